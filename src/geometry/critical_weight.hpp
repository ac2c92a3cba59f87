// SPDX-License-Identifier: MIT
// The critical weight of a cell for a point (theory paper, Section 7): pi(p, c) =
// |p - z_c|^2 - Z_c^2, the power distance from p (weight 0) to the orthosphere (z_c, Z_c^2)
// of the cell c.  It is the weight P^2 at which p^ = (p, P^2) becomes orthogonal to that
// orthosphere: for P^2 < pi(p, c) the orthosphere is empty of p^ (c may stay), for
// P^2 > pi(p, c) c is in conflict with p^ and leaves the triangulation.  The prestar sweep
// of the pump (exudation/sweep.hpp) orders the cells it absorbs by it.
#pragma once
#include "geometry/outcome.hpp"
#include "geometry/vec3.hpp"

#include <array>

namespace sliverkit::geometry {

/// det of a 4x4 matrix, expanded along its last column (an explicit order of operations, so
/// that double and interval results do not depend on the compiler).
template <class FT>
FT det4(const std::array<std::array<FT, 4>, 4>& m) {
  const auto d3 = [&](int r0, int r1, int r2, int c0, int c1, int c2) {
    return FT(m[r0][c0] * (m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1]) -
              m[r0][c1] * (m[r1][c0] * m[r2][c2] - m[r1][c2] * m[r2][c0]) +
              m[r0][c2] * (m[r1][c0] * m[r2][c1] - m[r1][c1] * m[r2][c0]));
  };
  return FT(-m[0][3] * d3(1, 2, 3, 0, 1, 2) + m[1][3] * d3(0, 2, 3, 0, 1, 2) - m[2][3] * d3(0, 1, 3, 0, 1, 2) +
            m[3][3] * d3(0, 1, 2, 0, 1, 2));
}

/// pi(p, c) as a quotient num / den.  Derivation: with e_i = x_i - p, c_i = |e_i|^2 - w_i,
/// y = z_c - p and kappa = |y|^2 - Z_c^2 = pi(p, c), orthogonality of the orthosphere to x^_i,
/// |y - e_i|^2 - Z_c^2 - w_i = 0, reads 2 e_i . y - kappa = c_i: four linear equations in
/// (y, kappa), solved for kappa by Cramer's rule.  den = det[2 e_i | -1] is zero iff the four
/// centres are coplanar.  Written once for every number type (the interval types included:
/// the caller decides what an uncertain denominator means).
template <class FT>
void critical_weight_quotient(const Vec3<FT>& p, const std::array<WeightedPoint<FT>, 4>& cell, FT* num, FT* den) {
  std::array<std::array<FT, 4>, 4> a, ac;
  for (int i = 0; i < 4; ++i) {
    const Vec3<FT> e = cell[i].point - p;
    const FT ci = FT(squared_norm(e) - cell[i].weight);
    a[i] = {FT(2 * e.x), FT(2 * e.y), FT(2 * e.z), FT(-1)};
    ac[i] = {a[i][0], a[i][1], a[i][2], ci};
  }
  *den = det4(a);
  *num = det4(ac);
}

/// pi(p, c) = |p - z_c|^2 - Z_c^2 for the cell c = (x^_0, .., x^_3); degenerate iff the four
/// centres are coplanar (uncertain for interval types that cannot tell).  Equal, in exact
/// arithmetic, to power_distance((p, 0), orthosphere(c)) (a test checks it).
template <class FT>
Outcome<FT> critical_weight(const Vec3<FT>& p, const std::array<WeightedPoint<FT>, 4>& cell) {
  FT num, den;
  critical_weight_quotient(p, cell, &num, &den);
  if (auto f = nonzero_failure(sign_of(den))) return Outcome<FT>::failure(*f, "the four centres are coplanar");
  return FT(num / den);
}

}  // namespace sliverkit::geometry
