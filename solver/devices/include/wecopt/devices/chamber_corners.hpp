#pragma once
// The OWC chamber's outline and its three chamferable corners. Fig. 5.3 of
// the thesis is not in the text; the project's reading (physics notes):
//   corner 1: the chamber-side lower corner of the front wall (its lip),
//   corner 2: where the chamber floor (the beach) meets the back wall,
//   corner 3: where the back wall meets the chamber roof.
// A chamfer (A_k, B_k) cuts corner k with a straight wall whose legs are
// A_k horizontal and B_k vertical. This file is the only place that says
// which corner is which, so the reading can change here alone.
#include <array>
#include <string>
#include <vector>

#include "wecopt/solver/vec2.hpp"

namespace wecopt::devices {

struct Chamfer {
  double A = 0;  // horizontal leg, m
  double B = 0;  // vertical leg, m
  bool cuts() const { return A > 0 || B > 0; }
};

// The chamber in tank coordinates (x from the paddle, z up from the bed at
// the paddle). The bed is flat up to the toe, then rises with `bed_slope`.
struct ChamberShape {
  double toe_x = 0, bed_slope = 0;
  double seaward_face_x = 0;  // front wall, sea side
  double chamber_face_x = 0;  // front wall, chamber side
  double back_wall_x = 0;     // back wall, chamber side
  double lip_z = 0;           // underside of the front wall
  double roof_z = 0;          // underside of the roof
  double top_z = 0;           // top of the front wall's seaward face
  std::array<Chamfer, 3> chamfers;  // corners 1, 2, 3

  double bed_z(double x) const { return x > toe_x ? bed_slope * (x - toe_x) : 0.0; }
};

// The wetted outline from the bed's toe to the top of the front wall's
// seaward face, walking with the solid on the right: up the beach into the
// chamber, up the back wall, along the roof, down the front wall's chamber
// face, under the lip and up its seaward face.
std::vector<Vec2> chamber_outline(const ChamberShape& s);

// How long the legs of corner k's chamfer may be: the walls it cuts, less
// what the other corners' chamfers already take of them.
struct CornerRoom {
  std::string corner;              // e.g. "corner 1 (front-wall lip)"
  double horizontal = 0;           // room for A_k, m
  std::string horizontal_wall;     // the wall A_k runs along
  double vertical = 0;             // room for B_k, m
  std::string vertical_wall;
};
CornerRoom corner_room(const ChamberShape& s, int corner);

}  // namespace wecopt::devices
