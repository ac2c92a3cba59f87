// SPDX-License-Identifier: MIT
// Seeded random weighted tetrahedra with double coordinates, for tests and benchmarks:
// well-shaped ones and nearly degenerate ones (slivers: four cocircular points, one lifted
// off their plane by 2^-k), weights within Weight Property [omega0] of the shortest edge.
#pragma once
#include "geometry/vec3.hpp"

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace sliverkit::geometry {

enum class ConfigurationKind { general, sliver, cap, coplanar };

struct RandomConfiguration {
  std::array<WeightedPoint<double>, 4> tet;   ///< (p, q, r, s); p is the apex
  std::vector<WeightedPoint<double>> others;  ///< nearby weighted points
};

class ConfigurationSampler {
 public:
  explicit ConfigurationSampler(std::uint64_t seed, double omega0 = 0.45)
      : rng_(seed), omega0_(omega0) {}

  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int uniform_int(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }
  std::mt19937_64& engine() { return rng_; }

  Vec3<double> point_in_box(double lo = 0.0, double hi = 1.0) {
    return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)};
  }

  /// A tetrahedron of the requested kind, with `n_others` weighted points around it.
  RandomConfiguration sample(ConfigurationKind kind, int n_others = 8) {
    RandomConfiguration c;
    std::array<Vec3<double>, 4> v;
    switch (kind) {
      case ConfigurationKind::general:
        for (auto& x : v) x = point_in_box();
        break;
      case ConfigurationKind::coplanar: {
        // Exactly coplanar doubles on a tilted plane z = d - a x - b y (small integers a, b;
        // x, y on a 2^-24 grid, so z is exact), where the plain-double determinant rounds.
        const double a = uniform_int(-3, 3), b = uniform_int(1, 3), d = uniform_int(0, 2);
        for (auto& x : v) {
          const double px = std::ldexp(uniform_int(0, 1 << 24), -24);
          const double py = std::ldexp(uniform_int(0, 1 << 24), -24);
          x = {px, py, d - a * px - b * py};
        }
        break;
      }
      case ConfigurationKind::sliver:
      case ConfigurationKind::cap: {
        // Points on the plane z = z0 (exactly coplanar in doubles), then one lifted by 2^-k.
        const double z0 = uniform(0.25, 0.75);
        for (int i = 0; i < 4; ++i) {
          const double a = uniform(0, 2 * M_PI), rad = kind == ConfigurationKind::cap && i == 3
                                                           ? uniform(0.0, 0.1)
                                                           : 0.4;
          const double ang = kind == ConfigurationKind::cap ? a : (i * M_PI / 2 + uniform(-0.3, 0.3));
          v[i] = {0.5 + rad * std::cos(ang), 0.5 + rad * std::sin(ang), z0};
        }
        const int k = uniform_int(8, 45);
        v[3].z += std::ldexp(uniform_int(0, 1) ? 1.0 : -1.0, -k);
        break;
      }
    }
    double l2 = HUGE_VAL;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) l2 = std::min(l2, squared_distance(v[i], v[j]));
    for (int i = 0; i < 4; ++i) c.tet[i] = {v[i], weight(l2)};
    for (int i = 0; i < n_others; ++i) {
      const Vec3<double> x = point_in_box(-0.25, 1.25);
      c.others.push_back({x, weight(l2)});
    }
    return c;
  }

 private:
  /// 0, the maximum omega0^2 l^2, or uniform in between (the extremes are the hard cases).
  double weight(double l2) {
    switch (uniform_int(0, 3)) {
      case 0: return 0.0;
      case 1: return omega0_ * omega0_ * l2;
      default: return uniform(0.0, omega0_ * omega0_ * l2);
    }
  }
  std::mt19937_64 rng_;
  double omega0_;
};

}  // namespace sliverkit::geometry
