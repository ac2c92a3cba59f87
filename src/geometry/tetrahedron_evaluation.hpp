// SPDX-License-Identifier: MIT
// Fused evaluation of everything the pumping engine asks of one tetrahedron pqrs with a
// moving apex weight t = P^2: the orthosphere at the current weight, Claim 13's law
// (H(0) D and D^2), the existence interval W_qrs against neighbouring weighted points, and
// sigma^2.  Same quantities as orthosphere(), apex_frame(), existence_interval() and
// tetra_quality() (the reference implementations, against which tests check it exactly),
// computed once from p-relative coordinates e_i = x_i - p and shared sub-expressions:
//   n_1 = e_2 x e_3, n_2 = e_3 x e_1, n_3 = e_1 x e_2,   det = e_1 . n_1,
//   n = n_1 + n_2 + n_3 = (r - q) x (s - q),             c_i = |e_i|^2 - w_i,
//   y(t) = (Y + t n) / (2 det)  with Y = sum c_i n_i     (orthocentre minus p),
//   Z^2(t) = |y(t)|^2 - t,      D^2 = det^2 / |n|^2,     H(0) D = (2 det^2 - Y.n) / (2 |n|^2),
//   det * pi(z(t)^, u^) = A_u + t B_u,  A_u = det c_u - Y.e_u,  B_u = det - n.e_u.
// The last line is why W_qrs is an intersection of half-lines with rational end points.
#pragma once
#include "geometry/existence_interval.hpp"
#include "geometry/tetra_quality.hpp"

#include <cmath>
#include <type_traits>
#include <vector>

namespace sliverkit::geometry {

template <class FT>
struct TetrahedronEvaluation {
  Sphere<FT> orthosphere;             ///< at p's current weight
  FT HD0;                             ///< H(0) D (Claim 13)
  FT D2;                              ///< D^2
  ExistenceInterval<FT> existence;    ///< W_qrs against the neighbours
  geometry::SignedSquare<FT> sigma;    ///< sigma = V / L^3
};

/// Fused evaluation for number type FT (double, or an exact type; not Interval: it compares
/// with operator<).  p's weight is t[0].weight.  Neighbours equal to q, r or s impose no
/// constraint (A = B = 0); N(p) is taken over q, r, s and the neighbours.
template <class FT>
Outcome<TetrahedronEvaluation<FT>> evaluate_tetrahedron(
    const std::array<WeightedPoint<FT>, 4>& t, const std::vector<WeightedPoint<FT>>& others,
    const FT& omega0) {
  using R = Outcome<TetrahedronEvaluation<FT>>;
  const Vec3<FT>& p = t[0].point;
  const Vec3<FT> e1 = t[1].point - p, e2 = t[2].point - p, e3 = t[3].point - p;
  const Vec3<FT> n1 = cross(e2, e3), n2 = cross(e3, e1), n3 = cross(e1, e2);
  const FT det = dot(e1, n1);
  if (auto f = nonzero_failure(sign_of(det))) return R::failure(*f, "the four centres are coplanar");
  const Vec3<FT> n = n1 + n2 + n3;
  const FT l1 = squared_norm(e1), l2 = squared_norm(e2), l3 = squared_norm(e3);
  const Vec3<FT> Y = FT(l1 - t[1].weight) * n1 + FT(l2 - t[2].weight) * n2 + FT(l3 - t[3].weight) * n3;
  const FT nn = squared_norm(n), Yn = dot(Y, n), det2 = FT(det * det);
  const FT P2 = t[0].weight;
  const FT inv2det = FT(1) / FT(FT(2) * det);
  const Vec3<FT> y = inv2det * (Y + P2 * n);
  TetrahedronEvaluation<FT> ev;
  ev.orthosphere = {p + y, FT(squared_norm(y) - P2)};
  ev.HD0 = FT(FT(FT(2) * det2 - Yn) / FT(FT(2) * nn));
  ev.D2 = FT(det2 / nn);
  // Existence interval: det * pi = A + t B >= 0 (times the sign of det).
  const bool flip = sign_of(det) == Sign::negative;
  FT n2min = l1 < l2 ? l1 : l2;
  if (l3 < n2min) n2min = l3;
  if constexpr (std::is_same_v<FT, double>) {
    // Floating point: branch-free min/max of the bounds -A/B (the signs of B are random,
    // branches on them mispredict); B = 0 selects no bound.
    double lo = -HUGE_VAL, hi = HUGE_VAL;
    bool empty = false;
    for (const auto& u : others) {
      const Vec3<FT> eu = u.point - p;
      const double lu = squared_norm(eu);
      if (lu == 0) return R::failure(Status::degenerate, "a point coincides with p");
      n2min = lu < n2min ? lu : n2min;
      double A = det * (lu - u.weight) - dot(Y, eu), B = det - dot(n, eu);
      A = flip ? -A : A;
      B = flip ? -B : B;
      const double tstar = -A / (B != 0 ? B : 1.0);
      lo = (B > 0 && tstar > lo) ? tstar : lo;
      hi = (B < 0 && tstar < hi) ? tstar : hi;
      empty |= (B == 0 && A < 0);
    }
    RealInterval<FT>& U = ev.existence.unrestricted;
    if (lo > -HUGE_VAL) U.lo = lo;
    if (hi < HUGE_VAL) U.hi = hi;
    U.empty = empty || lo > hi;
  } else {
    // Bounds kept as fractions num/den (den > 0) and compared by cross-multiplication: one
    // division per end point instead of one per neighbour.
    FT lo_num(0), lo_den(0), hi_num(0), hi_den(0);
    bool lo_set = false, hi_set = false, empty = false;
    for (const auto& u : others) {
      const Vec3<FT> eu = u.point - p;
      const FT lu = squared_norm(eu);
      if (auto f = nonzero_failure(sign_of(lu))) return R::failure(*f, "a point coincides with p");
      if (lu < n2min) n2min = lu;
      FT A = FT(det * FT(lu - u.weight) - dot(Y, eu)), B = FT(det - dot(n, eu));
      if (flip) {
        A = -A;
        B = -B;
      }
      const Sign sB = sign_of(B);
      if (sB == Sign::positive) {  // t >= -A/B
        if (!lo_set || FT(-A * lo_den) > FT(lo_num * B)) {
          lo_num = -A;
          lo_den = B;
          lo_set = true;
        }
      } else if (sB == Sign::negative) {  // t <= A/(-B)
        if (!hi_set || FT(A * hi_den) < FT(FT(-B) * hi_num)) {
          hi_num = A;
          hi_den = -B;
          hi_set = true;
        }
      } else if (sign_of(A) == Sign::negative) {
        empty = true;
      }
    }
    RealInterval<FT>& U = ev.existence.unrestricted;
    if (lo_set) U.lo = FT(lo_num / lo_den);
    if (hi_set) U.hi = FT(hi_num / hi_den);
    U.empty = empty || (lo_set && hi_set && FT(lo_num * hi_den) > FT(hi_num * lo_den));
  }
  ev.existence.weight = RealInterval<FT>::closed(FT(0), FT(omega0 * omega0 * n2min));
  ev.existence.in_weight = ev.existence.unrestricted.intersect(ev.existence.weight);
  // sigma^2 = det^2 / (36 L^6), L over the six edges of pqrs
  FT L2 = l1 < l2 ? l1 : l2;
  if (l3 < L2) L2 = l3;
  for (const FT& l : {squared_norm(e2 - e1), squared_norm(e3 - e1), squared_norm(e3 - e2)})
    if (l < L2) L2 = l;
  ev.sigma = {sign_of(det), FT(det2 / FT(FT(36) * L2 * L2 * L2))};
  return ev;
}

/// The exact evaluation on double inputs, computed with integers: every double is an integer
/// times 2^E for a common E, so all quantities above are integer polynomials (mpz) until the
/// final divisions.  Equal, value for value, to evaluate_tetrahedron<Exact> on the exact
/// values of the same doubles; several times faster.
Outcome<TetrahedronEvaluation<Exact>> evaluate_tetrahedron_exact(
    const std::array<WeightedPoint<double>, 4>& t, const std::vector<WeightedPoint<double>>& others,
    double omega0);

}  // namespace sliverkit::geometry
