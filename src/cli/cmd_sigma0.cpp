// SPDX-License-Identifier: MIT
// `sliverkit sigma0`: the empirical sigma0 study the theory paper asks for (Section 8,
// "Experiments": "how big a constant sigma0 we can expect in practical cases and how sigma0
// depends on rho0 and on omega0", and "whether some orderings perform better than others";
// issue 8).  A sweep over rho0 (the target of the ratio refinement; the achieved max r/l is
// recorded), omega0, n, generator, vertex order and criterion, K seeds per cell.  This file
// declares the options, checks their values and prints the outcome; the study lives in
// src/studies/: the grid of runs (sigma0_plan), the CSV store (sigma0_csv), the MPI ranks and
// worker processes that run it (sigma0_workers, sigma0_mpi: `mpirun -np K sliverkit sigma0
// ...`, --jobs J), and the report computed from the CSV alone (sigma0_report).
//
// The empirical sigma0 of a run is the minimum sigma = V/L^3 over the exuded triangulation.
// Outputs under --out, all written atomically: sigma0.csv (one row per run, rewritten at
// most every 2 s as rows arrive, so an interrupted sweep leaves its finished rows and
// --resume runs only the others; a failed run is a row with status "failed:<reason>", never
// dropped), then from the CSV alone: summary.json, report.md (tables) and gnuplot PNGs.
// `sliverkit sigma0 --report-only DIR` regenerates the last three from DIR/sigma0.csv.
// Deterministic except the three seconds_* columns (the last three of every row) and
// nothing else; the CSV does not depend on K or J (tests/sigma0/test_sigma0_mpi.sh).
#include "cli/command.hpp"
#include "cli/options.hpp"
#include "constants/parameters.hpp"
#include "exudation/exude.hpp"
#include "pointsets/generators.hpp"
#include "studies/sigma0_csv.hpp"
#include "studies/sigma0_plan.hpp"
#include "studies/sigma0_report.hpp"
#include "studies/sigma0_workers.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

namespace sliverkit::cli {
namespace {

namespace sigma0 = studies::sigma0;

/// The values of the sweep's lists (every rank, before MPI starts): rho0 and omega0 through
/// their one home (constants/parameters, exact on the double typed), the item that failed
/// named after the message; the names of orders, criteria, check and generator.
void check_values(const sigma0::Options& o) {
  const auto in_range = [](const std::string& list, const std::string& what, void (*check)(double, const std::string&)) {
    for (const auto& item : sigma0::parse_list(list, what)) {
      const double v = sigma0::parse_double(item, what);
      try {
        check(v, what);
      } catch (const constants::ParameterError& e) {
        throw InputError(std::string(e.what()) + ": " + item);
      }
    }
  };
  in_range(o.rho0, "--rho0", constants::check_rho0);
  in_range(o.omega0, "--omega0", constants::check_omega0);
  for (const auto& x : sigma0::parse_list(o.order, "--order")) named_option(exudation::parse_order, x);
  for (const auto& x : sigma0::parse_list(o.criterion, "--criterion")) named_option(exudation::parse_criterion, x);
  named_option(exudation::parse_check, o.check);
  named_option(pointsets::parse_generator, o.generator);
}

std::string render(const sigma0::SweepSummary& s, const std::string& out) {
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.1f", s.seconds);
  return "sliverkit sigma0: " + std::to_string(s.runs) + " runs (" + std::to_string(s.failed) + " failed, " +
         std::to_string(s.resumed) + " resumed) in " + seconds + " s on " + std::to_string(s.ranks) + " rank" +
         (s.ranks > 1 ? "s" : "") + " x " + std::to_string(s.jobs) + " job" + (s.jobs > 1 ? "s" : "") +
         "; written " + s.csv_path + ", " + out + "/summary.json, " + out + "/report.md and the figures\n";
}

int run_sigma0(const sigma0::Options& o) {
  if (!o.report_only.empty()) {
    sigma0::write_report(o.report_only, sigma0::read_csv(o.report_only + "/sigma0.csv"));
    std::cout << "sliverkit sigma0: report regenerated from " << o.report_only << "/sigma0.csv\n";
    return 0;
  }
  check_values(o);  // bad input: exit 2 on every rank, before MPI starts
  const auto summary = sigma0::run_sweep(sigma0::make_plan(o));
  if (summary.root) std::cout << render(summary, o.out);
  return 0;
}

void declare_options(CLI::App& sub, sigma0::Options& o) {
  sub.add_option("--rho0", o.rho0, "comma list of refinement targets (Ratio Property [rho0])")->capture_default_str();
  sub.add_option("--omega0", o.omega0, "comma list of Weight Property parameters in (0, 1/2)")->capture_default_str();
  sub.add_option("--n", o.n, "comma list of initial point counts (before refinement)")->capture_default_str();
  sub.add_option("--generator", o.generator, "uniform | jittered | bcc")->capture_default_str();
  sub.add_option("--order", o.order, "comma list of vertex orders: input, random, worst-first, worst-cell (CGAL's exuder's dynamic queue)")->capture_default_str();
  sub.add_option("--criterion", o.criterion, "comma list of criteria: sigma, zeta")->capture_default_str();
  sub.add_option("--seeds", o.seeds, "K seeds per cell: seed-base .. seed-base+K-1")->capture_default_str();
  sub.add_option("--seed-base", o.seed_base, "first seed")->capture_default_str();
  sub.add_option("--check", o.check, "exact | cross | none (the pipeline's decision check)")->capture_default_str();
  sub.add_flag("--pair-n-rho0", o.pair_n_rho0,
               "zip --n with --rho0 (the i-th n goes with the i-th rho0, for comparable vertex counts) instead of "
               "the cross product");
  sub.add_option("--out", o.out, "output directory (sigma0.csv, summary.json, report.md, PNGs)")->capture_default_str();
  sub.add_option("--report-only", o.report_only,
                 "regenerate summary.json, report.md and the figures of DIR from DIR/sigma0.csv; no runs");
  add_quiet_flag(sub, o.quiet);
  sub.add_option("--jobs", o.jobs,
                 "local worker processes (per MPI rank); 0: the cores this process may run on, shared by the "
                 "ranks of a node unless the launcher bound them")
      ->capture_default_str();
  sub.add_flag("--resume", o.resume,
               "keep the finished rows of an existing OUT/sigma0.csv of the same sweep and run only the others");
}

OptionsCommand<sigma0::Options> reg{
    "sigma0",
    "the empirical sigma0 study (theory paper, Section 8): a sweep over rho0, omega0, n, order, criterion, seeds",
    declare_options, run_sigma0};

}  // namespace
}  // namespace sliverkit::cli
