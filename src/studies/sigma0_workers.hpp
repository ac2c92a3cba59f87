// SPDX-License-Identifier: MIT
// The sigma0 sweep's execution: the runs of a plan (sigma0_plan.hpp) shared out statically,
// the t-th run to do to MPI rank t mod K (sigma0_mpi.hpp; one rank without a launcher) and
// within a rank the u-th to local worker process u mod J.  A worker generates and refines
// each of its point sets once and runs each (omega0, order, criterion) on it as
// studies::run_periodic (--check as given, exact validation) in a forked child, so a crash
// is a failed row, not a lost sweep.  Rank 0 gathers the rows into sigma0.csv in the plan's
// order (rewritten at most every 2 s, so an interrupted sweep keeps its finished rows for
// --resume), so the CSV does not depend on K or J; then it writes the report
// (sigma0_report.hpp).
#pragma once
#include "studies/sigma0_plan.hpp"

#include <string>

namespace sliverkit::studies::sigma0 {

/// What a finished sweep did (filled on rank 0; `root` false elsewhere).
struct SweepSummary {
  bool root = false;
  size_t runs = 0, failed = 0, resumed = 0;
  size_t ranks = 1, jobs = 1;  ///< MPI ranks x local worker processes of this rank
  double seconds = 0;
  std::string csv_path;
};

/// Runs `plan` (its options checked by make_plan and the caller) in an MPI session of its
/// own; writes plan.o.out/sigma0.csv, summary.json, report.md and the figures.  Progress on
/// stderr unless plan.o.quiet.  An error on one of several ranks aborts them all.
SweepSummary run_sweep(const Plan& plan);

}  // namespace sliverkit::studies::sigma0
