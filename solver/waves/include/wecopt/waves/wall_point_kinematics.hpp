#pragma once
// Where a material point of a moving wall is, and how it moves, at time t.
// x horizontal (the direction the waves travel), z vertical, up.
#include <Eigen/Core>

namespace wecopt::waves {

struct WallPointKinematics {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();
};

}  // namespace wecopt::waves
