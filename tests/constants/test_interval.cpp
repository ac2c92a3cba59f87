// SPDX-License-Identifier: MIT
// The outward-rounded MPFR interval type (src/constants/interval.hpp): every operation
// must contain the exact (rational) or high-precision result for every point of its
// operands, non-monotone functions must include interior extrema, and the cancellation-
// free forms must stay tight where the printed forms lose every digit.
#include "constants/interval.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

#include <random>

using sliverkit::constants::Interval;
namespace sc = sliverkit::constants;

namespace {

constexpr mpfr_prec_t kPrec = 96;

mpq_class random_rational(std::mt19937_64& rng, long max_num = 1000, long max_den = 97) {
  std::uniform_int_distribution<long> num(-max_num, max_num), den(1, max_den);
  mpq_class q(num(rng), den(rng));
  q.canonicalize();
  return q;
}

// An interval [a, b] with rational end points and a rational point inside it.
struct Sample {
  Interval box;
  mpq_class inside;
};
Sample random_box(std::mt19937_64& rng) {
  mpq_class a = random_rational(rng), b = random_rational(rng);
  if (b < a) std::swap(a, b);
  std::uniform_int_distribution<long> t(0, 16);
  mpq_class x = a + (b - a) * mpq_class(t(rng), 16);
  x.canonicalize();
  Interval box = sc::hull(Interval::from_rational(a, kPrec), Interval::from_rational(b, kPrec));
  return {box, x};
}

// f(x) at 2000 bits, as a thin interval [RNDD, RNDU] (the reference).
template <class F>
Interval reference(F f, const mpq_class& x) {
  Interval r(2000);
  mpfr_t xx;
  mpfr_init2(xx, 4000);
  mpfr_set_q(xx, x.get_mpq_t(), MPFR_RNDN);  // 4000 bits: error far below 2^-2000 here
  f(r.lo_mut(), xx, MPFR_RNDD);
  f(r.hi_mut(), xx, MPFR_RNDU);
  mpfr_clear(xx);
  return r;
}

}  // namespace

TEST_CASE("interval + - * / contain the exact rational result at every sampled point",
          "[constants][interval]") {
  std::mt19937_64 rng(sliverkit::testing::test_seed("interval arithmetic"));
  for (int it = 0; it < 2000; ++it) {
    const Sample a = random_box(rng), b = random_box(rng);
    INFO("iteration " << it << ": x = " << a.inside << ", y = " << b.inside);
    CHECK((a.box + b.box).contains(mpq_class(a.inside + b.inside)));
    CHECK((a.box - b.box).contains(mpq_class(a.inside - b.inside)));
    CHECK((a.box * b.box).contains(mpq_class(a.inside * b.inside)));
    CHECK(sc::sqr(a.box).contains(mpq_class(a.inside * a.inside)));
    if (!b.box.contains_zero()) CHECK((a.box / b.box).contains(mpq_class(a.inside / b.inside)));
    else CHECK_THROWS_AS(a.box / b.box, std::domain_error);
  }
}

TEST_CASE("interval sqr of a box straddling 0 starts at 0", "[constants][interval]") {
  const Interval x = sc::hull(Interval::from_long(-2, kPrec), Interval::from_long(3, kPrec));
  const Interval y = sc::sqr(x);
  CHECK(mpfr_zero_p(y.lo()));
  CHECK(mpfr_cmp_si(y.hi(), 9) == 0);
  // The naive product x*x would give [-6, 9]: not wrong, but sqr must be tighter.
  CHECK(mpfr_cmp_si((x * x).lo(), -6) == 0);
}

TEST_CASE("monotone functions contain 2000-bit reference values", "[constants][interval]") {
  std::mt19937_64 rng(sliverkit::testing::test_seed("interval monotone functions"));
  for (int it = 0; it < 500; ++it) {
    const Sample s = random_box(rng);
    INFO("iteration " << it << ": x = " << s.inside);
    const auto& x = s.inside;
    CHECK(sc::exp(s.box / 100).overlaps(reference(mpfr_exp, x / 100)));
    CHECK(sc::exp10(s.box / 100).overlaps(reference(mpfr_exp10, x / 100)));
    CHECK(sc::atan(s.box).overlaps(reference(mpfr_atan, x)));
    if (mpfr_sgn(s.box.lo()) > 0) {
      CHECK(sc::log(s.box).overlaps(reference(mpfr_log, x)));
      CHECK(sc::log10(s.box).overlaps(reference(mpfr_log10, x)));
      CHECK(sc::sqrt(s.box).overlaps(reference(mpfr_sqrt, x)));
    } else {
      CHECK_THROWS_AS(sc::log(s.box), std::domain_error);
      if (mpfr_sgn(s.box.lo()) < 0) CHECK_THROWS_AS(sc::sqrt(s.box), std::domain_error);
    }
    const Interval small = s.box / 1000;  // inside [-1, 1]
    CHECK(sc::asin(small).overlaps(reference(mpfr_asin, x / 1000)));
    CHECK(sc::log10p1(small).overlaps(reference(mpfr_log10p1, x / 1000)));
    // Containment of the function value at the sampled interior point, not just overlap
    // with the end points: the reference is thin, so check it lies inside.
    const Interval at = sc::atan(s.box);
    const Interval ref = reference(mpfr_atan, x);
    CHECK(mpfr_lessequal_p(at.lo(), ref.lo()));
    CHECK(mpfr_greaterequal_p(at.hi(), ref.hi()));
  }
}

TEST_CASE("sin and cos include interior extrema (non-monotone handling)", "[constants][interval]") {
  const Interval a = sc::hull(Interval::from_long(1, kPrec), Interval::from_long(2, kPrec));  // pi/2 inside
  const Interval s = sc::sin(a);
  CHECK(mpfr_cmp_si(s.hi(), 1) == 0);
  CHECK(mpfr_cmp_d(s.lo(), std::sin(1.0) + 1e-15) < 0);  // sin(1) = min over [1, 2]
  CHECK(mpfr_cmp_d(s.lo(), std::sin(1.0) - 1e-15) > 0);
  const Interval b = sc::hull(Interval::from_long(3, kPrec), Interval::from_rational(mpq_class(33, 10), kPrec));
  CHECK(mpfr_cmp_si(sc::cos(b).lo(), -1) == 0);  // pi inside
  const Interval c = sc::hull(Interval::from_rational(mpq_class(-1, 10), kPrec),
                              Interval::from_rational(mpq_class(1, 10), kPrec));
  const Interval cc = sc::cos(c);
  CHECK(mpfr_cmp_si(cc.hi(), 1) == 0);  // 0 inside
  CHECK(mpfr_cmp_d(cc.lo(), std::cos(0.1) - 1e-15) > 0);  // and tight at the ends
  const Interval wide = sc::hull(Interval::from_long(-100, kPrec), Interval::from_long(100, kPrec));
  CHECK(mpfr_cmp_si(sc::sin(wide).lo(), -1) == 0);
  CHECK(mpfr_cmp_si(sc::sin(wide).hi(), 1) == 0);

  std::mt19937_64 rng(sliverkit::testing::test_seed("interval sin cos"));
  for (int it = 0; it < 500; ++it) {
    const Sample smp = random_box(rng);
    const Interval box = smp.box / 50;  // widths up to ~40 rad, so many boxes hold extrema
    const mpq_class x = smp.inside / 50;
    INFO("iteration " << it << ": x = " << x);
    const Interval rs = reference(mpfr_sin, x), rc = reference(mpfr_cos, x);
    const Interval is = sc::sin(box), ic = sc::cos(box);
    CHECK(mpfr_lessequal_p(is.lo(), rs.lo()));
    CHECK(mpfr_greaterequal_p(is.hi(), rs.hi()));
    CHECK(mpfr_lessequal_p(ic.lo(), rc.lo()));
    CHECK(mpfr_greaterequal_p(ic.hi(), rc.hi()));
  }
}

TEST_CASE("pow takes the corner hull (monotone in each argument)", "[constants][interval]") {
  const Interval base = sc::hull(Interval::from_rational(mpq_class(1, 2), kPrec), Interval::from_long(2, kPrec));
  const Interval ex = sc::hull(Interval::from_long(-1, kPrec), Interval::from_long(3, kPrec));
  const Interval p = sc::pow(base, ex);
  CHECK(mpfr_cmp_d(p.lo(), 0.125) == 0);  // 1/2 ^ 3
  CHECK(mpfr_cmp_si(p.hi(), 8) == 0);     // 2 ^ 3
  CHECK(p.contains(1.0));
  CHECK_THROWS_AS(sc::pow(Interval::from_long(0, kPrec), ex), std::domain_error);
}

TEST_CASE("1 - cos(x) for tiny x: the printed form cancels, 2 sin^2(x/2) does not",
          "[constants][interval][cancellation]") {
  // x = 10^-30: 1 - cos x = x^2/2 (1 - x^2/12 + ...) = 5e-61 to 60 digits.
  const Interval x = Interval::from_rational(mpq_class(1, mpz_class("1000000000000000000000000000000")), 128);
  const Interval one = Interval::from_long(1, 128);
  const Interval naive = one - sc::cos(x);
  CHECK(naive.contains_zero());  // every digit lost at 128 bits
  const Interval stable = 2 * sc::sqr(sc::sin(x / 2));
  CHECK_FALSE(stable.contains_zero());
  CHECK(stable.relative_width() < 1e-35);
  // The exact value v lies in [x^2/2 - x^4/24, x^2/2]; the enclosure must meet that range.
  const mpq_class half_x2(1, mpz_class("2" + std::string(60, '0')));
  const mpq_class x4_24(1, mpz_class("24" + std::string(120, '0')));
  CHECK(mpfr_cmp_q(stable.lo(), half_x2.get_mpq_t()) <= 0);
  CHECK(mpfr_cmp_q(stable.hi(), mpq_class(half_x2 - x4_24).get_mpq_t()) >= 0);
}

TEST_CASE("to_decimal rounds outward", "[constants][interval]") {
  const Interval third = Interval::from_rational(mpq_class(1, 3), 200);
  CHECK(sc::to_decimal(third.lo(), 5, MPFR_RNDD) == "3.3333e-1");
  CHECK(sc::to_decimal(third.hi(), 5, MPFR_RNDU) == "3.3334e-1");
  const Interval neg = -third;
  CHECK(sc::to_decimal(neg.lo(), 5, MPFR_RNDD) == "-3.3334e-1");
  CHECK(sc::to_decimal(neg.hi(), 5, MPFR_RNDU) == "-3.3333e-1");
  CHECK(sc::to_decimal(Interval(64).lo(), 5, MPFR_RNDD) == "0");
}
