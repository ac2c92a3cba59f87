// SPDX-License-Identifier: MIT
// The statuses of proofs/claimNN.md, each pinned by a test:
//  - regression inputs named after where they came from (the shrunk counterexamples that
//    `sliverkit claims --all --seed 1` printed) for the proof steps that are false;
//  - the claims as printed that fail on one tetrahedron (12, 14), on an explicit sliver;
//  - tightness values that are known in closed form (Claims 2, 3, 5), so a changed
//    constant is caught even where the conclusion still holds;
//  - the runner's status words on a short seeded run.
#include "claims/claim_check.hpp"
#include "claims/runner.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <algorithm>
#include <set>

using namespace sliverkit::claims;

namespace {

WPoint wp(const char* x, const char* y, const char* z, const char* w) {
  return WPoint{{Exact(x), Exact(y), Exact(z)}, Exact(w)};
}

std::vector<StepOutcome> evaluate(int claim, const Configuration& cf, const Context& ctx) {
  const ClaimCheck* c = find_claim_check(claim);
  REQUIRE(c != nullptr);
  INFO("hypotheses: " << c->check_hypotheses(cf, ctx));
  REQUIRE(c->check_hypotheses(cf, ctx).empty());
  std::vector<StepOutcome> out(c->steps.size());
  c->evaluate(cf, ctx, out);
  return out;
}

int step_index(int claim, const std::string& id) {
  const ClaimCheck* c = find_claim_check(claim);
  for (size_t s = 0; s < c->steps.size(); ++s)
    if (c->steps[s].id == id) return static_cast<int>(s);
  FAIL("no step " << id);
  return -1;
}

Verdict verdict(int claim, const std::string& id, const Configuration& cf, const Context& ctx) {
  return evaluate(claim, cf, ctx)[step_index(claim, id)].verdict;
}

/// Apex (1, 0, +-2^-k) over q, r, s on the unit circle of z = 0; weights: q^ at the maximum.
Configuration extreme_sliver(const Context& ctx, int k) {
  mpz_class den = 1;
  den <<= k;
  Configuration cf;
  cf.points = {WPoint{{Exact(1), Exact(0), Exact(mpz_class(1), den)}, Exact(0)},
               WPoint{{Exact(0), Exact(1), Exact(0)}, Exact(0)},
               WPoint{{Exact(-1), Exact(0), Exact(0)}, Exact(0)},
               WPoint{{Exact(0), Exact(-1), Exact(0)}, Exact(0)}};
  cf.points[1].weight = ctx.omega0 * ctx.omega0 * 2;  // N(q)^2 = |q - p|^2 >= 2 (nearest: p or s)
  return cf;
}

}  // namespace

TEST_CASE("Claim 4: the first line of the proof, Z^2 >= min ||x - p_i^||^2, is false", "[claims][claim04][regression]") {
  // `sliverkit claims --all --seed 1 --samples 200`, rho0 = 0.75, omega0 = 0.1, shrunk.
  const Context ctx = make_context(Exact(3, 4), Exact(1, 10));
  Configuration cf;
  cf.points = {wp("-5/4", "-1/2", "7/8", "5/256"), wp("-1/8", "0", "7/4", "0"), wp("1/4", "1", "3/4", "5/256")};
  CHECK(verdict(4, "min_weighted_distance", cf, ctx) == Verdict::violated);
  CHECK(verdict(4, "lower", cf, ctx) == Verdict::held);  // the conclusion survives
  CHECK(verdict(4, "upper", cf, ctx) == Verdict::held);
}

TEST_CASE("Claim 4: sin phi >= 1/(2 rho0) and sin xi >= sin phi are false", "[claims][claim04][regression]") {
  const Context ctx = make_context(Exact(3, 4), Exact(1, 10));
  Configuration a, b;
  a.points = {wp("0", "0", "0", "1/128"), wp("1", "0", "1", "1/256"), wp("0", "0", "1", "0")};
  b.points = {wp("-1", "0", "-1/2", "1/128"), wp("2", "0", "0", "0"), wp("0", "0", "2", "1/16")};
  CHECK(verdict(4, "sin_phi", a, ctx) == Verdict::violated);
  CHECK(verdict(4, "sin_xi", b, ctx) == Verdict::violated);
  for (const auto* cf : {&a, &b}) {
    CHECK(verdict(4, "distance", *cf, ctx) == Verdict::held);
    CHECK(verdict(4, "lower", *cf, ctx) == Verdict::held);
    CHECK(verdict(4, "upper", *cf, ctx) == Verdict::held);
  }
}

TEST_CASE("Claims 12 and 14 as printed fail on one sliver; they hold given Claim 7", "[claims][claim12][claim14][regression]") {
  for (const char* r : {"1", "2"}) {
    const Context ctx = make_context(Exact(r), Exact(9, 20));
    // 2^-k below omega0^2 / rho1: H(P) ~ P^2 / (2D) exceeds c12 L ~ rho1 L.
    const int k = static_cast<int>(std::ceil((ctx.log10_rho1 + 12) * 3.3219280948873623));
    const Configuration cf = extreme_sliver(ctx, k);
    CHECK(verdict(12, "as_printed", cf, ctx) == Verdict::violated);
    CHECK(verdict(12, "claim7", cf, ctx) == Verdict::violated);      // Z > rho1 L: not in Del S^
    CHECK(verdict(12, "given_claim7", cf, ctx) == Verdict::not_applicable);
    CHECK(verdict(12, "own_rho1", cf, ctx) == Verdict::held);
    CHECK(verdict(12, "pythagoras", cf, ctx) == Verdict::held);
    CHECK(verdict(14, "as_printed", cf, ctx) == Verdict::violated);
    CHECK(verdict(14, "own_rho1", cf, ctx) == Verdict::held);
    CHECK(verdict(14, "window_length_own_rho1", cf, ctx) == Verdict::held);
    // A modest sliver (k = 40) satisfies everything.
    const Configuration mild = extreme_sliver(ctx, 40);
    CHECK(verdict(12, "as_printed", mild, ctx) == Verdict::held);
    CHECK(verdict(14, "as_printed", mild, ctx) == Verdict::held);
  }
}

TEST_CASE("Claim 2 is tight: equality at P^2 = Q^2 = omega0^2 |p-q|^2 and at zero weights", "[claims][claim02][tightness]") {
  for (const char* w : {"1/10", "3/10", "9/20"}) {
    const Context ctx = make_context(Exact(1), Exact(w));
    Configuration cf;
    const Exact m = ctx.omega0 * ctx.omega0 * 9;  // |p - q|^2 = 9
    cf.points = {WPoint{{0, 0, 0}, m}, WPoint{{1, 2, 2}, m}};
    const auto out = evaluate(2, cf, ctx);
    CHECK(out[0].verdict == Verdict::held);
    CHECK(out[0].log10_ratio == 0.0);  // c2^2 |p-q|^2 == ||p^-q^||^2 exactly
    cf.points[0].weight = cf.points[1].weight = 0;
    CHECK(evaluate(2, cf, ctx)[1].log10_ratio == 0.0);
  }
}

TEST_CASE("tightness in closed form: Claims 3 and 5 (short seeded runs)", "[claims][claim03][claim05][tightness]") {
  const auto seed = sliverkit::testing::test_seed("claims tightness");
  for (const char* r : {"3/4", "1", "2"}) {
    const Context ctx = make_context(Exact(r), Exact(9, 20));
    const double rho0 = ctx.rho0.get_d(), alpha = std::asin(0.5 / rho0);
    const auto run3 = run_claim(*find_claim_check(3), {ctx}, 1500, seed);
    // Claim 3: min |pqr|/X^2 is cos(alpha)/(2 rho0^3) (angles alpha, alpha, pi - 2 alpha):
    // sup c3 X^2/|pqr| = 1/(2 cos alpha); max |pqr| = 3 sqrt(3)/4 X^2: sup = 3 sqrt(3)/(4 pi).
    const double lower3 = std::pow(10, run3.steps[0].sup_log10_ratio);
    const double upper3 = std::pow(10, run3.steps[1].sup_log10_ratio);
    INFO("rho0 = " << r << ": Claim 3 sups " << lower3 << ", " << upper3);
    CHECK(lower3 <= 1 / (2 * std::cos(alpha)) + 1e-9);
    CHECK(lower3 >= 0.98 / (2 * std::cos(alpha)));
    CHECK(upper3 <= 3 * std::sqrt(3.0) / (4 * M_PI) + 1e-9);
    CHECK(upper3 >= 0.97 * 3 * std::sqrt(3.0) / (4 * M_PI));
    // Claim 5: sup c5 (D/Y)/sigma = 1/(8 rho0^3) (qrs equilateral with side L);
    // sup sigma/(C5 D/Y) <= 3 sqrt(3)/(4 pi).
    const auto run5 = run_claim(*find_claim_check(5), {ctx}, 600, seed);
    const double lower5 = std::pow(10, run5.steps[0].sup_log10_ratio);
    const double upper5 = std::pow(10, run5.steps[1].sup_log10_ratio);
    INFO("Claim 5 sups " << lower5 << ", " << upper5);
    CHECK(lower5 <= 1 / (8 * rho0 * rho0 * rho0) + 1e-9);
    CHECK(lower5 >= 0.95 / (8 * rho0 * rho0 * rho0));
    CHECK(upper5 <= 3 * std::sqrt(3.0) / (4 * M_PI) + 1e-9);
  }
}

TEST_CASE("status words of a short seeded run of every claim", "[claims][status][heavy]") {
  const auto seed = sliverkit::testing::test_seed("claims status");
  std::vector<Context> grid;
  for (const char* r : {"3/4", "1", "2"})
    for (const char* w : {"1/10", "3/10", "9/20"}) grid.push_back(make_context(Exact(r), Exact(w)));
  const std::map<int, std::string> expected{{1, "identity_verified"}, {2, "held_tight"}, {3, "held_loose"},
                                            {4, "held_loose"},        {5, "held_loose"}, {12, "violated"},
                                            {13, "identity_verified"}, {14, "violated"}};
  for (const auto& [n, status] : expected) {
    const ClaimCheck* c = find_claim_check(n);
    REQUIRE(c != nullptr);
    const long samples = (n == 12 || n == 14) ? 250 : 60;
    const ClaimRun run = run_claim(*c, grid, samples, seed, /*shrink=*/false);
    INFO("Claim " << n);
    CHECK(to_string(claim_status(*c, run).status) == status);
    CHECK(run.samples > 0);
    for (size_t s = 0; s < c->steps.size(); ++s) {
      INFO("step " << c->steps[s].id);
      if (c->steps[s].kind == StepKind::identity) CHECK(run.steps[s].violated == 0);
    }
  }
}

TEST_CASE("registry: Claims 1-14 and the Sliver Theorem (15), unique step ids, constants enclose the catalog",
          "[claims][registry]") {
  std::vector<int> numbers;
  for (const auto& c : claim_checks()) numbers.push_back(c.number);
  std::sort(numbers.begin(), numbers.end());
  CHECK(numbers == std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15});
  for (const auto& c : claim_checks()) {
    std::set<std::string> ids;
    for (const auto& s : c.steps) CHECK(ids.insert(s.id).second);
    CHECK(c.evaluate);
    CHECK(c.sample);
  }
  const Context ctx = make_context(Exact(1), Exact(9, 20));
  CHECK(ctx.k.pi_lo < Exact("157079633/50000000"));
  CHECK(ctx.k.pi_hi > Exact("62831853/20000000"));
  CHECK(ctx.k.pi_lo <= ctx.k.pi_hi);
  CHECK(ctx.k.rho1_sq_lo <= ctx.k.rho1_sq_hi);
  CHECK(ctx.log10_rho1 > 800);
  CHECK_THROWS(make_context(Exact(1), Exact(1, 2)));
  CHECK_THROWS(make_context(Exact(6, 10), Exact(1, 10)));
}
