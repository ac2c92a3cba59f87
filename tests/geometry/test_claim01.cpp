// SPDX-License-Identifier: MIT
// Claim 1 (Section 3, "Cross-sections"), verified exactly by RapidCheck:
//   if (p, P^2) is orthogonal to (z, Z^2), any plane through p cuts the two spheres in two
//   orthogonal circles;
// and its 2D consequence: all circles orthogonal to p^ and q^ meet the line pq in the same
// two points (their intersection quadratics coincide).
#include "geometry/orthosphere.hpp"
#include "support/exact_generators.hpp"

#include <rapidcheck/catch.h>

#include <catch2/catch.hpp>

using namespace sliverkit::geometry;
using sliverkit::testing::gen_point;
using sliverkit::testing::gen_rational;
using sliverkit::testing::gen_weighted_point;

namespace {

/// The circle in which the plane {x : (x - o) . m = 0} cuts the sphere (z, Z^2): centre v =
/// projection of z on the plane, squared radius V^2 = Z^2 - |z - v|^2 (negative = imaginary).
Sphere<Exact> plane_section(const Sphere<Exact>& sphere, const Vec3<Exact>& o, const Vec3<Exact>& m) {
  const Exact t = dot(sphere.point - o, m) / squared_norm(m);
  const Vec3<Exact> v = sphere.point - Exact(t) * m;
  return {v, Exact(sphere.weight - squared_distance(sphere.point, v))};
}

}  // namespace

TEST_CASE("Claim 1: a plane through p cuts orthogonal spheres in orthogonal circles", "[claim1][rapidcheck]") {
  rc::prop("arbitrary orthogonal pair, arbitrary plane through p", [] {
    const auto p = *gen_point();
    const auto z = *gen_point();
    const Exact Z2 = *gen_rational(32, 8);
    const auto m = *gen_point();
    RC_PRE(sign_of(squared_norm(m)) != Sign::zero);
    const WeightedPoint<Exact> ph{p, Exact(squared_distance(p, z) - Z2)};  // p^ orthogonal to z^
    const Sphere<Exact> zh{z, Z2};
    RC_ASSERT(sign_of(power_distance(ph, zh)) == Sign::zero);
    // The plane through p cuts p^ in (p, P^2) itself and z^ in (v, V^2).
    const Sphere<Exact> u = plane_section(ph, p, m), v = plane_section(zh, p, m);
    RC_ASSERT(u.point == p);
    RC_ASSERT(u.weight == ph.weight);
    RC_ASSERT(sign_of(power_distance(u, v)) == Sign::zero);
  });

  rc::prop("the orthosphere of p^q^r^s^ cut by the plane pqr is the orthocircle of p^q^r^", [] {
    const auto a = *gen_weighted_point(), b = *gen_weighted_point(), c = *gen_weighted_point(),
               d = *gen_weighted_point();
    const auto z = orthosphere(a, b, c, d);
    const auto y = orthocircle(a, b, c);
    RC_PRE(z.ok() && y.ok());
    // Claim 1 at a, b and c: the section circle is orthogonal to the three, so it is their
    // (unique) orthocircle.
    const Vec3<Exact> m = cross(b.point - a.point, c.point - a.point);
    const Sphere<Exact> section = plane_section(*z, a.point, m);
    RC_ASSERT(section.point == y->point);
    RC_ASSERT(section.weight == y->weight);
  });
}

TEST_CASE("Claim 1, 2D: circles orthogonal to p^ and q^ meet line pq in the same two points",
          "[claim1][rapidcheck]") {
  rc::prop("intersection quadratics of two orthocircles coincide", [] {
    const auto p = *gen_weighted_point(), q = *gen_weighted_point();
    const auto x1 = *gen_weighted_point(), x2 = *gen_weighted_point();
    const auto c1 = orthocircle(p, q, x1), c2 = orthocircle(p, q, x2);
    RC_PRE(c1.ok() && c2.ok());
    // Points p + lambda (q - p) on a circle (c, C^2): lambda^2 |d|^2 + 2 lambda (p - c).d +
    // |p - c|^2 - C^2 = 0.  Monic coefficients of both circles, and the prediction from p^, q^
    // alone: (Q^2 - P^2 - |d|^2)/|d|^2 and P^2/|d|^2.
    const Vec3<Exact> d = q.point - p.point;
    const Exact d2 = squared_norm(d);
    const auto monic = [&](const Sphere<Exact>& c) {
      return std::make_pair(Exact(2 * dot(p.point - c.point, d) / d2),
                            Exact((squared_distance(p.point, c.point) - c.weight) / d2));
    };
    const auto k1 = monic(*c1), k2 = monic(*c2);
    RC_ASSERT(k1 == k2);
    RC_ASSERT(k1.first == Exact((q.weight - p.weight - d2) / d2));
    RC_ASSERT(k1.second == Exact(p.weight / d2));
  });
}
