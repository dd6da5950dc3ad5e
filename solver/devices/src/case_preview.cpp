#include "wecopt/devices/case_preview.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "wecopt/solver/simulation.hpp"

namespace wecopt::devices {

namespace {

struct Frame {
  Vec2 lo, hi;
  double scale = 1, margin = 40;
  double px(double x) const { return margin + (x - lo.x) * scale; }
  double pz(double z) const { return margin + (hi.z - z) * scale; }  // SVG's y runs down
};

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

}  // namespace

std::string case_preview_svg(const Case& c, double width_px, PreviewCounts* counts) {
  const Simulation sim(c);
  const auto& p = sim.particles();
  Frame f;
  f.lo = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  f.hi = -f.lo;
  for (std::size_t i = 0; i < p.size(); ++i) {
    f.lo = {std::min(f.lo.x, p.x[i]), std::min(f.lo.z, p.z[i])};
    f.hi = {std::max(f.hi.x, p.x[i]), std::max(f.hi.z, p.z[i])};
  }
  const double span = std::max(f.hi.x - f.lo.x, 1e-9);
  f.scale = (width_px - 2 * f.margin) / span;
  const double height_px = (f.hi.z - f.lo.z) * f.scale + 2 * f.margin + 30;
  const double radius = std::max(0.3, 0.45 * c.dx * f.scale);

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fmt(width_px) << "\" height=\"" << fmt(height_px)
      << "\" viewBox=\"0 0 " << fmt(width_px) << " " << fmt(height_px) << "\">\n"
      << "<title>" << c.name << ": walls and initial particles, dx = " << c.dx << " m</title>\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  PreviewCounts n;
  const char* colour[] = {"#1f77b4", "#7f7f7f", "#ff7f0e"};  // fluid, fixed wall, moving wall
  for (int layer = 0; layer < 3; ++layer) {
    svg << "<g fill=\"" << colour[layer] << "\">\n";
    for (std::size_t i = 0; i < p.size(); ++i) {
      int kind = -1;
      if (p.kind[i] == ParticleKind::fluid) kind = 0;
      else if (p.kind[i] == ParticleKind::wall) kind = c.walls[p.group[i]].motion ? 2 : 1;
      if (kind != layer) continue;
      (kind == 0 ? n.fluid : kind == 1 ? n.wall : n.moving_wall)++;
      svg << "<circle cx=\"" << fmt(f.px(p.x[i])) << "\" cy=\"" << fmt(f.pz(p.z[i])) << "\" r=\"" << fmt(radius)
          << "\"/>\n";
    }
    svg << "</g>\n";
  }
  for (const auto& w : c.walls) {
    svg << "<" << (w.closed ? "polygon" : "polyline") << " fill=\"none\" stroke=\"black\" stroke-width=\"1\" points=\"";
    for (Vec2 q : w.points) svg << fmt(f.px(q.x)) << "," << fmt(f.pz(q.z)) << " ";
    svg << "\"><title>" << w.name << "</title></" << (w.closed ? "polygon" : "polyline") << ">\n";
  }
  for (const auto& g : c.gauges) {
    const double z = g.kind == GaugeKind::point ? g.z : f.hi.z;
    svg << "<path d=\"M" << fmt(f.px(g.x) - 5) << "," << fmt(f.pz(z) - 5) << " l10,10 m0,-10 l-10,10\" stroke=\"red\" "
        << "stroke-width=\"2\"><title>gauge " << g.name << "</title></path>\n";
  }
  svg << "<text x=\"" << fmt(f.margin) << "\" y=\"" << fmt(height_px - 12) << "\" font-family=\"sans-serif\" "
      << "font-size=\"14\">" << c.name << " (dx = " << c.dx << " m): " << n.fluid << " fluid (blue), " << n.wall
      << " wall (grey), " << n.moving_wall << " moving wall (orange) particles; gauges in red</text>\n</svg>\n";
  if (counts) *counts = n;
  return svg.str();
}

}  // namespace wecopt::devices
