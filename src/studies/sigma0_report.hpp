// SPDX-License-Identifier: MIT
// The report of the sigma0 sweep, a function of sigma0.csv alone (`sliverkit sigma0
// --report-only DIR` regenerates it): summary.json, report.md and gnuplot PNGs.  Per cell
// the median over seeds of the empirical sigma0 (min sigma = V/L^3 after exudation) with a
// percentile-bootstrap interval; the orderings paired by seed (Wilcoxon signed-rank); the
// trend with n (Kendall's tau, Theil-Sen); the gap to the Sliver Theorem's sigma0
// (paper-constants, MPFR enclosures).
#pragma once
#include "studies/sigma0_csv.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace sliverkit::studies::sigma0 {

struct Report {
  nlohmann::json summary;                                 ///< summary.json
  std::string markdown;                                   ///< report.md
  std::vector<std::pair<std::string, std::string>> pngs;  ///< file name, bytes
};

/// The report of `csv`.  The figures need gnuplot (skipped, and said so, without it);
/// io::PlotError when gnuplot fails.
Report make_report(const Csv& csv);

/// make_report, its files written atomically into `dir`; a gnuplot failure as io::InputError.
void write_report(const std::string& dir, const Csv& csv);

}  // namespace sliverkit::studies::sigma0
