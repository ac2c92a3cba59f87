// SPDX-License-Identifier: MIT
// The verdict vocabulary (issue 15, src/claims/status.hpp): every status is reachable through
// the real runner (run_claim, claim_status) on small seeded checks of a toy statement, and the
// status words mean what status.hpp says (the threshold is stated, not_exercised carries no
// ratio, vacuous names its baseline, bound_only says which way).  Claims 9 and 15 on real
// triangulations: tests/claims_triangulation/.
#include "claims/claim_check.hpp"
#include "claims/runner.hpp"
#include "claims/status.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace sliverkit::claims;

namespace {

/// Toy statement "x <= K" with K known only in the enclosure [k_lo, k_hi] (as the paper's
/// constants are), x = k/1000 with k uniform in [lo, hi] (one point (x, 0, 0)); samples with x
/// below `hypothesis_from` do not meet the hypothesis (not applicable).
struct Toy {
  int lo = 0, hi = 500;
  Exact k_lo = 1, k_hi = 1;
  Exact hypothesis_from = 0;
  StepKind kind = StepKind::inequality;
};

Configuration toy_sample(Rng& rng, int lo, int hi) {
  Configuration cf;
  cf.points = {WPoint{{Exact(rng.uniform_int(lo, hi), 1000), Exact(0), Exact(0)}, Exact(0)}};
  cf.points[0].point.x.canonicalize();
  return cf;
}

ClaimCheck toy_check(const Toy& t) {
  ClaimCheck c;
  c.number = 100;
  c.title = "toy: x <= K";
  c.statement = "x <= K";
  c.steps = {{"bound", "x <= K", t.kind, StepRole::conclusion}};
  c.sample = [t](Rng& rng, const Context&) { return toy_sample(rng, t.lo, t.hi); };
  c.check_hypotheses = [](const Configuration&, const Context&) { return std::string(); };
  c.evaluate = [t](const Configuration& cf, const Context&, std::vector<StepOutcome>& out) {
    const Exact& x = cf.points[0].point.x;
    if (x < t.hypothesis_from) return;  // not applicable
    if (t.kind == StepKind::identity) {
      out[0] = identity_outcome(x == x);
      return;
    }
    out[0] = {le_enclosed(x, t.k_lo, t.k_hi, Exact(1)), log10_ratio(x, t.k_lo)};
  };
  return c;
}

ClaimRun run(const ClaimCheck& c, std::uint64_t seed, long samples = 400) {
  return run_claim(c, {make_context(Exact(1), Exact(9, 20))}, samples, seed, /*shrink=*/false);
}

Status status_of(const ClaimCheck& c, std::uint64_t seed) { return claim_status(c, run(c, seed)).status; }

}  // namespace

TEST_CASE("every status is reachable through the runner", "[claims][status]") {
  const auto seed = sliverkit::testing::test_seed("claims statuses reachable");
  SECTION("violated: x up to 2 > K = 1, with the counterexample kept") {
    const ClaimCheck c = toy_check({1001, 2000});
    const ClaimRun r = run(c, seed);
    CHECK(claim_status(c, r).status == Status::violated);
    CHECK(r.steps[0].counterexample.has_value());
  }
  SECTION("held_tight: sup x / K >= 0.999, and the output states the threshold") {
    const ClaimCheck c = toy_check({999, 1000});
    const ClaimStatus s = claim_status(c, run(c, seed));
    CHECK(s.status == Status::held_tight);
    CHECK_THAT(s.text(), Catch::Contains(">= 0.999"));
  }
  SECTION("held_loose: sup x / K <= 1/2") {
    const ClaimCheck c = toy_check({0, 500});
    const ClaimStatus s = claim_status(c, run(c, seed));
    CHECK(s.status == Status::held_loose);
    CHECK_THAT(s.text(), Catch::Contains("< 0.999"));
  }
  SECTION("identity_verified: LHS = RHS on every sample") {
    Toy t;
    t.kind = StepKind::identity;
    CHECK(status_of(toy_check(t), seed) == Status::identity_verified);
  }
  SECTION("undecided: x inside the enclosure [1, 2] of K") {
    Toy t{1001, 1500};
    t.k_hi = 2;
    CHECK(status_of(toy_check(t), seed) == Status::undecided);
  }
  SECTION("not_exercised: no sample meets the hypothesis x >= 3; no ratio anywhere") {
    Toy t{0, 1000};
    t.hypothesis_from = 3;
    const ClaimCheck c = toy_check(t);
    const ClaimRun r = run(c, seed);
    const ClaimStatus s = claim_status(c, r);
    CHECK(s.status == Status::not_exercised);
    CHECK(r.steps[0].evaluated() == 0);
    CHECK(r.steps[0].not_applicable == 400);
    CHECK_THAT(s.text(), !Catch::Contains("LHS/RHS"));
  }
  SECTION("bound_only: held on an under-approximation, or violated on an over-approximation; says which way") {
    // Only a violation of a lower bound, or an upper bound that holds, would speak for the claim.
    const auto bound_only = [&](const Toy& t, const Approximation& a, const std::string& prefix, bool held) {
      ClaimCheck c = toy_check(t);
      c.approximation = a;
      const ClaimStatus s = claim_status(c, run(c, seed));
      INFO(s.text());
      CHECK(s.status == Status::bound_only);
      CHECK_THAT(s.text(), Catch::StartsWith(prefix));
      CHECK(s.held == held);
    };
    bound_only({0, 500}, {Approximation::Side::lower_bound, "G ⊂ K"}, "bound_only (lower bound: G ⊂ K", true);
    bound_only({1001, 2000}, {Approximation::Side::upper_bound, "a superset"}, "bound_only (upper bound: a superset",
               false);
  }
  SECTION("vacuous: a baseline without the mechanism meets the conclusion too; named with its extreme") {
    ClaimCheck c = toy_check({0, 500});
    c.baseline = Baseline{"the toy baseline", [](Rng& rng, const Context&) { return toy_sample(rng, 900, 900); }, "x",
                          [](const Configuration& cf) { return cf.points[0].point.x.get_d(); }, false};
    const ClaimRun r = run(c, seed);
    const ClaimStatus s = claim_status(c, r);
    CHECK(s.status == Status::vacuous);
    CHECK_THAT(s.text(), Catch::Contains("also met by the toy baseline"));
    CHECK_THAT(s.text(), Catch::Contains("max x 0.9 (the check's own samples: max x 0."));
    CHECK(r.baseline_samples == 400);
    CHECK(r.baseline_conclusions.held == 400);
    // The claim's own samples do not depend on the baseline (its own seed stream).
    const ClaimRun plain = run(toy_check({0, 500}), seed);
    CHECK(plain.steps[0].sup_log10_ratio == r.steps[0].sup_log10_ratio);
  }
  SECTION("a baseline that fails the conclusion leaves the status: the check discriminates") {
    ClaimCheck c = toy_check({0, 500});
    c.baseline = Baseline{"a failing baseline", [](Rng& rng, const Context&) { return toy_sample(rng, 1500, 2000); },
                          "x", [](const Configuration& cf) { return cf.points[0].point.x.get_d(); }, false};
    const ClaimStatus s = claim_status(c, run(c, seed));
    CHECK(s.status == Status::held_loose);
    CHECK_THAT(s.detail, Catch::Contains("discriminates: a failing baseline fails it on 400 of 400"));
  }
}

TEST_CASE("status combination and tallies of maxima", "[claims][status]") {
  const auto held = [](double l) {
    Tally t;
    t.held = 5;
    t.sup_log10_ratio = l;
    return t;
  };
  const ClaimStatus tight = decide_status(held(0), false), loose = decide_status(held(-1), false);
  Tally none;
  none.not_applicable = 7;
  const ClaimStatus unexercised = decide_status(none, false);
  CHECK(unexercised.status == Status::not_exercised);
  CHECK(!unexercised.held);
  // One conclusion not exercised: the claim is not exercised as a whole (no tight or loose verdict).
  CHECK(combine_statuses({loose, unexercised}, {"a", "b"}).status == Status::not_exercised);
  CHECK(combine_statuses({loose, unexercised}, {"a", "b"}).detail.rfind("b: ", 0) == 0);
  CHECK(combine_statuses({loose, tight}, {"a", "b"}).status == Status::held_tight);
  CHECK(combine_statuses({loose, loose}, {"a", "b"}).status == Status::held_loose);
  CHECK(combine_statuses({}, {}).status == Status::not_exercised);
  // A baseline is applied only to a check that held.
  Tally b = held(-2);
  CHECK(apply_baseline(loose, "B", b, "").status == Status::vacuous);
  CHECK(apply_baseline(unexercised, "B", b, "").status == Status::not_exercised);
  CHECK(apply_baseline(loose, "B", Tally{}, "").status == Status::held_loose);  // baseline not evaluated
  // Maxima against a bound (EMPIRICAL.md): far below, far above, too close to tell, nothing measured.
  CHECK(decide_status(tally_of_maximum(10, -830), false).status == Status::held_loose);
  CHECK(decide_status(tally_of_maximum(10, 0.5), false).status == Status::violated);
  CHECK(decide_status(tally_of_maximum(10, 1e-12), false).status == Status::undecided);
  CHECK(decide_status(tally_of_maximum(0, -830), false).status == Status::not_exercised);
  CHECK(decide_status(tally_of_maximum(10, -std::numeric_limits<double>::infinity()), false).status ==
        Status::held_loose);
  CHECK(to_string(Status::held_tight) == "held_tight");
  CHECK(to_string(Status::bound_only) == "bound_only");
}

TEST_CASE("held_loose names the conclusion closest to tight", "[claims][status]") {
  Tally a, b;
  a.held = b.held = 3;
  a.sup_log10_ratio = -0.5;
  b.sup_log10_ratio = -0.1;
  const ClaimStatus s = combine_statuses({decide_status(a, false), decide_status(b, false)}, {"lower", "upper"});
  CHECK(s.status == Status::held_loose);
  CHECK_THAT(s.detail, Catch::StartsWith("upper: sup LHS/RHS 0.7943282 < 0.999"));
}
