// SPDX-License-Identifier: MIT
// Issue 15, deliverable 3: the tightness search, started from random configurations (points
// uniform in [-1, 1]^3, weight fractions uniform: away from the hard-case samplers' extremal
// kinds), reaches the closed form of sup LHS/RHS of each bound of Claims 3-5
// (src/claims/closed_forms.hpp) to a relative 1e-4, at two (rho0, omega0) grid points; and
// never exceeds one (which would make the closed form false).  This includes Claim 5's bounds
// attained only on the Ratio Property's boundary (upper, face_ratio, claim3_lower, Y_vs_L:
// X/L = rho0, face qrs a great triangle), which the search reaches through its constraint
// handling (runner.cpp: Arnold and Hansen's constrained (1+1)-CMA-ES).
#include "claims/claim_check.hpp"
#include "claims/closed_forms.hpp"
#include "claims/runner.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace sliverkit::claims;

namespace {

constexpr double kTolerance = 1e-4;  // relative
constexpr int kRestarts = 4;          // independent searches at most per bound

/// |search/closed - 1| <= 1e-4: the comparison of the test, also applied to a perturbed closed
/// form below to show it can fail.
bool reaches(double search, double closed) { return std::fabs(search / closed - 1) <= kTolerance; }

struct Point {
  const char *rho0, *omega0;
};
constexpr Point kPoints[] = {{"3/4", "1/10"}, {"2", "9/20"}};

}  // namespace

TEST_CASE("random-start search reaches the closed forms of Claims 3-5 to 1e-4", "[claims][closed_forms][search][heavy]") {
  const auto seed = sliverkit::testing::test_seed("claims closed forms");
  int compared = 0;
  for (const Point& g : kPoints) {
    const Context ctx = make_context(Exact(g.rho0), Exact(g.omega0));
    for (int n : {3, 4, 5}) {
      const ClaimCheck* c = find_claim_check(n);
      REQUIRE(c != nullptr);
      for (size_t s = 0; s < c->steps.size(); ++s) {
        const auto form = closed_form(n, c->steps[s].id, ctx.rho0, ctx.omega0);
        if (!form) continue;
        // Up to kRestarts independent searches (seeds seed, seed + 1, ...), the best kept: a
        // multi-start search. One run misses 1e-4 on about 1 in 10 (seed, bound) pairs of the
        // four bounds of Claim 5 attained on the hypothesis's boundary (upper, face_ratio,
        // claim3_lower, Y_vs_L), where a random start can settle in another local maximum.
        SearchResult r = search_bound(*c, ctx, static_cast<int>(s), seed, 12000, SearchStarts::random);
        int runs = 1;
        for (; runs < kRestarts && !reaches(std::pow(10.0, r.best_log10_ratio), form->value); ++runs) {
          SearchResult again = search_bound(*c, ctx, static_cast<int>(s), seed + static_cast<std::uint64_t>(runs), 12000,
                                            SearchStarts::random);
          if (again.best && (!r.best || again.best_log10_ratio > r.best_log10_ratio)) r = std::move(again);
        }
        const double v = std::pow(10.0, r.best_log10_ratio);
        INFO("independent runs: " << runs << " (seeds " << seed << " ..)");
        INFO("Claim " << n << " " << c->steps[s].id << " at rho0 = " << g.rho0 << ", omega0 = " << g.omega0
                      << ": search " << v << " (" << r.evaluations << " evaluations), closed form " << form->value
                      << " = " << form->formula);
        REQUIRE(r.best.has_value());
        CHECK(r.verdict == Verdict::held);
        CHECK(v <= form->value * (1 + kTolerance));  // nothing beyond the closed form
        CHECK(reaches(v, form->value));
        // The same comparison rejects the closed form perturbed by 1e-3 (the test can fail).
        CHECK_FALSE(reaches(v, form->value * (1 + 1e-3)));
        CHECK_FALSE(reaches(v, form->value * (1 - 1e-3)));
        ++compared;
      }
    }
  }
  CHECK(compared == 2 * 17);
}

TEST_CASE("closed forms: values at known points, and none where none is known", "[claims][closed_forms]") {
  const Exact one(1), w(3, 10);
  CHECK(closed_form(3, "lower", one, w)->value == Approx(1 / std::sqrt(3.0)).epsilon(1e-12));
  CHECK(closed_form(4, "distance", Exact(3, 4), w)->value == Approx(2.0 / 3).epsilon(1e-12));
  CHECK(closed_form(5, "lower", Exact(2), w)->value == Approx(1.0 / 64).epsilon(1e-12));
  CHECK(closed_form(5, "upper", one, w)->value == Approx(3 * std::sqrt(3.0) / (4 * M_PI)).epsilon(1e-12));
  CHECK_FALSE(closed_form(5, "upper", Exact(7, 10), w).has_value());  // rho0 < 1/sqrt(2)
  CHECK_FALSE(closed_form(4, "sin_phi", one, w).has_value());        // a false step
  CHECK_FALSE(closed_form(12, "as_printed", one, w).has_value());
  CHECK(closed_form_text(std::nullopt) == "closed form: none known");
}
