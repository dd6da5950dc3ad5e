#pragma once
// Prescribed motion of a wall: every wall particle follows r(t) given its
// position r0 at t = 0. Paddles (flap, piston) are motions of this kind.
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "wecopt/solver/error.hpp"
#include "wecopt/solver/vec2.hpp"

namespace wecopt {

class FieldReader;
class SimulationView;
struct Case;

class WallMotion {
 public:
  virtual ~WallMotion() = default;
  virtual Vec2 position(Vec2 r0, double t) const = 0;
  virtual Vec2 velocity(Vec2 r0, double t) const = 0;
  virtual Vec2 acceleration(Vec2 r0, double t) const = 0;
  // The field and the reason this motion cannot run as read, or nothing. A
  // motion that a case section must drive (a paddle, driven by "waves")
  // says so here; parse_case asks once every section has had its turn.
  virtual std::optional<FieldError> unready() const { return std::nullopt; }

  // A motion that answers the flow (an absorbing paddle) has state of its
  // own. Each simulation asks for its own instance (nullptr: this one has no
  // state and can be shared), lets it see the flow once at the end of every
  // step, and keeps its state in the checkpoint.
  virtual std::shared_ptr<const WallMotion> instance_for_simulation() const { return nullptr; }
  virtual void observe(const SimulationView&) const {}
  virtual void save(std::ostream&) const {}
  virtual void load(std::istream&) const {}
};

// A motion type readable from a case file: `"motion": {"type": NAME, ...}`.
// The factory reads its own fields from the reader; `c` is the case read so
// far (dx, gravity, fluid, waves), for motions that derive from it.
using MotionFactory = std::function<std::shared_ptr<const WallMotion>(FieldReader&, const Case& c)>;
void register_motion(const std::string& type, MotionFactory factory);
std::shared_ptr<const WallMotion> make_motion(FieldReader& r, const Case& c);

}  // namespace wecopt
