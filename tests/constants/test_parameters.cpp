// SPDX-License-Identifier: MIT
// The one home of the run-parameter ranges (constants/parameters.hpp): omega0 in (0, 1/2)
// and rho0 >= sqrt(6)/4, decided exactly on the rational or on the double as typed.
#include "constants/parameters.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace sliverkit::constants;

TEST_CASE("parameters: omega0_in_range is the open interval (0, 1/2), exactly", "[constants][parameters]") {
  CHECK(omega0_in_range(mpq_class(9, 20)));
  CHECK(omega0_in_range(mpq_class(1, 2) - mpq_class(1, 1000000000)));
  CHECK_FALSE(omega0_in_range(mpq_class(1, 2)));
  CHECK_FALSE(omega0_in_range(mpq_class(0)));
  CHECK_FALSE(omega0_in_range(mpq_class(-1, 10)));
}

TEST_CASE("parameters: check_omega0 and check_rho0 on doubles", "[constants][parameters]") {
  CHECK_NOTHROW(check_omega0(std::nextafter(0.5, 0.0), "--omega0"));
  CHECK_THROWS_WITH(check_omega0(0.5, "--omega0"), "--omega0 must lie in (0, 1/2)");
  CHECK_THROWS_AS(check_omega0(std::numeric_limits<double>::quiet_NaN()), ParameterError);
  CHECK_THROWS_AS(check_omega0(std::numeric_limits<double>::infinity()), ParameterError);
  // sqrt(6)/4 ~ 0.61237243569579: decided on the exact value of the double.
  CHECK(rho0_in_range(0.6124));
  CHECK_FALSE(rho0_in_range(0.6123));
  CHECK_FALSE(rho0_in_range(std::numeric_limits<double>::quiet_NaN()));
  CHECK_THROWS_WITH(check_rho0(0.5, "--ratio"), "--ratio must be at least sqrt(6)/4 ~ 0.6124");
}
