// SPDX-License-Identifier: MIT
// `sliverkit pump --vertex I`: one vertex's prestar sweep (theory paper, Section 7, "Searching
// the skyline"), decided exactly, as a report (studies/pump_report.hpp); --plot draws the
// skyline as the theory paper's Fig. 12.
#include "cli/command.hpp"
#include "cli/options.hpp"
#include "constants/parameters.hpp"
#include "io/skyline_plot.hpp"
#include "studies/pump_report.hpp"

#include <iostream>
#include <memory>

namespace sliverkit::cli {
namespace {

struct PumpOptions {
  long vertex = -1;
  studies::PointSource source;  ///< --points FILE, or --n N --rho0 R --seed S --generator G
  double omega0 = 0.45;
  std::string criterion = "sigma";
  std::string plot;
  bool json = false;
};

int run_pump(const PumpOptions& o) {
  studies::PumpStudy study;
  study.criterion = named_option(exudation::parse_criterion, o.criterion);
  constants::check_omega0(o.omega0, "--omega0");
  if (o.vertex < 0) throw InputError("--vertex I is required (a vertex index, 0-based)");
  if (!o.source.file.empty() && o.source.n != 0) throw InputError("give either --points FILE or --n N, not both");
  check_plot_option(o.plot);
  study.vertex = o.vertex;
  study.points = o.source;
  study.omega0 = o.omega0;
  const auto r = studies::pump_report(study);
  std::string png;
  if (!o.plot.empty()) png = plot_option_png([&] { return io::skyline_png(studies::skyline_plot(r)); });
  const std::string text = o.json ? r.dump(2) + "\n" : studies::render_pump_report(r);
  if (!o.plot.empty()) write_file_atomically(o.plot, png);
  std::cout << text;
  return 0;
}

void declare_options(CLI::App& sub, PumpOptions& o) {
  sub.add_option("--vertex", o.vertex, "index of the vertex to pump (0-based)")->required();
  add_point_source_options(sub, o.source, "... refined to Ratio Property [rho0] (0: no refinement)",
                           "seed of the generator");
  add_omega0_option(sub, o.omega0);
  add_criterion_option(sub, o.criterion);
  add_plot_option(sub, o.plot, "draw the skyline as a step plot (PNG, gnuplot)");
  add_json_flag(sub, o.json, "print the trajectory as JSON");
}

OptionsCommand<PumpOptions> reg{
    "pump", "one vertex's prestar sweep, decided exactly: the skyline, the absorbed cells, the chosen weight (Fig. 12)",
    declare_options, run_pump};

}  // namespace
}  // namespace sliverkit::cli
