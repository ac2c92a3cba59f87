// SPDX-License-Identifier: MIT
#include "studies/periodic_run.hpp"

#include "io/atomic_file.hpp"
#include "studies/report_json.hpp"
#include "triangulation/periodic_triangulation.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>

namespace sliverkit::studies {
namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::function<void(size_t, size_t)> exude_progress_on_stderr() {
  return [](size_t done, size_t total) {
    std::cerr << "\rexude: " << done << "/" << total << " vertices" << std::flush;
    if (done == total) std::cerr << "\n";
  };
}

PeriodicRun run_periodic(const std::vector<geometry::Vec3<double>>& points, const PeriodicRunOptions& options) {
  PeriodicRun run;
  run.options = options;
  const auto t_total = std::chrono::steady_clock::now();
  triangulation::PeriodicMesh del;
  auto t0 = std::chrono::steady_clock::now();
  try {
    del = triangulation::periodic_delaunay(points);
  } catch (const triangulation::TriangulationError& e) {
    throw io::InputError(e.what());
  }
  run.seconds_delaunay = since(t0);
  run.vertices = del.points.size();
  const auto nn2 = triangulation::nearest_neighbour_distance2(del);
  quality::StatisticsOptions before_options;
  before_options.keep_cells = options.keep_cells_before;
  run.before = quality::compute_statistics(del, before_options);
  exudation::Mesh mesh(del);
  run.exude = exudation::exude(mesh, nn2, options.exude);
  run.result = mesh.snapshot();

  // Exact validation: the maintained triangulation is regular, equals CGAL's regular
  // triangulation rebuilt from scratch, and the Weight Property holds exactly.
  PeriodicValidation& v = run.validation;
  t0 = std::chrono::steady_clock::now();
  v.regular = triangulation::is_regular_exact(run.result);
  std::vector<int> hidden;
  triangulation::PeriodicMesh rebuilt;
  try {
    rebuilt = triangulation::periodic_regular(points, run.exude.weights, &hidden);
    v.equals_cgal_rebuild = triangulation::same_cells(run.result, rebuilt, &v.cells_differing_from_cgal);
  } catch (const triangulation::TriangulationError& e) {
    v.cgal_rebuild_error = e.what();
  }
  v.hidden_points = hidden.size();
  v.weight_property = triangulation::check_weight_property(del, run.exude.weights, options.exude.omega0);
  v.seconds = since(t0);

  quality::StatisticsOptions after_options;
  after_options.keep_cells = options.keep_cells_after;
  const bool on_rebuild = options.statistics_on_rebuild && v.cgal_rebuild_error.empty();
  run.after = quality::compute_statistics(on_rebuild ? rebuilt : run.result, after_options);
  run.seconds_total = since(t_total);
  return run;
}

nlohmann::json exude_report(const PeriodicRun& run, const nlohmann::json& input) {
  using nlohmann::json;
  const exudation::ExudeOptions& eo = run.options.exude;
  const exudation::ExudeResult& res = run.exude;
  const PeriodicValidation& v = run.validation;
  json r = input;
  r["seconds_delaunay"] = run.seconds_delaunay;
  if (!v.cgal_rebuild_error.empty()) r["cgal_rebuild_error"] = v.cgal_rebuild_error;
  r["validation"] = {{"regular_exact", v.regular.ok},
                     {"problem", v.regular.first_problem},
                     {"facets", v.regular.facets},
                     {"cospherical_facets", v.regular.cospherical_facets},
                     {"filter_failures", v.regular.filter_failures},
                     {"equals_cgal_rebuild", v.equals_cgal_rebuild},
                     {"cells_differing_from_cgal", v.cells_differing_from_cgal},
                     {"hidden_points", v.hidden_points},
                     {"weight_property_exact", v.weight_property.ok},
                     {"max_weight_usage", v.weight_property.max_usage.get_d()},
                     {"seconds", v.seconds}};
  r["vertices"] = run.vertices;
  r["criterion"] = exudation::to_string(eo.criterion);
  r["order"] = exudation::to_string(eo.order);
  r["check"] = exudation::to_string(eo.check);
  r["omega0"] = eo.omega0;
  r["seed"] = eo.seed;
  r["before"] = quality::to_json(run.before);
  r["after"] = quality::to_json(run.after);
  r["min_sigma_before"] = run.before.sigma.min.value;
  r["min_sigma_after"] = run.after.sigma.min.value;
  r["min_dihedral_before_deg"] = run.before.zeta_true.min.value;
  r["min_dihedral_after_deg"] = run.after.zeta_true.min.value;
  r["min_sine_dihedral_before_deg"] = run.before.zeta_folded.min.value;
  r["min_sine_dihedral_after_deg"] = run.after.zeta_folded.min.value;
  const auto& c = res.counters;
  r["decisions"] = c.total();
  r["mismatches"] = c.mismatches();
  r["decision_counters"] = decision_counters_json(c);
  r["decision_counters"]["exact_invariant_violations"] = c.exact_invariant_violations;
  if (!res.log.empty()) r["mismatch_log"] = mismatch_log_json(res.log);
  r["passes"] = eo.passes;
  r["passes_run"] = res.passes_run;
  r["changed_per_pass"] = res.changed_per_pass;
  r["beyond_the_papers"] = eo.passes > 1 || eo.order == exudation::Order::worst_cell || eo.polish;
  if (eo.polish) {
    r["polish"] = {{"cells", eo.polish_cells},
                   {"rounds", res.polish_rounds},
                   {"attempts", res.polish_attempts},
                   {"improved", res.polish_improved},
                   {"reset_failures", res.polish_reset_failures},
                   {"accept", c.accept},
                   {"accept_mismatches", c.accept_mismatches}};
  }
  r["weights_changed"] = res.changed;
  r["fraction_weights_changed"] = run.vertices == 0 ? 0.0 : double(res.changed) / run.vertices;
  r["no_double_inside"] = res.no_double_inside;
  r["seconds"] = res.seconds;
  r["seconds_total"] = run.seconds_total;
  r["exudation_over_delaunay"] = res.seconds / std::max(1e-9, run.seconds_delaunay);
  return r;
}

}  // namespace sliverkit::studies
