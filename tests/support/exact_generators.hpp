// SPDX-License-Identifier: MIT
// RapidCheck generators of exact rational configurations.  Values are built from small
// integers (numerator / denominator), so RapidCheck shrinks counterexamples towards small,
// readable rationals.
#pragma once
#include "geometry/vec3.hpp"

#include <ostream>

#include <rapidcheck.h>

namespace sliverkit::testing {

using geometry::Exact;
using geometry::Vec3;
using geometry::WeightedPoint;

inline rc::Gen<Exact> gen_rational(int max_num = 64, int max_den = 16) {
  return rc::gen::map(
      rc::gen::pair(rc::gen::inRange(-max_num, max_num + 1), rc::gen::inRange(1, max_den + 1)),
      [](std::pair<int, int> nd) {
        Exact q(nd.first, nd.second);
        q.canonicalize();
        return q;
      });
}

inline rc::Gen<Vec3<Exact>> gen_point() {
  return rc::gen::apply([](Exact x, Exact y, Exact z) { return Vec3<Exact>{x, y, z}; },
                        gen_rational(), gen_rational(), gen_rational());
}

/// Weighted point with weight in [-w, w] (negative = imaginary radius, allowed by Section 3).
inline rc::Gen<WeightedPoint<Exact>> gen_weighted_point(int max_weight_num = 32) {
  return rc::gen::apply([](Vec3<Exact> p, Exact w) { return WeightedPoint<Exact>{p, w}; },
                        gen_point(), gen_rational(max_weight_num, 8));
}

}  // namespace sliverkit::testing

namespace sliverkit::geometry {
inline std::ostream& operator<<(std::ostream& os, const Vec3<Exact>& v) {
  return os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
}
inline std::ostream& operator<<(std::ostream& os, const WeightedPoint<Exact>& w) {
  return os << "(" << w.point << ", w=" << w.weight << ")";
}
// RapidCheck prints counterexamples through showValue (found by ADL).
inline void showValue(const Vec3<Exact>& v, std::ostream& os) { os << v; }
inline void showValue(const WeightedPoint<Exact>& w, std::ostream& os) { os << w; }
}  // namespace sliverkit::geometry
