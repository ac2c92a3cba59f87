// SPDX-License-Identifier: MIT
#include "io/skyline_plot.hpp"

#include "io/format_number.hpp"

#include <algorithm>
#include <sstream>

namespace sliverkit::io {
namespace {

std::string g17(double x) { return format_double(x, "%.17g"); }

}  // namespace

std::string skyline_png(const SkylinePlot& p) {
  double ymax = 0;
  std::ostringstream out;
  for (size_t i = 0; i < p.lo.size(); ++i) {
    out << g17(p.lo[i]) << " " << g17(p.quality[i]) << "\n";
    ymax = std::max(ymax, p.quality[i]);
  }
  out << g17(p.hi) << " " << g17(p.quality.back()) << "\n";
  out << "\n\n" << g17(p.weight) << " " << g17(p.weight_quality) << "\n";
  std::ostringstream gp;
  gp << "set terminal pngcairo size 1000,650 noenhanced\n"
     << "set output \"plot.png\"\n"
     << "set title " << gnuplot_string(p.title) << "\n"
     << "set xlabel " << gnuplot_string("weight P^2 in W(p) = [0, omega0^2 N(p)^2] = [0, " + g17(p.t_max) + "]") << "\n"
     << "set ylabel " << gnuplot_string("minimum over the star: " + p.quality_name) << "\n"
     << "set xrange [0:" << g17(p.t_max) << "]\n"
     << "set yrange [0:" << g17(ymax > 0 ? ymax * 1.15 : 1) << "]\n"
     << "set key bottom right\n"
     << "set arrow from " << g17(p.weight) << ", graph 0 to " << g17(p.weight)
     << ", graph 1 nohead dt 2 lc rgb \"#e41a1c\"\n"
     << "plot \"skyline.dat\""
     << " index 0 using 1:2 with steps lw 2 lc rgb \"#377eb8\" title \"skyline (min quality of the star)\", "
     << "\"skyline.dat\""
     << " index 1 using 1:2 with points pt 7 ps 1.6 lc rgb \"#e41a1c\" title "
     << gnuplot_string("chosen weight " + g17(p.weight)) << "\n";
  return gnuplot_png(gp.str(), {{"skyline.dat", out.str()}});
}

}  // namespace sliverkit::io
