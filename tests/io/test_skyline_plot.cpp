// SPDX-License-Identifier: MIT
// The skyline step plot (io/skyline_plot.hpp) and the sliver figure (io/sliver_figure.hpp):
// gnuplot renders both to PNG bytes (checked when gnuplot is installed).
#include "io/skyline_plot.hpp"
#include "io/sliver_figure.hpp"

#include <catch2/catch.hpp>

using namespace sliverkit::io;

namespace {

bool is_png(const std::string& bytes) { return bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0; }

}  // namespace

TEST_CASE("skyline_png and sliver_figure_png draw PNGs", "[io][plot]") {
  if (!have_gnuplot()) {
    WARN("gnuplot not installed: plots not drawn");
    return;
  }
  SkylinePlot p;
  p.lo = {0, 0.001, 0.002};
  p.quality = {0.1, 0.3, 0.2};
  p.hi = 0.004;
  p.t_max = 0.004;
  p.weight = 0.0015;
  p.weight_quality = 0.3;
  p.title = "skyline";
  p.quality_name = "sigma = V/L^3";
  CHECK(is_png(skyline_png(p)));

  const std::vector<sliverkit::geometry::Vec3<double>> pts{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<std::array<int, 3>> tris{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  std::vector<SliverPanel> panels{{"I", "I.dat", {}},
                                  {"X", "X.dat", {{pts[0], pts[1], pts[2], {0.3, 0.3, 0.01}}}}};
  CHECK(is_png(sliver_figure_png(pts, tris, tris.size(), panels)));
}
