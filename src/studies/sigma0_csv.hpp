// SPDX-License-Identifier: MIT
// sigma0.csv, the store of the sigma0 sweep: three comment lines (# git_revision, # command,
// # code_revision: the last commit that changed the code, the provenance stamp of issue 15),
// the header, one row per run in the plan's order.  Everything else the sweep writes
// (summary.json, report.md, the figures) is computed from this file alone, and --resume
// keeps its finished rows.
#pragma once
#include "studies/sigma0_plan.hpp"

#include <map>
#include <string>
#include <vector>

namespace sliverkit::studies::sigma0 {

/// The columns, in order.  The last three (timings) are the only non-deterministic ones.
/// Endpoints of a run (issue 15, deliverable 6): min_sigma_* (the minimum, the empirical
/// sigma0), p1_sigma_* (the nearest-rank 1st percentile of sigma over the same cells,
/// quality::Percentile), slivers_sigma001_* (cells with sigma < 0.01) and slivers_zeta5_*
/// (cells with true minimum dihedral < 5 degrees), before and after exudation.  Files
/// written before p1_sigma_* existed still parse (their cells are empty, the report says so).
extern const std::vector<std::string> kColumns;

/// One row: column -> cell text (a missing column is an empty cell).
using Row = std::map<std::string, std::string>;

struct Csv {
  std::string git_revision, command;
  std::string code_revision;  ///< SLIVERKIT_CODE_REVISION of the writer (empty in older files)
  std::vector<Row> rows;
};

/// One row as a CSV line (kColumns' order, '\n' at the end).
std::string csv_line(const Row& r);

/// `v` in a printf format ("%.3f"), as a cell or a report's number.
std::string fmt(const char* format, double v);
/// `v` to 17 significant digits (the double exactly, for data that round-trips).
inline std::string g17(double v) { return fmt("%.17g", v); }

/// `s` with every ',', '\n' and '\r' replaced by ';' (a failure reason as one cell).
std::string sanitize(std::string s);

/// The whole file: the comment lines, the header, the rows.
std::string format_csv(const Csv& c);

/// Parses a file's text (`name` in messages): '#' comment lines before the header (the three
/// above; others ignored), blank lines ignored, every other line after the header a row.
/// io::InputError "<name>:<line>: ..." on a row
/// whose field count is not the header's or a header lacking a key column, "<name>: no
/// header line" on a file without one.
Csv parse_csv(const std::string& text, const std::string& name);

/// parse_csv of the file at `path`; io::InputError when it cannot be opened.
Csv read_csv(const std::string& path);

/// The number in a row's cell; NaN when the cell is missing or empty.
double num(const Row& r, const std::string& key);

/// The key columns of a run's row (all a failed row is sure to have).
Row key_row(const Plan& plan, const RunSpec& s);

/// A status that says the run was killed from outside (an interrupted sweep): --resume redoes it.
bool killed_from_outside(const std::string& status);

/// --resume: the rows of `old` (read from `path`) to keep, by run index in `plan`: every row
/// but those killed from outside.  io::InputError when `old` was written by another sweep,
/// by other code (its code_revision is not `code_revision`: rows of two versions of the code
/// may not make one report), or holds a row that is not a run of this plan.
std::map<size_t, Row> resumable_rows(const Csv& old, const Plan& plan, const std::string& path,
                                     const std::string& code_revision);

}  // namespace sliverkit::studies::sigma0
