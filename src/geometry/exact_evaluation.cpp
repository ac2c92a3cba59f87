// SPDX-License-Identifier: MIT
// evaluate_tetrahedron_exact: the fused evaluation in integer arithmetic (see the header of
// tetrahedron_evaluation.hpp for the formulas).  Every finite double is m 2^k with an integer
// m; with E = the smallest such k over the coordinates (and half of it over the weights),
// coordinates are integers in units of 2^E and weights integers in units of 2^(2E), so the
// determinants and dot products are exact mpz polynomials and only the few final results are
// turned into rationals.
#include "geometry/integer_scaling.hpp"
#include "geometry/tetrahedron_evaluation.hpp"

#include <climits>
#include <cmath>
#include <stdexcept>

namespace sliverkit::geometry {
namespace {

struct ZVec {
  mpz_class x, y, z;
};
inline ZVec sub(const ZVec& a, const ZVec& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline ZVec cross(const ZVec& a, const ZVec& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline mpz_class dot(const ZVec& a, const ZVec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

/// num / den * 2^(power), canonical.
Exact rational(const mpz_class& num, const mpz_class& den, long power) {
  Exact q(num, den);
  q.canonicalize();
  if (power > 0) mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(power));
  if (power < 0) mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-power));
  return q;
}

/// A bound -A/B of the existence interval kept as a fraction num/den with den > 0.
struct Bound {
  mpz_class num, den;
  bool set = false;
};

}  // namespace

Outcome<TetrahedronEvaluation<Exact>> evaluate_tetrahedron_exact(
    const std::array<WeightedPoint<double>, 4>& t, const std::vector<WeightedPoint<double>>& others,
    double omega0) {
  using R = Outcome<TetrahedronEvaluation<Exact>>;
  IntegerScaling sc;
  const auto scan = [&](const WeightedPoint<double>& w) {
    if (!std::isfinite(w.point.x) || !std::isfinite(w.point.y) || !std::isfinite(w.point.z) ||
        !std::isfinite(w.weight))
      throw std::invalid_argument("evaluate_tetrahedron_exact: non-finite input");
    sc.coordinate(w.point.x);
    sc.coordinate(w.point.y);
    sc.coordinate(w.point.z);
    sc.weight(w.weight);
  };
  for (const auto& w : t) scan(w);
  for (const auto& w : others) scan(w);
  const auto P = [&](const Vec3<double>& v) {
    return ZVec{sc.integer(v.x, 1), sc.integer(v.y, 1), sc.integer(v.z, 1)};
  };
  const ZVec p = P(t[0].point);
  const ZVec e1 = sub(P(t[1].point), p), e2 = sub(P(t[2].point), p), e3 = sub(P(t[3].point), p);
  const ZVec n1 = cross(e2, e3), n2 = cross(e3, e1), n3 = cross(e1, e2);
  const mpz_class det = dot(e1, n1);
  if (sgn(det) == 0) return R::failure(Status::degenerate, "the four centres are coplanar");
  const ZVec n{n1.x + n2.x + n3.x, n1.y + n2.y + n3.y, n1.z + n2.z + n3.z};
  const mpz_class l1 = dot(e1, e1), l2 = dot(e2, e2), l3 = dot(e3, e3);
  const mpz_class c1 = l1 - sc.integer(t[1].weight, 2), c2 = l2 - sc.integer(t[2].weight, 2),
                  c3 = l3 - sc.integer(t[3].weight, 2);
  const ZVec Y{c1 * n1.x + c2 * n2.x + c3 * n3.x, c1 * n1.y + c2 * n2.y + c3 * n3.y,
               c1 * n1.z + c2 * n2.z + c3 * n3.z};
  const mpz_class nn = dot(n, n), Yn = dot(Y, n), det2 = det * det;
  const mpz_class P2 = sc.integer(t[0].weight, 2);
  const long E = sc.exponent();

  TetrahedronEvaluation<Exact> ev;
  // Orthosphere: z = p + (Y + P2 n) / (2 det);  Z^2 = (|Y + P2 n|^2 - 4 det^2 P2) / (4 det^2).
  const ZVec Yt{Y.x + P2 * n.x, Y.y + P2 * n.y, Y.z + P2 * n.z};
  const mpz_class twodet = 2 * det;
  ev.orthosphere.point = {rational(p.x * twodet + Yt.x, twodet, E), rational(p.y * twodet + Yt.y, twodet, E),
                          rational(p.z * twodet + Yt.z, twodet, E)};
  ev.orthosphere.weight = rational(dot(Yt, Yt) - 4 * det2 * P2, 4 * det2, 2 * E);
  ev.HD0 = rational(2 * det2 - Yn, 2 * nn, 2 * E);
  ev.D2 = rational(det2, nn, 2 * E);

  // Existence interval: det * pi = A + t B >= 0 after multiplying by sign(det).
  const bool flip = sgn(det) < 0;
  mpz_class n2min = l1 < l2 ? l1 : l2;
  if (l3 < n2min) n2min = l3;
  Bound lo, hi;
  bool empty = false;
  mpz_class A, B;
  for (const auto& u : others) {
    const ZVec eu = sub(P(u.point), p);
    const mpz_class lu = dot(eu, eu);
    if (sgn(lu) == 0) return R::failure(Status::degenerate, "a point coincides with p");
    if (lu < n2min) n2min = lu;
    A = det * (lu - sc.integer(u.weight, 2)) - dot(Y, eu);
    B = det - dot(n, eu);
    if (flip) {
      A = -A;
      B = -B;
    }
    const int sB = sgn(B);
    if (sB > 0) {  // t >= -A/B
      if (!lo.set || (-A) * lo.den > lo.num * B) {
        lo.num = -A;
        lo.den = B;
        lo.set = true;
      }
    } else if (sB < 0) {  // t <= -A/B = A/(-B)
      if (!hi.set || A * hi.den < hi.num * (-B)) {
        hi.num = A;
        hi.den = -B;
        hi.set = true;
      }
    } else if (sgn(A) < 0) {
      empty = true;
    }
  }
  RealInterval<Exact>& U = ev.existence.unrestricted;
  if (lo.set) U.lo = rational(lo.num, lo.den, 2 * E);
  if (hi.set) U.hi = rational(hi.num, hi.den, 2 * E);
  U.empty = empty || (lo.set && hi.set && lo.num * hi.den > hi.num * lo.den);
  const Exact w0(omega0);
  ev.existence.weight = RealInterval<Exact>::closed(Exact(0), Exact(w0 * w0 * rational(n2min, 1, 2 * E)));
  ev.existence.in_weight = U.intersect(ev.existence.weight);

  mpz_class L2 = l1 < l2 ? l1 : l2;
  if (l3 < L2) L2 = l3;
  for (const ZVec& d : {sub(e2, e1), sub(e3, e1), sub(e3, e2)}) {
    const mpz_class l = dot(d, d);
    if (l < L2) L2 = l;
  }
  ev.sigma = {flip ? Sign::negative : Sign::positive, rational(det2, 36 * L2 * L2 * L2, 0)};
  return ev;
}

}  // namespace sliverkit::geometry
