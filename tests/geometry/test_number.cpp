// SPDX-License-Identifier: MIT
// geometry/number.hpp: the conversions between the number types.  exact -> double rounds to
// nearest (ties to even), as the header says; mpq_get_d would truncate.
#include "geometry/number.hpp"
#include "geometry/vec3.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using sliverkit::geometry::Convert;
using sliverkit::geometry::Exact;
using sliverkit::geometry::Interval;
using sliverkit::geometry::nearest_double;

namespace {
// 2^-k exactly.
Exact two_to_minus(unsigned k) {
  mpz_class d = 1;
  d <<= k;
  return Exact(mpz_class(1), d);
}
}  // namespace

TEST_CASE("nearest_double rounds to nearest, ties to even", "[geometry][number]") {
  const Exact ulp = two_to_minus(52);  // the spacing of doubles in [1, 2)
  CHECK(nearest_double(Exact(1) + ulp * Exact(3, 4)) == std::nextafter(1.0, 2.0));  // 0.75 ulp up
  CHECK(nearest_double(Exact(1) + ulp * Exact(1, 4)) == 1.0);                        // 0.25 ulp: down
  CHECK(nearest_double(Exact(1) + ulp / 2) == 1.0);                                  // tie: to even (1.0)
  CHECK(nearest_double(Exact(1) + ulp * Exact(3, 2)) == 1.0 + 2 * 0x1p-52);          // tie: to even
  CHECK(nearest_double(-(Exact(1) + ulp * Exact(3, 4))) == -std::nextafter(1.0, 2.0));
  CHECK(nearest_double(Exact(1, 3)) == 1.0 / 3.0);  // IEEE division rounds to nearest too
  CHECK(nearest_double(Exact(2, 3)) == 2.0 / 3.0);
}

TEST_CASE("Convert<double> from an exact rational rounds to nearest", "[geometry][number]") {
  const Exact ulp = two_to_minus(52);
  const Exact x = Exact(1) + ulp * Exact(3, 4);
  // Truncation (mpq_get_d) would give 1.0, 0.75 ulp away; the nearest double is 0.25 ulp away.
  CHECK(Convert<double>::from(x) == std::nextafter(1.0, 2.0));
  CHECK(Convert<double>::from(-x) == -std::nextafter(1.0, 2.0));
  CHECK(Convert<double>::from(Exact(2, 3)) == 2.0 / 3.0);
  // An exactly representable value is returned as is.
  CHECK(Convert<double>::from(Exact(0.1)) == 0.1);
  // The interval enclosure contains the exact value and is at most two ulps wide.
  const Interval iv = Convert<Interval>::from(x);
  CHECK(Exact(iv.inf()) <= x);
  CHECK(x <= Exact(iv.sup()));
  CHECK(iv.sup() <= std::nextafter(std::nextafter(iv.inf(), 2.0), 2.0));
}
