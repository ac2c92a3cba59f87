// SPDX-License-Identifier: MIT
// `sliverkit run`: the kit's main job, the periodic sliver-exudation study on an embedded
// default input (studies/main_study.hpp says what it does; this file parses and prints).
// The default n = 2000, rho0 = 1 (41,048 vertices after refinement) takes about 2 minutes
// on the 2-core development machine.
//
// `run --worked-example` keeps the kit's earlier main job: the geometry calculator on a
// built-in weighted sliver.
#include "sliverkit_revision.h"
#include "cli/command.hpp"
#include "cli/options.hpp"
#include "io/format_number.hpp"
#include "studies/main_study.hpp"
#include "studies/tet_report.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

namespace sliverkit::cli {
namespace {

using geometry::Exact;
using geometry::WeightedPoint;
using studies::TetInput;
using studies::render_tet_report;

// ---------------------------------------------------------------- the worked example

TetInput builtin_sliver() {
  const auto wp = [](Exact x, Exact y, Exact z, Exact w) {
    return WeightedPoint<Exact>{{x, y, z}, w};
  };
  TetInput in;
  in.tet = {wp(0, 0, Exact(1, 20), Exact(1, 100)), wp(1, 0, Exact(-1, 20), 0),
            wp(1, 1, Exact(1, 20), Exact(1, 50)), wp(0, 1, Exact(-1, 20), 0)};
  // Neighbours: above and below the sliver, and a ring around it in its plane.
  in.others = {wp(Exact(1, 2), Exact(1, 2), Exact(9, 10), 0), wp(Exact(1, 2), Exact(1, 2), Exact(-9, 10), 0),
               wp(Exact(-9, 10), Exact(1, 2), 0, 0),          wp(Exact(19, 10), Exact(1, 2), 0, 0),
               wp(Exact(1, 2), Exact(-9, 10), 0, 0),          wp(Exact(1, 2), Exact(19, 10), 0, 0)};
  for (auto& u : in.others) u.weight = Exact(1, 40);
  in.omega0 = Exact(9, 20);
  return in;
}

int run_worked_example(const std::string& out_dir) {
  const TetInput in = builtin_sliver();
  validate(in, false);
  const auto report = tet_report(in);
  const std::string text = render_tet_report(report);
  write_file_atomically(out_dir + "/worked-example.json", report.dump(2) + "\n");
  write_file_atomically(out_dir + "/worked-example.txt", text);
  std::cout << "sliverkit run --worked-example: the geometry calculator on the built-in weighted sliver\n\n"
            << text << "\nwritten: " << out_dir << "/worked-example.txt, " << out_dir << "/worked-example.json\n";
  return 0;
}

// ---------------------------------------------------------------- the study

constexpr size_t kDefaultN = 2000;  // about 2 minutes on 2 cores (README)
constexpr size_t kQuickN = 100;     // --quick (tests): a few seconds

struct RunOptions {
  studies::MainStudyOptions study;
  bool quick = false, worked_example = false;
};

int run_study(const studies::MainStudyOptions& o) {
  const studies::MainStudy study = studies::run_main_study(o);
  const auto& ref = study.refinement;
  const std::string& dir = o.out_dir;
  std::cout << "sliverkit run: sliver exudation on a periodic point set (revision " << SLIVERKIT_GIT_REVISION << ")\n"
            << "  input: " << o.n << " uniform points (seed " << o.seed << ") refined to Ratio Property [" << o.rho0
            << "]: " << ref.points.size() << " vertices, " << study.before.tetrahedra << " tetrahedra, max r/l "
            << io::format_double(ref.max_ratio, "%.6f") << (ref.reached ? "" : " (NOT reached)") << "\n"
            << "  exudation: omega0 " << o.omega0
            << ", every vertex once, --check cross (double proposes, exact decides, every decision compared)\n\n"
            << study.table.text() << "\n"
            << "  min dihedral: true = smallest angle (experimental paper); sine/CGAL = min(theta, 180 - theta) "
               "(CGAL's exuder)\n"
            << "  exact validation: regular, equals CGAL's rebuild, Weight Property [omega0] exactly\n\n"
            << "written: " << dir << "/report.md, " << dir << "/report.json";
  for (const auto& f : study.figures) std::cout << ", " << dir << "/" << f;
  std::cout << "\ntotal " << io::format_double(study.seconds_total, "%.1f") << " s\n";
  if (!study.all_valid()) throw InputError("exact validation failed for at least one run (see " + dir + "/report.md)");
  return 0;
}

CommandRegistrar reg{
    "run",
    "the kit's main job: the periodic sliver-exudation study on an embedded default (writes out/report.md)",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<RunOptions>();
      o->study.n = kDefaultN;
      auto* n = sub.add_option("--n", o->study.n, "uniform points before refinement")->capture_default_str();
      sub.add_option("--rho0", o->study.rho0, "refine once to Ratio Property [rho0]")->capture_default_str();
      add_omega0_option(sub, o->study.omega0);
      sub.add_option("--seed", o->study.seed, "seed of the points and of the random order")->capture_default_str();
      auto* out = sub.add_option("--out", o->study.out_dir, "report directory")->capture_default_str();
      sub.add_flag("--quick", o->quick, "a small study (n = 100 unless --n is given), for tests");
      add_quiet_flag(sub, o->study.quiet);
      sub.add_flag("--worked-example", o->worked_example,
                   "instead: the geometry calculator's worked example on a built-in weighted sliver "
                   "(writes DIR/worked-example.{txt,json}; DIR defaults to report)");
      return [o, n, out] {
        if (o->worked_example) return run_worked_example(out->count() ? o->study.out_dir : std::string("report"));
        if (o->quick && !n->count()) o->study.n = kQuickN;
        return run_study(o->study);
      };
    }};

}  // namespace
}  // namespace sliverkit::cli
