// SPDX-License-Identifier: MIT
// Number types of the geometry core and the one question every algorithm asks of them:
// the sign of a quantity.  `mpq_class` decides exactly; `double` proposes; `Interval`
// (CGAL::Interval_nt, outward rounding) proposes with a certificate: when its sign is
// not certain the configuration is flagged as ill-conditioned instead of being answered.
#pragma once
#include <CGAL/Interval_nt.h>
#include <gmpxx.h>

#include <cmath>
#include <string>

namespace sliverkit::geometry {

using Exact = mpq_class;
using Interval = CGAL::Interval_nt<true>;  // self-protecting rounding mode

/// Sign of a quantity; `uncertain` only for interval types whose enclosure contains 0
/// without being {0}.
enum class Sign { negative = -1, zero = 0, positive = 1, uncertain = 2 };

inline Sign sign_of(double x) {
  return x > 0 ? Sign::positive : (x < 0 ? Sign::negative : Sign::zero);
}
inline Sign sign_of(const Exact& x) {
  const int s = sgn(x);
  return s > 0 ? Sign::positive : (s < 0 ? Sign::negative : Sign::zero);
}
/// Either kind of CGAL interval: Interval (rounding set by every operation) or
/// Interval_nt<false> (rounding set upward by the caller, CGAL::Protect_FPU_rounding).
template <bool Protected>
Sign sign_of(const CGAL::Interval_nt<Protected>& x) {
  if (x.inf() > 0) return Sign::positive;
  if (x.sup() < 0) return Sign::negative;
  if (x.inf() == 0 && x.sup() == 0) return Sign::zero;
  return Sign::uncertain;
}

inline int to_int(Sign s) { return s == Sign::uncertain ? 0 : static_cast<int>(s); }

inline double to_double(double x) { return x; }
inline double to_double(const Exact& x) { return x.get_d(); }  ///< truncates: for reports (Convert rounds)
inline double to_double(const Interval& x) { return CGAL::to_double(x); }

/// The double nearest to x (round to nearest, ties to even; MPFR: mpq_get_d truncates).
double nearest_double(const Exact& x);

/// Exact value of a double (every finite double is a dyadic rational).
inline Exact exact(double x) { return Exact(x); }

/// Conversion between the number types (exact -> double rounds to nearest,
/// double -> interval is a point interval).
template <class To> struct Convert;
template <> struct Convert<double> {
  static double from(double x) { return x; }
  static double from(const Exact& x) { return nearest_double(x); }
};
template <> struct Convert<Exact> {
  static Exact from(double x) { return Exact(x); }
  static Exact from(const Exact& x) { return x; }
};
template <> struct Convert<Interval> {
  static Interval from(double x) { return Interval(x); }
  static Interval from(const Exact& x) {
    // Tight enclosure of a rational: nearest double, widened to its neighbours when inexact.
    const double d = x.get_d();
    if (Exact(d) == x) return Interval(d);
    return Interval(std::nextafter(d, -HUGE_VAL), std::nextafter(d, HUGE_VAL));
  }
};

/// Canonical textual form of an exact rational ("-3/8", "5").
inline std::string to_string(const Exact& x) { return x.get_str(); }

}  // namespace sliverkit::geometry
