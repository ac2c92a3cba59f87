// SPDX-License-Identifier: MIT
// A tetrahedron seen from an apex p over its face qrs, as in Sections 4 and 6 of the theory
// paper (Figs. 7, 10, 11): the distance D of p from the plane of qrs, the distance E of p
// from the normal line l through the orthocentre y of q^r^s^, the circumradius of qrs (the
// "Y" of Claims 5 and 14) and the orthocircle radius of q^r^s^ (the "Y" of Claims 12 and 13),
// named apart here, and the height H(P) of the orthocentre z above the plane (Claim 13).
//
// D and H are irrational in general (square roots), but D^2, E^2 and the product H(P) * D are
// rational, so Claim 13, H(P) = H(0) - P^2/(2D), is represented exactly as the affine law
//     H(P) D = H(0) D - P^2 / 2,        H(0) D = (D^2 + E^2 - Y^2) / 2.
#pragma once
#include "geometry/orthosphere.hpp"

namespace sliverkit::geometry {

template <class FT>
struct ApexFrame {
  FT D2;                     ///< D^2: squared distance of p from the plane of qrs
  FT E2;                     ///< E^2: squared distance of p from the line l (Claim 13)
  Sphere<FT> circumcircle;   ///< circumcircle of qrs: the "Y" of Claims 5, 14 (radius^2)
  Sphere<FT> orthocircle;    ///< orthocircle of q^r^s^: the "Y" of Claims 12, 13 (radius^2)
  FT HD0;                    ///< H(0) * D, Claim 13's constant term
  Vec3<FT> normal;           ///< n = (r - q) x (s - q), oriented so that (p - q) . n > 0

  /// H(P) * D = H(0) D - P^2 / 2 (Claim 13), exact for every weight P^2 of p.
  FT HD(const FT& P2) const { return FT(HD0 - P2 / FT(2)); }
  /// H(P)^2 = (H(P) D)^2 / D^2.
  FT H2(const FT& P2) const {
    const FT hd = HD(P2);
    return FT(hd * hd / D2);
  }
  /// Sign of H(P): positive when z lies on p's side of the plane of qrs.
  Sign H_sign(const FT& P2) const { return sign_of(HD(P2)); }
};

/// The apex frame of p over the weighted face q^ r^ s^.  The weight of p is not needed:
/// the frame is the affine law in P^2.  Degenerate if qrs is collinear or p lies in its plane.
template <class FT>
Outcome<ApexFrame<FT>> apex_frame(const Vec3<FT>& p, const WeightedPoint<FT>& q,
                                  const WeightedPoint<FT>& r, const WeightedPoint<FT>& s) {
  Vec3<FT> n = cross(r.point - q.point, s.point - q.point);
  const FT n2 = squared_norm(n);
  if (auto f = nonzero_failure(sign_of(n2)))
    return Outcome<ApexFrame<FT>>::failure(*f, "the face qrs is degenerate (collinear)");
  FT h = dot(p - q.point, n);
  const Sign hs = sign_of(h);
  if (auto f = nonzero_failure(hs))
    return Outcome<ApexFrame<FT>>::failure(*f, "the apex p lies in the plane of qrs");
  if (hs == Sign::negative) {
    n = FT(-1) * n;
    h = FT(-h);
  }
  auto ortho = orthocircle(q, r, s);
  auto circ = circumcircle(q.point, r.point, s.point);
  if (!ortho) return Outcome<ApexFrame<FT>>::failure(ortho.status(), ortho.reason());
  if (!circ) return Outcome<ApexFrame<FT>>::failure(circ.status(), circ.reason());
  const FT D2 = FT(h * h / n2);
  const FT py2 = squared_distance(p, ortho->point);
  ApexFrame<FT> f{D2, FT(py2 - D2), *circ, *ortho, FT(FT(py2 - ortho->weight) / FT(2)), n};
  return f;
}

/// H(P) * D computed directly from the orthosphere z of (p, P^2), q^, r^, s^ (no Claim 13):
/// ((z - q) . n)((p - q) . n) / |n|^2.  The independent side of Claim 13's exact check.
template <class FT>
Outcome<FT> height_times_distance(const WeightedPoint<FT>& p, const WeightedPoint<FT>& q,
                                  const WeightedPoint<FT>& r, const WeightedPoint<FT>& s) {
  auto z = orthosphere(p, q, r, s);
  if (!z) return Outcome<FT>::failure(z.status(), z.reason());
  const Vec3<FT> n = cross(r.point - q.point, s.point - q.point);
  return FT(dot(z->point - q.point, n) * dot(p.point - q.point, n) / squared_norm(n));
}

}  // namespace sliverkit::geometry
