// SPDX-License-Identifier: MIT
// Orthosphere of four weighted points and orthocircle of three (Section 3): the unique
// sphere (circle in the plane of the centres) orthogonal to all of them.  With zero
// weights these are the circumsphere and the circumcircle.
#pragma once
#include "geometry/outcome.hpp"
#include "geometry/power_distance.hpp"

namespace sliverkit::geometry {

/// Orthosphere (z, Z^2) of a^, b^, c^, d^: pi(z^, x^) = 0 for the four.  Z^2 may be negative
/// (imaginary radius).  Derivation: with y = z - a and e_i = x_i - a, orthogonality to x_i
/// and to a gives e_i . y = (|e_i|^2 - w_i + w_a) / 2 =: b_i, solved by Cramer's rule:
/// y = (b_1 e_2 x e_3 + b_2 e_3 x e_1 + b_3 e_1 x e_2) / det[e_1; e_2; e_3].
/// Degenerate iff the four centres are coplanar (including coincident centres).
template <class FT>
Outcome<Sphere<FT>> orthosphere(const WeightedPoint<FT>& a, const WeightedPoint<FT>& b,
                                const WeightedPoint<FT>& c, const WeightedPoint<FT>& d) {
  const Vec3<FT> e1 = b.point - a.point, e2 = c.point - a.point, e3 = d.point - a.point;
  const Vec3<FT> n1 = cross(e2, e3), n2 = cross(e3, e1), n3 = cross(e1, e2);
  const FT det = dot(e1, n1);
  if (auto f = nonzero_failure(sign_of(det)))
    return Outcome<Sphere<FT>>::failure(*f, "the four centres are coplanar");
  const FT two(2);
  const FT b1 = FT(squared_norm(e1) - b.weight + a.weight) / two;
  const FT b2 = FT(squared_norm(e2) - c.weight + a.weight) / two;
  const FT b3 = FT(squared_norm(e3) - d.weight + a.weight) / two;
  const FT inv = FT(1) / det;
  const Vec3<FT> y = FT(inv) * (FT(b1) * n1 + FT(b2) * n2 + FT(b3) * n3);
  return Sphere<FT>{a.point + y, FT(squared_norm(y) - a.weight)};
}

/// Orthocircle (z, Z^2) of a^, b^, c^: the circle in the plane of a, b, c orthogonal to the
/// three (Section 3, Fig. 5).  With u = b - a, v = c - a, n = u x v and y = z - a in the plane:
/// u . y = (|u|^2 - w_b + w_a)/2 =: b_u, v . y =: b_v, so y = (b_u v x n + b_v n x u)/|n|^2.
/// Degenerate iff the centres are collinear (including coincident centres).
template <class FT>
Outcome<Sphere<FT>> orthocircle(const WeightedPoint<FT>& a, const WeightedPoint<FT>& b,
                                const WeightedPoint<FT>& c) {
  const Vec3<FT> u = b.point - a.point, v = c.point - a.point;
  const Vec3<FT> n = cross(u, v);
  const FT n2 = squared_norm(n);
  if (auto f = nonzero_failure(sign_of(n2)))
    return Outcome<Sphere<FT>>::failure(*f, "the three centres are collinear");
  const FT two(2);
  const FT bu = FT(squared_norm(u) - b.weight + a.weight) / two;
  const FT bv = FT(squared_norm(v) - c.weight + a.weight) / two;
  const Vec3<FT> y = FT(FT(1) / n2) * (FT(bu) * cross(v, n) + FT(bv) * cross(n, u));
  return Sphere<FT>{a.point + y, FT(squared_norm(y) - a.weight)};
}

template <class FT>
WeightedPoint<FT> unweighted(const Vec3<FT>& p) {
  return {p, FT(0)};
}

/// Circumsphere (centre, squared circumradius) of the tetrahedron pqrs.
template <class FT>
Outcome<Sphere<FT>> circumsphere(const Vec3<FT>& p, const Vec3<FT>& q, const Vec3<FT>& r,
                                 const Vec3<FT>& s) {
  return orthosphere(unweighted(p), unweighted(q), unweighted(r), unweighted(s));
}

/// Circumcircle (centre in the plane, squared circumradius) of the triangle pqr.
template <class FT>
Outcome<Sphere<FT>> circumcircle(const Vec3<FT>& p, const Vec3<FT>& q, const Vec3<FT>& r) {
  return orthocircle(unweighted(p), unweighted(q), unweighted(r));
}

}  // namespace sliverkit::geometry
