// SPDX-License-Identifier: MIT
// triangulation/refine: Ratio Property [rho0] refinement reaches its target, stops at its cap
// below 1 and says so, and does not depend on what ran before it in the process.
#include "geometry/orthosphere.hpp"
#include "pointsets/generators.hpp"
#include "geometry/tetra_quality.hpp"
#include "support/periodic_sets.hpp"
#include "support/seed.hpp"
#include "triangulation/periodic_triangulation.hpp"
#include "triangulation/refine.hpp"
#include "triangulation/validate.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace sliverkit;
using namespace sliverkit::triangulation;
using geometry::Exact;

TEST_CASE("refinement reaches Ratio Property [rho0] for rho0 in {1, 1.5, 2}", "[triangulation][refine]") {
  const std::uint64_t seed = sliverkit::testing::test_seed("refine");
  for (double rho0 : {2.0, 1.5, 1.0}) {
    RefinementOptions o;
    o.rho0 = rho0;
    const auto r = refine_to_ratio(testing::uniform_points(150, seed), o);
    INFO("rho0 " << rho0 << ": " << r.stop_reason);
    REQUIRE(r.reached);
    const PeriodicMesh mesh = periodic_delaunay(r.points);
    const auto cert = certify_radius_edge(mesh, rho0);
    CHECK(cert.violating.empty());
    CHECK(cert.max_ratio2 <= Exact(rho0) * Exact(rho0));
    CHECK(cert.max_ratio2 == r.max_ratio2);
    // independent recomputation of the maximum, exactly, over all cells
    Exact worst = 0;
    for (const auto& c : mesh.cells) worst = std::max(worst, geometry::tetra_quality(mesh.exact_tetrahedron(c))->radius_edge2);
    CHECK(worst == cert.max_ratio2);
    CHECK(is_delaunay_exact(mesh).ok);
  }
}

TEST_CASE("refinement below 1 stops at its cap and says so", "[triangulation][refine]") {
  RefinementOptions o;
  o.rho0 = 0.65;
  o.max_points = 400;
  const auto r = refine_to_ratio(testing::uniform_points(150, 5), o);
  CHECK_FALSE(r.reached);
  CHECK(r.stop_reason == "point cap reached");
  CHECK(r.max_ratio > 0.65);
}

TEST_CASE("refinement does not depend on what ran before it in the process", "[triangulation][refine]") {
  // Regression: CGAL stores a cell's vertices in a history-dependent order (and, in its
  // 27-sheeted covering, a cell may hold two copies of one point), so the double circumcentre
  // was rounded differently from run to run: 1340 uniform points (seed 1) refined to Ratio
  // Property [1] gave 26852, 26879, 26870 points in one process.
  pointsets::GeneratorOptions g;
  g.n = 1340;
  g.seed = 1;
  const auto pts = pointsets::generate_points(g);
  triangulation::RefinementOptions o;
  o.rho0 = 1.0;
  const auto first = triangulation::refine_to_ratio(pts, o);
  pointsets::GeneratorOptions other = g;
  other.n = 2000;
  other.seed = 7;
  (void)triangulation::refine_to_ratio(pointsets::generate_points(other), o);  // unrelated work
  const auto second = triangulation::refine_to_ratio(pts, o);
  REQUIRE(first.points.size() == second.points.size());
  CHECK(first.points == second.points);
}
