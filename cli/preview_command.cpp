// wecopt preview CASE.json --out FILE.svg
#include <cstdio>
#include <fstream>
#include <string>

#include "commands.hpp"
#include "wecopt/solver/case.hpp"
#include "wecopt/solver/error.hpp"
#include "wecopt/solver/geometry_svg.hpp"

namespace wecopt::cli {

namespace {
void preview_usage(FILE* to) {
  std::fprintf(to,
               "usage: wecopt preview CASE.json --out FILE.svg [--width PIXELS]\n\n"
               "Draws what the case will simulate, without running it: the wall lines and the\n"
               "initial particles (fluid blue, fixed walls grey, moving walls orange, bodies purple),\n"
               "gauges in red; the same picture as POST /api/v1/preview (geometry_svg).\n"
               "Exit status: 0 written, 2 bad case or usage, 1 cannot write the file.\n");
}
}  // namespace

int preview_main(int argc, char** argv) {
  std::string case_path, out;
  double width = 1600;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      preview_usage(stdout);
      return 0;
    } else if ((a == "--out" || a == "--width") && i + 1 < argc) {
      const std::string v = argv[++i];
      if (a == "--out") {
        out = v;
      } else {
        try {
          width = std::stod(v);
        } catch (const std::exception&) {
          width = 0;
        }
        if (!(width >= 100 && width <= 20000)) {
          std::fprintf(stderr, "wecopt preview: --width must be a number of pixels in [100, 20000]\n");
          return 2;
        }
      }
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "wecopt preview: unknown option or missing value: %s\n", a.c_str());
      preview_usage(stderr);
      return 2;
    } else if (case_path.empty()) {
      case_path = a;
    } else {
      std::fprintf(stderr, "wecopt preview: one case file only\n");
      return 2;
    }
  }
  if (case_path.empty() || out.empty()) {
    preview_usage(stderr);
    return 2;
  }
  try {
    const Case c = load_case_file(case_path);
    GeometrySvgOptions options;
    options.width_px = width;
    // A file on disk, not a response to send: draw every particle.
    options.max_particles = 20'000'000;
    GeometrySvgCounts n;
    const std::string svg = geometry_svg(c, options, &n);
    std::ofstream f(out);
    f << svg << "\n";
    if (!f) {
      std::fprintf(stderr, "wecopt preview: cannot write %s\n", out.c_str());
      return 1;
    }
    std::printf("%s: %zu fluid, %zu fixed-wall, %zu moving-wall, %zu body particles drawn to %s\n", c.name.c_str(),
                n.fluid, n.fixed_wall, n.moving_wall, n.body, out.c_str());
    return 0;
  } catch (const CaseError& e) {
    std::fprintf(stderr, "wecopt preview: %s is not a valid case:\n%s", case_path.c_str(), format_errors(e.errors()).c_str());
    return 2;
  }
}

}  // namespace wecopt::cli
