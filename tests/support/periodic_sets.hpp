// SPDX-License-Identifier: MIT
// Refined random periodic point sets (generated, then refined to a radius-edge ratio) and
// their Delaunay triangulations, for the tests of the engines that work on them.
#pragma once
#include "geometry/number.hpp"
#include "geometry/vec3.hpp"
#include "pointsets/generators.hpp"
#include "triangulation/periodic_triangulation.hpp"
#include "triangulation/refine.hpp"
#include "triangulation/validate.hpp"

#include <cstdint>
#include <vector>

namespace sliverkit::testing {

/// n uniform random points in [0, 1)^3 (seeded), not refined.
inline std::vector<geometry::Vec3<double>> uniform_points(size_t n, std::uint64_t seed) {
  pointsets::GeneratorOptions g;
  g.n = n;
  g.seed = seed;
  return pointsets::generate_points(g);
}

/// n random points (seeded), refined to radius-edge ratio rho0.
inline std::vector<geometry::Vec3<double>> refined_points(std::uint64_t seed, size_t n = 120, double rho0 = 2.0) {
  pointsets::GeneratorOptions g;
  g.n = n;
  g.seed = seed;
  triangulation::RefinementOptions o;
  o.rho0 = rho0;
  return triangulation::refine_to_ratio(pointsets::generate_points(g), o).points;
}

/// A refined random periodic set with its Delaunay triangulation and N(p)^2.
struct PeriodicSet {
  std::vector<geometry::Vec3<double>> pts;
  triangulation::PeriodicMesh del;
  std::vector<geometry::Exact> nn2;
};
inline PeriodicSet periodic_set(std::uint64_t seed, size_t n) {
  PeriodicSet s;
  s.pts = refined_points(seed, n);
  s.del = triangulation::periodic_delaunay(s.pts);
  s.nn2 = triangulation::nearest_neighbour_distance2(s.del);
  return s;
}

}  // namespace sliverkit::testing
