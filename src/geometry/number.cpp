// SPDX-License-Identifier: MIT
#include "geometry/number.hpp"

#include <mpfr.h>

namespace sliverkit::geometry {

double nearest_double(const Exact& x) {
  // mpq_get_d truncates; MPFR rounds correctly to nearest.
  mpfr_t t;
  mpfr_init2(t, 53);
  mpfr_set_q(t, x.get_mpq_t(), MPFR_RNDN);
  const double d = mpfr_get_d(t, MPFR_RNDN);
  mpfr_clear(t);
  return d;
}

}  // namespace sliverkit::geometry
