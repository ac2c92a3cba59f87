// SPDX-License-Identifier: MIT
#include "io/scatter_plot.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sliverkit::io {
namespace {

using geometry::DihedralConvention;
using quality::kShapeClassCount;
using quality::ShapeClass;

// good in grey (the bulk), the nine classes in distinct colours, slivers in black.
constexpr const char* kColours[kShapeClassCount] = {"#b0b0b0", "#e41a1c", "#377eb8", "#4daf4a", "#984ea3",
                                                    "#ff7f00", "#a65628", "#f781bf", "#00a0c0", "#000000"};

}  // namespace

std::string ratio_angle_plot_png(const std::vector<quality::CellMeasures>& cells, geometry::DihedralConvention convention,
                                 const std::string& title) {
  double max_rl = 10;
  std::ostringstream out;
  {
    // One block per shape class (blank-line separated: gnuplot's "index").
    for (int k = 0; k < kShapeClassCount; ++k) {
      out << "# " << quality::to_string(static_cast<ShapeClass>(k)) << "\n";
      bool any = false;
      for (const auto& c : cells) {
        if (c.degenerate || static_cast<int>(c.shape) != k) continue;
        char buf[64];
        const double z = convention == DihedralConvention::true_angle ? c.zeta_true_deg : c.zeta_folded_deg;
        std::snprintf(buf, sizeof buf, "%.6g %.6g\n", c.radius_edge, z);
        out << buf;
        max_rl = std::max(max_rl, c.radius_edge);
        any = true;
      }
      if (!any) out << "nan nan\n";  // keep the block so the index numbering stays fixed
      out << "\n\n";
    }
  }
  std::ostringstream gp;
  {
    gp << "set terminal pngcairo size 1000,750 noenhanced\n"
       << "set output \"plot.png\"\n"
       << "set title " << gnuplot_string(title) << "\n"
       << "set logscale x\n"
       << "set xrange [0.5:" << std::ceil(max_rl * 1.2) << "]\n"
       << "set yrange [0:75]\n"
       << "set xlabel \"radius-edge ratio r/l (log scale)\"\n"
       << "set ylabel " << gnuplot_string(std::string("minimum dihedral angle zeta, degrees (") +
                                          (convention == DihedralConvention::true_angle ? "true angle" : "folded") + ")")
       << "\n"
       << "set key outside right\n"
       << "set arrow from graph 0, first 5 to graph 1, first 5 nohead dt 2 lc rgb \"gray40\"\n"
       << "set arrow from 1, graph 0 to 1, graph 1 nohead dt 2 lc rgb \"gray40\"\n"
       << "plot ";
    for (int k = 0; k < kShapeClassCount; ++k)
      gp << (k ? ", " : "") << "\"cells.dat\" index " << k
         << " using 1:2 with points pt 7 ps " << (k == 0 ? "0.2" : "0.35") << " lc rgb \"" << kColours[k] << "\" title "
         << gnuplot_string(quality::to_string(static_cast<ShapeClass>(k)));
    gp << "\n";
  }
  return io::gnuplot_png(gp.str(), {{"cells.dat", out.str()}});
}

}  // namespace sliverkit::io
