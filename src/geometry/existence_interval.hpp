// SPDX-License-Identifier: MIT
// The existence interval W_qrs of a tetrahedron pqrs as the weight P^2 of p varies
// (Section 6, "Weight pumping idea", Fig. 9; Claim 14): the weights for which the
// orthosphere of (p, P^2) q^ r^ s^ is empty of a given set of other weighted points,
// intersected with p's weight interval W(p) = [0, omega0^2 N(p)^2].
//
// Why it is an interval with rational end points: the orthocentre z(t), t = P^2, solves a
// linear system whose right-hand side is affine in t, so z(t) = z0 + t dz; and
//   pi(z(t)^, u^) = |z - u|^2 - Z^2 - U^2 = -2 z . (u - q) + |u|^2 - |q|^2 + Q^2 - U^2
// (using Z^2 = |z - q|^2 - Q^2) is affine in t.  Emptiness, pi >= 0 for every u, is an
// intersection of closed half-lines.
#pragma once
#include "geometry/orthosphere.hpp"

#include <optional>
#include <vector>

namespace sliverkit::geometry {

/// A closed interval of the real line with exact end points; either end may be infinite
/// (nullopt), and the interval may be empty.
template <class FT>
struct RealInterval {
  std::optional<FT> lo, hi;  ///< nullopt = -infinity / +infinity
  bool empty = false;

  static RealInterval whole() { return {}; }
  static RealInterval closed(FT a, FT b) { return RealInterval{std::move(a), std::move(b)}.normalised(); }

  bool contains(const FT& t) const {
    if (empty) return false;
    if (lo && sign_of(FT(t - *lo)) == Sign::negative) return false;
    if (hi && sign_of(FT(*hi - t)) == Sign::negative) return false;
    return true;
  }
  void raise_lo(const FT& a) {
    if (!lo || sign_of(FT(a - *lo)) == Sign::positive) lo = a;
    normalise();
  }
  void lower_hi(const FT& b) {
    if (!hi || sign_of(FT(*hi - b)) == Sign::positive) hi = b;
    normalise();
  }
  RealInterval intersect(const RealInterval& o) const {
    RealInterval r = *this;
    if (o.empty) r.empty = true;
    if (o.lo) r.raise_lo(*o.lo);
    if (o.hi) r.lower_hi(*o.hi);
    return r;
  }
  bool bounded() const { return lo.has_value() && hi.has_value(); }
  /// |W|: hi - lo, 0 when empty; requires bounded().
  FT width() const { return empty ? FT(0) : FT(*hi - *lo); }

 private:
  RealInterval normalised() const {
    RealInterval r = *this;
    r.normalise();
    return r;
  }
  void normalise() {
    if (lo && hi && sign_of(FT(*hi - *lo)) == Sign::negative) empty = true;
  }
};

/// The orthocentre of (p, t) q^ r^ s^ as an affine function of t = P^2: z(t) = z0 + t dz.
template <class FT>
struct OrthocentreLaw {
  Vec3<FT> z0, dz;
  Vec3<FT> at(const FT& t) const { return z0 + FT(t) * dz; }
};

template <class FT>
Outcome<OrthocentreLaw<FT>> orthocentre_law(const Vec3<FT>& p, const WeightedPoint<FT>& q,
                                            const WeightedPoint<FT>& r,
                                            const WeightedPoint<FT>& s) {
  // orthosphere() with a = (p, t): b_i = (|e_i|^2 - w_i + t)/2, so dz = (n1 + n2 + n3)/(2 det).
  auto z0 = orthosphere(WeightedPoint<FT>{p, FT(0)}, q, r, s);
  if (!z0) return Outcome<OrthocentreLaw<FT>>::failure(z0.status(), z0.reason());
  const Vec3<FT> e1 = q.point - p, e2 = r.point - p, e3 = s.point - p;
  const Vec3<FT> n1 = cross(e2, e3), n2 = cross(e3, e1), n3 = cross(e1, e2);
  const FT det = dot(e1, n1);
  return OrthocentreLaw<FT>{z0->point, FT(FT(1) / FT(FT(2) * det)) * (n1 + n2 + n3)};
}

/// pi(z(t)^, u^) = a + b t for the orthosphere of (p, t) q^ r^ s^ and a weighted point u^.
template <class FT>
struct AffineInWeight {
  FT a, b;
  FT at(const FT& t) const { return FT(a + b * t); }
};

template <class FT>
AffineInWeight<FT> power_distance_law(const OrthocentreLaw<FT>& law, const WeightedPoint<FT>& q,
                                      const WeightedPoint<FT>& u) {
  const Vec3<FT> uq = u.point - q.point;
  const FT c = FT(squared_norm(u.point) - squared_norm(q.point) + q.weight - u.weight);
  return {FT(FT(-2) * dot(law.z0, uq) + c), FT(FT(-2) * dot(law.dz, uq))};
}

/// W(p) = [0, omega0^2 N(p)^2] with N(p) the distance from p to the nearest other point of
/// `neighbours` (unweighted; Section 6).  Degenerate if a neighbour coincides with p or the
/// list is empty.
template <class FT>
Outcome<RealInterval<FT>> weight_interval(const Vec3<FT>& p,
                                          const std::vector<Vec3<FT>>& neighbours,
                                          const FT& omega0) {
  std::optional<FT> n2;
  for (const auto& x : neighbours) {
    const FT d2 = squared_distance(p, x);
    if (auto f = nonzero_failure(sign_of(d2)))
      return Outcome<RealInterval<FT>>::failure(*f, "a point coincides with p");
    if (!n2 || sign_of(FT(d2 - *n2)) == Sign::negative) n2 = d2;
  }
  if (!n2) return Outcome<RealInterval<FT>>::failure(Status::degenerate, "p has no neighbours");
  return RealInterval<FT>::closed(FT(0), FT(omega0 * omega0 * *n2));
}

template <class FT>
struct ExistenceInterval {
  RealInterval<FT> unrestricted;  ///< all real t with the orthosphere empty of `others`
  RealInterval<FT> weight;        ///< W(p) = [0, omega0^2 N(p)^2]
  RealInterval<FT> in_weight;     ///< W_qrs = unrestricted intersected with W(p)
  FT width() const { return in_weight.width(); }  ///< |W_qrs|
};

/// W_qrs for the tetrahedron (p, t) q^ r^ s^ with respect to `others` (weighted points other
/// than p, q, r, s; entries equal to q, r or s impose no constraint).  N(p) is taken over
/// q, r, s and `others`.  Degenerate if pqrs is coplanar or a point coincides with p.
template <class FT>
Outcome<ExistenceInterval<FT>> existence_interval(const Vec3<FT>& p, const WeightedPoint<FT>& q,
                                                  const WeightedPoint<FT>& r,
                                                  const WeightedPoint<FT>& s,
                                                  const std::vector<WeightedPoint<FT>>& others,
                                                  const FT& omega0) {
  using R = Outcome<ExistenceInterval<FT>>;
  auto law = orthocentre_law(p, q, r, s);
  if (!law) return R::failure(law.status(), law.reason());
  std::vector<Vec3<FT>> neighbours{q.point, r.point, s.point};
  RealInterval<FT> interval;
  for (const auto& u : others) {
    neighbours.push_back(u.point);
    const AffineInWeight<FT> f = power_distance_law(*law, q, u);
    // a + b t >= 0
    switch (sign_of(f.b)) {
      case Sign::positive: interval.raise_lo(FT(-f.a / f.b)); break;
      case Sign::negative: interval.lower_hi(FT(-f.a / f.b)); break;
      case Sign::zero:
        if (sign_of(f.a) == Sign::negative) interval.empty = true;
        else if (sign_of(f.a) == Sign::uncertain) return R::failure(Status::uncertain, "emptiness undecided");
        break;
      case Sign::uncertain: return R::failure(Status::uncertain, "half-line direction undecided");
    }
  }
  auto w = weight_interval(p, neighbours, omega0);
  if (!w) return R::failure(w.status(), w.reason());
  return ExistenceInterval<FT>{interval, *w, interval.intersect(*w)};
}

/// Direct emptiness test (no affine law): is the orthosphere of (p, t) q^ r^ s^ empty of
/// every weighted point of `others` (pi >= 0)?  The independent oracle for existence_interval.
template <class FT>
Outcome<bool> orthosphere_is_empty(const WeightedPoint<FT>& p, const WeightedPoint<FT>& q,
                                   const WeightedPoint<FT>& r, const WeightedPoint<FT>& s,
                                   const std::vector<WeightedPoint<FT>>& others) {
  auto z = orthosphere(p, q, r, s);
  if (!z) return Outcome<bool>::failure(z.status(), z.reason());
  for (const auto& u : others) {
    const Sign side = power_side(*z, u);
    if (side == Sign::uncertain) return Outcome<bool>::failure(Status::uncertain, "undecided");
    if (side == Sign::negative) return false;
  }
  return true;
}

}  // namespace sliverkit::geometry
