// SPDX-License-Identifier: MIT
// Exact integer images of doubles: every finite double is m 2^k with an odd integer m.  With
// E the smallest k over a set of coordinates (and half of it over a set of weights), every
// coordinate is an integer in units of 2^E and every weight an integer in units of 2^(2E), so
// determinants and dot products become exact integer (mpz) polynomials, much faster than
// rational arithmetic.  Integer offsets o (periodic copies) are o 2^(-E) in those units.
#pragma once
#include <gmpxx.h>

#include <climits>
#include <cmath>

namespace sliverkit::geometry {

/// x = m 2^k with m odd; false for x = 0.  x must be finite.
inline bool decompose_double(double x, long& m, int& k) {
  if (x == 0) return false;
  int e;
  const double f = std::frexp(x, &e);  // x = f 2^e, 0.5 <= |f| < 1
  const long mm = static_cast<long>(std::ldexp(f, 53));
  const int tz = __builtin_ctzl(static_cast<unsigned long>(mm < 0 ? -mm : mm));
  m = mm >> tz;
  k = e - 53 + tz;
  return true;
}

class IntegerScaling {
 public:
  /// Registers a coordinate (unit 2^E must divide it).
  void coordinate(double x) {
    long m;
    int k;
    if (decompose_double(x, m, k) && k < E_) E_ = k;
  }
  /// Registers a weight (unit 2^(2E) must divide it).
  void weight(double w) {
    long m;
    int k;
    if (decompose_double(w, m, k)) {
      const int half = k >= 0 ? k / 2 : -((-k + 1) / 2);  // floor(k / 2)
      if (half < E_) E_ = half;
    }
  }
  /// Registers an integer offset (always representable once E <= 0).
  void offset() {
    if (E_ > 0) E_ = 0;
  }
  int exponent() const { return E_ == INT_MAX ? 0 : E_; }

  /// x / 2^(unit_power E), an integer.
  mpz_class integer(double x, int unit_power = 1) const {
    long m;
    int k;
    mpz_class z;
    if (!decompose_double(x, m, k)) return z;
    z = m;
    const long shift = static_cast<long>(k) - static_cast<long>(unit_power) * exponent();
    mpz_mul_2exp(z.get_mpz_t(), z.get_mpz_t(), static_cast<mp_bitcnt_t>(shift));
    return z;
  }
  /// The integer o / 2^E (requires E <= 0).
  mpz_class integer_offset(int o) const {
    mpz_class z = o;
    mpz_mul_2exp(z.get_mpz_t(), z.get_mpz_t(), static_cast<mp_bitcnt_t>(-exponent()));
    return z;
  }

 private:
  int E_ = INT_MAX;
};

}  // namespace sliverkit::geometry
