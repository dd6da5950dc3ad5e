#pragma once
// A picture of a case before it runs: its walls, the particles the solver
// would start from, and its gauges, as an SVG document. Used by the
// service's preview endpoint and by the CLI, so both draw the same thing.
#include <cstddef>
#include <string>

#include "wecopt/solver/case.hpp"

namespace wecopt {

struct GeometrySvgOptions {
  double width_px = 800;
  // Above this many particles the fluid is drawn as its region outlines
  // and the walls as lines only, so the picture stays small to send.
  std::size_t max_particles = 40000;
};

std::string geometry_svg(const Case& c, const GeometrySvgOptions& options = {});

}  // namespace wecopt
