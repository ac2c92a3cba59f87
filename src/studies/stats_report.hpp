// SPDX-License-Identifier: MIT
// `sliverkit stats FILE` as a study: the periodic Delaunay triangulation of a point file, its
// exact validation (issue 4, "--self-check": proved to be the periodic Delaunay triangulation
// of the file's points, triangulation::is_delaunay_exact, and with rho0 > 0 its Ratio
// Property [rho0] certified exactly) and its quality statistics as both papers report them
// (quality/statistics.hpp).  With a weights file, the same for the periodic regular
// triangulation of the weighted points, and the Weight Property [omega0] decided exactly: a
// researcher's weights (or another exuder's) checked as the kit checks its own.  Deterministic: the same file gives the same report.
#pragma once
#include "quality/statistics.hpp"
#include "triangulation/periodic_mesh.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace sliverkit::studies {

struct StatsStudy {
  std::string file;                       ///< point file (.pts or .xyz)
  quality::StatisticsOptions statistics;  ///< thresholds, eps, keep_cells
  bool self_check = true;                 ///< exact validation
  double rho0 = 0;                        ///< > 0: also certify Ratio Property [rho0] exactly
  /// A weights file (io::read_weights; "" for none): the statistics are then those of the
  /// periodic regular triangulation of (S0, weights), validated as such, and the weights'
  /// Weight Property [omega0] (Section 4) is decided exactly.
  std::string weights_file;
  double omega0 = 0.45;  ///< with weights_file: the Weight Property parameter, in (0, 1/2)
};

struct StatsReport {
  triangulation::PeriodicMesh mesh;
  quality::Statistics statistics;
  nlohmann::json validation;    ///< the "validation" key of `stats --json` (null without self-check)
  std::string validation_line;  ///< its line after the table ("" without self-check)
};

/// Reads, triangulates, validates and measures.  A bad file, a failed exact validation, a
/// failed Ratio Property or (with weights) a failed Weight Property throws io::InputError
/// "<file>: ...".
StatsReport stats_report(const StatsStudy& study);

}  // namespace sliverkit::studies
