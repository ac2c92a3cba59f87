// SPDX-License-Identifier: MIT
// The skyline of one vertex as a step plot (the theory paper's Fig. 12; Section 7,
// "Searching the skyline"): weight P^2 on x, the minimum quality over the star on y, the
// chosen weight marked.  Rendered to PNG by gnuplot (io/gnuplot.hpp).
#pragma once
#include "io/gnuplot.hpp"

#include <string>
#include <vector>

namespace sliverkit::io {

struct SkylinePlot {
  std::vector<double> lo;       ///< t_i, the start of every interval
  std::vector<double> quality;  ///< the height of every interval, as a quality
  double hi = 0;                ///< the end of the last interval
  double t_max = 0;             ///< omega0^2 N(p)^2, the right end of W(p)
  double weight = 0;            ///< the chosen weight ...
  double weight_quality = 0;    ///< ... and the height of its interval
  std::string title;
  std::string quality_name;     ///< what the heights measure ("sigma = V/L^3", ...)
};

/// The PNG bytes; throws PlotError (gnuplot missing or failed).
std::string skyline_png(const SkylinePlot& plot);

}  // namespace sliverkit::io
