// SPDX-License-Identifier: MIT
#include "io/histogram.hpp"

#include "io/format_number.hpp"
#include "io/gnuplot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace sliverkit::io {
std::string histogram_png(const std::string& title, const std::string& xlabel, const std::vector<std::string>& names,
                          const std::vector<std::vector<double>>& values, double lo, double hi, int bins) {
  std::ostringstream out;
  {
    const double w = (hi - lo) / bins;
    for (const auto& vs : values) {
      std::vector<long> count(static_cast<size_t>(bins), 0);
      for (double v : vs) {
        if (!std::isfinite(v)) continue;
        const int k = std::clamp(static_cast<int>(std::floor((v - lo) / w)), 0, bins - 1);
        ++count[static_cast<size_t>(k)];
      }
      for (int k = 0; k < bins; ++k)
        out << format_double(lo + (k + 0.5) * w, "%.9g") << " " << (count[static_cast<size_t>(k)] ? std::to_string(count[static_cast<size_t>(k)]) : "nan") << "\n";
      out << "\n\n";
    }
  }
  std::ostringstream gp;
  {
    static const char* colours[] = {"#000000", "#e41a1c", "#377eb8", "#4daf4a", "#984ea3", "#ff7f00"};
    gp << "set terminal pngcairo size 1000,720 noenhanced\n"
       << "set output \"plot.png\"\n"
       << "set title " << gnuplot_string(title) << "\n"
       << "set xlabel " << gnuplot_string(xlabel) << "\n"
       << "set ylabel \"tetrahedra per bin (log scale)\"\n"
       << "set logscale y\nset xrange [" << lo << ":" << hi << "]\nset key below\n"
       << "plot ";
    for (size_t i = 0; i < names.size(); ++i)
      gp << (i ? ", " : "") << "\"hist.dat\" index " << i << " using 1:2 with histeps lw "
         << (i == 0 ? 3 : 2) << " lc rgb \"" << colours[i % 6] << "\" title " << gnuplot_string(names[i]);
    gp << "\n";
  }
  return gnuplot_png(gp.str(), {{"hist.dat", out.str()}});
}

}  // namespace sliverkit::io
