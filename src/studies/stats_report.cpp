// SPDX-License-Identifier: MIT
#include "studies/stats_report.hpp"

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
  try {
    points = io::read_points(s.file);
  } catch (const io::PointFileError& e) {
    throw InputError(e.what());
  }
  try {
    r.mesh = triangulation::periodic_delaunay(points);
  } catch (const triangulation::TriangulationError& e) {
    throw InputError(s.file + ": " + e.what());
  }
  // Exact validation (issue 4, "--self-check"): the snapshot is Del S, proved exactly.
  if (s.self_check) {
    const auto v = triangulation::is_delaunay_exact(r.mesh);
    triangulation::RadiusEdgeCertificate rc;
    if (s.rho0 > 0) rc = triangulation::certify_radius_edge(r.mesh, s.rho0);
    r.validation = validation_json(v, s.rho0 > 0 ? &rc : nullptr, s.rho0);
    if (!v.ok)
      throw InputError(s.file + ": exact validation failed: not the periodic Delaunay triangulation: " +
                       v.first_problem);
    if (s.rho0 > 0 && !rc.violating.empty())
      throw InputError(s.file + ": Ratio Property [" + fuzzy_text(s.rho0) + "] fails: " +
                       std::to_string(rc.violating.size()) + " cells, max r/l = " +
                       fuzzy_text(std::sqrt(rc.max_ratio2.get_d())) + " (exact (r/l)^2 = " + rc.max_ratio2.get_str() +
                       ")");
    r.validation_line = "exact validation: periodic Delaunay triangulation proved (" + std::to_string(v.facets) +
                        " facets locally Delaunay, " + std::to_string(v.cospherical_facets) + " cospherical, " +
                        std::to_string(v.filter_failures) + " decided by exact arithmetic; volumes sum to 1 exactly)";
    if (s.rho0 > 0)
      r.validation_line += "; Ratio Property [" + fuzzy_text(s.rho0) + "] holds exactly (max r/l = " +
                           fuzzy_text(std::sqrt(rc.max_ratio2.get_d())) + ")";
    r.validation_line += "\n";
  }
  r.statistics = quality::compute_statistics(r.mesh, s.statistics);
  return r;
}

}  // namespace sliverkit::studies
