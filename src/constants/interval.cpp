// SPDX-License-Identifier: MIT
// Outward-rounded MPFR intervals; see interval.hpp for the contract.
#include "constants/interval.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace sliverkit::constants {

namespace {

mpfr_prec_t pmax(const Interval& a, const Interval& b) { return std::max(a.prec(), b.prec()); }

void require_not_nan(const Interval& a, const char* op) {
  if (mpfr_nan_p(a.lo()) || mpfr_nan_p(a.hi()))
    throw std::domain_error(std::string("interval ") + op + ": NaN operand");
}

// Monotone increasing unary function f evaluated at the end points.
template <class F>
Interval increasing(const Interval& a, F f, const char* op) {
  require_not_nan(a, op);
  Interval r(a.prec());
  f(r.lo_mut(), a.lo(), MPFR_RNDD);
  f(r.hi_mut(), a.hi(), MPFR_RNDU);
  return r;
}

void set_min(mpfr_ptr dst, mpfr_srcptr x) {
  if (mpfr_less_p(x, dst)) mpfr_set(dst, x, MPFR_RNDD);
}
void set_max(mpfr_ptr dst, mpfr_srcptr x) {
  if (mpfr_greater_p(x, dst)) mpfr_set(dst, x, MPFR_RNDU);
}

// Integers k that may satisfy a <= offset + k*pi <= b, as a conservative range
// [k_first, k_last] (possibly including a few k whose point is just outside: that only
// widens the hull, never loses an extremum).  Returns false if the range is large.
bool critical_indices(const Interval& a, double offset_in_pi, long& k_first, long& k_last) {
  const mpfr_prec_t p = a.prec();
  Interval pi = Interval::pi(p);
  mpq_class off_q(static_cast<long>(offset_in_pi * 2), 2);
  off_q.canonicalize();
  Interval off = Interval::from_rational(off_q, p);
  // t = a / pi - offset, enclosing both end points' images.
  Interval lo_pt = Interval::from_bounds(a.lo(), a.lo(), p);
  Interval hi_pt = Interval::from_bounds(a.hi(), a.hi(), p);
  Interval tlo = lo_pt / pi - off;
  Interval thi = hi_pt / pi - off;
  mpfr_t f;
  mpfr_init2(f, p);
  mpfr_ceil(f, tlo.lo());  // smallest k that may be >= a/pi - off
  const bool small_lo = mpfr_fits_slong_p(f, MPFR_RNDN);
  k_first = small_lo ? mpfr_get_si(f, MPFR_RNDN) : 0;
  mpfr_floor(f, thi.hi());
  const bool small_hi = mpfr_fits_slong_p(f, MPFR_RNDN);
  k_last = small_hi ? mpfr_get_si(f, MPFR_RNDN) : 0;
  mpfr_clear(f);
  if (!small_lo || !small_hi) return false;
  return k_last - k_first <= 4;
}

}  // namespace

Interval::Interval(mpfr_prec_t prec) {
  mpfr_init2(lo_, prec);
  mpfr_init2(hi_, prec);
  mpfr_set_zero(lo_, 1);
  mpfr_set_zero(hi_, 1);
}

Interval::Interval(const Interval& other) {
  mpfr_init2(lo_, other.prec());
  mpfr_init2(hi_, other.prec());
  mpfr_set(lo_, other.lo_, MPFR_RNDD);
  mpfr_set(hi_, other.hi_, MPFR_RNDU);
}

Interval::Interval(Interval&& other) noexcept : Interval(other) {}

Interval& Interval::operator=(const Interval& other) {
  if (this != &other) {
    mpfr_set_prec(lo_, other.prec());
    mpfr_set_prec(hi_, other.prec());
    mpfr_set(lo_, other.lo_, MPFR_RNDD);
    mpfr_set(hi_, other.hi_, MPFR_RNDU);
  }
  return *this;
}

Interval& Interval::operator=(Interval&& other) noexcept {
  if (this != &other) {
    mpfr_swap(lo_, other.lo_);
    mpfr_swap(hi_, other.hi_);
  }
  return *this;
}

Interval::~Interval() {
  mpfr_clear(lo_);
  mpfr_clear(hi_);
}

Interval Interval::from_rational(const mpq_class& q, mpfr_prec_t prec) {
  Interval r(prec);
  mpfr_set_q(r.lo_, q.get_mpq_t(), MPFR_RNDD);
  mpfr_set_q(r.hi_, q.get_mpq_t(), MPFR_RNDU);
  return r;
}

Interval Interval::from_long(long v, mpfr_prec_t prec) {
  Interval r(prec);
  mpfr_set_si(r.lo_, v, MPFR_RNDD);
  mpfr_set_si(r.hi_, v, MPFR_RNDU);
  return r;
}

Interval Interval::from_bounds(mpfr_srcptr lo, mpfr_srcptr hi, mpfr_prec_t prec) {
  Interval r(prec);
  mpfr_set(r.lo_, lo, MPFR_RNDD);
  mpfr_set(r.hi_, hi, MPFR_RNDU);
  r.check_order();
  return r;
}

Interval Interval::pi(mpfr_prec_t prec) {
  Interval r(prec);
  mpfr_const_pi(r.lo_, MPFR_RNDD);
  mpfr_const_pi(r.hi_, MPFR_RNDU);
  return r;
}

void Interval::check_order() const {
  if (mpfr_nan_p(lo_) || mpfr_nan_p(hi_) || mpfr_greater_p(lo_, hi_))
    throw std::domain_error("interval: invalid bounds");
}

bool Interval::contains(double x) const {
  return mpfr_cmp_d(lo_, x) <= 0 && mpfr_cmp_d(hi_, x) >= 0;
}

bool Interval::contains(const mpq_class& q) const {
  return mpfr_cmp_q(lo_, q.get_mpq_t()) <= 0 && mpfr_cmp_q(hi_, q.get_mpq_t()) >= 0;
}

bool Interval::overlaps(const Interval& other) const {
  return !mpfr_less_p(hi_, other.lo_) && !mpfr_less_p(other.hi_, lo_);
}

double Interval::relative_width() const {
  if (contains_zero()) return std::numeric_limits<double>::infinity();
  mpfr_t w, m;
  mpfr_init2(w, 64);
  mpfr_init2(m, 64);
  mpfr_sub(w, hi_, lo_, MPFR_RNDU);
  if (mpfr_cmpabs(lo_, hi_) < 0)
    mpfr_abs(m, lo_, MPFR_RNDD);
  else
    mpfr_abs(m, hi_, MPFR_RNDD);
  mpfr_div(w, w, m, MPFR_RNDU);
  const double r = mpfr_get_d(w, MPFR_RNDU);
  mpfr_clear(w);
  mpfr_clear(m);
  return r;
}

double Interval::mid_double() const {
  mpfr_t m;
  mpfr_init2(m, prec() + 1);
  mpfr_add(m, lo_, hi_, MPFR_RNDN);  // exact with one extra bit unless under/overflow
  mpfr_div_2ui(m, m, 1, MPFR_RNDN);
  const double d = mpfr_get_d(m, MPFR_RNDN);
  mpfr_clear(m);
  return d;
}

bool Interval::representable_as_double() const {
  if (!is_finite()) return false;
  auto ok = [](mpfr_srcptr x) {
    if (mpfr_zero_p(x)) return true;
    const long e = mpfr_get_exp(x);
    return e > std::numeric_limits<double>::min_exponent && e < std::numeric_limits<double>::max_exponent;
  };
  return ok(lo_) && ok(hi_);
}

Interval operator+(const Interval& a, const Interval& b) {
  Interval r(pmax(a, b));
  mpfr_add(r.lo_mut(), a.lo(), b.lo(), MPFR_RNDD);
  mpfr_add(r.hi_mut(), a.hi(), b.hi(), MPFR_RNDU);
  require_not_nan(r, "+");
  return r;
}

Interval operator-(const Interval& a, const Interval& b) {
  Interval r(pmax(a, b));
  mpfr_sub(r.lo_mut(), a.lo(), b.hi(), MPFR_RNDD);
  mpfr_sub(r.hi_mut(), a.hi(), b.lo(), MPFR_RNDU);
  require_not_nan(r, "-");
  return r;
}

Interval operator-(const Interval& a) {
  Interval r(a.prec());
  mpfr_neg(r.lo_mut(), a.hi(), MPFR_RNDD);
  mpfr_neg(r.hi_mut(), a.lo(), MPFR_RNDU);
  return r;
}

namespace {

/// The product or quotient of two intervals: min and max over the four end-point
/// combinations, each rounded outward.
template <class Op>
Interval corners(const Interval& a, const Interval& b, Op op, const char* what) {
  const mpfr_prec_t p = pmax(a, b);
  Interval r(p);
  mpfr_t t;
  mpfr_init2(t, p);
  mpfr_srcptr as[2] = {a.lo(), a.hi()};
  mpfr_srcptr bs[2] = {b.lo(), b.hi()};
  mpfr_set_inf(r.lo_mut(), 1);
  mpfr_set_inf(r.hi_mut(), -1);
  for (auto x : as)
    for (auto y : bs) {
      op(t, x, y, MPFR_RNDD);
      set_min(r.lo_mut(), t);
      op(t, x, y, MPFR_RNDU);
      set_max(r.hi_mut(), t);
    }
  mpfr_clear(t);
  require_not_nan(r, what);
  return r;
}

}  // namespace

Interval operator*(const Interval& a, const Interval& b) {
  return corners(a, b, [](mpfr_ptr t, mpfr_srcptr x, mpfr_srcptr y, mpfr_rnd_t r) { mpfr_mul(t, x, y, r); }, "*");
}

Interval operator/(const Interval& a, const Interval& b) {
  if (b.contains_zero()) throw std::domain_error("interval /: divisor may be zero");
  return corners(a, b, [](mpfr_ptr t, mpfr_srcptr x, mpfr_srcptr y, mpfr_rnd_t r) { mpfr_div(t, x, y, r); }, "/");
}

Interval operator*(long k, const Interval& a) { return Interval::from_long(k, a.prec()) * a; }
Interval operator/(const Interval& a, long k) { return a / Interval::from_long(k, a.prec()); }

Interval sqr(const Interval& a) {
  require_not_nan(a, "sqr");
  Interval r(a.prec());
  mpfr_t t;
  mpfr_init2(t, a.prec());
  if (a.contains_zero()) {
    mpfr_set_zero(r.lo_mut(), 1);
  } else if (mpfr_sgn(a.lo()) > 0) {
    mpfr_sqr(r.lo_mut(), a.lo(), MPFR_RNDD);
  } else {
    mpfr_sqr(r.lo_mut(), a.hi(), MPFR_RNDD);
  }
  mpfr_sqr(r.hi_mut(), a.lo(), MPFR_RNDU);
  mpfr_sqr(t, a.hi(), MPFR_RNDU);
  set_max(r.hi_mut(), t);
  mpfr_clear(t);
  return r;
}

Interval sqrt(const Interval& a) {
  if (mpfr_sgn(a.lo()) < 0) throw std::domain_error("interval sqrt: operand may be negative");
  return increasing(a, mpfr_sqrt, "sqrt");
}

Interval log(const Interval& a) {
  if (mpfr_sgn(a.lo()) <= 0) throw std::domain_error("interval log: operand may be <= 0");
  return increasing(a, mpfr_log, "log");
}

Interval log10(const Interval& a) {
  if (mpfr_sgn(a.lo()) <= 0) throw std::domain_error("interval log10: operand may be <= 0");
  return increasing(a, mpfr_log10, "log10");
}

Interval log10p1(const Interval& a) {
  if (mpfr_cmp_si(a.lo(), -1) <= 0)
    throw std::domain_error("interval log10p1: operand may be <= -1");
  return increasing(a, mpfr_log10p1, "log10p1");
}

Interval exp(const Interval& a) { return increasing(a, mpfr_exp, "exp"); }
Interval exp10(const Interval& a) { return increasing(a, mpfr_exp10, "exp10"); }

Interval atan(const Interval& a) { return increasing(a, mpfr_atan, "atan"); }

Interval asin(const Interval& a) {
  if (mpfr_cmp_si(a.lo(), -1) < 0 || mpfr_cmp_si(a.hi(), 1) > 0)
    throw std::domain_error("interval asin: operand may lie outside [-1, 1]");
  return increasing(a, mpfr_asin, "asin");
}

namespace {
// Hull of f over [a.lo, a.hi] for f in {sin, cos}: values at the end points plus the
// extrema +-1 at critical points offset + k*pi that may lie inside; the sign of the
// extremum at index k is sign_at(k).
template <class F, class S>
Interval trig_hull(const Interval& a, F f, double offset_in_pi, S sign_at, const char* op) {
  require_not_nan(a, op);
  if (!a.is_finite()) throw std::domain_error(std::string("interval ") + op + ": infinite operand");
  const mpfr_prec_t p = a.prec();
  Interval r(p);
  mpfr_t t;
  mpfr_init2(t, p);
  f(r.lo_mut(), a.lo(), MPFR_RNDD);
  f(t, a.hi(), MPFR_RNDD);
  set_min(r.lo_mut(), t);
  f(r.hi_mut(), a.lo(), MPFR_RNDU);
  f(t, a.hi(), MPFR_RNDU);
  set_max(r.hi_mut(), t);
  mpfr_clear(t);
  long k_first = 0, k_last = 0;
  if (!critical_indices(a, offset_in_pi, k_first, k_last)) {
    mpfr_set_si(r.lo_mut(), -1, MPFR_RNDD);
    mpfr_set_si(r.hi_mut(), 1, MPFR_RNDU);
    return r;
  }
  for (long k = k_first; k <= k_last; ++k) {
    if (sign_at(k) > 0)
      mpfr_set_si(r.hi_mut(), 1, MPFR_RNDU);
    else
      mpfr_set_si(r.lo_mut(), -1, MPFR_RNDD);
  }
  // Rounding can never push a bound beyond [-1, 1] legitimately; clamp.
  if (mpfr_cmp_si(r.lo_mut(), -1) < 0) mpfr_set_si(r.lo_mut(), -1, MPFR_RNDD);
  if (mpfr_cmp_si(r.hi_mut(), 1) > 0) mpfr_set_si(r.hi_mut(), 1, MPFR_RNDU);
  return r;
}
}  // namespace

Interval sin(const Interval& a) {
  // sin has a maximum at pi/2 + 2k pi and a minimum at pi/2 + (2k+1) pi.
  return trig_hull(a, mpfr_sin, 0.5, [](long k) { return (k % 2 == 0) ? 1 : -1; }, "sin");
}

Interval cos(const Interval& a) {
  // cos has a maximum at 2k pi and a minimum at (2k+1) pi.
  return trig_hull(a, mpfr_cos, 0.0, [](long k) { return (k % 2 == 0) ? 1 : -1; }, "cos");
}

Interval pow(const Interval& a, const Interval& b) {
  if (mpfr_sgn(a.lo()) <= 0) throw std::domain_error("interval pow: base may be <= 0");
  // x^y on x > 0 is monotone in each argument: its extremes are at the corners.
  return corners(a, b, mpfr_pow, "pow");
}

Interval max(const Interval& a, const Interval& b) {
  Interval r(pmax(a, b));
  mpfr_max(r.lo_mut(), a.lo(), b.lo(), MPFR_RNDD);
  mpfr_max(r.hi_mut(), a.hi(), b.hi(), MPFR_RNDU);
  return r;
}

Interval min(const Interval& a, const Interval& b) {
  Interval r(pmax(a, b));
  mpfr_min(r.lo_mut(), a.lo(), b.lo(), MPFR_RNDD);
  mpfr_min(r.hi_mut(), a.hi(), b.hi(), MPFR_RNDU);
  return r;
}

Interval hull(const Interval& a, const Interval& b) {
  Interval r(pmax(a, b));
  mpfr_min(r.lo_mut(), a.lo(), b.lo(), MPFR_RNDD);
  mpfr_max(r.hi_mut(), a.hi(), b.hi(), MPFR_RNDU);
  return r;
}

std::string to_decimal(mpfr_srcptr x, int digits, mpfr_rnd_t rnd) {
  if (mpfr_nan_p(x)) return "nan";
  if (mpfr_inf_p(x)) return mpfr_sgn(x) > 0 ? "inf" : "-inf";
  if (mpfr_zero_p(x)) return "0";
  mpfr_exp_t e = 0;
  char* s = mpfr_get_str(nullptr, &e, 10, static_cast<size_t>(digits), x, rnd);
  if (!s) throw std::runtime_error("mpfr_get_str failed");
  std::string digs(s);
  mpfr_free_str(s);
  std::string out;
  if (!digs.empty() && digs[0] == '-') {
    out = "-";
    digs.erase(0, 1);
  }
  // mpfr_get_str returns 0.DIGITS * 10^e; print D.IGITS e(e-1).
  out += digs.substr(0, 1);
  if (digs.size() > 1) out += "." + digs.substr(1);
  const long ex = static_cast<long>(e) - 1;
  out += (ex < 0 ? "e-" : "e+");
  out += std::to_string(ex < 0 ? -ex : ex);
  return out;
}

}  // namespace sliverkit::constants
