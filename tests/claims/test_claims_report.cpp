// SPDX-License-Identifier: MIT
// The report of `sliverkit claims` (claims/claims_report.hpp): one entry per claim and step,
// the text and the JSON telling the same counts, deterministic in the seed.
#include "claims/claims_report.hpp"
#include "claims/runner.hpp"

#include <catch2/catch.hpp>

using namespace sliverkit::claims;

TEST_CASE("claims_report: Claim 2 on a two-point grid", "[claims][report]") {
  const ClaimCheck* c = find_claim_check(2);
  REQUIRE(c != nullptr);
  ClaimsReportOptions o;
  o.checks = {c};
  o.grid = {make_context(Exact(1), Exact(3, 10)), make_context(Exact(2), Exact(9, 20))};
  o.rho0_text = "1,2";
  o.omega0_text = "0.3";
  o.samples = 20;
  o.seed = 7;
  const ClaimsReport r = claims_report(o);
  REQUIRE(r.json["claims"].size() == 1);
  const auto& jc = r.json["claims"][0];
  CHECK(jc["claim"] == 2);
  CHECK(jc["steps"].size() == c->steps.size());
  CHECK(jc["violations"] == 0);
  CHECK(r.json["samples_per_point"] == 20);
  CHECK(r.json["rho0"] == "1,2");
  CHECK_FALSE(r.json.contains("iterations"));
  CHECK(r.text.rfind("sliverkit claims: seed 7, 20 samples per (rho0, omega0), grid 2 points (rho0 in {1,2}", 0) == 0);
  CHECK(r.text.find("\nClaim 2 (" + std::string(c->title) + "): " + jc["status"].get<std::string>()) != std::string::npos);
  CHECK(claims_report(o).text == r.text);  // a function of the options
  CHECK(render_claim_list().find("Claim 2: " + std::string(c->title) + "\n") != std::string::npos);
}
