// SPDX-License-Identifier: MIT
// Exact comparisons the proof steps of Claims 1-5, 12-14 need when the printed statement has
// square roots: every quantity is kept as a rational square (X^2, Z^2, |x - z|^2, sigma^2),
// and a comparison such as Z <= X + |x - z| or cos(2 phi) <= kappa is decided by the sign
// of a + b sqrt(M) with rational a, b, M.  Ratios LHS/RHS are reported as log10 values
// computed from the exact rationals (no underflow: Claim 12's rho1 is about 10^830).
#pragma once
#include <gmpxx.h>

#include <cmath>
#include <limits>

namespace sliverkit::claims {

using Exact = mpq_class;

/// Sign of a + b sqrt(M) for M >= 0 (exact): -1, 0, +1.
inline int sign_a_plus_b_sqrt(const Exact& a, const Exact& b, const Exact& M) {
  const int sa = sgn(a), sb = sgn(b) * (sgn(M) > 0 ? 1 : 0);
  if (sb == 0) return sa;
  if (sa == 0) return sb;
  if (sa == sb) return sa;
  // Opposite signs: compare a^2 with b^2 M.
  const int c = cmp(Exact(a * a), Exact(b * b * M));
  return c == 0 ? 0 : (c > 0 ? sa : sb);
}

/// log10 |q| (q != 0), from the mantissas and exponents of numerator and denominator:
/// valid for rationals far outside the double range.
inline double log10_abs(const Exact& q) {
  if (sgn(q) == 0) return -std::numeric_limits<double>::infinity();
  long en = 0, ed = 0;
  const double mn = mpz_get_d_2exp(&en, q.get_num_mpz_t());
  const double md = mpz_get_d_2exp(&ed, q.get_den_mpz_t());
  return std::log10(std::fabs(mn / md)) + static_cast<double>(en - ed) * std::log10(2.0);
}

/// log10 of LHS/RHS from the squares LHS^2, RHS^2 (both >= 0): 0.5 log10(l2 / r2).
/// +inf if RHS is 0 and LHS is not, -inf if LHS is 0.
inline double log10_ratio_from_squares(const Exact& l2, const Exact& r2) {
  if (sgn(l2) <= 0) return -std::numeric_limits<double>::infinity();
  if (sgn(r2) <= 0) return std::numeric_limits<double>::infinity();
  return 0.5 * (log10_abs(l2) - log10_abs(r2));
}

/// log10 of LHS/RHS from positive rationals (LHS <= 0 gives -inf, RHS <= 0 gives +inf).
inline double log10_ratio(const Exact& l, const Exact& r) {
  if (sgn(l) <= 0) return -std::numeric_limits<double>::infinity();
  if (sgn(r) <= 0) return std::numeric_limits<double>::infinity();
  return log10_abs(l) - log10_abs(r);
}

}  // namespace sliverkit::claims
