// SPDX-License-Identifier: MIT
// The CSV store of the sigma0 sweep (studies/sigma0_csv.hpp): rows round-trip byte for byte,
// a malformed file is one InputError naming its line, and --resume keeps the rows of the same
// sweep (not those killed from outside) and refuses another sweep's file.
#include "io/atomic_file.hpp"
#include "studies/sigma0_csv.hpp"
#include "sigma0/sweep_options.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

#include <random>
#include <string>

using namespace sliverkit::studies::sigma0;
using sliverkit::io::InputError;

namespace {

Plan tiny_plan() { return make_plan(sliverkit::testing::sweep_options("2", "0.45", "80", "random,worst-first", 2)); }

}  // namespace

TEST_CASE("sigma0 csv: rows round-trip byte for byte", "[sigma0]") {
  std::mt19937_64 rng(sliverkit::testing::test_seed("sigma0 csv round trip"));
  const Plan plan = tiny_plan();
  Csv c;
  c.git_revision = "abc1234";
  c.command = plan.command;
  c.code_revision = "def5678";
  for (const auto& s : plan.runs) {
    Row r = key_row(plan, s);
    r["status"] = "ok";
    r["vertices"] = std::to_string(100 + rng() % 900);
    r["min_sigma_after"] = std::to_string(rng() % 1000) + "e-4";
    r["seconds_run"] = "0.125";
    c.rows.push_back(r);
  }
  c.rows.back()["status"] = sanitize("failed:a, b\nc");
  CHECK(c.rows.back()["status"] == "failed:a; b;c");
  const std::string text = format_csv(c);
  CHECK(text.rfind("# git_revision abc1234\n# command sliverkit sigma0 --rho0 2 ", 0) == 0);
  CHECK(text.find("\n# code_revision def5678\n") != std::string::npos);
  const Csv back = parse_csv(text, "x.csv");
  CHECK(back.git_revision == c.git_revision);
  CHECK(back.code_revision == c.code_revision);
  CHECK(back.command == c.command);
  REQUIRE(back.rows.size() == c.rows.size());
  CHECK(format_csv(back) == text);
  for (size_t i = 0; i < c.rows.size(); ++i) CHECK(csv_line(back.rows[i]) == csv_line(c.rows[i]));
  CHECK(back.rows[0].at("rho0_achieved").empty());  // a missing cell is empty, not dropped
  CHECK(num(back.rows[0], "seconds_run") == 0.125);
  CHECK(std::isnan(num(back.rows[0], "rho0_achieved")));
  // A cell may start with '#': after the header that line is a row, not a comment, so what
  // format_csv writes of any parsed file reads back the same (fuzz_sigma0_csv found a row lost).
  c.rows[0]["rho0_target"] = "# command other";
  const Csv hashed = parse_csv(format_csv(c), "x.csv");
  REQUIRE(hashed.rows.size() == c.rows.size());
  CHECK(hashed.rows[0].at("rho0_target") == "# command other");
  CHECK(hashed.command == c.command);
}

TEST_CASE("sigma0 csv: a malformed file is one InputError naming the line", "[sigma0]") {
  Csv c;
  c.command = "sliverkit sigma0";
  Row r = key_row(tiny_plan(), tiny_plan().runs[0]);
  r["status"] = "ok";
  c.rows = {r, r};
  std::string text = format_csv(c);
  text.insert(text.rfind('\n', text.size() - 2) + 1, "1,2,3\n");  // before the last row: line 5
  CHECK_THROWS_AS(parse_csv(text, "x.csv"), InputError);
  CHECK_THROWS_WITH(parse_csv(text, "x.csv"), "x.csv:5: 3 fields, the header has " + std::to_string(kColumns.size()));
  CHECK_THROWS_WITH(parse_csv("# command x\nrho0_target,omega0\n", "x.csv"), "x.csv:2: the header lacks the column n");
  CHECK_THROWS_WITH(parse_csv("# command x\n\n", "x.csv"), "x.csv: no header line");
  CHECK_THROWS_WITH(read_csv("/nonexistent/sigma0.csv"),
                    "/nonexistent/sigma0.csv: cannot open (is it a sigma0 output directory?)");
}

TEST_CASE("sigma0 csv: --resume keeps the rows of the same sweep, not the killed ones", "[sigma0]") {
  const Plan plan = tiny_plan();
  Csv old;
  old.command = plan.command;
  old.code_revision = "def5678";
  for (size_t i : {3, 1, 2}) {
    Row r = key_row(plan, plan.runs[i]);
    r["status"] = i == 2 ? "failed:crashed with signal 9 in the exude pipeline" : "ok";
    old.rows.push_back(r);
  }
  const auto kept = resumable_rows(old, plan, "o/sigma0.csv", "def5678");
  REQUIRE(kept.size() == 2);
  CHECK(kept.count(1) == 1);
  CHECK(kept.count(3) == 1);
  CHECK(kept.at(3).at("seed") == "2");
  CHECK(killed_from_outside("failed:crashed with signal 15 in the exude pipeline"));
  CHECK_FALSE(killed_from_outside("failed:crashed with signal 11 in the exude pipeline"));

  Csv other = old;
  other.command += " --generator bcc";
  CHECK_THROWS_WITH(resumable_rows(other, plan, "o/sigma0.csv", "def5678"),
                    Catch::Matchers::StartsWith("--resume: o/sigma0.csv was written by another sweep"));
  Csv stray = old;
  stray.rows[0]["seed"] = "99";
  // Staleness cannot land (issue 15): rows of other code are not resumed into this report.
  CHECK_THROWS_WITH(resumable_rows(old, plan, "o/sigma0.csv", "0a1b2c3"),
                    "--resume: o/sigma0.csv was written by code revision 'def5678', this binary is code revision "
                    "'0a1b2c3' (rows of two versions of the code do not make one report): run without --resume");
  Csv unstamped = old;
  unstamped.code_revision.clear();
  CHECK_THROWS_WITH(resumable_rows(unstamped, plan, "o/sigma0.csv", "def5678"),
                    Catch::Matchers::StartsWith("--resume: o/sigma0.csv was written by code revision ''"));
  CHECK_THROWS_WITH(resumable_rows(stray, plan, "o/sigma0.csv", "def5678"),
                    "--resume: o/sigma0.csv has a row that is not a run of this sweep (rho0 2, omega0 0.45, n 80, seed 99)");
}
