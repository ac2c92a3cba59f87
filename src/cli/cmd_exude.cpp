// SPDX-License-Identifier: MIT
// `sliverkit exude`: sliver exudation on a periodic point set with every floating-point
// pumping decision certified (--check cross), exact validation of the result, and
// before/after statistics.
#include "cli/command.hpp"
#include "cli/exude_pipeline.hpp"
#include "studies/point_source.hpp"
#include "exudation/exude.hpp"
#include "io/mesh_writer.hpp"
#include "io/parse_number.hpp"
#include "io/point_file.hpp"
#include "pointsets/generators.hpp"
#include "quality/statistics.hpp"
#include "triangulation/periodic_triangulation.hpp"
#include "triangulation/refine.hpp"
#include "triangulation/validate.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace sliverkit::cli {
namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

nlohmann::json summary(const quality::Statistics& s) {
  return {{"tetrahedra", s.tetrahedra},
          {"min_sigma", s.sigma.min.value},
          {"min_dihedral_deg", s.zeta_true.min.value},
          {"min_sine_dihedral_deg", s.zeta_folded.min.value},
          {"max_radius_edge", s.radius_edge.max.value},
          {"slivers_zeta_below_5", s.slivers_zeta_true},
          {"slivers_sine_below_5", s.slivers_zeta_folded},
          {"slivers_sigma", s.slivers_sigma}};
}

}  // namespace

nlohmann::json run_exudation(const ExudeCliOptions& o) {
  using nlohmann::json;
  exudation::ExudeOptions eo;
  try {
    eo.criterion = exudation::parse_criterion(o.criterion);
    eo.order = exudation::parse_order(o.order);
    eo.check = exudation::parse_check(o.check);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  if (!(o.omega0 > 0 && o.omega0 < 0.5)) throw InputError("--omega0 must lie in (0, 1/2)");
  eo.omega0 = o.omega0;
  eo.seed = o.seed;
  if (o.passes < 1 || o.passes > 1000) throw InputError("--passes must lie in [1, 1000]");
  eo.passes = o.passes;
  if (o.polish_cells < 1) throw InputError("--polish-cells must be at least 1");
  eo.polish = o.polish;
  eo.polish_cells = o.polish_cells;
  io::MeshFormat mesh_format{};
  if (!o.mesh_out.empty()) {
    try {
      mesh_format = io::mesh_format_from_path(o.mesh_out);
    } catch (const io::MeshFormatError& e) {
      throw InputError(std::string("--mesh: ") + e.what());
    }
  }
  json r;
  const auto t_total = std::chrono::steady_clock::now();
  if (o.points.empty() && !(o.rho0 >= std::sqrt(6.0) / 4))
    throw InputError("--rho0 must be at least sqrt(6)/4 ~ 0.6124");
  const std::vector<geometry::Vec3<double>> pts =
      studies::load_points(studies::PointSource{o.points, o.n, o.rho0, o.seed, o.generator}, r);
  triangulation::PeriodicMesh del;
  auto t0 = std::chrono::steady_clock::now();
  try {
    del = triangulation::periodic_delaunay(pts);
  } catch (const triangulation::TriangulationError& e) {
    throw InputError(e.what());
  }
  r["seconds_delaunay"] = since(t0);
  const auto nn2 = triangulation::nearest_neighbour_distance2(del);
  const auto before = quality::compute_statistics(del);
  exudation::Mesh mesh(del);
  if (!o.quiet)
    eo.progress = [](size_t done, size_t total) {
      std::cerr << "\rexude: " << done << "/" << total << " vertices" << std::flush;
      if (done == total) std::cerr << "\n";
    };
  const auto res = exudation::exude(mesh, nn2, eo);
  const auto after_mesh = mesh.snapshot();
  // Exact validation: the maintained triangulation is regular, equals CGAL's regular
  // triangulation rebuilt from scratch, and the Weight Property holds exactly.
  t0 = std::chrono::steady_clock::now();
  const auto v = triangulation::is_regular_exact(after_mesh);
  std::vector<int> hidden;
  size_t diff = 0;
  bool same = false;
  try {
    const auto rebuilt = triangulation::periodic_regular(pts, res.weights, &hidden);
    same = triangulation::same_cells(after_mesh, rebuilt, &diff);
  } catch (const triangulation::TriangulationError& e) {
    r["cgal_rebuild_error"] = e.what();
  }
  const auto wp = triangulation::check_weight_property(del, res.weights, o.omega0);
  r["validation"] = {{"regular_exact", v.ok},
                     {"problem", v.first_problem},
                     {"facets", v.facets},
                     {"cospherical_facets", v.cospherical_facets},
                     {"filter_failures", v.filter_failures},
                     {"equals_cgal_rebuild", same},
                     {"cells_differing_from_cgal", diff},
                     {"hidden_points", hidden.size()},
                     {"weight_property_exact", wp.ok},
                     {"max_weight_usage", wp.max_usage.get_d()},
                     {"seconds", since(t0)}};
  quality::StatisticsOptions after_options;
  after_options.keep_cells = !o.mesh_out.empty();  // per-cell fields for --mesh
  const auto after = quality::compute_statistics(after_mesh, after_options);
  r["vertices"] = del.points.size();
  r["criterion"] = o.criterion;
  r["order"] = o.order;
  r["check"] = o.check;
  r["omega0"] = o.omega0;
  r["seed"] = o.seed;
  r["before"] = summary(before);
  r["after"] = summary(after);
  r["min_sigma_before"] = before.sigma.min.value;
  r["min_sigma_after"] = after.sigma.min.value;
  r["min_dihedral_before_deg"] = before.zeta_true.min.value;
  r["min_dihedral_after_deg"] = after.zeta_true.min.value;
  r["min_sine_dihedral_before_deg"] = before.zeta_folded.min.value;
  r["min_sine_dihedral_after_deg"] = after.zeta_folded.min.value;
  const auto& c = res.counters;
  r["decisions"] = c.total();
  r["mismatches"] = c.mismatches();
  r["decision_counters"] = {{"pops", c.pops},
                            {"pop_mismatches", c.pop_mismatches},
                            {"invariant_checks", c.invariant_checks},
                            {"invariant_violations", c.invariant_violations},
                            {"argmax", c.argmax},
                            {"argmax_mismatches", c.argmax_mismatches},
                            {"inside", c.inside},
                            {"inside_mismatches", c.inside_mismatches},
                            {"limit", c.limit},
                            {"limit_mismatches", c.limit_mismatches},
                            {"exact_invariant_violations", c.exact_invariant_violations}};
  for (const auto& m : res.log) r["mismatch_log"].push_back({{"vertex", m.vertex}, {"kind", m.kind}, {"detail", m.detail}});
  r["passes"] = o.passes;
  r["passes_run"] = res.passes_run;
  r["changed_per_pass"] = res.changed_per_pass;
  r["beyond_the_papers"] = o.passes > 1 || eo.order == exudation::Order::worst_cell || o.polish;
  if (o.polish) {
    r["polish"] = {{"cells", o.polish_cells},
                   {"rounds", res.polish_rounds},
                   {"attempts", res.polish_attempts},
                   {"improved", res.polish_improved},
                   {"reset_failures", res.polish_reset_failures},
                   {"accept", c.accept},
                   {"accept_mismatches", c.accept_mismatches}};
  }
  r["weights_changed"] = res.changed;
  r["fraction_weights_changed"] = del.points.empty() ? 0.0 : double(res.changed) / del.points.size();
  r["no_double_inside"] = res.no_double_inside;
  r["seconds"] = res.seconds;
  r["seconds_total"] = since(t_total);
  r["exudation_over_delaunay"] = res.seconds / std::max(1e-9, r["seconds_delaunay"].get<double>());
  if (!o.weights_out.empty()) write_file_atomically(o.weights_out, io::format_weights(res.weights));
  if (!o.mesh_out.empty()) write_file_atomically(o.mesh_out, io::format_mesh(after_mesh, after.cells, mesh_format));
  if (!o.json_out.empty()) write_file_atomically(o.json_out, r.dump(2) + "\n");
  if (!v.ok || !wp.ok) throw InputError("exact validation of the exuded triangulation failed: " + v.first_problem);
  return r;
}

namespace {

std::string render(const nlohmann::json& r) {
  std::ostringstream os;
  os << std::setprecision(6);
  os << "exude: " << r["vertices"].get<size_t>() << " vertices, criterion " << r["criterion"].get<std::string>()
     << ", order " << r["order"].get<std::string>() << ", check " << r["check"].get<std::string>() << ", omega0 "
     << r["omega0"].get<double>() << "\n";
  os << "                          before        after\n";
  const auto row = [&](const char* name, const char* key) {
    os << "  " << std::left << std::setw(22) << name << std::right << std::setw(12) << r["before"][key].get<double>()
       << std::setw(13) << r["after"][key].get<double>() << "\n";
  };
  row("tetrahedra", "tetrahedra");
  row("min sigma", "min_sigma");
  row("min dihedral (deg)", "min_dihedral_deg");
  row("min sine dihedral", "min_sine_dihedral_deg");
  row("cells zeta < 5 deg", "slivers_zeta_below_5");
  row("cells sigma < 0.01", "slivers_sigma");
  os << "  decisions " << r["decisions"].get<size_t>() << ", mismatches " << r["mismatches"].get<size_t>()
     << " (exact answer used); weights changed " << r["weights_changed"].get<size_t>() << "\n";
  const auto& v = r["validation"];
  os << "  exact validation: regular " << (v["regular_exact"].get<bool>() ? "yes" : "NO") << ", equals CGAL's rebuild "
     << (v["equals_cgal_rebuild"].get<bool>() ? "yes" : "NO") << ", Weight Property "
     << (v["weight_property_exact"].get<bool>() ? "yes" : "NO") << "\n";
  os << "  exudation " << r["seconds"].get<double>() << " s (" << r["exudation_over_delaunay"].get<double>()
     << "x the Delaunay triangulation), total " << r["seconds_total"].get<double>() << " s\n";
  return os.str();
}

CommandRegistrar reg{
    "exude", "sliver exudation on a periodic point set, every pumping decision certified",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<ExudeCliOptions>();
      sub.add_option("--points", o->points, "point file (.pts or .xyz) in [0,1)^3");
      sub.add_option("--n", o->n, "or: generate N points ...");
      sub.add_option("--rho0", o->rho0, "... refined to Ratio Property [rho0]")->capture_default_str();
      sub.add_option("--seed", o->seed, "seed (generation and the random order)")->capture_default_str();
      sub.add_option("--generator", o->generator, "uniform | jittered | bcc")->capture_default_str();
      sub.add_option("--omega0", o->omega0, "Weight Property parameter in (0, 1/2)")->capture_default_str();
      sub.add_option("--criterion", o->criterion, "sigma | zeta | sine")->capture_default_str();
      sub.add_option("--order", o->order, "input | random | worst-first")->capture_default_str();
      sub.add_option("--check", o->check, "exact | cross | none")->capture_default_str();
      sub.add_option("--weights", o->weights_out, "write the final weights (hex floats, bit-exact)");
      sub.add_option("--mesh", o->mesh_out,
                     "write the final weighted triangulation as Medit .mesh or VTK .vtu (per-cell sigma, zeta, r/l)");
      sub.add_option("--report", o->json_out, "write the JSON report to this file");
      sub.add_option("--passes", o->passes,
                     "passes over the vertices; 1 = the papers' single pass; more = BEYOND THE PAPERS: "
                     "re-pump upward from the current weights until a pass changes nothing")
          ->capture_default_str();
      sub.add_flag("--polish", o->polish,
                   "BEYOND THE PAPERS: after the passes, re-pump the vertices of the worst cells over their "
                   "whole weight range (lower weights too), keeping a re-pump only if it raises that star's "
                   "minimum (certified): the global minimum never decreases; rounds until it stops rising");
      sub.add_option("--polish-cells", o->polish_cells, "with --polish: the worst cells each round starts from")
          ->capture_default_str();
      sub.add_flag("--json", o->json, "print the JSON report");
      sub.add_flag("--quiet", o->quiet, "no progress on stderr");
      return [o] {
        const auto r = run_exudation(*o);
        std::cout << (o->json ? r.dump(2) + "\n" : render(r));
        return 0;
      };
    }};

}  // namespace
}  // namespace sliverkit::cli
