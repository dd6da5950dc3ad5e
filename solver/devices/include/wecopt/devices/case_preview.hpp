#pragma once
// A picture of what a case will simulate, before the run: its wall lines,
// its initial particles coloured by kind (fluid, fixed wall, moving wall)
// and its gauges, as an SVG. Works for any case, with a device or without.
#include <string>

#include "wecopt/solver/case.hpp"

namespace wecopt::devices {

struct PreviewCounts {
  std::size_t fluid = 0, wall = 0, moving_wall = 0;
};

// Builds the initial particles exactly as a run would and draws them.
// `width_px` is the picture's width; its height follows the case's aspect.
std::string case_preview_svg(const Case& c, double width_px = 1600, PreviewCounts* counts = nullptr);

}  // namespace wecopt::devices
