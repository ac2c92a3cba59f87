// SPDX-License-Identifier: MIT
// Tables 1-5 of the experimental paper, reproduced (issue 10; issue 17, item 5): the bounded
// pipeline B -> I -> R -> X (and X+, beyond the paper) on each data set's surface, in memory,
// and TABLES.md, our tables beside the paper's (transcribed in src/studies/tables_paper.json),
// the comparison lines, a summary and a figure per data set (Fig. 10 layout).
#pragma once
#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace sliverkit::studies {

/// A data set: its name in the paper's tables ("wheel") and the surface it is run on.
struct TablesDataSet {
  std::string name, surface;
};

/// One data set's run: the report of `sliverkit mesh --boundary-aware --json` (null when the
/// run failed before a report existed: then `error` says why), and the run's wall seconds
/// (pipeline, exact validation, statistics, files, figure).
struct TablesRun {
  std::string name;
  nlohmann::json report;
  std::string error;
  double wall_seconds = 0;
};

/// What TABLES.md says besides the runs.
struct TablesPage {
  std::string suffix;           ///< "" (the data sets) or "_small" (their small variants)
  std::string datasets_report;  ///< the last line: how the surfaces were built
  std::string revision;
  double wall_seconds = 0;      ///< the whole reproduction, data sets included
};

struct TablesOptions {
  std::vector<TablesDataSet> datasets;
  std::string runs_dir;     ///< RUNS/NAME/ (the files of `mesh --out`), RUNS/NAME.json (the report)
  std::string figures_dir;  ///< FIGURES/NAME.png (the figure of each run)
  TablesPage page;          ///< page.wall_seconds: the seconds spent before (data sets); the runs are added
  std::function<void(const std::string&)> progress;
};

struct TablesResult {
  std::vector<TablesRun> runs;
  std::string markdown;  ///< TABLES.md
  bool all_ok() const;   ///< every data set has a report with every validation ok (X+ too)
};

/// The paper's tables (tables_paper.json: {"tables": [{"table", "name", "title", "rows",
/// "dist", "text"?}]}); a missing or malformed file throws io::InputError naming the file, the
/// table and the field.  The shape is checked as render_tables reads it: "name" and "title"
/// strings, "table" an integer or a string; "rows" an object of rows, each with "vert", "tri",
/// "tet" (null or counts), "time" (null, a string or a number), "rl" and "zeta" (null or three
/// numbers or nulls), rows R and X present with a numeric "tet" and X's "zeta" given; "dist"
/// null, empty, or "I, int" ... "X, bd" (and optionally "X+, ...") each two lists of five counts.
nlohmann::json read_paper_tables(const std::string& path);

/// The names of the paper's data sets, in the paper's order.
std::vector<std::string> paper_table_names(const nlohmann::json& paper);

/// Runs each data set (the parameters of `sliverkit mesh --boundary-aware`), writes its files,
/// report and figure, and renders TABLES.md.  A run that fails is recorded, not thrown.
TablesResult tables_study(const nlohmann::json& paper, const TablesOptions& options);

/// TABLES.md from the reports: a paper table whose data set is not in `runs` is "not
/// reproduced" (with the run's error, if it ran).
std::string render_tables(const nlohmann::json& paper, const std::vector<TablesRun>& runs, const TablesPage& page);

}  // namespace sliverkit::studies
