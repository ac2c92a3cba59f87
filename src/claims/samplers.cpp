// SPDX-License-Identifier: MIT
#include "claims/samplers.hpp"

#include <cmath>

namespace sliverkit::claims {
namespace {

Exact dyadic(double x, int bits) {
  Exact q(static_cast<long>(std::llround(std::ldexp(x, bits))));
  q /= Exact(1) << bits;  // exact division: canonical
  return q;
}

double alpha_of(const Exact& rho0) { return std::asin(std::min(1.0, 0.5 / rho0.get_d())); }

/// Scales, rotates and translates in place (exact rational similarity).
void place(Rng& rng, std::vector<WPoint>& pts) {
  const auto R = random_rotation(rng);
  const Exact s = dyadic(rng.uniform(0.5, 2.0), 8);
  const Vec3<Exact> t{dyadic(rng.uniform(-1, 1), 10), dyadic(rng.uniform(-1, 1), 10),
                      dyadic(rng.uniform(-1, 1), 10)};
  for (auto& w : pts) w.point = t + s * rotate(R, w.point);
}

Exact lift(Rng& rng, int lo_bits, int hi_bits) {
  const int k = rng.uniform_int(lo_bits, hi_bits);
  mpz_class den = 1;
  den <<= k;
  return Exact(mpz_class(rng.coin() ? 1 : -1), den);  // +-2^-k, canonical as built
}

}  // namespace

Exact random_dyadic(Rng& rng, double lo, double hi, int bits) { return dyadic(rng.uniform(lo, hi), bits); }

std::array<Vec3<Exact>, 3> random_rotation(Rng& rng) {
  long a, b, c, d;
  do {
    a = rng.uniform_int(-6, 6), b = rng.uniform_int(-6, 6), c = rng.uniform_int(-6, 6),
    d = rng.uniform_int(-6, 6);
  } while (a == 0 && b == 0 && c == 0 && d == 0);
  const Exact n(a * a + b * b + c * c + d * d);
  const auto e = [&n](long v) { return Exact(Exact(v) / n); };
  return {Vec3<Exact>{e(a * a + b * b - c * c - d * d), e(2 * (b * c - a * d)), e(2 * (b * d + a * c))},
          Vec3<Exact>{e(2 * (b * c + a * d)), e(a * a - b * b + c * c - d * d), e(2 * (c * d - a * b))},
          Vec3<Exact>{e(2 * (b * d - a * c)), e(2 * (c * d + a * b)), e(a * a - b * b - c * c + d * d)}};
}

Vec3<Exact> rotate(const std::array<Vec3<Exact>, 3>& R, const Vec3<Exact>& v) {
  return {geometry::dot(R[0], v), geometry::dot(R[1], v), geometry::dot(R[2], v)};
}

Vec3<Exact> circle_point(double theta) {
  // t = tan(theta/2) on a 2^-30 grid; theta near pi maps to |t| large, fine for |t| < 2^20.
  double half = std::remainder(theta, 2 * M_PI) / 2;
  double tt = std::tan(half);
  if (std::fabs(tt) > 1e6) tt = tt > 0 ? 1e6 : -1e6;
  const Exact t = dyadic(tt, 30);
  const Exact d = 1 + t * t;
  return {Exact((1 - t * t) / d), Exact(2 * t / d), Exact(0)};
}

void assign_weights(Rng& rng, std::vector<WPoint>& pts, const Exact& omega0, int mode) {
  const Exact w2 = omega0 * omega0;
  for (size_t i = 0; i < pts.size(); ++i) {
    Exact n2 = -1;
    for (size_t j = 0; j < pts.size(); ++j) {
      if (i == j) continue;
      const Exact d2 = geometry::squared_distance(pts[i].point, pts[j].point);
      if (n2 < 0 || d2 < n2) n2 = d2;
    }
    const int m = mode >= 0 ? mode : rng.uniform_int(0, 2);
    if (m == 0) pts[i].weight = 0;
    else if (m == 1) pts[i].weight = w2 * n2;
    else pts[i].weight = dyadic(rng.uniform01(), 16) * w2 * n2;
  }
}

TriangleKind random_triangle_kind(Rng& rng) {
  const int k = rng.uniform_int(0, 3);
  return k == 0 ? TriangleKind::random : (k == 1 ? TriangleKind::obtuse_bound : TriangleKind::ratio_bound);
}

std::vector<WPoint> sample_triangle(Rng& rng, const Exact& rho0, TriangleKind kind) {
  const double a = alpha_of(rho0);
  for (int attempt = 0; attempt < 200; ++attempt) {
    std::vector<WPoint> pts(3);
    if (kind == TriangleKind::random || attempt > 100) {
      for (auto& w : pts)
        w.point = {random_dyadic(rng, 0, 1), random_dyadic(rng, 0, 1), random_dyadic(rng, 0, 1)};
    } else {
      // Arcs a1, a2, a3 between consecutive vertices; chord_i = 2 sin(a_i / 2) >= 1/rho0
      // iff a_i in [2 alpha, 2 pi - 2 alpha].  Hard cases sit at a_i = 2 alpha (1 + eps).
      const auto eps = [&rng] {
        return rng.coin() ? std::ldexp(1.0, -rng.uniform_int(8, 40)) : rng.uniform(0, 0.05);
      };
      const double a1 = 2 * a * (1 + eps());
      double a2;
      if (kind == TriangleKind::obtuse_bound) a2 = 2 * a * (1 + eps());
      else a2 = rng.uniform(2 * a, std::max(2 * a, 2 * M_PI - 2 * a - a1));
      const double th0 = rng.uniform(0, 2 * M_PI);
      pts[0].point = circle_point(th0);
      pts[1].point = circle_point(th0 + a1);
      pts[2].point = circle_point(th0 + a1 + a2);
      if (rng.coin()) std::swap(pts[0], pts[rng.uniform_int(1, 2)]);
      place(rng, pts);
    }
    if (check_ratio_property(pts, rho0).empty()) return pts;
  }
  // Fallback: an equilateral-like triangle always has Ratio Property for rho0 >= sqrt(6)/4.
  std::vector<WPoint> pts(3);
  pts[0].point = circle_point(0);
  pts[1].point = circle_point(2 * M_PI / 3);
  pts[2].point = circle_point(4 * M_PI / 3);
  return pts;
}

TetraKind random_tetra_kind(Rng& rng, bool allow_extreme) {
  const int k = rng.uniform_int(0, allow_extreme ? 9 : 8);
  if (k <= 1) return TetraKind::random;
  if (k <= 6) return TetraKind::sliver;
  if (k == 7) return TetraKind::near_regular;
  if (k == 8) return TetraKind::cap;
  return TetraKind::sliver_extreme;
}

std::vector<WPoint> sample_tetrahedron(Rng& rng, const Exact& rho0, TetraKind kind, int max_lift_bits) {
  const double a = alpha_of(rho0);
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::vector<WPoint> pts(4);
    switch (kind) {
      case TetraKind::random:
        for (auto& w : pts)
          w.point = {random_dyadic(rng, 0, 1), random_dyadic(rng, 0, 1), random_dyadic(rng, 0, 1)};
        break;
      case TetraKind::near_regular: {
        const int s[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
        const int bits = rng.uniform_int(3, 40);
        for (int i = 0; i < 4; ++i)
          pts[i].point = {Exact(s[i][0]) + lift(rng, bits, bits) * rng.uniform_int(0, 1),
                          Exact(s[i][1]) + lift(rng, bits, bits) * rng.uniform_int(0, 1),
                          Exact(s[i][2]) + lift(rng, bits, bits) * rng.uniform_int(0, 1)};
        place(rng, pts);
        break;
      }
      case TetraKind::sliver:
      case TetraKind::sliver_extreme: {
        // Four cocircular points, arcs >= 2 alpha (some at the bound), one lifted by 2^-k.
        double arcs[4], total = 0;
        for (double& x : arcs) {
          x = rng.coin(0.3) ? 2 * a * (1 + std::ldexp(1.0, -rng.uniform_int(6, 30)))
                            : rng.uniform(2 * a, M_PI / 2 + 0.6);
          total += x;
        }
        // Rescale the free arcs so the four sum to 2 pi (keeps each >= 2 alpha when possible).
        const double f = 2 * M_PI / total;
        double th = rng.uniform(0, 2 * M_PI);
        for (int i = 0; i < 4; ++i) {
          pts[i].point = circle_point(th);
          th += arcs[i] * f;
        }
        const int lo = kind == TetraKind::sliver_extreme ? max_lift_bits * 7 / 8 : 4;
        const int hi = kind == TetraKind::sliver_extreme ? max_lift_bits : std::min(60, max_lift_bits);
        const int lifted = rng.coin(0.75) ? 0 : rng.uniform_int(1, 3);
        pts[lifted].point.z += lift(rng, lo, std::max(lo, hi));
        // Extreme slivers stay axis-aligned: small coordinates, one 2^-k lift, so their
        // counterexamples print readably.
        if (kind != TetraKind::sliver_extreme) place(rng, pts);
        break;
      }
      case TetraKind::cap: {
        const double th = rng.uniform(0, 2 * M_PI);
        for (int i = 1; i < 4; ++i) pts[i].point = circle_point(th + (i - 1) * 2 * M_PI / 3 + rng.uniform(-0.4, 0.4));
        pts[0].point = {random_dyadic(rng, -0.2, 0.2), random_dyadic(rng, -0.2, 0.2), lift(rng, 4, 40)};
        place(rng, pts);
        return pts;  // caps usually violate Ratio Property: the caller decides
      }
    }
    if (kind == TetraKind::sliver_extreme) return pts;
    if (check_ratio_property(pts, rho0).empty()) return pts;
    if (kind == TetraKind::random && attempt > 30) kind = TetraKind::sliver;
  }
  // Fallback: the regular tetrahedron (X/L = sqrt(6)/4 <= rho0 always).
  std::vector<WPoint> pts(4);
  pts[0].point = {1, 1, 1};
  pts[1].point = {1, -1, -1};
  pts[2].point = {-1, 1, -1};
  pts[3].point = {-1, -1, 1};
  return pts;
}

}  // namespace sliverkit::claims
