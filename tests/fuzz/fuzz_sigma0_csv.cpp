// SPDX-License-Identifier: MIT
// Fuzz target: sigma0.csv as `sigma0 --resume` and `--report-only` read it back
// (studies::sigma0::parse_csv), and the report computed from it (make_report, as
// --report-only does; gnuplot off, PATH emptied, so no figure is drawn).  Oracle: the file the
// kit writes from what it read (format_csv) reads back to the same content, and writing it
// again gives the same bytes (a fixed point after one round); a rejected file throws
// io::InputError with a one-line message naming the file (and the line, for a row); the
// report is made or refused with an io::InputError, one line.
#include "fuzz_support.hpp"
#include "io/atomic_file.hpp"
#include "studies/sigma0_csv.hpp"
#include "studies/sigma0_report.hpp"

#include <cstdlib>

using namespace sliverkit;
using namespace sliverkit::fuzz;
namespace sigma0 = sliverkit::studies::sigma0;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool no_gnuplot = setenv("PATH", "/nonexistent", 1) == 0;
  (void)no_gnuplot;
  sigma0::Csv c;
  try {
    c = sigma0::parse_csv(text_of(data, size), "fuzz.csv");
  } catch (const io::InputError& e) {
    require_one_line(e.what(), "parse_csv");
    require(std::string(e.what()).rfind("fuzz.csv:", 0) == 0, std::string("the message does not name the file: ") + e.what());
    return 0;
  }
  const std::string written = sigma0::format_csv(c);
  sigma0::Csv again;
  try {
    again = sigma0::parse_csv(written, "again.csv");
  } catch (const io::InputError& e) {
    violated(std::string("the written CSV is rejected: ") + e.what());
  }
  require(again.git_revision == c.git_revision && again.command == c.command && again.code_revision == c.code_revision,
          "round trip: a comment line changed");
  require(again.rows.size() == c.rows.size(), "round trip: the row count changed");
  for (size_t i = 0; i < c.rows.size(); ++i)
    for (const auto& k : sigma0::kColumns) {
      const auto a = c.rows[i].find(k), b = again.rows[i].find(k);
      const std::string va = a == c.rows[i].end() ? "" : a->second, vb = b == again.rows[i].end() ? "" : b->second;
      require(va == vb, "round trip: row " + std::to_string(i) + " column " + k + " changed");
    }
  require(sigma0::format_csv(again) == written, "round trip: the second write differs from the first");
  try {
    const sigma0::Report r = sigma0::make_report(c);
    (void)r;
  } catch (const io::InputError& e) {
    require_one_line(e.what(), "make_report");
  }
  return 0;
}
