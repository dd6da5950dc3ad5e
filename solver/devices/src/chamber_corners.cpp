#include "wecopt/devices/chamber_corners.hpp"

namespace wecopt::devices {

std::vector<Vec2> chamber_outline(const ChamberShape& s) {
  const Chamfer& lip = s.chamfers[0];
  const Chamfer& floor = s.chamfers[1];
  const Chamfer& roof = s.chamfers[2];
  const double xb = s.back_wall_x, xc = s.chamber_face_x;
  std::vector<Vec2> pts;
  pts.push_back({s.toe_x, 0});
  // Corner 2: the beach meets the back wall.
  if (floor.cuts()) {
    pts.push_back({xb - floor.A, s.bed_z(xb - floor.A)});
    pts.push_back({xb, s.bed_z(xb) + floor.B});
  } else {
    pts.push_back({xb, s.bed_z(xb)});
  }
  // Corner 3: the back wall meets the roof.
  if (roof.cuts()) {
    pts.push_back({xb, s.roof_z - roof.B});
    pts.push_back({xb - roof.A, s.roof_z});
  } else {
    pts.push_back({xb, s.roof_z});
  }
  pts.push_back({xc, s.roof_z});
  // Corner 1: the lip, the chamber-side lower corner of the front wall.
  if (lip.cuts()) {
    pts.push_back({xc, s.lip_z + lip.B});
    pts.push_back({xc - lip.A, s.lip_z});
  } else {
    pts.push_back({xc, s.lip_z});
  }
  pts.push_back({s.seaward_face_x, s.lip_z});
  pts.push_back({s.seaward_face_x, s.top_z});
  return pts;
}

CornerRoom corner_room(const ChamberShape& s, int corner) {
  const double length = s.back_wall_x - s.chamber_face_x;
  const double back_wall_height = s.roof_z - s.bed_z(s.back_wall_x);
  switch (corner) {
    case 1:
      return {"corner 1 (front-wall lip)", s.chamber_face_x - s.seaward_face_x, "the lip underside (wall_thickness)",
              s.roof_z - s.lip_z, "the front wall's chamber face (y + roof_height)"};
    case 2:
      return {"corner 2 (floor and back wall)", length, "the chamber floor (w)",
              back_wall_height - s.chamfers[2].B, "the back wall, less B3"};
    default:
      return {"corner 3 (back wall and roof)", length, "the roof (w)", back_wall_height - s.chamfers[1].B,
              "the back wall, less B2"};
  }
}

}  // namespace wecopt::devices
