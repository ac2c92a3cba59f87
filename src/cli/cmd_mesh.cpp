// SPDX-License-Identifier: MIT
// `sliverkit mesh SURFACE`: the experimental paper's pipeline B -> I -> R -> X on a bounded
// domain, validated exactly, and its report, table, meshes and figure (Fig. 10) written into
// --out (studies/mesh_report.hpp).
#include "cli/command.hpp"
#include "cli/options.hpp"
#include "constants/parameters.hpp"
#include "studies/mesh_report.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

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
  std::string protecting = "equator";
  std::string protection = "auto";
  std::string sliver_refinement = "on";
  bool remesh = false;
  double remesh_edge_length = 0, remesh_edge_factor = 1, remesh_sharp_angle = 60;
};

int run_mesh(const MeshCliOptions& o) {
  bounded::PipelineOptions po;
  po.criterion = named_option(exudation::parse_criterion, o.criterion);
  po.order = named_option(exudation::parse_order, o.order);
  po.check = named_option(exudation::parse_check, o.check);
  constants::check_omega0(o.omega0, "--omega0");
  constants::check_rho0(o.ratio, "--ratio");  // the ratio threshold of R is a rho0
  po.ratio = o.ratio;
  po.omega0 = o.omega0;
  po.seed = o.seed;
  po.max_splits = o.max_splits;
  po.protecting = named_option(bounded::parse_protecting_sphere, o.protecting);
  po.protection = named_option(bounded::parse_protection_rule, o.protection);
  po.max_insertions = o.max_sinks;
  if (o.sliver_refinement != "on" && o.sliver_refinement != "off")
    throw InputError("--sliver-refinement: unknown value '" + o.sliver_refinement + "' (on | off)");
  po.refine_slivers = o.sliver_refinement == "on";
  po.keep_cells = true;
  po.boundary_aware = o.boundary_aware;
  if (o.remesh) po.remesh = bounded::RemeshOptions{o.remesh_edge_length, o.remesh_sharp_angle, o.remesh_edge_factor};
  if (!o.quiet) po.progress = [](const std::string& s) { std::cerr << "mesh: " << s << "\n"; };
  const PipelineResult r = studies::mesh_pipeline(o.surface, po);
  const nlohmann::json j = studies::mesh_report(o.surface, po, r);
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw InputError("cannot create output directory '" + o.out + "': " + ec.message());
  const std::string md = studies::render_mesh_report(o.surface, r, j);
  for (const auto& [name, bytes] : studies::mesh_output_files(r, j, md, !o.no_figure))
    write_file_atomically(o.out + "/" + name, bytes);
  std::cout << (o.json ? j.dump(2) + "\n" : md);
  if (!r.ok()) {
    std::cerr << "sliverkit: error: exact validation failed (see " << o.out << "/report.json)\n";
    return 1;
  }
  return 0;
}

void declare_options(CLI::App& sub, MeshCliOptions& o) {
  sub.add_option("surface", o.surface, "closed oriented 2-manifold triangle surface (.off .ply .stl .obj)")
      ->required();
  sub.add_option("--ratio", o.ratio, "R: refine tetrahedra with r/l above this")->capture_default_str();
  add_omega0_option(sub, o.omega0, "X: ");
  add_criterion_option(sub, o.criterion, "X: ");
  add_order_and_check_options(sub, o.order, o.check, "X: ");
  sub.add_option("--seed", o.seed, "seed of the random order")->capture_default_str();
  sub.add_option("--max-splits", o.max_splits, "protection: cap on added boundary vertices (0: 10 x the input's triangles + 1000)")->capture_default_str();
  sub.add_option("--protecting-sphere", o.protecting,
                 "protection: equator (the paper: split a triangle whose equator sphere holds a vertex) | pencil "
                 "(issue 16: split only a triangle with no empty sphere of its pencil)")
      ->capture_default_str();
  sub.add_option("--protection", o.protection,
                 "protection: auto (bisection; where it reaches its cap, refinement instead) | bisection (edge "
                 "midpoints only) | refinement (issue 16: Delaunay refinement of the surface's facets)")
      ->capture_default_str();
  sub.add_option("--max-sinks", o.max_sinks, "R: cap on inserted sinks")->capture_default_str();
  sub.add_option("--sliver-refinement", o.sliver_refinement,
                 "beyond the paper: on (where X leaves a sliver, split the boundary triangle whose protecting sphere "
                 "holds its circumcentre, or add the circumcentre inside, and run R and X again) | off (the paper's "
                 "pipeline)")
      ->capture_default_str();
  sub.add_option("--out", o.out, "output directory")->capture_default_str();
  sub.add_flag("--no-figure", o.no_figure, "do not draw slivers.png");
  add_json_flag(sub, o.json, "print the JSON report");
  add_quiet_flag(sub, o.quiet);
  sub.add_flag("--boundary-aware", o.boundary_aware,
               "beyond the paper: also exude R with protecting spheres shifted outward (X+)");
  CLI::Option* remesh = sub.add_flag("--remesh", o.remesh,
               "not the surface as given: replace it first by CGAL's isotropic remeshing with its sharp edges kept "
               "(the report says so, and how far the remeshed surface lies from the input)");
  sub.add_option("--remesh-edge-length", o.remesh_edge_length,
                 "--remesh: target edge length (0: --remesh-edge-factor x the input's mean edge length)")
      ->capture_default_str()
      ->needs(remesh);
  sub.add_option("--remesh-edge-factor", o.remesh_edge_factor,
                 "--remesh: without --remesh-edge-length, the target is this times the input's mean edge length")
      ->capture_default_str()
      ->needs(remesh);
  sub.add_option("--remesh-sharp-angle", o.remesh_sharp_angle,
                 "--remesh: keep the edges whose face normals are more than this many degrees apart (0: none)")
      ->capture_default_str()
      ->needs(remesh);
}

OptionsCommand<MeshCliOptions> reg{
    "mesh", "the experimental paper's pipeline B -> I -> R -> X on a bounded domain, validated exactly",
    declare_options, run_mesh};

}  // namespace
}  // namespace sliverkit::cli
