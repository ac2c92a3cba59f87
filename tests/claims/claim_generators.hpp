// SPDX-License-Identifier: MIT
// RapidCheck generators of exact configurations that satisfy the hypotheses of Claims 2-5,
// 12-14, built from small integers so counterexamples shrink toward readable rationals:
// cocircular points from rational circle parameters t = n/d, slivers lifted by 2^-k (k
// shrinks toward 1), weights as fractions f/16 of omega0^2 N^2 with the extremes 0 and 1
// drawn often.
#pragma once
#include "claims/claim_check.hpp"
#include "claims/samplers.hpp"
#include "support/exact_generators.hpp"

#include <rapidcheck.h>

namespace sliverkit::testing {

using claims::Configuration;
using claims::WPoint;

inline rc::Gen<int> gen_weight_sixteenths() {
  return rc::gen::weightedOneOf<int>({{2, rc::gen::just(0)}, {2, rc::gen::just(16)}, {3, rc::gen::inRange(0, 17)}});
}

/// Weights f_i/16 * omega0^2 N_i^2 (N_i the nearest other point): Weight Property [omega0].
inline void apply_weights(std::vector<WPoint>& pts, const std::vector<int>& sixteenths, const Exact& omega0) {
  for (size_t i = 0; i < pts.size(); ++i) {
    Exact n2 = -1;
    for (size_t j = 0; j < pts.size(); ++j)
      if (i != j) {
        const Exact d2 = geometry::squared_distance(pts[i].point, pts[j].point);
        if (n2 < 0 || d2 < n2) n2 = d2;
      }
    Exact f(sixteenths[i], 16);
    f.canonicalize();  // mpq_class(num, den) does not canonicalise (DESIGN.md pitfall)
    pts[i].weight = f * omega0 * omega0 * n2;
  }
}

/// Point of the unit circle in the plane z = 0 from the rational parameter t.
inline Vec3<Exact> rational_circle_point(const Exact& t) {
  const Exact d = 1 + t * t;
  return {Exact((1 - t * t) / d), Exact(2 * t / d), Exact(0)};
}

/// n points: either general rational points or exactly cocircular ones (rational circle
/// parameters), weighted or not.  For n = 4 the cocircular ones form a sliver whose apex
/// (point 0) is lifted by +-2^-k, k in [1, max_lift_bits].
inline rc::Gen<Configuration> gen_configuration(int n, const Exact& omega0, bool weighted, int max_lift_bits = 60) {
  return rc::gen::exec([=] {
    Configuration cf;
    cf.points.resize(n);
    const int mode = *rc::gen::inRange(0, 3);
    if (mode == 0) {
      for (auto& w : cf.points) w.point = *gen_point();
    } else {
      // Exactly cocircular, one point per quadrant of the circle parameter t = tan(theta/2):
      // t in (-inf, -1), (-1, 0), (0, 1), (1, inf) (the first n of them), so the points
      // stay apart and Ratio Property holds often; mode 2 keeps them nearer the bound.
      const auto unit = [] {
        Exact u(*rc::gen::inRange(0, 17), 16);
        u.canonicalize();
        return u;
      };
      std::vector<Exact> t{Exact(-1) - 4 * unit(), -unit(), unit(), Exact(1) + 4 * unit()};
      if (n == 3) t = {t[0], t[2], t[3]};
      for (int i = 0; i < n; ++i) cf.points[i].point = rational_circle_point(t[i]);
      if (n == 4) {
        const int k = *rc::gen::inRange(1, max_lift_bits + 1);
        mpz_class den = 1;
        den <<= k;
        cf.points[0].point.z = Exact(mpz_class(*rc::gen::element(1, -1)), den);
      }
      if (mode == 2) {
        // A rational similarity: the same shape elsewhere, at another scale.
        const Exact s = *gen_rational(8, 4);
        const Vec3<Exact> off = *gen_point();
        if (s != 0)
          for (auto& w : cf.points) w.point = off + s * w.point;
      }
    }
    if (weighted) {
      std::vector<int> f;
      for (int i = 0; i < n; ++i) f.push_back(*gen_weight_sixteenths());
      apply_weights(cf.points, f, omega0);
    }
    return cf;
  });
}

}  // namespace sliverkit::testing

namespace sliverkit::claims {
inline void showValue(const Configuration& c, std::ostream& os) { os << to_string(c); }
}  // namespace sliverkit::claims
