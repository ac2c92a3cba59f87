// SPDX-License-Identifier: MIT
// The kit's main job (`sliverkit run`): the periodic sliver-exudation study on an embedded
// default input.  n uniform points in [0,1)^3 (seeded) are refined once to Ratio Property
// [rho0] (one circumcentre at a time, worst first), and the same periodic Delaunay
// triangulation is exuded four times with `--check cross` (the double path proposes, the
// exact path decides, every pumping decision compared): criterion sigma (theory paper) and
// zeta (experimental paper), each in random (seeded) and worst-first order.  Each run is
// studies::run_periodic in memory, ending with its exact validation.  The study writes under
// its directory: report.md, report.json, the point file, each run's weights and full report,
// and gnuplot figures (sigma and dihedral-angle distributions before and after, the
// experimental paper's Fig. 3 ratio-angle scatter before and after).  Deterministic except
// the timings (every timing key of report.json contains "seconds").
#pragma once
#include "io/table.hpp"
#include "studies/periodic_run.hpp"
#include "triangulation/refine.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace sliverkit::studies {

struct MainStudyOptions {
  size_t n = 2000;
  double rho0 = 1.0;
  double omega0 = 0.45;
  std::uint64_t seed = 1;
  std::string out_dir = "out";
  bool quiet = false;  ///< no progress on stderr
};

/// One of the four exudations.
struct MainStudyRun {
  std::string criterion, order;
  std::string name() const { return criterion + "-" + order; }
  std::string label() const { return criterion + ", " + order; }
  PeriodicRun run;
  nlohmann::json report;  ///< the entry of report.json's "runs"
};

struct MainStudy {
  MainStudyOptions options;
  std::string command;  ///< the `sliverkit run ...` line that reproduces it
  triangulation::RefinementResult refinement;
  double seconds_refinement = 0;
  quality::Statistics before;  ///< the Delaunay triangulation, per-cell measures kept
  std::vector<MainStudyRun> runs;
  io::Table table;                              ///< before/after, one column per run
  std::vector<std::string> figures;             ///< file names under out_dir
  std::string figure_note;                      ///< why figures were skipped, or ""
  double seconds_total = 0;
  bool all_valid() const;
};

/// Runs the study and writes its files under options.out_dir (atomically).  Throws
/// constants::ParameterError on parameters out of range, io::InputError on other bad input
/// and when a run's exact validation fails (regular, Weight Property: after that run's files
/// are written, before report.md); a rebuild that differs is in the result (all_valid()).
MainStudy run_main_study(const MainStudyOptions& options);

}  // namespace sliverkit::studies
