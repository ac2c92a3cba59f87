// SPDX-License-Identifier: MIT
#include "exudation/weight_choice.hpp"

#include <cmath>

namespace sliverkit::exudation {

using geometry::Exact;

std::optional<double> weight_inside(const Exact& lo, const Exact& hi) {
  if (!(lo < hi)) return std::nullopt;
  const double mid = geometry::nearest_double(Exact((lo + hi) / 2));
  if (Exact(mid) > lo && Exact(mid) < hi) return mid;
  double x = geometry::nearest_double(lo);
  while (!(Exact(x) > lo)) x = std::nextafter(x, HUGE_VAL);
  if (Exact(x) < hi) return x;
  return std::nullopt;
}

}  // namespace sliverkit::exudation
