#include "wecopt/solver/paddle_motion.hpp"

#include "wecopt/solver/case.hpp"
#include "wecopt/solver/field_reader.hpp"

namespace wecopt {

namespace {
Eigen::Vector2d eigen(Vec2 v) { return {v.x, v.z}; }
Vec2 vec(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }
}  // namespace

PaddleMotion::PaddleMotion(PaddleKind kind, Vec2 hinge, std::string field)
    : kind_(kind), hinge_(hinge), field_(std::move(field)) {}

std::shared_ptr<const PaddleMotion> PaddleMotion::driven_by(waves::FlapPaddle flap) const {
  auto m = std::make_shared<PaddleMotion>(*this);
  m->drive_ = std::move(flap);
  return m;
}

std::shared_ptr<const PaddleMotion> PaddleMotion::driven_by(waves::PistonPaddle piston) const {
  auto m = std::make_shared<PaddleMotion>(*this);
  m->drive_ = std::move(piston);
  return m;
}

waves::TimeDerivatives PaddleMotion::swl_displacement(double t) const {
  if (const auto* f = std::get_if<waves::FlapPaddle>(&drive_)) return f->swl_displacement(t);
  if (const auto* p = std::get_if<waves::PistonPaddle>(&drive_)) return p->swl_displacement(t);
  return {};
}

waves::WallPointKinematics PaddleMotion::at(Vec2 r0, double t) const {
  if (const auto* f = std::get_if<waves::FlapPaddle>(&drive_)) return f->wall_point(eigen(r0), t);
  if (const auto* p = std::get_if<waves::PistonPaddle>(&drive_)) return p->wall_point(eigen(r0), t);
  waves::WallPointKinematics rest;
  rest.position = eigen(r0);
  return rest;
}

std::optional<FieldError> PaddleMotion::unready() const {
  if (bound()) return std::nullopt;
  return FieldError{field_ + "/type", std::string("is \"") + (kind_ == PaddleKind::flap ? "flap" : "piston") +
                                          "\", a paddle that only a \"waves\" section drives; the case has none, "
                                          "so the paddle would stay at rest"};
}

Vec2 PaddleMotion::position(Vec2 r0, double t) const { return vec(at(r0, t).position); }
Vec2 PaddleMotion::velocity(Vec2 r0, double t) const { return vec(at(r0, t).velocity); }
Vec2 PaddleMotion::acceleration(Vec2 r0, double t) const { return vec(at(r0, t).acceleration); }

void register_paddle_motions() {
  register_motion("flap", [](FieldReader& r, const Case&) -> std::shared_ptr<const WallMotion> {
    const Vec2 hinge = r.point("hinge");
    return std::make_shared<PaddleMotion>(PaddleKind::flap, hinge, r.path());
  });
  register_motion("piston", [](FieldReader& r, const Case&) -> std::shared_ptr<const WallMotion> {
    return std::make_shared<PaddleMotion>(PaddleKind::piston, Vec2{}, r.path());
  });
}

}  // namespace wecopt
