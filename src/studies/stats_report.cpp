// SPDX-License-Identifier: MIT
#include "studies/stats_report.hpp"

#include "constants/parameters.hpp"
#include "io/atomic_file.hpp"
#include "io/format_number.hpp"
#include "io/point_file.hpp"
#include "studies/report_json.hpp"
#include "triangulation/periodic_triangulation.hpp"
#include "triangulation/validate.hpp"

#include <cmath>

namespace sliverkit::studies {
namespace {

using io::InputError;

/// The exact validators' report as JSON (the "validation" key); no timings, so the output
/// stays deterministic.
nlohmann::json validation_json(const triangulation::ValidationReport& v,
                               const triangulation::RadiusEdgeCertificate* rc, double rho0) {
  nlohmann::json j = validation_counts_json(v);
  j.update({{"ok", v.ok},
            {"delaunay_exact", v.ok},
            {"facets", v.facets},
            {"volume_is_one", v.volume_is_one},
            {"filter_failures", v.filter_failures},
            {"problem", v.first_problem},
            {"ratio_property", nullptr}});
  if (rc) {
    const bool ok = rc->violating.empty();
    j["ratio_property"] = {{"rho0", rho0},
                           {"ok", ok},
                           {"max_radius_edge", std::sqrt(rc->max_ratio2.get_d())},
                           {"max_radius_edge2_exact", rc->max_ratio2.get_str()},
                           {"worst_cell", rc->worst_cell},
                           {"violating_cells", rc->violating.size()},
                           {"exact_evaluations", rc->exact_evaluations}};
    j["ok"] = v.ok && ok;
  }
  return j;
}

std::string fuzzy_text(double x) { return io::format_double(x, "%g"); }

}  // namespace

StatsReport stats_report(const StatsStudy& s) {
  StatsReport r;
  std::vector<geometry::Vec3<double>> points;
  std::vector<double> weights;
  const bool weighted = !s.weights_file.empty();
  try {
    points = io::read_points(s.file);
    if (weighted) weights = io::read_weights(s.weights_file);
  } catch (const io::PointFileError& e) {
    throw InputError(e.what());
  }
  if (weighted) {
    constants::check_omega0(s.omega0, "--omega0");
    if (weights.size() != points.size())
      throw InputError(s.weights_file + ": " + std::to_string(weights.size()) + " weights for the " +
                       std::to_string(points.size()) + " points of " + s.file);
  }
  triangulation::PeriodicMesh del;  // Del S: the mesh, or (with weights) N(p) for the Weight Property
  std::vector<int> hidden;
  try {
    del = triangulation::periodic_delaunay(points);
    r.mesh = weighted ? triangulation::periodic_regular(points, weights, &hidden) : del;
  } catch (const triangulation::TriangulationError& e) {
    throw InputError((weighted ? s.weights_file : s.file) + ": " + e.what());
  }
  // Exact validation (issue 4, "--self-check"): the snapshot is Del S (with weights: the
  // regular triangulation of the weighted points, and the Weight Property holds), proved exactly.
  if (s.self_check) {
    const auto v = weighted ? triangulation::is_regular_exact(r.mesh) : triangulation::is_delaunay_exact(r.mesh);
    triangulation::RadiusEdgeCertificate rc;
    if (s.rho0 > 0) rc = triangulation::certify_radius_edge(r.mesh, s.rho0);
    r.validation = validation_json(v, s.rho0 > 0 ? &rc : nullptr, s.rho0);
    if (!v.ok)
      throw InputError(s.file + ": exact validation failed: not the periodic " +
                       (weighted ? "regular" : "Delaunay") + " triangulation: " + v.first_problem);
    if (weighted) {
      // Section 4: 0 <= P^2 <= omega0^2 N(p)^2 for every p, omega0 the exact value of the double.
      const auto wp = triangulation::check_weight_property(del, weights, s.omega0);
      r.validation.erase("delaunay_exact");
      r.validation["regular_exact"] = v.ok;
      r.validation["hidden_points"] = hidden.size();
      r.validation["weight_property"] = {{"omega0", s.omega0},
                                         {"ok", wp.ok},
                                         {"violations", wp.violations},
                                         {"first_violation", wp.first_violation},
                                         {"max_usage", wp.max_usage.get_d()},
                                         {"max_usage_exact", wp.max_usage.get_str()}};
      if (!wp.ok) {
        const double w = weights[static_cast<size_t>(wp.first_violation)];
        // Points numbered from 1 as in the other messages; point k's weight is on line k + 1.
        throw InputError(s.weights_file + ":" + std::to_string(wp.first_violation + 2) + ": Weight Property [" +
                         fuzzy_text(s.omega0) + "] fails at " + std::to_string(wp.violations) +
                         " points, the first point " + std::to_string(wp.first_violation + 1) + " (weight " +
                         io::format_double(w, "%a") + (w < 0 ? ", negative" : ", above omega0^2 N(p)^2") + ")");
      }
    }
    if (s.rho0 > 0 && !rc.violating.empty())
      throw InputError(s.file + ": Ratio Property [" + fuzzy_text(s.rho0) + "] fails: " +
                       std::to_string(rc.violating.size()) + " cells, max r/l = " +
                       fuzzy_text(std::sqrt(rc.max_ratio2.get_d())) + " (exact (r/l)^2 = " + rc.max_ratio2.get_str() +
                       ")");
    r.validation_line = std::string("exact validation: periodic ") + (weighted ? "regular" : "Delaunay") +
                        " triangulation proved (" + std::to_string(v.facets) + " facets locally " +
                        (weighted ? "regular, " : "Delaunay, ") + std::to_string(v.cospherical_facets) +
                        (weighted ? " orthospherical, " : " cospherical, ") + std::to_string(v.filter_failures) +
                        " decided by exact arithmetic; volumes sum to 1 exactly)";
    if (weighted)
      r.validation_line += "; Weight Property [" + fuzzy_text(s.omega0) + "] holds exactly (max P^2/(omega0^2 N(p)^2) = " +
                           io::format_double(r.validation["weight_property"]["max_usage"].get<double>(), "%.17g") +
                           (hidden.empty() ? "" : ", " + std::to_string(hidden.size()) + " points hidden") + ")";
    if (s.rho0 > 0)
      r.validation_line += "; Ratio Property [" + fuzzy_text(s.rho0) + "] holds exactly (max r/l = " +
                           fuzzy_text(std::sqrt(rc.max_ratio2.get_d())) + ")";
    r.validation_line += "\n";
  }
  r.statistics = quality::compute_statistics(r.mesh, s.statistics);
  return r;
}

}  // namespace sliverkit::studies
