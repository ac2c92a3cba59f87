// SPDX-License-Identifier: MIT
#include "studies/mesh_report.hpp"

#include "io/atomic_file.hpp"
#include "io/mesh_writer.hpp"
#include "io/point_file.hpp"
#include "io/sliver_figure.hpp"
#include "studies/report_json.hpp"

#include <sstream>

namespace sliverkit::studies {
namespace {

using bounded::PipelineResult;

nlohmann::json validation_json(const bounded::StageValidation& v) {
  nlohmann::json j = validation_counts_json(v.regular);
  j.update({{"ok", v.ok()},
            {"facets_tested", v.regular.facets},
            {"volume_equals_enclosed", v.regular.volume_is_one},
            {"first_problem", v.regular.first_problem},
            {"boundary_triangles", v.conformity.triangles},
            {"boundary_triangles_certified", v.conformity.certified},
            {"certified_by_equator_sphere", v.conformity.at_equator},
            {"certified_with_ties", v.conformity.tied}});
  return j;
}

nlohmann::json stage_json(const bounded::BoundedMesh& m, const bounded::StageStatistics& s,
                          const bounded::StageValidation& v, double secs) {
  return {{"vertices", m.mesh.points.size()}, {"seconds", secs}, {"all", quality::to_json(s.all)},
          {"interior", quality::to_json(s.interior)}, {"next_to_boundary", quality::to_json(s.boundary)},
          {"validation", validation_json(v)}};
}

nlohmann::json limits_json(const bounded::WeightLimitsReport& l) {
  return {{"capped_by_boundary", l.capped_by_boundary}, {"violations", l.violations},
          {"weight_property_violations", l.weight_property_violations}};
}

/// X+ (beyond the paper: shifted protecting spheres), the same keys as X.
nlohmann::json x_plus_json(const bounded::ExudationStage& x) {
  nlohmann::json j = stage_json(x.mesh, x.stats, x.valid, x.seconds);
  j["weights_changed"] = x.exude.changed;
  j["limits"] = limits_json(x.limits);
  j["spheres"] = {{"triangles", x.shift.triangles}, {"shifted", x.shift.shifted}, {"shifted_fully", x.shift.at_most},
                  {"mean_shift_over_radius", x.shift.mean_shift}};
  j["decisions"] = x.exude.counters.total();
  j["mismatches"] = x.exude.counters.mismatches();
  j["exact_invariant_violations"] = x.exude.counters.exact_invariant_violations;
  j["ok"] = x.ok();
  return j;
}

/// Fig. 10 of the experimental paper: the boundary (transparent) and the slivers (zeta < 5
/// degrees) of I, R and X (and X+), opaque.
std::string figure(const PipelineResult& r) {
  const auto slivers = [](const char* name, const char* file, const bounded::BoundedMesh& m,
                          const bounded::StageStatistics& s) {
    io::SliverPanel p{name, file, {}};
    for (size_t c = 0; c < m.mesh.cells.size(); ++c) {
      const auto& cm = s.all.cells[c];
      if (!cm.degenerate && cm.zeta_true_deg < 5) p.slivers.push_back(m.mesh.tetrahedron(m.mesh.cells[c]));
    }
    return p;
  };
  std::vector<io::SliverPanel> panels{slivers("I", "I.dat", r.I, r.stats_I), slivers("R", "R.dat", r.R, r.stats_R),
                                      slivers("X", "X.dat", r.X, r.stats_X)};
  if (r.X_plus) panels.push_back(slivers("X+ (beyond the paper)", "Xplus.dat", r.X_plus->mesh, r.X_plus->stats));
  return io::sliver_figure_png(r.boundary.points, r.boundary.triangles, r.B.triangles, panels);
}

}  // namespace

bounded::PipelineResult mesh_pipeline(const std::string& surface, const bounded::PipelineOptions& options) {
  try {
    return bounded::run_pipeline(bounded::read_surface(surface), options);
  } catch (const bounded::ProtectionError& e) {
    // The alternative a user has today (issue 16; experiments/REMESH.md), when not taken yet.
    throw io::InputError(surface + ": " + e.what() +
                         (options.remesh ? std::string()
                                         : "; `--remesh` (an isotropic remeshing: not the surface as given) may protect it"));
  } catch (const bounded::SurfaceError& e) {
    throw io::InputError(surface + ": " + e.what());
  }
}

nlohmann::json sliver_refinement_json(const bounded::SliverRefinementReport& s) {
  return {{"passes", s.passes},
          {"kept_pass", s.kept_pass},
          {"slivers_kept", s.slivers_kept},
          {"by_sphere", s.by_sphere},
          {"by_facet", s.by_facet},
          {"by_interior_point", s.by_interior_point},
          {"untreated", s.untreated},
          {"triangles_split", s.triangles_split},
          {"boundary_vertices_added", s.vertices_added},
          {"sinks_dropped", s.sinks_dropped},
          {"stopped", s.stopped}};
}

namespace {
nlohmann::json remesh_json(const std::optional<bounded::RemeshReport>& r) {
  if (!r) return nullptr;
  return {{"input_vertices", r->input_vertices}, {"input_triangles", r->input_triangles},
          {"vertices", r->vertices}, {"triangles", r->triangles},
          {"edge_length", r->edge_length}, {"edge_factor", r->edge_factor}, {"sharp_angle_deg", r->sharp_angle},
          {"sharp_edges", r->sharp_edges}, {"corners", r->corners},
          {"max_distance", r->max_distance}, {"bbox_diagonal", r->bbox_diagonal},
          {"volume_change", r->volume_change}, {"iterations", r->iterations},
          {"relaxation_steps", r->relaxation_steps}, {"seconds", r->seconds}};
}
}  // namespace

nlohmann::json mesh_report(const std::string& surface, const bounded::PipelineOptions& o, const PipelineResult& r) {
  using nlohmann::json;
  const auto stage = stage_json;
  json rounds = json::array();
  for (const auto& rr : r.refine.rounds)
    rounds.push_back({{"bad_at_start", rr.bad_at_start}, {"inserted", rr.inserted},
                      {"skipped_protected", rr.skipped_protected}, {"skipped_flow_exits", rr.skipped_flow_exits},
                      {"skipped_other", rr.skipped_other}, {"exact_decisions", rr.exact_decisions}});
  const auto& c = r.exude.counters;
  return {{"surface", surface},
          {"parameters", {{"ratio", o.ratio}, {"omega0", o.omega0}, {"criterion", exudation::to_string(o.criterion)},
                          {"order", exudation::to_string(o.order)}, {"check", exudation::to_string(o.check)},
                          {"seed", o.seed}, {"boundary_aware", o.boundary_aware},
                          {"protecting_sphere", bounded::to_string(o.protecting)},
                          {"sliver_refinement", o.refine_slivers}}},
          {"remesh", remesh_json(r.remesh)},
          {"B", {{"vertices", r.B.vertices}, {"triangles", r.B.triangles}, {"input_vertices", r.input.points.size()},
                 {"input_triangles", r.input.triangles.size()}, {"reoriented", r.input.reoriented},
                 {"protection", bounded::to_string(r.protection.rule)}, {"facet_points", r.protection.facet_points},
                 {"bisection_splits_before_cap", r.protection.bisection_tried},
                 {"splits", r.protection.splits}, {"initially_unprotected", r.protection.initial_unprotected},
                 {"pencil_protected", r.protection.pencil_protected}, {"tie_flips", r.protection.flips}, {"planar_flips", r.protection.planar_flips},
                 {"ratio_min", r.B.ratio_min}, {"ratio_avg", r.B.ratio_avg}, {"ratio_max", r.B.ratio_max},
                 {"seconds", r.seconds_B}}},
          {"I", stage(r.I, r.stats_I, r.valid_I, r.seconds_I)},
          {"I_labels", {{"delaunay_cells", r.initial.finite_cells}, {"inside_cells", r.initial.inside_cells},
                        {"side_of_triangle_mesh_disagreements", r.initial.label_disagreements}}},
          {"R", stage(r.R, r.stats_R, r.valid_R, r.seconds_R)},
          {"R_rounds", rounds},
          {"R_bad_left", r.refine.bad_left},
          {"R_capped", r.refine.capped},
          {"sliver_refinement", sliver_refinement_json(r.sliver_refinement)},
          {"X", stage(r.X, r.stats_X, r.valid_X, r.seconds_X)},
          {"X_weights_changed", r.exude.changed},
          {"X_limits", limits_json(r.limits)},
          {"decisions", c.total()},
          {"mismatches", c.mismatches()},
          {"exact_invariant_violations", c.exact_invariant_violations},
          {"decision_counters", decision_counters_json(c)},
          {"mismatch_log", mismatch_log_json(r.exude.log)},
          {"X_plus", r.X_plus ? x_plus_json(*r.X_plus) : json(nullptr)},
          {"ok", r.ok()},
          {"seconds_total", r.seconds_total}};
}

std::string render_mesh_report(const std::string& surface, const PipelineResult& r, const nlohmann::json& j) {
  std::ostringstream os;
  os << "# sliverkit mesh: " << surface << "\n\n";
  os << bounded::table_markdown(r) << "\n";
  if (r.remesh) os << r.remesh->summary() << "\n";
  os << r.protection.summary() << "\n";
  if (r.sliver_refinement.passes > 1) {
    const auto& s = r.sliver_refinement;
    os << "sliver refinement (beyond the paper): " << s.passes << " passes of R and X, pass " << s.kept_pass
       << " kept (" << s.slivers_kept << " slivers; before it " << s.triangles_split << " boundary triangles split, "
       << s.vertices_added << " boundary vertices added); slivers of all passes: " << s.by_sphere
       << " by a protecting sphere, " << s.by_facet << " by their boundary facets, " << s.by_interior_point
       << " by an interior point, " << s.untreated << " untreated; " << s.sinks_dropped << " sinks dropped"
       << (s.stopped.empty() ? "" : "; " + s.stopped) << "\n";
  }
  os << "validation (exact): I " << (r.valid_I.ok() ? "ok" : "FAILED") << ", R " << (r.valid_R.ok() ? "ok" : "FAILED")
     << ", X " << (r.valid_X.ok() ? "ok" : "FAILED") << " (triangulation of the domain, every interior facet locally "
     << "regular, every boundary triangle certified a face); boundary limits: " << r.limits.violations
     << " violations, Weight Property: " << r.limits.weight_property_violations << " violations\n";
  os << "X: " << r.exude.changed << " weights changed, " << r.limits.capped_by_boundary
     << " vertices limited by a protecting sphere; decisions " << j["decisions"] << ", mismatches " << j["mismatches"]
     << "\n";
  if (r.X_plus) {
    const auto& x = *r.X_plus;
    os << "X+ (beyond the paper: protecting spheres shifted outward, " << x.shift.shifted << " of " << x.shift.triangles
       << " moved): validation " << (x.valid.ok() ? "ok" : "FAILED") << ", boundary limits: " << x.limits.violations
       << " violations, Weight Property: " << x.limits.weight_property_violations << " violations; "
       << x.exude.changed << " weights changed, " << x.limits.capped_by_boundary
       << " vertices limited by a protecting sphere; decisions " << x.exude.counters.total() << ", mismatches "
       << x.exude.counters.mismatches() << "\n";
  }
  return os.str();
}

std::vector<std::pair<std::string, std::string>> mesh_output_files(const PipelineResult& r, const nlohmann::json& j,
                                                                   const std::string& md, bool draw_figure) {
  std::vector<std::pair<std::string, std::string>> files;
  const auto mesh = [&](const std::string& name, const bounded::BoundedMesh& m, const bounded::StageStatistics& s) {
    std::vector<int> sliver(m.mesh.cells.size()), bd(m.mesh.cells.size());
    for (size_t c = 0; c < m.mesh.cells.size(); ++c) {
      sliver[c] = !s.all.cells[c].degenerate && s.all.cells[c].zeta_true_deg < 5 ? 1 : 0;
      bd[c] = m.next_to_boundary(m.mesh.cells[c]) ? 1 : 0;
    }
    const std::vector<io::CellField> extra{{"sliver", sliver}, {"next_to_boundary", bd}};
    for (auto f : {io::MeshFormat::medit, io::MeshFormat::vtu})
      files.push_back({name + (f == io::MeshFormat::medit ? ".mesh" : ".vtu"), io::format_mesh(m.mesh, s.all.cells, f, extra)});
  };
  mesh("I", r.I, r.stats_I);
  mesh("R", r.R, r.stats_R);
  mesh("X", r.X, r.stats_X);
  files.push_back({"boundary.off", bounded::format_off(r.boundary)});
  files.push_back({"X.weights", io::format_weights(r.X.mesh.weights)});
  if (r.X_plus) {
    mesh("Xplus", r.X_plus->mesh, r.X_plus->stats);
    files.push_back({"Xplus.weights", io::format_weights(r.X_plus->mesh.mesh.weights)});
  }
  files.push_back({"table.csv", bounded::table_csv(r)});
  files.push_back({"report.json", j.dump(2) + "\n"});
  std::string figure_note;
  if (draw_figure) {
    try {
      files.push_back({"slivers.png", figure(r)});
      figure_note = std::string("\n![B, I, R, X") + (r.X_plus ? ", X+" : "") +
                    ": slivers inside the transparent boundary](slivers.png)\n";
    } catch (const io::PlotError& e) {
      figure_note = std::string("\n(figure not drawn: ") + e.what() + ")\n";
    }
  }
  files.push_back({"table.md", md + figure_note});
  return files;
}

}  // namespace sliverkit::studies
