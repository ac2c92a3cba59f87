// SPDX-License-Identifier: MIT
// Power distance and orthogonality of weighted points (Section 3, "Weighted points and
// distance").
#pragma once
#include "geometry/vec3.hpp"

namespace sliverkit::geometry {

/// pi(x^, y^) = |x - y|^2 - X^2 - Y^2: the squared weighted distance ||x^ - y^||^2.
/// Zero iff the spheres are orthogonal; positive iff x^ is "outside" y^ (for the
/// orthosphere of a tetrahedron: the sphere is empty of x^ when pi >= 0).
template <class FT>
FT power_distance(const WeightedPoint<FT>& a, const WeightedPoint<FT>& b) {
  return FT(squared_distance(a.point, b.point) - a.weight - b.weight);
}

/// Sign of pi(a^, b^): Sign::zero means a^ and b^ are orthogonal.
template <class FT>
Sign power_side(const WeightedPoint<FT>& a, const WeightedPoint<FT>& b) {
  return sign_of(power_distance(a, b));
}

}  // namespace sliverkit::geometry
