// SPDX-License-Identifier: MIT
// Test surfaces for the bounded pipeline, generated in memory: a unit cube (12 triangles, all
// eight corners cospherical: ties everywhere), a thin slab (needs protection splits), a
// jittered icosphere and a jittered torus (general position), a sharp wedge (its ties
// defeated bisection; coplanar flips mend them), and defective surfaces.
#pragma once
#include "bounded/surface.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

namespace sliverkit::testing {

using bounded::Surface;
using geometry::Vec3;

inline Surface box(double x, double y, double z) {
  Surface s;
  s.points = {{0, 0, 0}, {x, 0, 0}, {x, y, 0}, {0, y, 0}, {0, 0, z}, {x, 0, z}, {x, y, z}, {0, y, z}};
  s.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                 {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  return s;
}

/// Icosphere subdivided `levels` times, each vertex pushed radially by a factor in
/// 1 +- jitter/2 (seeded): no five vertices cospherical.
inline Surface icosphere(int levels, std::uint64_t seed, double jitter = 0.02) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  Surface s;
  s.points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
              {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : s.points) p = (1 / std::sqrt(squared_norm(p))) * p;
  s.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    const auto m = [&](int a, int b) {
      const auto k = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(k);
      if (it != mid.end()) return it->second;
      const auto p = 0.5 * (s.points[a] + s.points[b]);
      s.points.push_back((1 / std::sqrt(squared_norm(p))) * p);
      return mid[k] = static_cast<int>(s.points.size()) - 1;
    };
    std::vector<bounded::Triangle> next;
    for (const auto& f : s.triangles) {
      const int ab = m(f[0], f[1]), bc = m(f[1], f[2]), ca = m(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    s.triangles = next;
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (auto& p : s.points) p = (1 + jitter * u(rng)) * p;
  return s;
}

/// Torus (R, r) from an nu x nv grid, grid positions jittered by up to `jitter` (default a
/// tenth) of a step in u and v and the tube radius by 2 jitter % (seeded).  (Jitter of a third
/// of a step makes triangles so obtuse that edge bisection no longer converges.)
inline Surface torus(int nu, int nv, std::uint64_t seed, double R = 1.0, double r = 0.4, double jitter = 0.1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  Surface s;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double a = 2 * pi * (i + u(rng)) / nu, b = 2 * pi * (j + u(rng)) / nv;
      const double rr = r * (1 + 0.02 * u(rng));
      s.points.push_back({(R + rr * std::cos(b)) * std::cos(a), (R + rr * std::cos(b)) * std::sin(a), rr * std::sin(b)});
    }
  const auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}

/// The first torus(nu, nv, seed + k, R, r, jitter), k = 0, 1, ..., that the kit's surface
/// checks accept, checked (a third of a step of jitter can fold a triangle over: seed 3
/// self-intersects).
inline Surface valid_torus(int nu, int nv, std::uint64_t seed, double R, double r, double jitter) {
  for (int i = 0;; ++i) {
    try {
      return bounded::check_surface(torus(nu, nv, seed + i, R, r, jitter));
    } catch (const bounded::SurfaceError&) {
      if (i == 100) throw;
    }
  }
}

/// A triangular prism whose cross-section has an angle of `degrees` at an edge: two sheets of
/// the boundary meet at a sharp dihedral angle there.
inline Surface wedge(double degrees) {
  const double a = degrees * std::acos(-1.0) / 180;
  Surface s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {std::cos(a), std::sin(a), 0}, {0, 0, 1}, {1, 0, 1}, {std::cos(a), std::sin(a), 1}};
  s.triangles = {{0, 2, 1}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}, {2, 0, 3}, {2, 3, 5}};
  return s;
}

/// Distance from x to triangle abc (double; brute-force oracle, independent of the kit).
inline double distance_to_triangle(const Vec3<double>& x, const Vec3<double>& a, const Vec3<double>& b,
                                   const Vec3<double>& c) {
  const auto seg = [&](const Vec3<double>& p, const Vec3<double>& q) {
    const Vec3<double> d = q - p;
    const double t = std::clamp(dot(x - p, d) / std::max(dot(d, d), 1e-300), 0.0, 1.0);
    const Vec3<double> y{p.x + t * d.x, p.y + t * d.y, p.z + t * d.z};
    return std::sqrt(squared_norm(x - y));
  };
  const Vec3<double> n = cross(b - a, c - a);
  const double nn = dot(n, n);
  const double h = dot(x - a, n) / nn;
  const Vec3<double> y{x.x - h * n.x, x.y - h * n.y, x.z - h * n.z};  // projection on the plane
  const bool inside = dot(cross(b - a, y - a), n) >= 0 && dot(cross(c - b, y - b), n) >= 0 && dot(cross(a - c, y - c), n) >= 0;
  if (inside) return std::abs(h) * std::sqrt(nn);
  return std::min({seg(a, b), seg(b, c), seg(c, a)});
}

/// The largest distance from a vertex of `after` to the surface `before` (brute force).
inline double largest_distance(const Surface& before, const Surface& after) {
  double worst = 0;
  for (const auto& x : after.points) {
    double d = INFINITY;
    for (const auto& t : before.triangles)
      d = std::min(d, distance_to_triangle(x, before.points[t[0]], before.points[t[1]], before.points[t[2]]));
    worst = std::max(worst, d);
  }
  return worst;
}

}  // namespace sliverkit::testing
