// SPDX-License-Identifier: MIT
// studies/tables: TABLES.md from a tiny synthetic set of reports (no pipeline run): our rows
// in the layout of the experimental paper's Tables 1-5 with the paper's row beside them, the
// distributions, the comparison lines (slivers I -> R -> X, #tet change by X), the summary;
// a table without the paper's distributions (Table 3), one not run, one failed.
#include "io/atomic_file.hpp"
#include "quality/statistics.hpp"
#include "studies/tables.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using nlohmann::json;
using sliverkit::studies::TablesPage;
using sliverkit::studies::TablesRun;

/// A statistics record in the kit's one schema (quality::to_json), with the fields the
/// tables read: #tet, r/l and zeta min/avg/max, the slivers and the bins.
json stats(long tets, std::array<double, 3> rl, std::array<double, 3> zeta, long slivers,
           std::array<long, 5> rl_bins, std::array<long, 5> zeta_bins) {
  sliverkit::quality::Statistics s;
  s.tetrahedra = tets;
  const auto summary = [](sliverkit::quality::MeasureSummary& m, std::array<double, 3> v) {
    m.min.value = v[0], m.min.cell = 0;
    m.avg = v[1];
    m.max.value = v[2], m.max.cell = 0;
  };
  summary(s.radius_edge, rl);
  summary(s.zeta_true, zeta);
  s.slivers_zeta_true = slivers;
  s.radius_edge_bins.count = rl_bins;
  s.zeta_true_bins.count = zeta_bins;
  return sliverkit::quality::to_json(s);
}

/// A stage of `mesh --json`: all cells, interior, next to the boundary (the counts add up).
json stage(long vertices, double seconds, long tets_int, long tets_bd, long slivers_int, long slivers_bd,
           double zeta_min_int, double zeta_min_bd) {
  const double zmin = std::min(zeta_min_int, zeta_min_bd);
  return {{"vertices", vertices},
          {"seconds", seconds},
          {"all", stats(tets_int + tets_bd, {0.6249, 0.8402, 1.926}, {zmin, 46.717, 68.6749}, slivers_int + slivers_bd,
                        {tets_int + tets_bd - 1119, 1119, 0, 0, 0}, {slivers_int + slivers_bd, 3, 145, 3955, 13982})},
          {"interior", stats(tets_int, {0.6287, 0.8217, 1.462}, {zeta_min_int, 47.09, 68.30}, slivers_int,
                             {tets_int - 117, 117, 0, 0, 0}, {slivers_int, 0, 36, 1052, 4061})},
          {"next_to_boundary", stats(tets_bd, {0.6249, 0.8476, 1.926}, {zeta_min_bd, 46.57, 68.6749}, slivers_bd,
                                     {tets_bd - 1002, 1002, 0, 0, 0}, {slivers_bd, 3, 109, 2903, 9921})}};
}

/// A report shaped like the Wheel's small variant (Table 2).
json wheel_report(bool x_plus) {
  json o = {{"B", {{"vertices", 2222}, {"triangles", 4444}, {"seconds", 1.51}, {"ratio_min", 0.5792},
                   {"ratio_avg", 0.6853}, {"ratio_max", 1.1617}, {"splits", 0}, {"initially_unprotected", 0}}},
            {"I", stage(2222, 0.26, 0, 6878, 0, 95, 90, 0.3947)},  // no interior cells
            {"R", stage(4118, 1.527, 5388, 13371, 4, 28, 2.632, 0.823)},
            {"X", stage(4118, 1.22, 5149, 12936, 0, 0, 11.113, 7.893)},
            {"X_plus", nullptr},
            {"decisions", 1234567},
            {"mismatches", 0},
            {"X_limits", {{"capped_by_boundary", 1502}}},
            {"ok", true}};
  if (x_plus) {
    o["X_plus"] = stage(4118, 1.409, 5152, 12926, 0, 0, 11.113, 7.893);
    o["X_plus"]["spheres"] = {{"triangles", 4444}, {"shifted", 4321}, {"mean_shift_over_radius", 0.456}};
    o["X_plus"]["limits"] = {{"capped_by_boundary", 1400}};
    o["X_plus"]["decisions"] = 1200000;
    o["X_plus"]["mismatches"] = 0;
    o["X_plus"]["ok"] = true;
  }
  return o;
}

json paper_row(json vert, json tri, json tet, json time, json rl, json zeta) {
  return {{"vert", vert}, {"tri", tri}, {"tet", tet}, {"time", time}, {"rl", rl}, {"zeta", zeta}};
}

/// The paper's Table 2 (Wheel) and Table 3 (ToothA) as transcribed, Tables 4 and 5 reduced
/// to their titles (they are not reproduced below).
json paper() {
  const json wheel_rows = {
      {"B", paper_row(11525, 23046, nullptr, nullptr, {0.58, 0.67, 1.78}, nullptr)},
      {"I", paper_row(11525, nullptr, 34892, nullptr, {0.65, 1.94, 6.57}, {0.0, 34.16, 63.92})},
      {"R", paper_row(20688, nullptr, 93186, "16 min", {0.61, 0.82, 2.34}, {0.0, 46.02, 70.28})},
      {"X", paper_row(20688, nullptr, 90969, "2 min", {0.61, 0.82, 2.34}, {0.336, 47.1, 70.28})}};
  const json wheel_dist = {{"I, int", {{0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}}},
                           {"I, bd", {{2402, 21255, 7922, 3313, 0}, {846, 2462, 8078, 5681, 17825}}},
                           {"R, int", {{32479, 24, 0, 0, 0}, {65, 182, 876, 7009, 24371}}},
                           {"R, bd", {{59709, 841, 133, 0, 0}, {188, 327, 1308, 11984, 46876}}},
                           {"X, int", {{31384, 109, 0, 0, 0}, {0, 0, 227, 6540, 24726}}},
                           {"X, bd", {{58345, 999, 132, 0, 0}, {3, 7, 423, 11463, 47850}}}};
  const json tooth_rows = {
      {"B", paper_row(13453, 26092, nullptr, nullptr, {0.58, 0.82, 3.4}, nullptr)},
      {"I", paper_row(13453, nullptr, 47286, nullptr, {0.74, 7.88, 37.02}, {0.007, 20.19, 60.12})},
      {"R", paper_row(52325, nullptr, 291122, "1 h", {0.61, 0.84, 3.6}, {0.047, 44.4, 70.48})},
      {"X", paper_row(52325, nullptr, 282633, "15 min", {0.61, 0.84, 3.6}, {0.17, 45.69, 70.48})}};
  return {{"tables",
           {{{"table", 2}, {"name", "wheel"}, {"title", "Wheel"}, {"rows", wheel_rows}, {"dist", wheel_dist}},
            {{"table", 3}, {"name", "toothA"}, {"title", "ToothA (poor boundary)"}, {"rows", tooth_rows},
             {"dist", nullptr}, {"text", "142 slivers with zeta = 0.17 deg after X, all next to the boundary"}},
            {{"table", 4}, {"name", "head"}, {"title", "Head"}, {"rows", json::object()}, {"dist", nullptr}},
            {{"table", 5}, {"name", "hog"}, {"title", "Hog"}, {"rows", json::object()}, {"dist", nullptr}}}}};
}

std::string render() {
  const std::vector<TablesRun> runs{{"wheel", wheel_report(true), "", 18.4},
                                    {"toothA", wheel_report(false), "", 75.0},
                                    {"head", nullptr, "mesh: protection\nhead_small.off: protection cascades", 3.0}};
  return sliverkit::studies::render_tables(paper(), runs, {"_small", "built by the test.", "abc1234", 95.0});
}

/// The text between the line starting with `from` and the next line starting with `to`.
std::string section(const std::string& md, const std::string& from, const std::string& to) {
  const size_t a = md.find(from);
  REQUIRE(a != std::string::npos);
  const size_t b = md.find(to, a + from.size());
  return md.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

}  // namespace

TEST_CASE("tables: our rows in the paper's layout, the paper's row beside them", "[studies][tables]") {
  const std::string md = render();
  const std::string wheel = section(md, "## Table 2: Wheel", "## Table 3");
  CHECK(wheel.find("Ours: `wheel_small.off` — libcgal-demo `pinion.off` (sharp edges kept as polylines), isotropic "
                   "remeshing. Protection: 0 edge splits (0 triangles initially unprotected).") != std::string::npos);
  // Ours: thousands separators, seconds, r/l to 2 places, the minimum zeta to 3.
  const std::string ours = section(wheel, "| | #vert", "The paper's Table 2:");
  CHECK(ours.find("| B | 2,222 | 4,444 | – | 1.5 s | 0.58 | 0.69 | 1.16 | – | – | – |\n") != std::string::npos);
  CHECK(ours.find("| I | 2,222 | – | 6,878 | 0.3 s | 0.62 | 0.84 | 1.93 | 0.395 | 46.72 | 68.67 |\n") != std::string::npos);
  CHECK(ours.find("| X | 4,118 | – | 18,085 | 1.2 s | 0.62 | 0.84 | 1.93 | 7.893 | 46.72 | 68.67 |\n") != std::string::npos);
  CHECK(ours.find("| X+ | 4,118 | – | 18,078 | 1.4 s |") != std::string::npos);
  // The paper's Table 2 right after ours: its times as transcribed, no X+ row.
  const std::string theirs = section(wheel, "The paper's Table 2:", "Distributions, ours:");
  CHECK(theirs.find("| B | 11,525 | 23,046 | – | – | 0.58 | 0.67 | 1.78 | – | – | – |\n") != std::string::npos);
  CHECK(theirs.find("| X | 20,688 | – | 90,969 | 2 min | 0.61 | 0.82 | 2.34 | 0.336 | 47.10 | 70.28 |\n") !=
        std::string::npos);
  CHECK(theirs.find("| X+ |") == std::string::npos);
  // Distributions: ours for I, R, X, X+ (interior and next to the boundary), then the paper's.
  CHECK(wheel.find("| X, bd | 11,934 | 1,002 | 0 | 0 | 0 | 0 | 3 | 109 | 2,903 | 9,921 |\n") != std::string::npos);
  CHECK(wheel.find("| X+, int | 5,035 | 117 |") != std::string::npos);
  CHECK(section(wheel, "The paper's:", "Comparison:").find("| X, bd | 58,345 | 999 | 132 | 0 | 0 | 3 | 7 | 423 | "
                                                          "11,463 | 47,850 |\n") != std::string::npos);
}

TEST_CASE("tables: the comparison lines count from the reports and the paper's distributions",
          "[studies][tables]") {
  const std::string wheel = section(render(), "## Table 2: Wheel", "## Table 3");
  // ours 95 -> 32 -> 0: R removes 63/95 = 66.3%; the paper's first zeta bins: 0 + 846, 65 + 188, 0 + 3.
  CHECK(wheel.find("- slivers (ζ < 5°) I → R → X: ours 95 → 32 → 0 (R removes 66.3%, X removes 100.0% of the rest); "
                   "paper 846 → 253 → 3 (R 70.1%, X 98.8%).\n") != std::string::npos);
  CHECK(wheel.find("- after X: min ζ interior 11.113° (0 slivers), next to the boundary 7.893° (0 slivers); paper: "
                   "min ζ 0.336° overall, 0 interior and 3 boundary slivers.\n") != std::string::npos);
  // (18,085 - 18,759) / 18,759 = -3.59%; the paper's (90,969 - 93,186) / 93,186 = -2.38%.
  CHECK(wheel.find("- #tet change by X: ours -3.6%, paper -2.4%.\n") != std::string::npos);
  CHECK(wheel.find("- time of X / time of R: ours 1.2 s / 1.5 s = 0.80; paper 2 min / 16 min.\n") != std::string::npos);
  CHECK(wheel.find("- exact checks: X cross-checked 1,234,567 pumping decisions, 0 mismatches (the exact answer used); "
                   "validation I/R/X ok; 1,502 vertices limited by a protecting sphere.\n") != std::string::npos);
  CHECK(wheel.find("- **X+** (beyond the paper): 4,321 of 4,444 protecting spheres shifted (mean shift 0.46 R)") !=
        std::string::npos);
  CHECK(wheel.find("the whole command (with exact validation, statistics, files, figure) 18.4 s.\n") !=
        std::string::npos);
  CHECK(wheel.find("![Wheel: boundary, then the slivers after I, R, X, X+](tables/wheel.png)\n") != std::string::npos);
}

TEST_CASE("tables: no distributions in the paper, not run, failed, and the summary", "[studies][tables]") {
  const std::string md = render();
  const std::string tooth = section(md, "## Table 3: ToothA", "## Table 4");
  CHECK(tooth.find("The paper gives no distributions for this table (142 slivers with zeta = 0.17 deg after X, all "
                   "next to the boundary).\n") != std::string::npos);
  CHECK(tooth.find("The paper's:") == std::string::npos);
  CHECK(tooth.find("(R removes 66.3%, X removes 100.0% of the rest).\n") != std::string::npos);  // no paper counts
  CHECK(tooth.find("X+") == std::string::npos);
  CHECK(md.find("## Table 4: Head\n\n**Not reproduced:** `head_small.off: protection cascades`\n") != std::string::npos);
  CHECK(md.find("## Table 5: Hog\n\n**Not reproduced:** `not run (tables.sh was given other data sets)`\n") !=
        std::string::npos);
  const std::string summary = section(md, "## Summary", "## Beyond the paper");
  CHECK(summary.find("| Wheel | 95 → 32 → 0 | 846 → 253 → 3 | 11.113° / 7.893° | 0.336° | 0 → 0 | 7.893° → 7.893° | "
                     "-3.6% / -2.4% | 0.80 |\n") != std::string::npos);
  CHECK(summary.find("| ToothA (poor boundary) | 95 → 32 → 0 | – | 11.113° / 7.893° | 0.170° | – | – | -3.6% / -2.9% "
                     "| 0.80 |\n") != std::string::npos);
  CHECK(summary.find("| Head | not reproduced | | | | | | | |\n") != std::string::npos);
  CHECK(md.find("Revision abc1234; ") != std::string::npos);
  CHECK(md.find("Whole reproduction: **1.6 min** wall time") != std::string::npos);
  const std::string last = "\nData sets: built by the test.\n\n";
  CHECK(md.compare(md.size() - last.size(), last.size(), last) == 0);
}

TEST_CASE("tables: the paper's tables file", "[studies][tables]") {
  CHECK(sliverkit::studies::paper_table_names(paper()) == std::vector<std::string>{"wheel", "toothA", "head", "hog"});
  CHECK_THROWS_AS(sliverkit::studies::read_paper_tables("/nonexistent/tables_paper.json"), sliverkit::io::InputError);
}

TEST_CASE("tables: read_paper_tables checks the shape render_tables reads", "[studies][tables]") {
  const std::string path = (std::filesystem::temp_directory_path() / "sliverkit_test_paper.json").string();
  const auto error_of = [&](const std::string& text) {
    {
      std::ofstream out(path, std::ios::binary);
      out << text;
    }
    std::string msg;
    try {
      sliverkit::studies::read_paper_tables(path);
    } catch (const sliverkit::io::InputError& e) {
      msg = e.what();
    }
    std::filesystem::remove(path);
    return msg.rfind(path + ": ", 0) == 0 ? msg.substr(path.size() + 2) : msg;
  };
  json p = paper();
  p["tables"].erase(p["tables"].begin() + 2, p["tables"].end());  // wheel and toothA, with their rows
  CHECK(error_of(p.dump()) == "");
  CHECK(error_of(paper().dump()) == "table 3 ('head'): rows has no \"R\" (the comparison needs R and X)");
  json q = p;
  q["tables"][0]["rows"]["X"]["tet"] = "many";
  CHECK(error_of(q.dump()) == "table 1 ('wheel'): rows.'X'.tet is not null or a count (an integer in [0, 2^53))");
  q = p;
  q["tables"][1]["rows"]["R"].erase("zeta");
  CHECK(error_of(q.dump()) == "table 2 ('toothA'): rows.'R' has no \"zeta\"");
  q = p;
  q["tables"][0]["rows"]["I"]["zeta"] = {1.0, 2.0};
  CHECK(error_of(q.dump()) == "table 1 ('wheel'): rows.'I'.zeta is not null or three numbers");
  q = p;
  q["tables"][0]["dist"]["X, bd"][1] = {1, 2, 3};
  CHECK(error_of(q.dump()) == "table 1 ('wheel'): dist.X, bd is not two lists of five counts");
  q = p;
  q["tables"][0]["name"] = 7;
  CHECK(error_of(q.dump()) == "table 1: \"name\" is not a string");
  CHECK(error_of("{\"source\": 1}") == "no \"tables\" array");
  CHECK(error_of("[1\x7f").find("parse error") != std::string::npos);
  CHECK(error_of("[1\x7f").find('\x7f') == std::string::npos);
  // nlohmann quotes the whole token it read last (here a 3000-character string): cut.
  const std::string long_token = error_of("[\"" + std::string(3000, 'a') + "\x01\"]");
  CHECK(long_token.find("last read: '\"aaaa") != std::string::npos);
  CHECK(long_token.size() < 300);
}
