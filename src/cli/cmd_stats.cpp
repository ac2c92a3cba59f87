// SPDX-License-Identifier: MIT
// `sliverkit stats FILE [--weights W]`: the periodic Delaunay (with weights: regular)
// triangulation of a point file, validated exactly (by default), and its quality statistics as both papers report them
// (studies/stats_report.hpp), as a table or JSON; the ratio-angle plot of the experimental
// paper's Fig. 3 (--plot) and the mesh with per-cell fields (--mesh).  A failed validation
// is an error (one line, exit 2, no output).  The same file gives the same bytes.
#include "cli/command.hpp"
#include "cli/options.hpp"
#include "io/format_number.hpp"
#include "io/mesh_writer.hpp"
#include "io/parse_number.hpp"
#include "io/scatter_plot.hpp"
#include "studies/stats_report.hpp"

#include <cmath>
#include <iostream>
#include <memory>

namespace sliverkit::cli {
namespace {

struct StatsOptions {
  std::string file;
  bool json = false;
  std::string plot, mesh_out;
  std::string sliver_sigma = "0.01";
  double fuzzy = 0.1;
  std::string convention = "true";
  bool self_check = true;  ///< exact validation (default on; --no-self-check skips it)
  double rho0 = 0;         ///< > 0: also certify Ratio Property [rho0] exactly
  std::string weights;     ///< a weights file: the regular triangulation, its Weight Property
  double omega0 = 0.45;
};

int run_stats(const StatsOptions& o) {
  if (o.rho0 < 0 || std::isnan(o.rho0)) throw InputError("--rho0 must be positive");
  quality::StatisticsOptions so;
  try {
    so.sliver_sigma = io::parse_rational(o.sliver_sigma);
  } catch (const io::ParseError& e) {
    throw InputError(std::string("--sliver-sigma: ") + e.what());
  }
  if (so.sliver_sigma <= 0) throw InputError("--sliver-sigma must be positive, got " + o.sliver_sigma);
  if (!quality::valid_fuzzy_epsilon(o.fuzzy))
    throw InputError("--fuzzy must lie in (0, 1/3) (the taxonomy's eps), got " + io::format_double(o.fuzzy, "%g"));
  const auto convention = geometry::value_named(geometry::kDihedralConventionNames, o.convention);
  if (!convention) throw InputError("--convention must be 'true' or 'folded', got '" + o.convention + "'");
  const geometry::DihedralConvention conv = *convention;
  // Check output names before the work, so a typo costs nothing.
  const io::MeshFormat mesh_format = mesh_format_option(o.mesh_out);
  check_plot_option(o.plot);

  so.fuzzy_epsilon = o.fuzzy;
  so.keep_cells = !o.plot.empty() || !o.mesh_out.empty();
  const studies::StatsReport r = studies::stats_report({o.file, so, o.self_check, o.rho0, o.weights, o.omega0});
  const quality::Statistics& st = r.statistics;

  // Every output is built in memory first; files are written atomically only after all of
  // them succeeded, so a failure leaves no partial output.
  std::string text;
  if (o.json) {
    nlohmann::json j = quality::to_json(st, conv);
    j["validation"] = r.validation;
    text = j.dump(2) + "\n";
  } else {
    text = quality::render_statistics(st, conv) + r.validation_line;
  }
  std::string png, mesh_text;
  if (!o.plot.empty())
    png = plot_option_png([&] {
      return io::ratio_angle_plot_png(st.cells, conv, o.file + ": " + std::to_string(st.tetrahedra) + " tetrahedra, " +
                                                          std::to_string(st.vertices) + " vertices");
    });
  if (!o.mesh_out.empty()) mesh_text = io::format_mesh(r.mesh, st.cells, mesh_format);
  if (!o.plot.empty()) write_file_atomically(o.plot, png);
  if (!o.mesh_out.empty()) write_file_atomically(o.mesh_out, mesh_text);
  std::cout << text;
  return 0;
}

void declare_options(CLI::App& sub, StatsOptions& o) {
  sub.add_option("file", o.file, "point file (.pts or .xyz), points in [0,1)^3")->required();
  add_json_flag(sub, o.json);
  add_plot_option(sub, o.plot, "write the ratio-angle scatter plot (Fig. 3 of the experimental paper) as PNG");
  add_mesh_option(sub, o.mesh_out, "write the triangulation as Medit .mesh or VTK .vtu with per-cell fields");
  sub.add_option("--sliver-sigma", o.sliver_sigma,
                 "count cells with sigma = V/L^3 below this exact threshold (fraction or decimal)")
      ->capture_default_str();
  sub.add_option("--fuzzy", o.fuzzy, "the taxonomy's fuzzy threshold eps, in (0, 1/3)")->capture_default_str();
  sub.add_option("--convention", o.convention,
                 "which minimum dihedral angle min_dihedral_deg reports: true (zeta, experimental paper) "
                 "or folded (min(theta, 180-theta), CGAL's exuder)")
      ->capture_default_str();
  add_self_check_flag(sub, o.self_check, true,
               "exact validation: prove the triangulation is the periodic Delaunay triangulation "
               "(on by default; a failure exits 2)");
  sub.add_option("--rho0", o.rho0, "also certify Ratio Property [rho0] (max r/l <= rho0) exactly");
  sub.add_option("--weights", o.weights,
                 "a weights file (as exude --weights writes): the periodic regular triangulation of the "
                 "weighted points instead, and its Weight Property [omega0] decided exactly");
  sub.add_option("--omega0", o.omega0, "with --weights: the Weight Property parameter in (0, 1/2)")
      ->capture_default_str();
}

OptionsCommand<StatsOptions> reg{
    "stats", "quality statistics of the periodic Delaunay triangulation of a point file (both papers' tables)",
    declare_options, run_stats};

}  // namespace
}  // namespace sliverkit::cli
