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
#include "wecopt/waves/active_absorption.hpp"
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

  // The same paddle absorbing the waves that come back to it
  // (active_absorption.hpp); `face_x` is its face at the still-water level
  // at rest, `still_water_z` that level.
  std::shared_ptr<const PaddleMotion> absorbing(waves::AbsorberSettings settings, double face_x,
                                                double still_water_z) const;
  bool absorbs() const { return absorption_ != nullptr; }

  // Horizontal displacement of the paddle at the still-water level, the
  // absorption's correction included.
  waves::TimeDerivatives swl_displacement(double t) const;
  // The correction alone, and the reflected elevation it answers (0 without absorption).
  waves::TimeDerivatives absorption_correction(double t) const;
  double reflected_elevation() const;

  Vec2 position(Vec2 r0, double t) const override;
  Vec2 velocity(Vec2 r0, double t) const override;
  Vec2 acceleration(Vec2 r0, double t) const override;
  std::optional<FieldError> unready() const override;
  std::shared_ptr<const WallMotion> instance_for_simulation() const override;
  void observe(const SimulationView& sim) const override;
  void save(std::ostream& out) const override;
  void load(std::istream& in) const override;

 private:
  struct Absorption {
    waves::ActiveAbsorber absorber;
    double face_x = 0, still_water_z = 0;
    double reference = 0;  // the probe's surface level in still water
    bool has_reference = false;
  };
  waves::WallPointKinematics at(Vec2 r0, double t) const;
  waves::TimeDerivatives target_swl_displacement(double t) const;
  PaddleKind kind_;
  Vec2 hinge_;
  std::string field_;
  std::variant<std::monostate, waves::FlapPaddle, waves::PistonPaddle> drive_;
  // The controller's state; not shared between simulations (instance_for_simulation).
  std::shared_ptr<Absorption> absorption_;
};

class Monitor;
// Records the displacement at the still-water level of the paddle that is
// case wall `wall` ("paddle" in results.h5), with the absorption's
// correction and the reflected elevation when it absorbs, and carries the
// generated wave in its figures.
std::shared_ptr<Monitor> make_paddle_monitor(std::size_t wall, bool absorbs, const nlohmann::json& wave);

// Registers the "flap" and "piston" motion types.
void register_paddle_motions();

}  // namespace wecopt
