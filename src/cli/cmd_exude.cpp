// SPDX-License-Identifier: MIT
// `sliverkit exude`: sliver exudation on a periodic point set with every floating-point
// pumping decision certified (--check cross), exact validation of the result, and
// before/after statistics.
#include "cli/command.hpp"
#include "cli/options.hpp"
#include "constants/parameters.hpp"
#include "io/mesh_writer.hpp"
#include "io/point_file.hpp"
#include "studies/periodic_run.hpp"
#include "studies/point_source.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace sliverkit::cli {
namespace {

struct ExudeCliOptions {
  studies::PointSource source;  ///< --points FILE, or --n N --rho0 R --seed S --generator G
  double omega0 = 0.45;
  std::string criterion = "sigma", order = "random", check = "cross";
  std::string weights_out, mesh_out, json_out;
  bool json = false, quiet = false;
  int passes = 1;  ///< 1: the papers' single pass; more: beyond the papers (re-pumping upward)
  bool polish = false;       ///< beyond the papers: monotone ascent on the global minimum afterwards
  size_t polish_cells = 100;  ///< how many of the worst cells each polish round starts from
};

exudation::ExudeOptions exude_options(const ExudeCliOptions& o) {
  exudation::ExudeOptions eo;
  eo.criterion = named_option(exudation::parse_criterion, o.criterion);
  eo.order = named_option(exudation::parse_order, o.order);
  eo.check = named_option(exudation::parse_check, o.check);
  constants::check_omega0(o.omega0, "--omega0");
  eo.omega0 = o.omega0;
  eo.seed = o.source.seed;
  if (o.passes < 1 || o.passes > 1000) throw InputError("--passes must lie in [1, 1000]");
  eo.passes = o.passes;
  if (o.polish_cells < 1) throw InputError("--polish-cells must be at least 1");
  eo.polish = o.polish;
  eo.polish_cells = o.polish_cells;
  return eo;
}

nlohmann::json run_exudation(const ExudeCliOptions& o) {
  studies::PeriodicRunOptions po;
  po.exude = exude_options(o);
  const io::MeshFormat mesh_format = mesh_format_option(o.mesh_out);
  if (o.source.file.empty()) constants::check_rho0(o.source.rho0, "--rho0");
  nlohmann::json input;
  const auto t_load = std::chrono::steady_clock::now();
  const auto pts = studies::load_points(o.source, input);
  const double seconds_load = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_load).count();
  if (!o.quiet) po.exude.progress = studies::exude_progress_on_stderr();
  po.keep_cells_after = !o.mesh_out.empty();  // per-cell fields for --mesh
  const auto run = studies::run_periodic(pts, po);
  nlohmann::json r = studies::exude_report(run, input);
  r["seconds_total"] = run.seconds_total + seconds_load;  // the whole command, points included
  if (!o.weights_out.empty()) write_file_atomically(o.weights_out, io::format_weights(run.exude.weights));
  if (!o.mesh_out.empty()) write_file_atomically(o.mesh_out, io::format_mesh(run.result, run.after.cells, mesh_format));
  if (!o.json_out.empty()) write_file_atomically(o.json_out, r.dump(2) + "\n");
  if (!run.validation.ok())
    throw InputError("exact validation of the exuded triangulation failed: " + run.validation.regular.first_problem);
  return r;
}

std::string render(const nlohmann::json& r) {
  std::ostringstream os;
  os << std::setprecision(6);
  os << "exude: " << r["vertices"].get<size_t>() << " vertices, criterion " << r["criterion"].get<std::string>()
     << ", order " << r["order"].get<std::string>() << ", check " << r["check"].get<std::string>() << ", omega0 "
     << r["omega0"].get<double>() << "\n";
  os << "                          before        after\n";
  const auto row = [&](const char* name, const char* key) {  // key: a JSON pointer into the statistics
    const nlohmann::json::json_pointer at(key);
    os << "  " << std::left << std::setw(22) << name << std::right << std::setw(12) << r["before"][at].get<double>()
       << std::setw(13) << r["after"][at].get<double>() << "\n";
  };
  row("tetrahedra", "/tetrahedra");
  row("min sigma", "/min_sigma");
  row("min dihedral (deg)", "/min_dihedral_deg");
  row("min sine dihedral", "/dihedral_folded/min/value");
  row("cells zeta < 5 deg", "/slivers/dihedral_below_5_deg_true");
  row("cells sigma < 0.01", "/slivers/sigma_below_threshold");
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

int run_exude(const ExudeCliOptions& o) {
  const auto r = run_exudation(o);
  std::cout << (o.json ? r.dump(2) + "\n" : render(r));
  return 0;
}

void declare_options(CLI::App& sub, ExudeCliOptions& o) {
  add_point_source_options(sub, o.source, "... refined to Ratio Property [rho0]",
                           "seed (generation and the random order)");
  add_omega0_option(sub, o.omega0);
  add_criterion_option(sub, o.criterion);
  add_order_and_check_options(sub, o.order, o.check);
  sub.add_option("--weights", o.weights_out, "write the final weights (hex floats, bit-exact)");
  add_mesh_option(sub, o.mesh_out,
                 "write the final weighted triangulation as Medit .mesh or VTK .vtu (per-cell sigma, zeta, r/l)");
  sub.add_option("--report", o.json_out, "write the JSON report to this file");
  sub.add_option("--passes", o.passes,
                 "passes over the vertices; 1 = the papers' single pass; more = BEYOND THE PAPERS: "
                 "re-pump upward from the current weights until a pass changes nothing")
      ->capture_default_str();
  sub.add_flag("--polish", o.polish,
               "BEYOND THE PAPERS: after the passes, re-pump the vertices of the worst cells over their "
               "whole weight range (lower weights too), keeping a re-pump only if it raises that star's "
               "minimum (certified): the global minimum never decreases; rounds until it stops rising");
  sub.add_option("--polish-cells", o.polish_cells, "with --polish: the worst cells each round starts from")
      ->capture_default_str();
  add_json_flag(sub, o.json, "print the JSON report");
  add_quiet_flag(sub, o.quiet);
}

OptionsCommand<ExudeCliOptions> reg{"exude", "sliver exudation on a periodic point set, every pumping decision certified",
                                    declare_options, run_exude};

}  // namespace
}  // namespace sliverkit::cli
