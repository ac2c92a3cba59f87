// SPDX-License-Identifier: MIT
// Histograms of several value sets (one curve each) as a PNG, log-scaled counts: the sigma
// and dihedral-angle distributions before and after exudation of the main job.
#pragma once
#include <string>
#include <vector>

namespace sliverkit::io {

/// Bins of [lo, hi) (`bins` of them) computed here, so the data are deterministic; values
/// outside are clamped into the first or last bin, non-finite values skipped.  Throws
/// PlotError (io/gnuplot.hpp) when gnuplot is missing or fails.
std::string histogram_png(const std::string& title, const std::string& xlabel, const std::vector<std::string>& names,
                          const std::vector<std::vector<double>>& values, double lo, double hi, int bins);

}  // namespace sliverkit::io
