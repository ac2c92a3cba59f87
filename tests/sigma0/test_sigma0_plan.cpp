// SPDX-License-Identifier: MIT
// The plan of the sigma0 sweep (studies/sigma0_plan.hpp): the grid expands into the runs in
// the canonical order (point sets rho0 x n x seeds; within one omega0 x order x criterion),
// --pair-n-rho0 zips, the command line names what the sweep computes, and a malformed
// sweep is one InputError naming the option.
#include "io/atomic_file.hpp"
#include "studies/sigma0_plan.hpp"
#include "sigma0/sweep_options.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace sliverkit::studies::sigma0;
using sliverkit::io::InputError;
using sliverkit::testing::sweep_options;

namespace {

std::vector<std::string> keys(const Plan& p) {
  std::vector<std::string> k;
  for (const auto& r : p.runs)
    k.push_back(run_key(r.rho0, std::to_string(r.n), p.o.generator, std::to_string(r.seed), r.omega0, r.order,
                        r.criterion) + "#" + std::to_string(r.pset));
  return k;
}

}  // namespace

TEST_CASE("sigma0 plan: the grid expands into the runs in the canonical order", "[sigma0]") {
  Options o = sweep_options("2,1.5", "0.45,0.1", "80", "random,worst-first", 2);
  o.seed_base = 7;
  const Plan p = make_plan(o);
  const std::vector<std::string> expected = {
      "2|80|uniform|7|0.45|random|sigma#0",   "2|80|uniform|7|0.45|worst-first|sigma#0",
      "2|80|uniform|7|0.1|random|sigma#0",    "2|80|uniform|7|0.1|worst-first|sigma#0",
      "2|80|uniform|8|0.45|random|sigma#1",   "2|80|uniform|8|0.45|worst-first|sigma#1",
      "2|80|uniform|8|0.1|random|sigma#1",    "2|80|uniform|8|0.1|worst-first|sigma#1",
      "1.5|80|uniform|7|0.45|random|sigma#2", "1.5|80|uniform|7|0.45|worst-first|sigma#2",
      "1.5|80|uniform|7|0.1|random|sigma#2",  "1.5|80|uniform|7|0.1|worst-first|sigma#2",
      "1.5|80|uniform|8|0.45|random|sigma#3", "1.5|80|uniform|8|0.45|worst-first|sigma#3",
      "1.5|80|uniform|8|0.1|random|sigma#3",  "1.5|80|uniform|8|0.1|worst-first|sigma#3"};
  CHECK(keys(p) == expected);
  CHECK(p.command ==
        "sliverkit sigma0 --rho0 2,1.5 --omega0 0.45,0.1 --n 80 --generator uniform --order random,worst-first "
        "--criterion sigma --seeds 2 --seed-base 7 --check cross --out sigma0-out");
}

TEST_CASE("sigma0 plan: the cross product of rho0 and n, or the zip with --pair-n-rho0", "[sigma0]") {
  Options o = sweep_options("1,2", "0.3", "50,100", "random", 1);
  const Plan cross = make_plan(o);
  REQUIRE(cross.runs.size() == 4);
  CHECK(cross.runs[1].rho0 == "1");
  CHECK(cross.runs[1].n == 100);
  CHECK(cross.runs[2].rho0 == "2");
  CHECK(cross.runs[2].n == 50);
  CHECK(cross.runs[3].pset == 3);
  o.pair_n_rho0 = true;
  const Plan zip = make_plan(o);
  REQUIRE(zip.runs.size() == 2);
  CHECK(zip.runs[0].n == 50);
  CHECK(zip.runs[1].rho0 == "2");
  CHECK(zip.runs[1].n == 100);
  CHECK(zip.command.find(" --pair-n-rho0 --out ") != std::string::npos);
}

TEST_CASE("sigma0 plan: a malformed sweep is one InputError naming the option", "[sigma0]") {
  CHECK_THROWS_WITH(make_plan(sweep_options("2", "0.2,,0.3", "80", "random", 1)),
                    "--omega0: empty item in the list '0.2,,0.3'");
  CHECK_THROWS_WITH(make_plan(sweep_options("2", "0.3", "3", "random", 1)), "--n must be at least 4: 3");
  CHECK_THROWS_WITH(make_plan(sweep_options("2", "0.3", "abc", "random", 1)), "--n: not a positive integer: 'abc'");
  CHECK_THROWS_WITH(make_plan(sweep_options("2", "0.3", "80", "random", 0)), "--seeds must lie in [1, 1000]");
  Options o = sweep_options("1,2", "0.3", "50", "random", 1);
  o.jobs = 5000;
  CHECK_THROWS_WITH(make_plan(o), Catch::Matchers::StartsWith("--jobs must lie in [0, 1024]"));
  o.jobs = 0;
  o.pair_n_rho0 = true;
  CHECK_THROWS_WITH(make_plan(o), "--pair-n-rho0: --n needs as many values as --rho0 (2)");
  CHECK_THROWS_AS(make_plan(o), InputError);
  CHECK_THROWS_AS(parse_double("1.5x", "--rho0"), InputError);
  CHECK_THROWS_AS(parse_double("nan", "--rho0"), InputError);
  CHECK(parse_double("1.5", "--rho0") == 1.5);
  CHECK(split("a,,b", ',') == std::vector<std::string>{"a", "", "b"});
}
