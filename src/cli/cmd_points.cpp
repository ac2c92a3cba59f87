// SPDX-License-Identifier: MIT
// `sliverkit points`: a seeded periodic point set S0, refined to Ratio Property [rho0],
// triangulated (CGAL's periodic Delaunay triangulation) and certified exactly.
#include "cli/command.hpp"
#include "cli/options.hpp"
#include "constants/parameters.hpp"
#include "io/point_file.hpp"
#include "studies/point_set_report.hpp"

#include <iostream>
#include <memory>

namespace sliverkit::cli {
namespace {

struct PointsOptions {
  size_t n = 1000;
  double rho0 = 0;  // 0: no refinement
  std::string generator = "uniform";
  double jitter = 0.25;
  std::uint64_t seed = 1;
  std::string out;
  size_t max_points = 0;
  int max_rounds = 200;
  bool self_check = false, json = false;
};

int run_points(const PointsOptions& o) {
  if (o.n < 4) throw InputError("--n must be at least 4");
  if (o.rho0 != 0 && !constants::rho0_in_range(o.rho0))
    throw InputError("--rho0 must be at least sqrt(6)/4 ~ 0.6124 (the regular tetrahedron's X/L)");
  if (!(o.jitter >= 0 && o.jitter < 0.5)) throw InputError("--jitter must lie in [0, 0.5)");
  if (o.out.empty()) throw InputError("--out FILE (.pts or .xyz) is required");
  io::PointFormat format;
  try {
    format = io::point_format_from_path(o.out);
  } catch (const io::PointFileError& e) {
    throw InputError(e.what());
  }
  studies::PointSetStudy study;
  study.generator.generator = named_option(pointsets::parse_generator, o.generator);
  study.generator.n = o.n;
  study.generator.seed = o.seed;
  study.generator.jitter = o.jitter;
  study.refinement = {o.rho0, o.max_points, o.max_rounds};
  study.self_check = o.self_check;
  auto [points, report] = studies::point_set_report(study);
  write_file_atomically(o.out, io::format_points(points, format));
  report["out"] = o.out;
  std::cout << (o.json ? report.dump(2) + "\n" : studies::render_point_set_report(report));
  return o.rho0 > 0 && !report["refinement"]["reached"].get<bool>() ? 1 : 0;
}

void declare_options(CLI::App& sub, PointsOptions& o) {
  sub.add_option("--n", o.n, "number of initial points")->capture_default_str();
  sub.add_option("--rho0", o.rho0, "refine until max X/L <= rho0 (>= sqrt(6)/4; 0 = no refinement)");
  sub.add_option("--generator", o.generator, "uniform | jittered | bcc")->capture_default_str();
  sub.add_option("--jitter", o.jitter, "lattice generators: displacement / spacing, in [0, 0.5)")
      ->capture_default_str();
  sub.add_option("--seed", o.seed, "random seed")->capture_default_str();
  sub.add_option("--out", o.out, "output point file (.pts exact hex, or .xyz)")->required();
  sub.add_option("--max-points", o.max_points, "refinement cap on the number of points (0: 50 n + 1000)");
  sub.add_option("--max-rounds", o.max_rounds, "refinement cap on rounds")->capture_default_str();
  add_self_check_flag(sub, o.self_check, false, "validate the final triangulation exactly");
  add_json_flag(sub, o.json, "machine-readable report");
}

OptionsCommand<PointsOptions> reg{"points",
                                  "generate a periodic point set, refine it to Ratio Property [rho0], certify it",
                                  declare_options, run_points};

}  // namespace
}  // namespace sliverkit::cli
