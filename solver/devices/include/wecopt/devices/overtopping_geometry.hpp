#pragma once
// The chapter 4 overtopping flume (Fig. 4.1): a paddle at x = 0, still
// water of depth d, a 1/10 slope from L1 to L2, then the device's ramp at
// angle alpha up to a crest Rc above still water, and a reservoir behind
// the crest that the overtopping water falls into.
#include <memory>
#include <string>
#include <vector>

#include "wecopt/solver/case.hpp"
#include "wecopt/solver/error.hpp"

namespace wecopt::devices {

struct OvertoppingGeometry {
  double depth = 0.82;          // d, still water at the paddle
  double flume_length = 12.5;   // L3
  double slope_start_x = 5;     // L1
  double slope_end_x = 8;       // L2, where the ramp starts
  double bed_slope = 0.1;       // 1/10
  double alpha_degrees = 45;    // ramp angle
  double crest_freeboard = 0.02;  // Rc, crest above still water (0.2 H)
  double crest_width = 0.1;     // flat top of the ramp
  double reservoir_floor_z = -1;  // < 0: the bed level at the ramp's foot
  double wall_height = 0;       // <= 0: 1.5 d

  double ramp_foot_z() const { return bed_slope * (slope_end_x - slope_start_x); }
  double crest_z() const { return depth + crest_freeboard; }
  double crest_front_x() const;  // where the ramp reaches the crest
  double crest_back_x() const { return crest_front_x() + crest_width; }  // the reservoir starts here
  double floor_z() const { return reservoir_floor_z < 0 ? ramp_foot_z() : reservoir_floor_z; }
  double top_z() const { return wall_height > 0 ? wall_height : 1.5 * depth; }
};

std::vector<FieldError> overtopping_geometry_errors(const OvertoppingGeometry& g, double dx, int layers,
                                                    const std::string& path);

// Adds the paddle (`paddle_motion`, null: fixed), the bed, slope, ramp,
// reservoir and end wall, and the still water seaward of the crest.
void add_overtopping_geometry(const OvertoppingGeometry& g, Case& c, int layers,
                              std::shared_ptr<const WallMotion> paddle_motion);

}  // namespace wecopt::devices
