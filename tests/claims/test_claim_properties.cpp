// SPDX-License-Identifier: MIT
// Property-based checks (RapidCheck, shrinking on) of Claims 1-5, 12-14: on configurations
// that satisfy each claim's hypotheses, every conclusion and every proof step that the
// paper's argument needs holds exactly, and every identity is exact.  The steps the kit
// found false (Claim 4's first line, its angle steps and ERRATA E3's bound as first argued; Claim 12/14 as printed on a single
// tetrahedron) are excluded here and pinned by test_claim_regressions.cpp instead.
#include "claim_generators.hpp"
#include "claims/claim_check.hpp"

#include <rapidcheck/catch.h>

#include <catch2/catch.hpp>

#include <map>
#include <set>

using namespace sliverkit::claims;
using sliverkit::testing::gen_configuration;

namespace {

/// Asserts every step of `number` except `known_false` on one configuration.
void assert_steps(int number, const Configuration& cf, const Context& ctx, const std::set<std::string>& known_false) {
  const ClaimCheck* c = find_claim_check(number);
  RC_ASSERT(c != nullptr);
  RC_PRE(c->check_hypotheses(cf, ctx).empty());
  std::vector<StepOutcome> out(c->steps.size());
  c->evaluate(cf, ctx, out);
  for (size_t s = 0; s < out.size(); ++s) {
    if (known_false.count(c->steps[s].id)) continue;
    if (out[s].verdict == Verdict::not_applicable) continue;
    if (out[s].verdict != Verdict::held) RC_FAIL("Claim " + std::to_string(number) + " step " + c->steps[s].id + ": " + to_string(out[s].verdict));
  }
}

const Context& ctx_at(const char* rho0, const char* omega0) {
  static std::map<std::string, Context> cache;
  const std::string key = std::string(rho0) + "/" + omega0;
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, make_context(Exact(rho0), Exact(omega0))).first;
  return it->second;
}

const char* kRho[] = {"3/4", "1", "2"};
const char* kOmega[] = {"1/10", "9/20"};

}  // namespace

TEST_CASE("Claim 1: cross-sections of orthogonal spheres are orthogonal", "[claims][claim01][rapidcheck]") {
  const Context& ctx = ctx_at("1", "9/20");
  Rng seed_rng(7);
  rc::prop("sampler configurations", [&] {
    Rng rng(*rc::gen::arbitrary<std::uint32_t>());
    assert_steps(1, find_claim_check(1)->sample(rng, ctx), ctx, {});
  });
}

TEST_CASE("Claim 2: c2 |p-q| <= ||p^-q^|| <= |p-q|", "[claims][claim02][rapidcheck]") {
  for (const char* w : kOmega) {
    const Context& ctx = ctx_at("1", w);
    rc::prop(std::string("omega0 = ") + w, [&] { assert_steps(2, *gen_configuration(2, ctx.omega0, true), ctx, {}); });
  }
}

TEST_CASE("Claim 3: c3 X^2 <= |pqr| <= pi X^2", "[claims][claim03][rapidcheck]") {
  for (const char* r : kRho) {
    const Context& ctx = ctx_at(r, "9/20");
    rc::prop(std::string("rho0 = ") + r, [&] { assert_steps(3, *gen_configuration(3, ctx.omega0, false), ctx, {}); });
  }
}

TEST_CASE("Claim 4: c4 X <= Z <= C4 X and the proof steps that hold", "[claims][claim04][rapidcheck]") {
  for (const char* r : kRho)
    for (const char* w : kOmega) {
      const Context& ctx = ctx_at(r, w);
      rc::prop(std::string("rho0 = ") + r + ", omega0 = " + w, [&] {
        assert_steps(4, *gen_configuration(3, ctx.omega0, true), ctx,
                     {"min_weighted_distance", "sin_phi", "sin_xi", "E3_parallelogram_as_stated"});
      });
    }
}

TEST_CASE("Claim 5: c5 D/Y <= sigma <= C5 D/Y", "[claims][claim05][rapidcheck]") {
  for (const char* r : {"1", "2"}) {
    const Context& ctx = ctx_at(r, "9/20");
    rc::prop(std::string("rho0 = ") + r, [&] { assert_steps(5, *gen_configuration(4, ctx.omega0, false), ctx, {}); });
  }
}

TEST_CASE("Claim 12: |H(P)| <= c12 L given Claim 7; the proof with rho1 := Z/L", "[claims][claim12][rapidcheck]") {
  for (const char* r : {"1", "2"})
    for (const char* w : kOmega) {
      const Context& ctx = ctx_at(r, w);
      rc::prop(std::string("rho0 = ") + r + ", omega0 = " + w, [&] {
        assert_steps(12, *gen_configuration(4, ctx.omega0, true), ctx, {"as_printed", "claim7"});
      });
    }
}

TEST_CASE("Claim 13: H(P) D = H(0) D - P^2/2 and the identities of its proof", "[claims][claim13][rapidcheck]") {
  const Context& ctx = ctx_at("1", "9/20");
  rc::prop("arbitrary weights", [&] {
    Configuration cf = *gen_configuration(4, ctx.omega0, false);
    for (auto& w : cf.points) w.weight = *sliverkit::testing::gen_rational(32, 8);
    assert_steps(13, cf, ctx, {});
  });
}

TEST_CASE("Claim 14: |W_qrs| <= (8 c12'/c5) sigma Y^2 with rho1 := max Z/L", "[claims][claim14][rapidcheck]") {
  for (const char* r : {"1", "2"}) {
    const Context& ctx = ctx_at(r, "9/20");
    rc::prop(std::string("rho0 = ") + r, [&] {
      assert_steps(14, *gen_configuration(4, ctx.omega0, true), ctx,
                   {"as_printed", "claim12_window", "window_length"});
    });
  }
}

TEST_CASE("Claims 2-5, 12, 14 on the kit's hard-case sampler (ratio at the bound, extreme slivers)",
          "[claims][rapidcheck][sampler]") {
  // The seed of the sampler is the generated value: a failure prints it, and
  // `sliverkit claims` reproduces the same configurations from the same seeds.
  const std::map<int, std::set<std::string>> known_false{
      {4, {"min_weighted_distance", "sin_phi", "sin_xi", "E3_parallelogram_as_stated"}},
      {12, {"as_printed", "claim7"}},
      {14, {"as_printed", "claim12_window", "window_length"}}};
  for (int n : {2, 3, 4, 5, 12, 14})
    for (const char* r : kRho) {
      const Context& ctx = ctx_at(r, "9/20");
      const auto it = known_false.find(n);
      const std::set<std::string> skip = it == known_false.end() ? std::set<std::string>{} : it->second;
      rc::prop("Claim " + std::to_string(n) + ", rho0 = " + r, [&] {
        Rng rng(*rc::gen::arbitrary<std::uint32_t>());
        assert_steps(n, find_claim_check(n)->sample(rng, ctx), ctx, skip);
      });
    }
}
