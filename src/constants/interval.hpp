// SPDX-License-Identifier: MIT
// A closed interval [lo, hi] of MPFR numbers with outward (directed) rounding: every
// operation returns an interval guaranteed to contain f(x) for every x in the operands.
// This is the number type of the paper-constants evaluation (Claims 2-14, Sliver Theorem).
//
// Rules kept by every function below:
//  * lo is computed with MPFR_RNDD, hi with MPFR_RNDU (outward rounding);
//  * monotone functions are evaluated at the end points only; non-monotone ones (x^2,
//    sin, cos, products, pow) take the hull of the end points and of every critical
//    point that may lie inside;
//  * a domain violation (sqrt of a possibly negative interval, division by an interval
//    containing 0, log of a possibly non-positive interval, ...) throws
//    std::domain_error instead of returning a meaningless enclosure;
//  * results carry the larger of the operands' precisions.
// MPFR under/overflow is harmless: RNDD/RNDU already round outward (an underflowing
// positive hi becomes the least positive number, an underflowing lo becomes +0).
#pragma once
#include <gmpxx.h>
#include <mpfr.h>

#include <string>

namespace sliverkit::constants {

class Interval {
 public:
  /// The point interval [0, 0] at `prec` bits.
  explicit Interval(mpfr_prec_t prec = 128);
  Interval(const Interval& other);
  Interval(Interval&& other) noexcept;
  Interval& operator=(const Interval& other);
  Interval& operator=(Interval&& other) noexcept;
  ~Interval();

  /// Smallest enclosure of the exact rational q at `prec` bits.
  static Interval from_rational(const mpq_class& q, mpfr_prec_t prec);
  static Interval from_long(long v, mpfr_prec_t prec);
  /// [lo, hi] from two already rounded bounds (lo <= hi is checked).
  static Interval from_bounds(mpfr_srcptr lo, mpfr_srcptr hi, mpfr_prec_t prec);
  /// Enclosure of pi.
  static Interval pi(mpfr_prec_t prec);

  mpfr_srcptr lo() const { return lo_; }
  mpfr_srcptr hi() const { return hi_; }
  mpfr_ptr lo_mut() { return lo_; }
  mpfr_ptr hi_mut() { return hi_; }
  mpfr_prec_t prec() const { return mpfr_get_prec(lo_); }

  bool is_finite() const { return mpfr_number_p(lo_) && mpfr_number_p(hi_); }
  bool contains_zero() const { return mpfr_sgn(lo_) <= 0 && mpfr_sgn(hi_) >= 0; }
  bool contains(double x) const;
  bool contains(const mpq_class& q) const;
  /// Every element of *this is < every element of other (hi < other.lo).
  bool certainly_less(const Interval& other) const { return mpfr_less_p(hi_, other.lo_); }
  bool overlaps(const Interval& other) const;
  /// (hi - lo) / min(|lo|, |hi|), rounded up; +inf if the interval contains 0.
  double relative_width() const;
  /// The midpoint rounded to the nearest double (may be +-inf or 0 if out of range).
  double mid_double() const;
  /// True if both end points lie in the normal double range (so mid_double is meaningful).
  bool representable_as_double() const;

 private:
  void check_order() const;
  mpfr_t lo_;
  mpfr_t hi_;
};

Interval operator+(const Interval& a, const Interval& b);
Interval operator-(const Interval& a, const Interval& b);
Interval operator-(const Interval& a);
Interval operator*(const Interval& a, const Interval& b);
Interval operator/(const Interval& a, const Interval& b);
Interval operator*(long k, const Interval& a);
Interval operator/(const Interval& a, long k);

Interval sqr(const Interval& a);     // hull includes 0 when a straddles 0
Interval sqrt(const Interval& a);    // requires a >= 0
Interval log(const Interval& a);     // natural log, requires a > 0
Interval log10(const Interval& a);   // requires a > 0
Interval log10p1(const Interval& a); // log10(1 + a), requires a > -1 (no cancellation)
Interval exp(const Interval& a);
Interval exp10(const Interval& a);
Interval sin(const Interval& a);     // non-monotone: critical points pi/2 + k pi
Interval cos(const Interval& a);     // non-monotone: critical points k pi
Interval asin(const Interval& a);    // requires [-1, 1]
Interval atan(const Interval& a);
/// a^b for a > 0: monotone in each argument separately, so the extrema are at corners.
Interval pow(const Interval& a, const Interval& b);
Interval max(const Interval& a, const Interval& b);
Interval min(const Interval& a, const Interval& b);
/// Convex hull of two intervals.
Interval hull(const Interval& a, const Interval& b);

/// Decimal string of x with `digits` significant digits, rounded in direction rnd
/// (MPFR_RNDD for lower bounds, MPFR_RNDU for upper bounds): "d.ddd...e+XX", "0", "inf".
std::string to_decimal(mpfr_srcptr x, int digits, mpfr_rnd_t rnd);

}  // namespace sliverkit::constants
