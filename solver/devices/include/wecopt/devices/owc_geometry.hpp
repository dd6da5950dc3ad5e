#pragma once
// The chapter 5 OWC tank (Fig. 5.2): a paddle at x = 0, still water of
// depth d, a bed rising with slope 4/10 from the toe at L1, and a chamber
// whose front wall's seaward face is at L2, closed by a back wall and a
// roof, in a tank of length L3.
#include <memory>
#include <string>
#include <vector>

#include "wecopt/devices/chamber_corners.hpp"
#include "wecopt/solver/case.hpp"
#include "wecopt/solver/error.hpp"

namespace wecopt::devices {

struct OwcGeometry {
  double depth = 10;            // d, still water at the paddle
  double tank_length = 120;     // L3
  double toe_x = 102.5;         // L1
  double beach_slope = 0.4;     // tan(theta), 4/10
  double front_wall_x = 110;    // L2, the front wall's seaward face
  double w = 3.3;               // chamber length (inside)
  double y = 3.0;               // front-wall draft below the still-water level
  double wall_thickness = 1.5;  // front wall; the back wall and roof are `layers` of particles
  double roof_height = 5.0;     // roof underside above the still-water level
  std::array<Chamfer, 3> chamfers;  // (A1,B1), (A2,B2), (A3,B3)

  // The chamber; the front wall's seaward face rises `roof_thickness` above the roof.
  ChamberShape shape(double roof_thickness) const;
  double still_water_z() const { return depth; }
};

// Every way the parameters contradict each other or the resolution, one
// FieldError per bad field, each naming the allowed range and the reason.
std::vector<FieldError> owc_geometry_errors(const OwcGeometry& g, double dx, int layers,
                                            const std::string& path);

// Adds the paddle (with `paddle_motion`, null: fixed), the bed, beach and
// chamber walls and the still water to the case.
void add_owc_geometry(const OwcGeometry& g, Case& c, int layers, std::shared_ptr<const WallMotion> paddle_motion);

}  // namespace wecopt::devices
