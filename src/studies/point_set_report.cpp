// SPDX-License-Identifier: MIT
#include "studies/point_set_report.hpp"

#include "io/atomic_file.hpp"
#include "resources/memory_budget.hpp"
#include "triangulation/periodic_triangulation.hpp"
#include "triangulation/validate.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace sliverkit::studies {
namespace {

using io::InputError;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

PointSetReport point_set_report(const PointSetStudy& s) {
  const pointsets::GeneratorOptions& g = s.generator;
  // The points job needs less per point than an exudation (resources/memory_budget.hpp).
  triangulation::RefinementOptions ro = s.refinement;
  ro.peak_bytes_per_point = resources::PeakPerVertex::points;
  resources::check_memory("the generated point set", g.n, ro.peak_bytes_per_point);
  PointSetReport r_out;
  nlohmann::json& report = r_out.report;
  report["generator"] = pointsets::to_string(g.generator);
  report["seed"] = g.seed;
  report["n_initial_requested"] = g.n;
  auto t0 = std::chrono::steady_clock::now();
  std::vector<geometry::Vec3<double>>& points = r_out.points;
  points = pointsets::generate_points(g);
  report["n_initial"] = points.size();
  report["time_generate_s"] = seconds_since(t0);

  triangulation::PeriodicMesh mesh;
  try {
    if (ro.rho0 > 0) {
      t0 = std::chrono::steady_clock::now();
      const auto r = triangulation::refine_to_ratio(points, ro);
      points = r.points;
      report["refinement"] = {{"rho0", ro.rho0},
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
  const auto cert = triangulation::certify_radius_edge(mesh, ro.rho0 > 0 ? ro.rho0 : 1.0);
  report["max_radius_edge"] = std::sqrt(cert.max_ratio2.get_d());
  report["max_radius_edge2_exact"] = cert.max_ratio2.get_str();
  if (ro.rho0 > 0) report["ratio_property_holds"] = cert.violating.empty();
  report["time_certify_ratio_s"] = seconds_since(t0);
  if (s.self_check) {
    t0 = std::chrono::steady_clock::now();
    const auto v = triangulation::is_delaunay_exact(mesh);
    report["validation"] = {{"delaunay_exact", v.ok},           {"facets", v.facets},
                            {"non_regular_facets", v.non_regular_facets}, {"cospherical_facets", v.cospherical_facets},
                            {"filter_failures", v.filter_failures},       {"volume_is_one", v.volume_is_one},
                            {"problem", v.first_problem},                 {"time_s", seconds_since(t0)}};
    if (!v.ok) throw InputError("exact validation failed: " + v.first_problem);
  }
  return r_out;
}

std::string render_point_set_report(const nlohmann::json& r) {
  std::ostringstream os;
  os << std::setprecision(6);
  os << "points: " << r["n_initial"].get<size_t>() << " " << r["generator"].get<std::string>() << " points (seed "
     << r["seed"].get<std::uint64_t>() << ")";
  if (r.contains("refinement")) {
    const auto& f = r["refinement"];
    os << ", refined to rho0 = " << f["rho0"].get<double>() << ": "
       << (f["reached"].get<bool>() ? "reached" : "NOT reached")
       << " after " << f["rounds"].get<size_t>() << " rounds, " << f["inserted"].get<size_t>()
       << " circumcentres inserted";
    if (!f["reached"].get<bool>()) os << " (" << f["stop_reason"].get<std::string>() << ")";
  }
  os << "\n  " << r["vertices"].get<size_t>() << " vertices, " << r["tetrahedra"].get<size_t>()
     << " tetrahedra; max X/L = " << std::setprecision(17) << r["max_radius_edge"].get<double>()
     << std::setprecision(6) << " (certified exactly; the exact (X/L)^2 is in --json)\n";
  if (r.contains("validation"))
    os << "  exact validation: Delaunay " << (r["validation"]["delaunay_exact"].get<bool>() ? "passed" : "FAILED")
       << " (" << r["validation"]["facets"].get<size_t>() << " facets, "
       << r["validation"]["filter_failures"].get<size_t>() << " decided by exact arithmetic)\n";
  os << "  written: " << r["out"].get<std::string>() << "\n";
  return os.str();
}

}  // namespace sliverkit::studies
