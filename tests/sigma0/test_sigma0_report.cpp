// SPDX-License-Identifier: MIT
// The report of the sigma0 sweep (studies/sigma0_report.hpp) on a tiny hand-made CSV: runs
// and failures counted, one cell per (rho0, omega0, n, generator, order, criterion) with the
// median over seeds, the orderings paired by seed against "random", the gap to the
// theorem's sigma0, and the markdown naming the failed run.
#include "studies/sigma0_report.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace sliverkit::studies::sigma0;

namespace {

Row row(const std::string& order, const std::string& seed, const std::string& after, const std::string& status = "ok") {
  Row r = {{"rho0_target", "2"},       {"rho0_achieved", "1.9"},     {"omega0", "0.45"},
           {"n", "80"},                {"generator", "uniform"},     {"seed", seed},
           {"order", order},           {"criterion", "sigma"},       {"status", status},
           {"vertices", "100"},        {"min_sigma_before", "0.01"}, {"min_sigma_after", after},
           {"min_zeta_after_deg", "5"}, {"slivers_zeta5_before", "3"}, {"slivers_zeta5_after", "1"},
           {"slivers_sigma001_before", "2"}, {"slivers_sigma001_after", "0"}, {"fraction_weights_changed", "0.5"},
           {"mismatches", "0"},        {"seconds_run", "1"}};
  return r;
}

}  // namespace

TEST_CASE("sigma0 report: the key fields of summary.json and report.md on a tiny CSV", "[sigma0]") {
  Csv c;
  c.git_revision = "abc1234";
  c.command = "sliverkit sigma0 --rho0 2";
  c.rows = {row("random", "1", "0.1"), row("worst-first", "1", "0.2"), row("random", "2", "0.3"),
            row("worst-first", "2", "0.5"), row("random", "3", "", "failed:refinement: too many points")};
  const Report rep = make_report(c);
  const auto& S = rep.summary;
  CHECK(S["runs"] == 5);
  CHECK(S["runs_failed"] == 1);
  CHECK(S["command"] == c.command);
  REQUIRE(S["failures"].size() == 1);
  CHECK(S["failures"][0]["seed"] == "3");
  REQUIRE(S["cells"].size() == 2);  // random, worst-first (orders in order of appearance)
  CHECK(S["cells"][0]["order"] == "random");
  CHECK(S["cells"][0]["seeds"] == 2);
  CHECK(S["cells"][0]["median_sigma0"].get<double>() == Approx(0.2));
  CHECK(S["cells"][0]["min_sigma0"].get<double>() == 0.1);
  CHECK(S["cells"][1]["median_sigma0"].get<double>() == Approx(0.35));
  CHECK(S["cells"][1]["slivers_zeta5_before"].get<double>() == 6);
  // worst-first against random, paired by seed: d = 0.1 and 0.2, both better.
  REQUIRE_FALSE(S["orderings"].empty());
  const auto& pooled = S["orderings"][0];
  CHECK(pooled["scope"] == "pooled");
  CHECK(pooled["baseline"] == "random");
  CHECK(pooled["pairs"] == 2);
  CHECK(pooled["better"] == 2);
  CHECK(pooled["median_difference"].get<double>() == Approx(0.15));
  CHECK(S["trends"].empty());  // one n only
  REQUIRE(S["theory"].size() == 1);
  CHECK(S["theory"][0]["smallest_empirical_sigma0"].get<double>() == 0.1);
  CHECK(S["theory"][0]["log10_neg_log10_sigma0_lo"].get<double>() <=
        S["theory"][0]["log10_neg_log10_sigma0_hi"].get<double>());
  CHECK(S["figures"].size() == rep.pngs.size());
  CHECK(rep.markdown.find("Runs: 5 (1 failed)") != std::string::npos);
  CHECK(rep.markdown.find("## Orderings, paired by seed") != std::string::npos);
  CHECK(rep.markdown.find("- rho0 2, omega0 0.45, n 80, seed 3, random, sigma: failed:refinement: too many points") !=
        std::string::npos);
}
