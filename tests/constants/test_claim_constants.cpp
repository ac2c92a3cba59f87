// SPDX-License-Identifier: MIT
// The Claim constants (src/constants/claim_constants.hpp): containment of an independent
// double evaluation, enclosure widths, log route = direct route, monotonicity in rho0 and
// omega0, the Sliver Theorem's final inequality chain, cancellation, parameters.
#include "constants/claim_constants.hpp"
#include "constants/parameters.hpp"
#include "constants/double_reference.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

#include <random>
#include <set>

namespace sc = sliverkit::constants;
using sc::Interval;

namespace {

mpq_class dec(const char* s) { return sc::parse_decimal(s, "test"); }

// x in [lo - tol |x|, hi + tol |x|]: the enclosure is 10^-20 wide, the double is not.
bool contains_with_tolerance(const Interval& enc, double x, double rel_tol) {
  const double slack = rel_tol * std::max(std::fabs(x), 1e-300);
  return mpfr_cmp_d(enc.lo(), x + slack) <= 0 && mpfr_cmp_d(enc.hi(), x - slack) >= 0;
}

// log10 of an enclosure computed the direct way.
Interval lg(const Interval& x) { return sc::log10(x); }

const std::vector<const char*> kRho = {"0.6124", "0.65", "0.75", "1", "1.5", "2", "3", "5"};
const std::vector<const char*> kOmega = {"0.001", "0.05", "0.25", "0.45", "0.49", "0.4999"};

}  // namespace

TEST_CASE("every enclosure contains the independent double evaluation", "[constants]") {
  auto check_pair = [](const mpq_class& r, const mpq_class& w) {
    const sc::ClaimConstants c = sc::evaluate_claim_constants(r, w, 20);
    const auto ref = sliverkit::testing::double_reference(r.get_d(), w.get_d());
    for (const auto& [name, enc] : c.values) {
      INFO("rho0 = " << r << ", omega0 = " << w << ", " << name << ": double " << ref.at(name)
                     << ", enclosure [" << sc::to_decimal(enc.lo(), 20, MPFR_RNDD) << ", "
                     << sc::to_decimal(enc.hi(), 20, MPFR_RNDU) << "]");
      REQUIRE(ref.count(name) == 1);
      CHECK(contains_with_tolerance(enc, ref.at(name), 1e-9));
    }
  };
  for (const char* r : kRho)
    for (const char* w : kOmega) check_pair(dec(r), dec(w));
  std::mt19937_64 rng(sliverkit::testing::test_seed("constants vs double reference"));
  std::uniform_int_distribution<long> rr(6124, 40000), ww(1, 4999);
  for (int it = 0; it < 40; ++it) {
    mpq_class r(rr(rng), 10000), w(ww(rng), 10000);
    r.canonicalize();
    w.canonicalize();
    check_pair(r, w);
  }
}

TEST_CASE("double reference agrees with the naive double formulas where rho1 fits a double",
          "[constants]") {
  // At rho0 = 0.62 c_T ~ 10^128 and rho1^2 are doubles; the printed formulas can run in double
  // (except the cancelling ones), which checks the reference's asymptotic forms.
  const double r = 0.62, w = 0.3;
  const auto ref = sliverkit::testing::double_reference(r, w);
  const double tau = std::asin(1 / (2 * r)) / 2;
  const double M = std::max(2 * r / std::sin(tau), 4 * r * r);
  const double cT = 64 * r * r * std::pow(M, 2 / (1 - std::cos(tau / 4)));
  REQUIRE(std::isfinite(cT));
  const double rho1 = (1 + w) * cT;
  CHECK(std::log10(rho1) == Approx(ref.at("log10_rho1")).epsilon(1e-12));
  const double c12 = std::sqrt(rho1 * rho1 + w * w - 0.25);
  CHECK(std::log10(c12) == Approx(ref.at("log10_c12")).epsilon(1e-12));
  // The printed eta0 numerator cancels to exactly 0 in double ...
  CHECK(rho1 - c12 == 0.0);
  // ... the rewritten one does not.
  const double eta0 = 0.5 * std::atan((0.25 - w * w) / (rho1 + c12) / std::sqrt(w * w + 0.25));
  CHECK(std::log10(eta0) == Approx(ref.at("log10_eta0")).epsilon(1e-12));
}

TEST_CASE("relative enclosure width below 10^-(digits-3), also as printed", "[constants]") {
  for (int digits : {6, 20, 50, 120}) {
    for (const char* r : {"0.6124", "1", "3"}) {
      for (const char* w : {"0.001", "0.45", "0.4999"}) {
        const sc::ClaimConstants c = sc::evaluate_claim_constants(dec(r), dec(w), digits);
        const double bound = std::pow(10.0, -(digits - 3));
        auto check_one = [&](const std::string& name, const Interval& v) {
          INFO("digits " << digits << ", rho0 " << r << ", omega0 " << w << ", " << name);
          CHECK(v.relative_width() < bound);
          // The printed decimal bounds (rounded outward to `digits` digits) too.
          Interval printed(c.prec);
          const std::string lo = sc::to_decimal(v.lo(), digits, MPFR_RNDD);
          const std::string hi = sc::to_decimal(v.hi(), digits, MPFR_RNDU);
          mpfr_set_str(printed.lo_mut(), lo.c_str(), 10, MPFR_RNDD);
          mpfr_set_str(printed.hi_mut(), hi.c_str(), 10, MPFR_RNDU);
          CHECK(mpfr_lessequal_p(printed.lo(), v.lo()));
          CHECK(mpfr_greaterequal_p(printed.hi(), v.hi()));
          CHECK(printed.relative_width() < bound);
        };
        for (const auto& [name, v] : c.values) check_one(name, v);
        for (const auto& [name, v] : c.extras) check_one(name, v);
      }
    }
  }
}

TEST_CASE("log route equals the direct route for c_T, rho1, c12, eta0, m", "[constants]") {
  for (const char* r : {"0.6124", "0.8", "1", "2", "3"}) {
    for (const char* w : {"0.01", "0.3", "0.49"}) {
      const sc::ClaimConstants c = sc::evaluate_claim_constants(dec(r), dec(w), 30);
      const sc::DirectRoute d = sc::direct_route(dec(r), dec(w), c.prec + 64);
      INFO("rho0 " << r << ", omega0 " << w);
      CHECK(lg(d.cT).overlaps(c.get("log10_cT")));
      CHECK(lg(d.rho1).overlaps(c.get("log10_rho1")));
      CHECK(lg(d.c12).overlaps(c.get("log10_c12")));
      CHECK(lg(d.eta0).overlaps(c.get("log10_eta0")));
      CHECK(lg(d.m).overlaps(c.get("log10_m")));
      // And both are tight, so the overlap means agreement to ~30 digits.
      CHECK(lg(d.eta0).relative_width() < 1e-25);
      CHECK(lg(d.m).relative_width() < 1e-25);
    }
  }
}

TEST_CASE("late stage (nu0, delta0, sigma0): log route equals direct route on small inputs",
          "[constants]") {
  // With the paper's inputs nu0 = 10^(10^1670) overflows every format, so the two routes
  // are compared on synthetic small (m, rho1) where nu0, delta0, sigma0 are ordinary.
  const mpfr_prec_t p = 200;
  for (const char* ms : {"1.5", "3.7", "12", "60"}) {
    for (const char* rs : {"1.1", "2", "35"}) {
      for (const char* ws : {"0.05", "0.3", "0.45"}) {
        const mpq_class wq = dec(ws);
        const Interval m = Interval::from_rational(dec(ms), p);
        const Interval rho1 = Interval::from_rational(dec(rs), p);
        const Interval c12 = sc::sqrt(sc::sqr(rho1) + Interval::from_rational(wq * wq - mpq_class(1, 4), p));
        const Interval c5 = Interval::from_rational(mpq_class(1, 96), p);
        const sc::LateStage direct = sc::late_stage_direct(m, rho1, c12, c5, wq, p);
        const sc::LateStage logr = sc::late_stage_log_route(lg(m), lg(rho1), lg(c12), c5, wq, p);
        INFO("m " << ms << ", rho1 " << rs << ", omega0 " << ws);
        REQUIRE(logr.has_plain_logs);
        CHECK(direct.log10_nu0.overlaps(logr.log10_nu0));
        CHECK(direct.log10_delta0.overlaps(logr.log10_delta0));
        CHECK(direct.neg_log10_sigma0.overlaps(logr.neg_log10_sigma0));
        CHECK(direct.log10_log10_nu0.overlaps(logr.log10_log10_nu0));
        CHECK(direct.log10_log10_delta0.overlaps(logr.log10_log10_delta0));
        CHECK(direct.log10_neg_log10_sigma0.overlaps(logr.log10_neg_log10_sigma0));
        CHECK(logr.log10_neg_log10_sigma0.relative_width() < 1e-50);
        CHECK(direct.log10_neg_log10_sigma0.relative_width() < 1e-50);
      }
    }
  }
}

TEST_CASE("monotonicity in rho0 and omega0 where the formulas imply it", "[constants]") {
  // Increasing in rho0 (omega0 fixed): C4, C5, c_exp, M, c_T, rho1, C8, m, nu0, delta0,
  // c12, c14, -log10 sigma0.  Decreasing in rho0: c3, c5, tau, c8, eta0.
  // Increasing in omega0 (rho0 fixed): C4, rho1, C8, C9, m, nu0, delta0, c12, c14,
  // -log10 sigma0 (nu0 dominates).  Decreasing in omega0: c2, c4, c8, eta0, c9.
  // Independent of omega0: c3, c5, tau, M, c_exp, c_T.  Of rho0: c2, c4, c9, C9.
  const std::vector<std::string> up_rho = {"C4", "C5", "c_exp", "M", "log10_cT", "log10_rho1",
                                           "log10_C8", "log10_m", "log10_log10_nu0",
                                           "log10_log10_delta0", "log10_c12", "log10_c14",
                                           "log10_neg_log10_sigma0"};
  const std::vector<std::string> down_rho = {"c3", "c5", "tau", "log10_c8", "log10_eta0"};
  const std::vector<std::string> up_w = {"C4", "log10_rho1", "log10_C8", "C9", "log10_m",
                                         "log10_log10_nu0", "log10_log10_delta0", "log10_c12",
                                         "log10_c14", "log10_neg_log10_sigma0"};
  const std::vector<std::string> down_w = {"c2", "c4", "log10_c8", "log10_eta0", "c9"};
  const std::vector<const char*> rhos = {"0.6124", "0.62", "0.7", "1", "1.0001", "1.5", "2", "3", "4"};
  const std::vector<const char*> omegas = {"0.001", "0.05", "0.1", "0.25", "0.4", "0.45", "0.4999"};
  for (const char* w : {"0.05", "0.45"}) {
    for (std::size_t i = 0; i + 1 < rhos.size(); ++i) {
      const auto a = sc::evaluate_claim_constants(dec(rhos[i]), dec(w), 25);
      const auto b = sc::evaluate_claim_constants(dec(rhos[i + 1]), dec(w), 25);
      for (const auto& n : up_rho) {
        INFO(n << " must increase from rho0 = " << rhos[i] << " to " << rhos[i + 1]);
        CHECK(a.get(n).certainly_less(b.get(n)));
      }
      for (const auto& n : down_rho) {
        INFO(n << " must decrease from rho0 = " << rhos[i] << " to " << rhos[i + 1]);
        CHECK(b.get(n).certainly_less(a.get(n)));
      }
      for (const char* n : {"c2", "c4", "c9", "C9"}) CHECK(a.get(n).overlaps(b.get(n)));
    }
  }
  for (const char* r : {"0.7", "1", "3"}) {
    for (std::size_t i = 0; i + 1 < omegas.size(); ++i) {
      const auto a = sc::evaluate_claim_constants(dec(r), dec(omegas[i]), 25);
      const auto b = sc::evaluate_claim_constants(dec(r), dec(omegas[i + 1]), 25);
      for (const auto& n : up_w) {
        INFO(n << " must increase from omega0 = " << omegas[i] << " to " << omegas[i + 1]);
        CHECK(a.get(n).certainly_less(b.get(n)));
      }
      for (const auto& n : down_w) {
        INFO(n << " must decrease from omega0 = " << omegas[i] << " to " << omegas[i + 1]);
        CHECK(b.get(n).certainly_less(a.get(n)));
      }
      for (const char* n : {"c3", "c5", "tau", "M", "c_exp", "log10_cT"}) CHECK(a.get(n).overlaps(b.get(n)));
    }
  }
}

TEST_CASE("Sliver Theorem: (8 c12/c5) sigma0 Y_max^2 delta0^3 <= omega0^2 for the enclosures",
          "[constants][sliver-theorem]") {
  // The last chain of the proof, rebuilt from the *reported* enclosures of c12, c5, rho1,
  // nu0 and delta0 (not from the sigma0 code path), with
  //   Y_max = rho1 nu0 / sqrt(1 - 4 omega0^2)   (Claims 4, 7, 10).
  // sigma0 is defined so that the chain is an equality; so we check both sides of it:
  //   with sigma0 / 10 (any smaller sigma0 is as good) the chain is certified to hold,
  //   with 10 sigma0 it is certified to fail.
  // In log form the terms are ~10^1672, so the enclosures must be absolutely tight to
  // well below 1: digits = log10(-log10 sigma0) + 25.
  struct Case {
    const char* rho0;
    const char* omega0;
  };
  for (const Case& cs : {Case{"0.6124", "0.2"}, Case{"0.7", "0.05"}, Case{"1", "0.45"},
                         Case{"1", "0.01"}}) {
    const mpq_class r = dec(cs.rho0), w = dec(cs.omega0);
    const auto coarse = sc::evaluate_claim_constants(r, w, 20);
    const int digits = static_cast<int>(coarse.get("log10_neg_log10_sigma0").mid_double()) + 25;
    const auto c = sc::evaluate_claim_constants(r, w, digits);
    const mpfr_prec_t p = c.prec;
    INFO("rho0 " << cs.rho0 << ", omega0 " << cs.omega0 << ", digits " << digits);
    REQUIRE(c.extras.size() == 3);
    const Interval lg8 = sc::log10(Interval::from_long(8, p));
    const Interval log10_c5 = sc::log10(c.get("c5"));
    const Interval log10_ymax = c.get("log10_rho1") + c.get("log10_nu0") -
                                sc::log10(Interval::from_rational(1 - 4 * w * w, p)) / 2;
    const Interval rhs = 2 * sc::log10(Interval::from_rational(w, p));
    auto lhs_with = [&](const Interval& log10_sigma) {
      return lg8 + c.get("log10_c12") - log10_c5 + log10_sigma + 2 * log10_ymax +
             3 * c.get("log10_delta0");
    };
    const Interval log10_sigma0 = -c.get("neg_log10_sigma0");
    const Interval one = Interval::from_long(1, p);
    const Interval lhs_small = lhs_with(log10_sigma0 - one);
    const Interval lhs_large = lhs_with(log10_sigma0 + one);
    CHECK(lhs_small.certainly_less(rhs));
    CHECK(rhs.certainly_less(lhs_large));
    // The enclosure of the equality itself is tight: |lhs - rhs| < 10^-10 in log10.
    const Interval gap = lhs_with(log10_sigma0) - rhs;
    CHECK(mpfr_cmp_d(gap.hi(), 1e-10) < 0);
    CHECK(mpfr_cmp_d(gap.lo(), -1e-10) > 0);
  }
}

TEST_CASE("cancellation: printed eta0 and m lose every digit, the rewritten forms none",
          "[constants][cancellation]") {
  const mpq_class r = dec("1"), w = dec("0.45");
  const auto c = sc::evaluate_claim_constants(r, w, 30);
  const sc::DirectRoute d = sc::direct_route(r, w, c.prec);
  // rho1 ~ 10^831: at ~160 bits rho1 - sqrt(rho1^2 + w^2 - 1/4) has no correct digit.
  const Interval printed = sc::eta0_printed_form(d.rho1, w);
  CHECK(printed.contains_zero());
  CHECK_THROWS_AS(sc::m_printed_form(d.eta0), std::domain_error);  // 1 - cos(eta0/4) ∋ 0
  CHECK(d.eta0.relative_width() < 1e-27);
  CHECK(d.m.relative_width() < 1e-27);
  // With enough bits (> 2 log2 rho1 ~ 5530 plus the 30 digits) the printed form works and
  // agrees: the rewriting is an identity, not an approximation.
  const mpfr_prec_t big = 5530 + 2 * 1670 * 4 + 200;  // m's cos(eta0/4) needs ~2 log2(1/eta0) more
  const sc::DirectRoute dh = sc::direct_route(r, w, big);
  const Interval printed_hi = sc::eta0_printed_form(dh.rho1, w);
  CHECK_FALSE(printed_hi.contains_zero());
  CHECK(printed_hi.overlaps(d.eta0));
  const Interval m_hi = sc::m_printed_form(dh.eta0);
  CHECK(m_hi.overlaps(d.m));
  CHECK(sc::log10(m_hi).overlaps(c.get("log10_m")));
}

TEST_CASE("catalog lists the required names in output order", "[constants]") {
  const std::vector<std::string> required = {
      "c2", "C2", "c3", "C3", "c4", "C4", "c5", "C5", "tau", "M", "c_exp", "log10_cT",
      "log10_rho1", "log10_eta0", "c9", "log10_m", "log10_log10_nu0", "log10_log10_delta0",
      "log10_c12", "log10_c14", "log10_neg_log10_sigma0"};
  const auto c = sc::evaluate_claim_constants(dec("1"), dec("0.45"), 10);
  const auto& cat = sc::constant_catalog();
  REQUIRE(cat.size() == c.values.size());
  std::set<std::string> names;
  for (std::size_t i = 0; i < cat.size(); ++i) {
    CHECK(c.values[i].first == cat[i].name);
    names.insert(cat[i].name);
  }
  for (const auto& n : required) CHECK(names.count(n) == 1);
  for (const char* n : {"log10_c8", "log10_C8", "C9"}) CHECK(names.count(n) == 1);
}

TEST_CASE("evaluation is deterministic", "[constants]") {
  const auto a = sc::evaluate_claim_constants(dec("1.25"), dec("0.3"), 40);
  const auto b = sc::evaluate_claim_constants(dec("1.25"), dec("0.3"), 40);
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    CHECK(mpfr_equal_p(a.values[i].second.lo(), b.values[i].second.lo()));
    CHECK(mpfr_equal_p(a.values[i].second.hi(), b.values[i].second.hi()));
  }
}

TEST_CASE("parameters: exact decimals, strict syntax, ranges", "[constants][parameters]") {
  CHECK(dec("0.45") == mpq_class(9, 20));
  CHECK(dec("045e-2") == mpq_class(9, 20));  // leading zero is not octal
  CHECK(dec(".5") == mpq_class(1, 2));
  CHECK(dec("5.") == 5);
  CHECK(dec("+1E1") == 10);
  CHECK(dec("-2.5e-1") == mpq_class(-1, 4));
  for (const char* bad : {"", "nan", "NaN", "inf", "-inf", "0x1p3", "1e", "1.2.3", "1,5", " 1", "1 ",
                          "e5", ".", "1e99999", "--1"})
    CHECK_THROWS_AS(sc::parse_decimal(bad, "--rho0"), sc::ParameterError);
  CHECK(sc::format_decimal(dec("0.450")) == "0.45");
  CHECK(sc::format_decimal(dec("3")) == "3");
  CHECK(sc::format_decimal(dec("1e-3")) == "0.001");

  const auto g = sc::parse_grid("0.05:0.45:0.05", "--omega0");
  REQUIRE(g.size() == 9);
  CHECK(g.back() == mpq_class(9, 20));
  CHECK(sc::parse_grid("1:3:0.5", "--rho0").size() == 5);
  CHECK(sc::parse_grid("2", "--rho0").size() == 1);
  for (const char* bad : {"1:2", "1:2:3:4", "1:0:0.1", "1:2:0", "1:2:-1", "a:b:c", "1::2", ":"})
    CHECK_THROWS_AS(sc::parse_grid(bad, "--rho0"), sc::ParameterError);
  CHECK_THROWS_AS(sc::parse_grid("0:1:1e-9", "--rho0"), sc::ParameterError);  // too many

  CHECK_NOTHROW(sc::check_parameters(dec("0.6124"), dec("0.4999999")));
  CHECK_THROWS_AS(sc::check_parameters(dec("0.6123"), dec("0.3")), sc::ParameterError);
  CHECK_THROWS_AS(sc::check_parameters(dec("0.5"), dec("0.3")), sc::ParameterError);
  CHECK_THROWS_AS(sc::check_parameters(dec("1"), dec("0.5")), sc::ParameterError);
  CHECK_THROWS_AS(sc::check_parameters(dec("1"), dec("0")), sc::ParameterError);
  CHECK_THROWS_AS(sc::check_parameters(dec("1"), dec("-0.1")), sc::ParameterError);
  CHECK_THROWS_AS(sc::evaluate_claim_constants(dec("1"), dec("0.3"), 3), sc::ParameterError);
  try {
    sc::check_parameters(dec("1"), dec("0.5"));
  } catch (const sc::ParameterError& e) {
    CHECK(std::string(e.what()).find("(0, 1/2)") != std::string::npos);
  }
  try {
    sc::check_parameters(dec("0.55"), dec("0.3"));
  } catch (const sc::ParameterError& e) {
    CHECK(std::string(e.what()).find("sqrt(6)/4") != std::string::npos);
  }
}
