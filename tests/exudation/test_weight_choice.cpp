// SPDX-License-Identifier: MIT
// weight_inside: the chosen weight is a double strictly inside the open interval of exact
// end points (the midpoint when it is), none when no double lies strictly inside.
#include "exudation/weight_choice.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace sliverkit::exudation;
using sliverkit::geometry::Exact;

TEST_CASE("weight_inside: the midpoint, the double next above lo, or none", "[exudation][weight_choice]") {
  CHECK(weight_inside(Exact(0), Exact(1)) == 0.5);
  CHECK_FALSE(weight_inside(Exact(1), Exact(1)));  // empty
  CHECK_FALSE(weight_inside(Exact(2), Exact(1)));  // reversed
  const double x = 0.1;
  const double next = std::nextafter(x, 1.0);
  CHECK_FALSE(weight_inside(Exact(x), Exact(next)));  // adjacent doubles: nothing strictly between
  // An interval around x narrower than an ulp: its midpoint is x, the one double inside.
  const Exact lo = Exact(x) - Exact(std::ldexp(1.0, -80)), hi = Exact(x) + Exact(std::ldexp(1.0, -80));
  CHECK(weight_inside(lo, hi) == x);
  const Exact hi2 = Exact(next) + Exact(std::ldexp(1.0, -80));
  const auto two = weight_inside(Exact(x), hi2);  // only `next` lies strictly inside
  REQUIRE(two);
  CHECK(*two == next);
}

TEST_CASE("weight_inside: strictly inside on random narrow intervals", "[exudation][weight_choice]") {
  std::mt19937_64 rng(sliverkit::testing::test_seed("weight_inside"));
  std::uniform_real_distribution<double> u(0.0, 0.05);
  int found = 0;
  for (int i = 0; i < 20000; ++i) {
    const double a = u(rng);
    const Exact lo = Exact(a) + Exact(std::ldexp(static_cast<double>(rng() % 7), -60 - static_cast<int>(rng() % 8)));
    const Exact hi = lo + Exact(std::ldexp(1.0 + static_cast<double>(rng() % 5), -56 - static_cast<int>(rng() % 10)));
    const auto w = weight_inside(lo, hi);
    INFO("interval " << i);
    if (!w) continue;
    REQUIRE(Exact(*w) > lo);
    REQUIRE(Exact(*w) < hi);
    ++found;
  }
  CHECK(found > 1000);
}
