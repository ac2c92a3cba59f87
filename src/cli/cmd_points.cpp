// SPDX-License-Identifier: MIT
// `sliverkit points`: a seeded periodic point set S0, refined to Ratio Property [rho0],
// triangulated (CGAL's periodic Delaunay triangulation) and certified exactly.
#include "cli/command.hpp"
#include "io/parse_number.hpp"
#include "io/point_file.hpp"
#include "pointsets/generators.hpp"
#include "triangulation/periodic_triangulation.hpp"
#include "triangulation/refine.hpp"
#include "triangulation/validate.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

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

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int run_points(const PointsOptions& o) {
  if (o.n < 4) throw InputError("--n must be at least 4");
  if (o.rho0 != 0 && !(o.rho0 >= std::sqrt(6.0) / 4))
    throw InputError("--rho0 must be at least sqrt(6)/4 ~ 0.6124 (the regular tetrahedron's X/L)");
  if (!(o.jitter >= 0 && o.jitter < 0.5)) throw InputError("--jitter must lie in [0, 0.5)");
  if (o.out.empty()) throw InputError("--out FILE (.pts or .xyz) is required");
  io::PointFormat format;
  try {
    format = io::point_format_from_path(o.out);
  } catch (const io::PointFileError& e) {
    throw InputError(e.what());
  }
  pointsets::GeneratorOptions g;
  try {
    g.generator = pointsets::parse_generator(o.generator);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  g.n = o.n;
  g.seed = o.seed;
  g.jitter = o.jitter;
  nlohmann::json report;
  report["generator"] = o.generator;
  report["seed"] = o.seed;
  report["n_initial_requested"] = o.n;
  auto t0 = std::chrono::steady_clock::now();
  std::vector<geometry::Vec3<double>> points = pointsets::generate_points(g);
  report["n_initial"] = points.size();
  report["time_generate_s"] = seconds_since(t0);

  triangulation::PeriodicMesh mesh;
  try {
    if (o.rho0 > 0) {
      t0 = std::chrono::steady_clock::now();
      triangulation::RefinementOptions ro;
      ro.rho0 = o.rho0;
      ro.max_points = o.max_points;
      ro.max_rounds = o.max_rounds;
      const auto r = triangulation::refine_to_ratio(points, ro);
      points = r.points;
      report["refinement"] = {{"rho0", o.rho0},
                              {"reached", r.reached},
                              {"max_radius_edge", r.max_ratio},
                              {"stop_reason", r.stop_reason},
                              {"rounds", r.rounds.size()},
                              {"inserted", points.size() - report["n_initial"].get<size_t>()},
                              {"exact_threshold_decisions", r.exact_threshold_decisions},
                              {"time_s", seconds_since(t0)}};
      if (r.reached) report["refinement"]["max_radius_edge2_exact"] = r.max_ratio2.get_str();
      for (const auto& rs : r.rounds)
        report["refinement"]["per_round"].push_back({{"round", rs.round}, {"cells", rs.cells},
                                                     {"violating", rs.violating}, {"max_ratio", rs.max_ratio},
                                                     {"inserted", rs.inserted}, {"skipped", rs.skipped}});
    }
    t0 = std::chrono::steady_clock::now();
    mesh = triangulation::periodic_delaunay(points);
    report["time_triangulate_s"] = seconds_since(t0);
  } catch (const triangulation::TriangulationError& e) {
    throw InputError(e.what());
  }
  report["vertices"] = mesh.points.size();
  report["tetrahedra"] = mesh.cells.size();
  t0 = std::chrono::steady_clock::now();
  const auto cert = triangulation::certify_radius_edge(mesh, o.rho0 > 0 ? o.rho0 : 1.0);
  report["max_radius_edge"] = std::sqrt(cert.max_ratio2.get_d());
  report["max_radius_edge2_exact"] = cert.max_ratio2.get_str();
  if (o.rho0 > 0) report["ratio_property_holds"] = cert.violating.empty();
  report["time_certify_ratio_s"] = seconds_since(t0);
  if (o.self_check) {
    t0 = std::chrono::steady_clock::now();
    const auto v = triangulation::is_delaunay_exact(mesh);
    report["validation"] = {{"delaunay_exact", v.ok},           {"facets", v.facets},
                            {"non_regular_facets", v.non_regular_facets}, {"cospherical_facets", v.cospherical_facets},
                            {"filter_failures", v.filter_failures},       {"volume_is_one", v.volume_is_one},
                            {"problem", v.first_problem},                 {"time_s", seconds_since(t0)}};
    if (!v.ok) throw InputError("exact validation failed: " + v.first_problem);
  }
  write_file_atomically(o.out, io::format_points(points, format));
  report["out"] = o.out;
  if (o.json) {
    std::cout << report.dump(2) << "\n";
  } else {
    std::ostringstream os;
    os << std::setprecision(6);
    os << "points: " << report["n_initial"].get<size_t>() << " " << o.generator << " points (seed " << o.seed << ")";
    if (report.contains("refinement")) {
      const auto& r = report["refinement"];
      os << ", refined to rho0 = " << o.rho0 << ": " << (r["reached"].get<bool>() ? "reached" : "NOT reached")
         << " after " << r["rounds"].get<size_t>() << " rounds, " << r["inserted"].get<size_t>()
         << " circumcentres inserted";
      if (!r["reached"].get<bool>()) os << " (" << r["stop_reason"].get<std::string>() << ")";
    }
    os << "\n  " << mesh.points.size() << " vertices, " << mesh.cells.size()
       << " tetrahedra; max X/L = " << std::setprecision(17) << report["max_radius_edge"].get<double>()
       << std::setprecision(6) << " (certified exactly; the exact (X/L)^2 is in --json)\n";
    if (report.contains("validation"))
      os << "  exact validation: Delaunay " << (report["validation"]["delaunay_exact"].get<bool>() ? "passed" : "FAILED")
         << " (" << report["validation"]["facets"].get<size_t>() << " facets, "
         << report["validation"]["filter_failures"].get<size_t>() << " decided by exact arithmetic)\n";
    os << "  written: " << o.out << "\n";
    std::cout << os.str();
  }
  return o.rho0 > 0 && !report["refinement"]["reached"].get<bool>() ? 1 : 0;
}

CommandRegistrar reg{
    "points", "generate a periodic point set, refine it to Ratio Property [rho0], certify it",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<PointsOptions>();
      sub.add_option("--n", o->n, "number of initial points")->capture_default_str();
      sub.add_option("--rho0", o->rho0, "refine until max X/L <= rho0 (>= sqrt(6)/4; 0 = no refinement)");
      sub.add_option("--generator", o->generator, "uniform | jittered | bcc")->capture_default_str();
      sub.add_option("--jitter", o->jitter, "lattice generators: displacement / spacing, in [0, 0.5)")
          ->capture_default_str();
      sub.add_option("--seed", o->seed, "random seed")->capture_default_str();
      sub.add_option("--out", o->out, "output point file (.pts exact hex, or .xyz)")->required();
      sub.add_option("--max-points", o->max_points, "refinement cap on the number of points (0: 50 n + 1000)");
      sub.add_option("--max-rounds", o->max_rounds, "refinement cap on rounds")->capture_default_str();
      sub.add_flag("--self-check", o->self_check, "validate the final triangulation exactly");
      sub.add_flag("--json", o->json, "machine-readable report");
      return [o] { return run_points(*o); };
    }};

}  // namespace
}  // namespace sliverkit::cli
