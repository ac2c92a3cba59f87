// SPDX-License-Identifier: MIT
// `sliverkit tables NAME...`: Tables 1-5 of the experimental paper reproduced
// (studies/tables.hpp): `mesh --boundary-aware` on each data set's surface, in memory, and
// TABLES.md beside the paper's tables.  experiments/tables.sh builds the data sets and calls it.
#include "cli/command.hpp"
#include "cli/options.hpp"
#include "studies/tables.hpp"

#include "sliverkit_revision.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

namespace sliverkit::cli {
namespace {

namespace fs = std::filesystem;

struct TablesCliOptions {
  std::vector<std::string> names;
  std::string data, paper, runs = "out/tables", out = "out/TABLES.md", figures, note, revision = SLIVERKIT_GIT_REVISION;
  double seconds_before = 0;
  bool small = false, quiet = false;
};

int run_tables(const TablesCliOptions& o) {
  const nlohmann::json paper = studies::read_paper_tables(o.paper);
  const std::vector<std::string> known = studies::paper_table_names(paper);
  if (!(o.seconds_before >= 0)) throw InputError("--seconds-before must be a number of seconds, at least 0");
  studies::TablesOptions so;
  so.page.suffix = o.small ? "_small" : "";
  for (const auto& name : o.names.empty() ? known : o.names) {
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw InputError("'" + name + "' is none of the paper's data sets (" + o.paper + ")");
    const std::string surface = o.data + "/" + name + so.page.suffix + ".off";
    if (!fs::is_regular_file(surface)) throw InputError("no surface '" + surface + "' (make_datasets builds it)");
    so.datasets.push_back({name, surface});
  }
  so.runs_dir = o.runs;
  so.figures_dir = o.figures.empty() ? (fs::path(o.out).parent_path() / "tables").string() : o.figures;
  so.page.datasets_report = o.note.empty() ? "the surfaces of " + o.data + "." : o.note;
  so.page.revision = o.revision;
  so.page.wall_seconds = o.seconds_before;
  if (!o.quiet) so.progress = [](const std::string& s) { std::cerr << "tables: " << s << "\n"; };
  const studies::TablesResult r = studies::tables_study(paper, so);
  write_file_atomically(o.out, r.markdown);
  for (const auto& run : r.runs)
    std::cout << run.name << ": "
              << (run.report.is_null() ? "not reproduced: " + run.error
                  : run.report["ok"].get<bool>() ? "validation ok"
                                                 : "validation FAILED (" + o.runs + "/" + run.name + ".json)")
              << "\n";
  std::cout << "wrote " << o.out << "\n";
  return 0;
}

void declare_options(CLI::App& sub, TablesCliOptions& o) {
  sub.add_option("names", o.names, "data sets (default: all of the paper's tables)");
  sub.add_option("--data", o.data, "directory of the surfaces NAME.off (make_datasets build --out)")->required();
  sub.add_option("--paper", o.paper, "the paper's tables (src/studies/tables_paper.json)")->required();
  sub.add_flag("--small", o.small, "the small variants NAME_small.off");
  sub.add_option("--runs", o.runs, "per-run outputs: RUNS/NAME/ (as mesh --out), RUNS/NAME.json")->capture_default_str();
  sub.add_option("--out", o.out, "TABLES.md to write")->capture_default_str();
  sub.add_option("--figures", o.figures, "figures NAME.png (default: DIR(out)/tables)");
  sub.add_option("--datasets-note", o.note, "the last line: how the data sets were built");
  sub.add_option("--seconds-before", o.seconds_before, "seconds spent before (building the data sets), for the total");
  sub.add_option("--revision", o.revision, "the revision named in TABLES.md")->capture_default_str();
  add_quiet_flag(sub, o.quiet);
}

OptionsCommand<TablesCliOptions> reg{
    "tables", "Tables 1-5 of the experimental paper: mesh --boundary-aware on each data set, TABLES.md beside the paper's",
    declare_options, run_tables};

}  // namespace
}  // namespace sliverkit::cli
