#pragma once
// A point or vector in the vertical plane: x horizontal, z vertical (up).
#include <cmath>

namespace wecopt {

using real = double;

struct Vec2 {
  real x = 0, z = 0;
  constexpr Vec2() = default;
  constexpr Vec2(real x_, real z_) : x(x_), z(z_) {}
  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, z + o.z}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, z - o.z}; }
  constexpr Vec2 operator*(real s) const { return {x * s, z * s}; }
  constexpr Vec2 operator/(real s) const { return {x / s, z / s}; }
  constexpr Vec2 operator-() const { return {-x, -z}; }
  Vec2& operator+=(Vec2 o) { x += o.x; z += o.z; return *this; }
  Vec2& operator-=(Vec2 o) { x -= o.x; z -= o.z; return *this; }
  Vec2& operator*=(real s) { x *= s; z *= s; return *this; }
};
inline constexpr Vec2 operator*(real s, Vec2 v) { return v * s; }
inline constexpr real dot(Vec2 a, Vec2 b) { return a.x * b.x + a.z * b.z; }
// z-component of the 3D cross product of two in-plane vectors.
inline constexpr real cross(Vec2 a, Vec2 b) { return a.x * b.z - a.z * b.x; }
inline real norm(Vec2 a) { return std::sqrt(dot(a, a)); }
inline constexpr real norm2(Vec2 a) { return dot(a, a); }
// Rotate by angle theta (counter-clockwise).
inline Vec2 rotate(Vec2 a, real theta) {
  const real c = std::cos(theta), s = std::sin(theta);
  return {c * a.x - s * a.z, s * a.x + c * a.z};
}

}  // namespace wecopt
