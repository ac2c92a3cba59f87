// SPDX-License-Identifier: MIT
// Rigorous evaluation of the constants of Claims 2-14 and the Sliver Theorem.
// Every rational sub-expression of rho0, omega0 (1 - 4 w^2, 1/4 - w^2, ...) is formed
// exactly in mpq_class and only then enclosed, so none of them cancels.
#include "constants/claim_constants.hpp"

#include "constants/parameters.hpp"

#include <cmath>
#include <stdexcept>

namespace sliverkit::constants {

namespace {

Interval Q(const mpq_class& q, mpfr_prec_t p) { return Interval::from_rational(q, p); }

mpq_class qfrac(long n, long d) {
  mpq_class q(n, d);
  q.canonicalize();
  return q;
}

Interval point_lo(const Interval& x) { return Interval::from_bounds(x.lo(), x.lo(), x.prec()); }
Interval point_hi(const Interval& x) { return Interval::from_bounds(x.hi(), x.hi(), x.prec()); }

// atan(x)/x for x >= 0 (decreasing in x, value 1 at 0), as the hull of its values at
// the end points.  Only if x underflowed to 0 (x < 2^(emin), i.e. rho0 in the hundreds)
// is the series enclosure [1 - x^2/3, 1] used; its width is then far below 10^-100000.
Interval atan_over_x(const Interval& x) {
  const mpfr_prec_t p = x.prec();
  if (mpfr_sgn(x.lo()) < 0) throw std::domain_error("atan_over_x: negative argument");
  if (mpfr_zero_p(x.lo())) {
    if (mpfr_cmp_d(x.hi(), std::ldexp(1.0, -64)) > 0)
      throw std::domain_error("atan_over_x: argument may be 0");
    Interval one = Interval::from_long(1, p);
    Interval bound = one - sqr(point_hi(x)) / 3;
    return Interval::from_bounds(bound.lo(), one.hi(), p);
  }
  const Interval a = point_lo(x), b = point_hi(x);
  return hull(atan(a) / a, atan(b) / b);
}

// sin(y)/y for 0 <= y <= 3 (decreasing), likewise; series [1 - y^2/6, 1] only after
// underflow.
Interval sin_over_x(const Interval& y) {
  const mpfr_prec_t p = y.prec();
  if (mpfr_sgn(y.lo()) < 0 || mpfr_cmp_d(y.hi(), 3.0) > 0)
    throw std::domain_error("sin_over_x: argument outside [0, 3]");
  if (mpfr_zero_p(y.lo())) {
    if (mpfr_cmp_d(y.hi(), std::ldexp(1.0, -64)) > 0)
      throw std::domain_error("sin_over_x: argument may be 0");
    Interval one = Interval::from_long(1, p);
    Interval bound = one - sqr(point_hi(y)) / 6;
    return Interval::from_bounds(bound.lo(), one.hi(), p);
  }
  const Interval a = point_lo(y), b = point_hi(y);
  return hull(sin(a) / a, sin(b) / b);
}

// tau, M, c (Claim 6) shared by both routes.
struct TalmorParts {
  Interval tau, M, c_exp;
};
TalmorParts talmor_parts(const mpq_class& r, mpfr_prec_t p) {
  TalmorParts t;
  t.tau = asin(Q(1 / (2 * r), p)) / 2;
  t.M = max(Q(2 * r, p) / sin(t.tau), Q(4 * r * r, p));
  // c = 2 / (1 - cos(tau/4)) = 2 / (2 sin^2(tau/8)) = 1 / sin^2(tau/8): no cancellation.
  t.c_exp = Interval::from_long(1, p) / sqr(sin(t.tau / 8));
  return t;
}

}  // namespace

const std::vector<ConstantInfo>& constant_catalog() {
  static const std::vector<ConstantInfo> catalog = {
      {"c2", "c2", "Claim 2", "c2 = sqrt(1 - 2 omega0^2)", "sqrt(1 - 2 omega0^2), radicand exact",
       "omega0", ""},
      {"C2", "C2", "Claim 2", "C2 = 1", "1", "-", ""},
      {"c3", "c3", "Claim 3", "c3 = 1/4rho0^3 (i.e. 1/(4 rho0^3))", "1/(4 rho0^3), exact rational",
       "rho0", ""},
      {"C3", "C3", "Claim 3", "C3 = pi", "pi", "-", "3 sqrt(3)/4 would do; pi is printed"},
      {"c4", "c4", "Claim 4", "c4 = sqrt(1 - 4 omega0^2)", "sqrt(1 - 4 omega0^2), radicand exact",
       "omega0", ""},
      {"C4", "C4", "Claim 4", "C4 = 1 + 2 rho0 omega0^2", "1 + 2 rho0 omega0^2, exact rational",
       "rho0, omega0", "ERRATA E3 (choice of the two bisectors)"},
      {"c5", "c5", "Claim 5", "c5 = c3/24 (= c3/3C^3 with C = 2)", "1/(96 rho0^3), exact rational",
       "c3", "ERRATA E4, E12"},
      {"C5", "C5", "Claim 5", "C5 = C3 rho0^3/3 (= C3/3c^3 with c = 1/rho0)", "pi rho0^3 / 3",
       "C3, rho0", ""},
      {"tau", "tau", "Claim 6", "tau = (arcsin 1/(2 rho0))/2", "asin(1/(2 rho0))/2", "rho0", ""},
      {"M", "M", "Claim 6", "M = max{2 rho0/sin tau, 4 rho0^2}", "max{2 rho0/sin tau, 4 rho0^2}",
       "rho0, tau", ""},
      {"c_exp", "c", "Claim 6", "c = 2/(1 - cos(tau/4))", "1/sin^2(tau/8)  (1 - cos x = 2 sin^2(x/2))",
       "tau", "ERRATA E5 (exponent lost in the OCR)"},
      {"log10_cT", "c_T", "Claim 6", "c_T = 64 rho0^2 M^c", "log10(64 rho0^2) + c log10 M",
       "rho0, M, c", ""},
      {"log10_rho1", "rho1", "Claim 7", "rho1 = (1 + omega0) c_T", "log10(1 + omega0) + log10 c_T",
       "omega0, c_T", ""},
      {"log10_c8", "c8", "Claim 8", "c8 = sqrt(1 - 4 omega0^2)/2rho1",
       "log10(1 - 4 omega0^2)/2 - log10 2 - log10 rho1", "omega0, rho1", "ERRATA E7"},
      {"log10_C8", "C8", "Claim 8", "C8 = 1/c8", "-log10 c8", "c8", ""},
      {"log10_eta0", "eta0", "Claim 9",
       "eta0 = 1/2 arctan((rho1 - sqrt(rho1^2 + omega0^2 - 1/4)) / sqrt(omega0^2 + 1/4)) (proof body)",
       "eta0 = atan(x)/2, x = (1/4 - omega0^2) / ((rho1 + c12) sqrt(omega0^2 + 1/4)); "
       "log10 x from log10 rho1, atan(x)/x in [1 - x^2/3, 1]",
       "rho1, omega0", "ERRATA E1 (two printed forms)"},
      {"c9", "c9", "Claim 9", "c9 = (1 - omega0)/2", "(1 - omega0)/2, exact rational", "omega0", ""},
      {"C9", "C9", "Claim 9", "C9 = 1/c9", "2/(1 - omega0), exact rational", "c9", ""},
      {"log10_m", "m", "Claim 10", "m = 2/(1 - cos(eta0/4))",
       "m = 1/sin^2(eta0/8); log10 m = -2 (log10(eta0/8) + log10(sin y / y)), y = eta0/8",
       "eta0", ""},
      {"log10_log10_nu0", "nu0", "Claim 10",
       "nu0 = (2/(1 - omega0))^m (2 rho1/sqrt(1 - 4 omega0^2))^(m-1)",
       "log10 log10 nu0 = log10 m + log10(A + B - B/m), A = log10(2/(1-omega0)), "
       "B = log10(2 rho1/sqrt(1 - 4 omega0^2))",
       "m, omega0, rho1", "ERRATA E8"},
      {"log10_log10_delta0", "delta0", "Claim 11", "delta0 = (2 nu0^2 + 1)^3",
       "log10 log10 delta0 = log10 6 + log10 L + log10(1 + (log10 2 + e)/(2L)), L = log10 nu0, "
       "e = log10(1 + 1/(2 nu0^2))",
       "nu0", "ERRATA E9"},
      {"log10_c12", "c12", "Claim 12", "c12 = sqrt(rho1^2 + omega0^2 - 1/4)",
       "log10 rho1 + log10(1 - (1/4 - omega0^2)/rho1^2)/2", "rho1, omega0",
       "ERRATA E10 (hypothesis [rho0] vs [omega0])"},
      {"log10_c14", "c14", "Claim 14", "c = 8 c12/c5", "log10 8 + log10 c12 - log10 c5", "c12, c5",
       "ERRATA E12"},
      {"log10_neg_log10_sigma0", "sigma0", "Sliver Theorem",
       "sigma0 = c5 (1 - 4 omega0^2) omega0^2 / (8 c12 rho1^2 nu0^2 (2 nu0^2 + 1)^9)",
       "-log10 sigma0 = K + 9 log10 2 + 9 e + 20 L, K = log10 8 + log10 c12 + 2 log10 rho1 - "
       "log10 c5 - log10(1 - 4 omega0^2) - 2 log10 omega0; then log10 of that as "
       "log10 20 + log10 L + log10(1 + (K + 9 log10 2 + 9 e)/(20 L))",
       "c5, omega0, c12, rho1, nu0", "ERRATA E13"},
  };
  return catalog;
}

const Interval& ClaimConstants::get(const std::string& name) const {
  for (const auto& kv : values)
    if (kv.first == name) return kv.second;
  for (const auto& kv : extras)
    if (kv.first == name) return kv.second;
  throw std::out_of_range("no constant named " + name);
}

mpfr_prec_t working_precision(int digits) {
  // log2(10) = 3.3219...; 64 guard bits absorb the error growth of the ~60 operations
  // (each log-domain step loses at most a few bits relative to the final magnitudes).
  return static_cast<mpfr_prec_t>(std::ceil(digits * 3.3219280948873623)) + 64;
}

LateStage late_stage_log_route(const Interval& log10_m, const Interval& log10_rho1,
                               const Interval& log10_c12, const Interval& c5,
                               const mpq_class& w, mpfr_prec_t p) {
  const mpq_class one_m_4w2 = 1 - 4 * w * w;
  const Interval lg2 = log10(Interval::from_long(2, p));
  // Claim 10: log10 nu0 = L = m A + (m - 1) B = m (A + B - B/m).
  const Interval A = log10(Q(2 / (1 - w), p));
  const Interval B = lg2 + log10_rho1 - log10(Q(one_m_4w2, p)) / 2;
  const Interval inv_m = exp10(-log10_m);  // underflows outward for huge m
  LateStage out;
  const Interval log10_L = log10_m + log10(A + B - B * inv_m);
  out.log10_log10_nu0 = log10_L;
  // e = log10(1 + 1/(2 nu0^2)) in [0, 1/(2 nu0^2)].
  Interval eps(p);
  Interval L(p);
  const bool L_fits = mpfr_cmp_si(log10_L.hi(), 1000000) <= 0;
  if (L_fits) {
    L = exp10(log10_L);
    eps = log10p1(exp10(-(lg2 + 2 * L)));
  } else {
    // L > 10^(10^6) - far beyond: 1/(2 nu0^2) = 10^(-log10 2 - 2L) < 10^-1000.
    if (mpfr_cmp_si(log10_L.lo(), 10) < 0) throw std::domain_error("late stage: inconsistent L");
    Interval tiny = exp10(Interval::from_long(-1000, p));
    eps = Interval::from_bounds(Interval(p).lo(), tiny.hi(), p);
  }
  const Interval inv_L = exp10(-log10_L);
  // Claim 11: log10 delta0 = 3 (log10 2 + 2 L + e) = 6 L (1 + (log10 2 + e)/(2 L)).
  out.log10_log10_delta0 =
      log10(Interval::from_long(6, p)) + log10_L + log10p1((lg2 + eps) * inv_L / 2);
  // Sliver Theorem: -log10 sigma0 = K + 9 log10 2 + 9 e + 20 L.
  const Interval K = log10(Interval::from_long(8, p)) + log10_c12 + 2 * log10_rho1 - log10(c5) -
                     log10(Q(one_m_4w2, p)) - 2 * log10(Q(w, p));
  const Interval rest = K + 9 * lg2 + 9 * eps;
  out.log10_neg_log10_sigma0 =
      log10(Interval::from_long(20, p)) + log10_L + log10p1(rest * inv_L / 20);
  if (L_fits) {
    out.has_plain_logs = true;
    out.log10_nu0 = L;
    out.log10_delta0 = 3 * (lg2 + 2 * L + eps);
    out.neg_log10_sigma0 = rest + 20 * L;
  }
  return out;
}

LateStage late_stage_direct(const Interval& m, const Interval& rho1, const Interval& c12,
                            const Interval& c5, const mpq_class& w, mpfr_prec_t p) {
  const mpq_class w2 = w * w;
  const Interval one = Interval::from_long(1, p);
  const Interval nu0 = pow(Q(2 / (1 - w), p), m) *
                       pow(Interval::from_long(2, p) * rho1 / sqrt(Q(1 - 4 * w2, p)), m - one);
  const Interval t = 2 * sqr(nu0) + one;
  const Interval delta0 = pow(t, Interval::from_long(3, p));
  const Interval sigma0 = c5 * Q((1 - 4 * w2) * w2, p) /
                          (8 * c12 * sqr(rho1) * sqr(nu0) * pow(t, Interval::from_long(9, p)));
  LateStage out;
  out.has_plain_logs = true;
  out.log10_nu0 = log10(nu0);
  out.log10_delta0 = log10(delta0);
  out.neg_log10_sigma0 = -log10(sigma0);
  out.log10_log10_nu0 = log10(out.log10_nu0);
  out.log10_log10_delta0 = log10(out.log10_delta0);
  out.log10_neg_log10_sigma0 = log10(out.neg_log10_sigma0);
  return out;
}

DirectRoute direct_route(const mpq_class& r, const mpq_class& w, mpfr_prec_t p) {
  const mpq_class w2 = w * w;
  const Interval u = Q(qfrac(1, 4) - w2, p);
  const TalmorParts t = talmor_parts(r, p);
  DirectRoute d;
  d.cT = Q(64 * r * r, p) * pow(t.M, t.c_exp);
  d.rho1 = Q(1 + w, p) * d.cT;
  d.c12 = sqrt(sqr(d.rho1) - u);
  // rho1 - sqrt(rho1^2 - u) = u / (rho1 + sqrt(rho1^2 - u)): no cancellation.
  d.eta0 = atan(u / ((d.rho1 + d.c12) * sqrt(Q(w2 + qfrac(1, 4), p)))) / 2;
  d.m = Interval::from_long(1, p) / sqr(sin(d.eta0 / 8));
  return d;
}

Interval eta0_printed_form(const Interval& rho1, const mpq_class& w) {
  const mpfr_prec_t p = rho1.prec();
  const mpq_class w2 = w * w;
  return atan((rho1 - sqrt(sqr(rho1) + Q(w2 - qfrac(1, 4), p))) / sqrt(Q(w2 + qfrac(1, 4), p))) / 2;
}

Interval m_printed_form(const Interval& eta0) {
  const mpfr_prec_t p = eta0.prec();
  const Interval one = Interval::from_long(1, p);
  return Interval::from_long(2, p) / (one - cos(eta0 / 4));
}

ClaimConstants evaluate_claim_constants(const mpq_class& rho0, const mpq_class& omega0,
                                        int digits) {
  check_parameters(rho0, omega0);
  if (digits < 4 || digits > 100000)
    throw ParameterError("digits must lie in [4, 100000], got " + std::to_string(digits));
  const mpfr_prec_t p = working_precision(digits);
  const mpq_class& r = rho0;
  const mpq_class& w = omega0;
  const mpq_class w2 = w * w;
  const mpq_class r3 = r * r * r;

  const Interval one = Interval::from_long(1, p);
  const Interval lg2 = log10(Interval::from_long(2, p));
  const Interval one_m_4w2 = Q(1 - 4 * w2, p);
  const Interval u = Q(qfrac(1, 4) - w2, p);  // 1/4 - omega0^2 > 0

  ClaimConstants out;
  out.rho0 = r;
  out.omega0 = w;
  out.digits = digits;
  out.prec = p;
  auto put = [&](const char* name, Interval v) { out.values.emplace_back(name, std::move(v)); };

  // Claim 2.
  put("c2", sqrt(Q(1 - 2 * w2, p)));
  put("C2", one);
  // Claim 3.
  const Interval c3 = Q(1 / (4 * r3), p);
  const Interval C3 = Interval::pi(p);
  put("c3", c3);
  put("C3", C3);
  // Claim 4.
  put("c4", sqrt(one_m_4w2));
  put("C4", Q(1 + 2 * r * w2, p));
  // Claim 5: c5 = c3/24 = c3/(3 C^3) with C = 2;  C5 = C3 rho0^3/3 = C3/(3 c^3), c = 1/rho0.
  const Interval c5 = c3 / 24;
  put("c5", c5);
  put("C5", C3 * Q(r3 / 3, p));
  // Claim 6 (Talmor).
  const TalmorParts t = talmor_parts(r, p);
  put("tau", t.tau);
  put("M", t.M);
  put("c_exp", t.c_exp);
  const Interval log10_cT = log10(Q(64 * r * r, p)) + t.c_exp * log10(t.M);
  put("log10_cT", log10_cT);
  // Claim 7.
  const Interval log10_rho1 = log10(Q(1 + w, p)) + log10_cT;
  put("log10_rho1", log10_rho1);
  // Claim 8.
  const Interval log10_c8 = log10(one_m_4w2) / 2 - lg2 - log10_rho1;
  put("log10_c8", log10_c8);
  put("log10_C8", -log10_c8);
  // Claim 12 first (eta0 needs c12/rho1):  c12 = rho1 sqrt(1 - u/rho1^2).
  const Interval g = exp10(-2 * log10_rho1);  // 1/rho1^2 (outward on underflow)
  const Interval log10_c12 = log10_rho1 + log10p1(-(u * g)) / 2;
  // Claim 9: eta0 = atan(x)/2 with x = u / ((rho1 + c12) sqrt(omega0^2 + 1/4)).
  const Interval log10_x = log10(u) - log10(Q(w2 + qfrac(1, 4), p)) / 2 - log10_rho1 -
                           log10(one + sqrt(one - u * g));
  const Interval log10_eta0 = log10_x - lg2 + log10(atan_over_x(exp10(log10_x)));
  put("log10_eta0", log10_eta0);
  put("c9", Q((1 - w) / 2, p));
  put("C9", Q(2 / (1 - w), p));
  // Claim 10: m = 2/(1 - cos(eta0/4)) = 1/sin^2(y), y = eta0/8.
  const Interval log10_y = log10_eta0 - log10(Interval::from_long(8, p));
  const Interval log10_m = -2 * (log10_y + log10(sin_over_x(exp10(log10_y))));
  put("log10_m", log10_m);
  LateStage late = late_stage_log_route(log10_m, log10_rho1, log10_c12, c5, w, p);
  put("log10_log10_nu0", late.log10_log10_nu0);
  put("log10_log10_delta0", late.log10_log10_delta0);
  put("log10_c12", log10_c12);
  put("log10_c14", log10(Interval::from_long(8, p)) + log10_c12 - log10(c5));
  put("log10_neg_log10_sigma0", late.log10_neg_log10_sigma0);
  if (late.has_plain_logs) {
    out.extras.emplace_back("log10_nu0", late.log10_nu0);
    out.extras.emplace_back("log10_delta0", late.log10_delta0);
    out.extras.emplace_back("neg_log10_sigma0", late.neg_log10_sigma0);
  }
  for (const auto& kv : out.values)
    if (!kv.second.is_finite())
      throw std::runtime_error("enclosure of " + kv.first + " is not finite");
  return out;
}

}  // namespace sliverkit::constants
