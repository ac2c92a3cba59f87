// SPDX-License-Identifier: MIT
// `sliverkit mesh SURFACE`: the experimental paper's pipeline B -> I -> R -> X on a bounded
// domain (bounded/pipeline.hpp), with the paper's table (Tables 1-5 layout), the meshes of
// I, R and X, the figure (Fig. 10: slivers inside the transparent boundary), a JSON report,
// and exact validation of every stage.
#include "bounded/pipeline.hpp"
#include "cli/command.hpp"
#include "io/gnuplot.hpp"
#include "io/mesh_writer.hpp"
#include "io/point_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

namespace sliverkit::cli {
namespace {

namespace fs = std::filesystem;
using bounded::PipelineResult;

struct MeshCliOptions {
  std::string surface, out = "out/mesh";
  double ratio = 1.0, omega0 = 0.45;
  std::string criterion = "zeta", order = "worst-first", check = "cross";
  std::uint64_t seed = 1;
  size_t max_splits = 0, max_sinks = 2000000;
  bool json = false, quiet = false, no_figure = false, boundary_aware = false;
};

nlohmann::json validation_json(const bounded::StageValidation& v) {
  return {{"ok", v.ok()},
          {"cells", v.regular.cells},
          {"facets_tested", v.regular.facets},
          {"non_regular_facets", v.regular.non_regular_facets},
          {"cospherical_facets", v.regular.cospherical_facets},
          {"non_positive_cells", v.regular.non_positive_cells},
          {"adjacency_errors", v.regular.adjacency_errors},
          {"volume_equals_enclosed", v.regular.volume_is_one},
          {"missing_vertices", v.regular.missing_vertices},
          {"boundary_triangles", v.conformity.triangles},
          {"boundary_triangles_certified", v.conformity.certified},
          {"certified_by_equator_sphere", v.conformity.at_equator},
          {"certified_with_ties", v.conformity.tied},
          {"first_problem", v.regular.first_problem}};
}

nlohmann::json stats_json(const quality::Statistics& s) {
  return {{"tetrahedra", s.tetrahedra},
          {"min_dihedral_deg", s.zeta_true.min.value},
          {"avg_dihedral_deg", s.zeta_true.avg},
          {"max_dihedral_deg", s.zeta_true.max.value},
          {"min_radius_edge", s.radius_edge.min.value},
          {"avg_radius_edge", s.radius_edge.avg},
          {"max_radius_edge", s.radius_edge.max.value},
          {"min_sigma", s.sigma.min.value},
          {"slivers_zeta_below_5", s.slivers_zeta_true},
          {"radius_edge_bins", s.radius_edge_bins.count},
          {"zeta_bins", s.zeta_true_bins.count}};
}

nlohmann::json mismatch_log(const std::vector<exudation::MismatchRecord>& log) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& m : log) a.push_back({{"vertex", m.vertex}, {"kind", m.kind}, {"detail", m.detail}});
  return a;
}

nlohmann::json stage_json(const bounded::BoundedMesh& m, const bounded::StageStatistics& s,
                          const bounded::StageValidation& v, double secs) {
  return {{"vertices", m.mesh.points.size()}, {"seconds", secs}, {"all", stats_json(s.all)},
          {"interior", stats_json(s.interior)}, {"next_to_boundary", stats_json(s.boundary)},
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

nlohmann::json report_json(const PipelineResult& r, const MeshCliOptions& o) {
  using nlohmann::json;
  const auto stage = stage_json;
  json rounds = json::array();
  for (const auto& rr : r.refine.rounds)
    rounds.push_back({{"bad_at_start", rr.bad_at_start}, {"inserted", rr.inserted},
                      {"skipped_protected", rr.skipped_protected}, {"skipped_flow_exits", rr.skipped_flow_exits},
                      {"skipped_other", rr.skipped_other}, {"exact_decisions", rr.exact_decisions}});
  const auto& c = r.exude.counters;
  return {{"surface", o.surface},
          {"parameters", {{"ratio", o.ratio}, {"omega0", o.omega0}, {"criterion", o.criterion}, {"order", o.order},
                          {"check", o.check}, {"seed", o.seed}, {"boundary_aware", o.boundary_aware}}},
          {"B", {{"vertices", r.B.vertices}, {"triangles", r.B.triangles}, {"input_vertices", r.input.points.size()},
                 {"input_triangles", r.input.triangles.size()}, {"reoriented", r.input.reoriented},
                 {"splits", r.protection.splits}, {"initially_unprotected", r.protection.initial_unprotected},
                 {"ratio_min", r.B.ratio_min}, {"ratio_avg", r.B.ratio_avg}, {"ratio_max", r.B.ratio_max},
                 {"seconds", r.seconds_B}}},
          {"I", stage(r.I, r.stats_I, r.valid_I, r.seconds_I)},
          {"I_labels", {{"delaunay_cells", r.initial.finite_cells}, {"inside_cells", r.initial.inside_cells},
                        {"side_of_triangle_mesh_disagreements", r.initial.label_disagreements}}},
          {"R", stage(r.R, r.stats_R, r.valid_R, r.seconds_R)},
          {"R_rounds", rounds},
          {"R_bad_left", r.refine.bad_left},
          {"R_capped", r.refine.capped},
          {"X", stage(r.X, r.stats_X, r.valid_X, r.seconds_X)},
          {"X_weights_changed", r.exude.changed},
          {"X_limits", limits_json(r.limits)},
          {"decisions", c.total()},
          {"mismatches", c.mismatches()},
          {"exact_invariant_violations", c.exact_invariant_violations},
          {"decision_counters", {{"pops", c.pops}, {"pop_mismatches", c.pop_mismatches},
                                 {"invariant_checks", c.invariant_checks}, {"invariant_violations", c.invariant_violations},
                                 {"argmax", c.argmax}, {"argmax_mismatches", c.argmax_mismatches},
                                 {"inside", c.inside}, {"inside_mismatches", c.inside_mismatches},
                                 {"limit", c.limit}, {"limit_mismatches", c.limit_mismatches}}},
          {"mismatch_log", mismatch_log(r.exude.log)},
          {"X_plus", r.X_plus ? x_plus_json(*r.X_plus) : json(nullptr)},
          {"ok", r.ok()},
          {"seconds_total", r.seconds_total}};
}

/// Fig. 10 of the experimental paper: the boundary (transparent) and the slivers (zeta < 5
/// degrees) of I, R and X, opaque.
std::string figure(const PipelineResult& r) {
  std::string edges;
  char buf[160];
  const auto& pts = r.boundary.points;
  const size_t stride = std::max<size_t>(1, r.boundary.triangles.size() / 20000);
  for (size_t t = 0; t < r.boundary.triangles.size(); t += stride) {
    const auto& tr = r.boundary.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const auto& a = pts[tr[k]];
      const auto& b = pts[tr[(k + 1) % 3]];
      std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g\n%.9g %.9g %.9g\n\n", a.x, a.y, a.z, b.x, b.y, b.z);
      edges += buf;
    }
  }
  const auto slivers = [&](const bounded::BoundedMesh& m, const bounded::StageStatistics& s, size_t* count) {
    std::string d;
    *count = 0;
    for (size_t c = 0; c < m.mesh.cells.size(); ++c) {
      const auto& cm = s.all.cells[c];
      if (cm.degenerate || !(cm.zeta_true_deg < 5)) continue;
      ++*count;
      const auto v = m.mesh.tetrahedron(m.mesh.cells[c]);
      for (int f = 0; f < 4; ++f) {
        for (int k = 0; k < 4; ++k) {
          if (k == f) continue;
          std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g\n", v[k].x, v[k].y, v[k].z);
          d += buf;
        }
        d += "\n";
      }
    }
    return d.empty() ? std::string("nan nan nan\n\n") : d;
  };
  size_t nI, nR, nX, nXp = 0;
  const std::string sI = slivers(r.I, r.stats_I, &nI), sR = slivers(r.R, r.stats_R, &nR), sX = slivers(r.X, r.stats_X, &nX);
  const std::string sXp = r.X_plus ? slivers(r.X_plus->mesh, r.X_plus->stats, &nXp) : std::string();
  const int panels = r.X_plus ? 5 : 4;
  std::ostringstream gp;
  gp << "set terminal pngcairo size " << 500 * panels << ",560 font 'sans,13'\nset output 'plot.png'\n"
        "set view equal xyz\nunset border\nunset tics\nunset key\nset view 60,30\n"
        "set multiplot layout 1," << panels << "\n"
     << "set title 'B: " << r.B.triangles << " boundary triangles'\n"
     << "splot 'edges.dat' with lines lc rgb '#404060a0' lw 0.5\n";
  const auto panel = [&](const char* name, size_t n, const char* file) {
    gp << "set title '" << name << ": " << n << " slivers (ζ < 5°)'\n"
       << "splot 'edges.dat' with lines lc rgb '#c0808080' lw 0.5, '" << file
       << "' with polygons fs solid 1.0 fc rgb '#c02020'\n";
  };
  panel("I", nI, "I.dat");
  panel("R", nR, "R.dat");
  panel("X", nX, "X.dat");
  if (r.X_plus) panel("X+ (beyond the paper)", nXp, "Xplus.dat");
  gp << "unset multiplot\n";
  std::vector<std::pair<std::string, std::string>> data{{"edges.dat", edges}, {"I.dat", sI}, {"R.dat", sR}, {"X.dat", sX}};
  if (r.X_plus) data.push_back({"Xplus.dat", sXp});
  return io::gnuplot_png(gp.str(), data);
}

std::string render(const PipelineResult& r, const nlohmann::json& j) {
  std::ostringstream os;
  os << bounded::table_markdown(r) << "\n";
  os << r.protection.summary() << "\n";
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

int run_mesh(const MeshCliOptions& o) {
  bounded::PipelineOptions po;
  try {
    po.criterion = exudation::parse_criterion(o.criterion);
    po.order = exudation::parse_order(o.order);
    po.check = exudation::parse_check(o.check);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  if (!(o.omega0 > 0 && o.omega0 < 0.5)) throw InputError("--omega0 must lie in (0, 1/2)");
  if (!(o.ratio >= std::sqrt(6.0) / 4) || !std::isfinite(o.ratio))
    throw InputError("--ratio must be at least sqrt(6)/4 = 0.612 (the regular tetrahedron's r/l)");
  po.ratio = o.ratio;
  po.omega0 = o.omega0;
  po.seed = o.seed;
  po.max_splits = o.max_splits;
  po.max_insertions = o.max_sinks;
  po.keep_cells = true;
  po.boundary_aware = o.boundary_aware;
  if (!o.quiet) po.progress = [](const std::string& s) { std::cerr << "mesh: " << s << "\n"; };
  PipelineResult r;
  try {
    const bounded::Surface s = bounded::read_surface(o.surface);
    r = bounded::run_pipeline(s, po);
  } catch (const bounded::SurfaceError& e) {
    throw InputError(o.surface + ": " + e.what());
  }
  const nlohmann::json j = report_json(r, o);
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw InputError("cannot create output directory '" + o.out + "': " + ec.message());
  const std::string md = "# sliverkit mesh: " + o.surface + "\n\n" + render(r, j);
  const auto write_mesh = [&](const char* name, const bounded::BoundedMesh& m, const bounded::StageStatistics& s) {
    std::vector<int> sliver(m.mesh.cells.size()), bd(m.mesh.cells.size());
    for (size_t c = 0; c < m.mesh.cells.size(); ++c) {
      sliver[c] = !s.all.cells[c].degenerate && s.all.cells[c].zeta_true_deg < 5 ? 1 : 0;
      bd[c] = m.next_to_boundary(m.mesh.cells[c]) ? 1 : 0;
    }
    const std::vector<io::CellField> extra{{"sliver", sliver}, {"next_to_boundary", bd}};
    for (auto f : {io::MeshFormat::medit, io::MeshFormat::vtu})
      write_file_atomically(o.out + "/" + name + (f == io::MeshFormat::medit ? ".mesh" : ".vtu"),
                            io::format_mesh(m.mesh, s.all.cells, f, extra));
  };
  write_mesh("I", r.I, r.stats_I);
  write_mesh("R", r.R, r.stats_R);
  write_mesh("X", r.X, r.stats_X);
  write_file_atomically(o.out + "/boundary.off", bounded::format_off(r.boundary));
  write_file_atomically(o.out + "/X.weights", io::format_weights(r.X.mesh.weights));
  if (r.X_plus) {
    write_mesh("Xplus", r.X_plus->mesh, r.X_plus->stats);
    write_file_atomically(o.out + "/Xplus.weights", io::format_weights(r.X_plus->mesh.mesh.weights));
  }
  write_file_atomically(o.out + "/table.csv", bounded::table_csv(r));
  write_file_atomically(o.out + "/report.json", j.dump(2) + "\n");
  std::string figure_note;
  if (!o.no_figure) {
    try {
      write_file_atomically(o.out + "/slivers.png", figure(r));
      figure_note = std::string("\n![B, I, R, X") + (r.X_plus ? ", X+" : "") +
                    ": slivers inside the transparent boundary](slivers.png)\n";
    } catch (const io::PlotError& e) {
      figure_note = std::string("\n(figure not drawn: ") + e.what() + ")\n";
    }
  }
  write_file_atomically(o.out + "/table.md", md + figure_note);
  std::cout << (o.json ? j.dump(2) + "\n" : md);
  if (!r.ok()) {
    std::cerr << "sliverkit: error: exact validation failed (see " << o.out << "/report.json)\n";
    return 1;
  }
  return 0;
}

CommandRegistrar reg{
    "mesh", "the experimental paper's pipeline B -> I -> R -> X on a bounded domain, validated exactly",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<MeshCliOptions>();
      sub.add_option("surface", o->surface, "closed oriented 2-manifold triangle surface (.off .ply .stl .obj)")
          ->required();
      sub.add_option("--ratio", o->ratio, "R: refine tetrahedra with r/l above this")->capture_default_str();
      sub.add_option("--omega0", o->omega0, "X: Weight Property parameter in (0, 1/2)")->capture_default_str();
      sub.add_option("--criterion", o->criterion, "X: zeta | sigma | sine")->capture_default_str();
      sub.add_option("--order", o->order, "X: input | random | worst-first")->capture_default_str();
      sub.add_option("--check", o->check, "X: exact | cross | none")->capture_default_str();
      sub.add_option("--seed", o->seed, "seed of the random order")->capture_default_str();
      sub.add_option("--max-splits", o->max_splits, "protection: cap on edge splits (0: 10 x the input's triangles + 1000)")->capture_default_str();
      sub.add_option("--max-sinks", o->max_sinks, "R: cap on inserted sinks")->capture_default_str();
      sub.add_option("--out", o->out, "output directory")->capture_default_str();
      sub.add_flag("--no-figure", o->no_figure, "do not draw slivers.png");
      sub.add_flag("--json", o->json, "print the JSON report");
      sub.add_flag("--quiet", o->quiet, "no progress on stderr");
      sub.add_flag("--boundary-aware", o->boundary_aware,
                   "beyond the paper: also exude R with protecting spheres shifted outward (X+)");
      return [o] { return run_mesh(*o); };
    }};

}  // namespace
}  // namespace sliverkit::cli
