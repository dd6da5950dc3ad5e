#pragma once
// Flap and piston wavemakers as wall motions. A wall reads
//   "motion": {"type": "flap", "hinge": [x, z]}   or   {"type": "piston"}
// and is at rest until the case's "waves" section drives it: parse_case
// reads the walls before the sections, so the section binds every paddle
// to its wave. A paddle no section drove is refused by parse_case
// (unready), naming the motion's field.
#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "wecopt/solver/motion.hpp"
#include "wecopt/waves/flap_paddle.hpp"
#include "wecopt/waves/piston_paddle.hpp"

namespace wecopt {

enum class PaddleKind { flap, piston };

class PaddleMotion final : public WallMotion {
 public:
  // Unbound, as read from the wall: `field` is its JSON pointer, for errors.
  PaddleMotion(PaddleKind kind, Vec2 hinge, std::string field);

  PaddleKind kind() const { return kind_; }
  Vec2 hinge() const { return hinge_; }
  const std::string& field() const { return field_; }
  bool bound() const { return !std::holds_alternative<std::monostate>(drive_); }

  // The same paddle driven by a wave.
  std::shared_ptr<const PaddleMotion> driven_by(waves::FlapPaddle flap) const;
  std::shared_ptr<const PaddleMotion> driven_by(waves::PistonPaddle piston) const;

  // Horizontal displacement of the paddle at the still-water level.
  waves::TimeDerivatives swl_displacement(double t) const;

  Vec2 position(Vec2 r0, double t) const override;
  Vec2 velocity(Vec2 r0, double t) const override;
  Vec2 acceleration(Vec2 r0, double t) const override;
  std::optional<FieldError> unready() const override;

 private:
  waves::WallPointKinematics at(Vec2 r0, double t) const;
  PaddleKind kind_;
  Vec2 hinge_;
  std::string field_;
  std::variant<std::monostate, waves::FlapPaddle, waves::PistonPaddle> drive_;
};

class Monitor;
// Records the paddle's displacement at the still-water level ("paddle"
// in results.h5) and carries the generated wave in its figures.
std::shared_ptr<Monitor> make_paddle_monitor(std::shared_ptr<const PaddleMotion> paddle, const nlohmann::json& wave);

// Registers the "flap" and "piston" motion types.
void register_paddle_motions();

}  // namespace wecopt
