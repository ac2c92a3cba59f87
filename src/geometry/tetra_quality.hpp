// SPDX-License-Identifier: MIT
// Shape measures of a tetrahedron pqrs, exact when FT is exact (Section 2 and 4 of the theory
// paper; Section 2 of the experimental paper).  None depends on the weights.
//  - signed volume V (as 6V = det[q-p; r-p; s-p]), shortest edge L (as L^2);
//  - sigma = V/L^3, exact as the signed square sigma^2 = V^2/L^6 with the sign of V;
//  - radius-edge ratio X/L (Ratio Property [rho0]) as X^2/L^2;
//  - the six dihedral angles, exact as sin^2 and the sign of cos.  At edge ab with the other
//    vertices c, d, n1 = (b-a) x (c-a), n2 = (b-a) x (d-a):  cos = n1.n2 / (|n1||n2|),
//    sin^2 = det^2 |b-a|^2 / (|n1|^2 |n2|^2) with det = det[b-a; c-a; d-a].
//    Two "minimum dihedral" conventions (DESIGN.md): the true minimum angle (experimental
//    paper, zeta) and min over edges of min(theta, 180 - theta) (CGAL's exuder, "folded").
#pragma once
#include "geometry/enum_names.hpp"
#include "geometry/orthosphere.hpp"

#include <array>
#include <cmath>

namespace sliverkit::geometry {


/// x = sign * sqrt(square), for quantities that are exact only as squares.
template <class FT>
struct SignedSquare {
  Sign sign;
  FT square;
  double to_double() const {
    return geometry::to_int(sign) * std::sqrt(geometry::to_double(square));
  }
};

/// A dihedral angle theta in (0, pi), exact as sin^2(theta) and the sign of cos(theta).
template <class FT>
struct DihedralAngle {
  FT sin2;
  Sign cos_sign;
  /// theta in degrees (for reports; not used for decisions).
  double degrees() const {
    const double s2 = geometry::to_double(sin2);
    const double c = geometry::to_int(cos_sign) * std::sqrt(std::max(0.0, 1.0 - s2));
    return std::atan2(std::sqrt(std::max(0.0, s2)), c) * 180.0 / M_PI;
  }
  /// min(theta, 180 - theta) in degrees.
  double folded_degrees() const {
    const double d = degrees();
    return std::min(d, 180.0 - d);
  }
  /// Signed cos^2: theta_a < theta_b  iff  key_a > key_b (cos decreases on (0, pi)).
  FT cos2_signed() const { return FT(FT(geometry::to_int(cos_sign)) * FT(FT(1) - sin2)); }
};

enum class DihedralConvention {
  true_angle,  ///< min over edges of theta (experimental paper's zeta)
  folded,      ///< min over edges of min(theta, 180 - theta) (CGAL's exuder)
};

/// "true" and "folded" (stats --convention, the statistics' JSON).
inline constexpr std::array<EnumName<DihedralConvention>, 2> kDihedralConventionNames{{
    {DihedralConvention::true_angle, "true"}, {DihedralConvention::folded, "folded"}}};

inline const char* to_string(DihedralConvention c) { return name_of(kDihedralConventionNames, c); }

/// Exact comparison of two dihedral angles in a convention; returns the sign of a - b.
/// Folded angles lie in (0, 90], where sin is increasing: compare sin^2.
template <class FT>
Sign compare_angles(const DihedralAngle<FT>& a, const DihedralAngle<FT>& b,
                    DihedralConvention conv) {
  if (conv == DihedralConvention::folded) return sign_of(FT(a.sin2 - b.sin2));
  return sign_of(FT(b.cos2_signed() - a.cos2_signed()));
}

/// Edges of a tetrahedron (vertex indices 0..3) and, for each, the two other vertices.
inline constexpr std::array<std::array<int, 4>, 6> kEdges{{
    {0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}}};

template <class FT>
struct TetraQuality {
  FT volume6;                 ///< 6V, signed: positive iff (p, q, r, s) is positively oriented
  FT shortest_edge2;          ///< L^2
  int shortest_edge;          ///< index into kEdges of a shortest edge (first one)
  FT circumradius2;           ///< X^2
  SignedSquare<FT> sigma;     ///< sigma = V / L^3 (theory paper), as sign and sigma^2
  FT radius_edge2;            ///< (X/L)^2 (Ratio Property)
  std::array<DihedralAngle<FT>, 6> dihedral;  ///< at the edges kEdges

  /// Index into kEdges of the smallest dihedral angle in the convention (first on ties).
  int min_dihedral_edge(DihedralConvention conv) const {
    int best = 0;
    for (int e = 1; e < 6; ++e)
      if (compare_angles(dihedral[e], dihedral[best], conv) == Sign::negative) best = e;
    return best;
  }
  const DihedralAngle<FT>& min_dihedral(DihedralConvention conv) const {
    return dihedral[min_dihedral_edge(conv)];
  }
  double min_dihedral_degrees(DihedralConvention conv) const {
    const auto& a = min_dihedral(conv);
    return conv == DihedralConvention::folded ? a.folded_degrees() : a.degrees();
  }
};

/// All shape measures of pqrs.  Degenerate if pqrs is coplanar (then no angle, no radius).
template <class FT>
Outcome<TetraQuality<FT>> tetra_quality(const std::array<Vec3<FT>, 4>& v) {
  using R = Outcome<TetraQuality<FT>>;
  const FT det = geometry::det3(v[1] - v[0], v[2] - v[0], v[3] - v[0]);
  const Sign ds = sign_of(det);
  if (auto f = geometry::nonzero_failure(ds)) return R::failure(*f, "the tetrahedron is flat (coplanar vertices)");
  auto circ = geometry::circumsphere(v[0], v[1], v[2], v[3]);
  if (!circ) return R::failure(circ.status(), circ.reason());
  TetraQuality<FT> t{det, FT(0), 0, circ->weight, {ds, FT(0)}, FT(0), {}};
  for (int e = 0; e < 6; ++e) {
    const auto& k = kEdges[e];
    const Vec3<FT> ab = v[k[1]] - v[k[0]];
    const FT l2 = squared_norm(ab);
    if (e == 0 || sign_of(FT(l2 - t.shortest_edge2)) == Sign::negative) {
      t.shortest_edge2 = l2;
      t.shortest_edge = e;
    }
    const Vec3<FT> n1 = cross(ab, v[k[2]] - v[k[0]]), n2 = cross(ab, v[k[3]] - v[k[0]]);
    // det[ab; c-a; d-a] = +-det (a permutation of the vertices), so det^2 serves every edge.
    t.dihedral[e] = {FT(det * det * l2 / (squared_norm(n1) * squared_norm(n2))),
                     sign_of(dot(n1, n2))};
  }
  const FT L6 = FT(t.shortest_edge2 * t.shortest_edge2 * t.shortest_edge2);
  t.sigma.square = FT(det * det / (FT(36) * L6));
  t.radius_edge2 = FT(t.circumradius2 / t.shortest_edge2);
  return t;
}

}  // namespace sliverkit::geometry
