// SPDX-License-Identifier: MIT
// Fuzz target: the paper's tables as `sliverkit tables --paper FILE` reads them
// (studies::read_paper_tables, the JSON reader that validates), then what the command does
// with them: the data set names and TABLES.md rendered (render_tables) with no run and with a
// real mesh report (data/mesh_report_cube.json, `sliverkit mesh --boundary-aware --json` on the
// unit cube) for every table, so the paper's rows and distributions are all read.  Oracle: a
// file is rejected with io::InputError (one line, naming the file) or is rendered without
// any other exception; rendering is deterministic.
#include "fuzz_support.hpp"
#include "io/atomic_file.hpp"
#include "studies/tables.hpp"

#include <fstream>
#include <sstream>

using namespace sliverkit;
using namespace sliverkit::fuzz;

namespace {

const nlohmann::json& cube_report() {
  static const nlohmann::json report = [] {
    std::ifstream in(SLIVERKIT_FUZZ_DATA_DIR "/mesh_report_cube.json");
    if (!in) violated("cannot read " SLIVERKIT_FUZZ_DATA_DIR "/mesh_report_cube.json");
    return nlohmann::json::parse(in);
  }();
  return report;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const nlohmann::json& report = cube_report();
  const std::string path = write_input("paper.json", data, size);
  nlohmann::json paper;
  std::vector<std::string> names;
  std::string none, all;
  try {
    paper = studies::read_paper_tables(path);
    names = studies::paper_table_names(paper);
    studies::TablesPage page;
    page.revision = "fuzz";
    none = studies::render_tables(paper, {}, page);
    std::vector<studies::TablesRun> runs;
    for (const auto& n : names) runs.push_back({n, report, "", 1.5});
    all = studies::render_tables(paper, runs, page);
    require(studies::render_tables(paper, runs, page) == all, "render_tables is not deterministic");
  } catch (const io::InputError& e) {
    require_one_line(e.what(), "read_paper_tables");
    require(std::string(e.what()).rfind(path, 0) == 0, std::string("the message does not name the file: ") + e.what());
    return 0;
  }
  return 0;
}
