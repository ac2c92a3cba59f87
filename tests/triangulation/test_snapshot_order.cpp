// SPDX-License-Identifier: MIT
// Snapshots of CGAL's periodic triangulation are canonical: they do not depend on what CGAL
// built before (its allocation and random state).
#include "support/periodic_sets.hpp"
#include "support/seed.hpp"
#include "triangulation/periodic_triangulation.hpp"

#include <catch2/catch.hpp>

using namespace sliverkit;
using sliverkit::testing::refined_points;

TEST_CASE("snapshots do not depend on CGAL's internal cell order", "[triangulation][determinism]") {
  const auto pts = refined_points(sliverkit::testing::test_seed("snapshot_order"), 120);
  const auto a = triangulation::periodic_delaunay(pts);
  // an unrelated triangulation in between changes CGAL's allocation and random state
  (void)triangulation::periodic_delaunay(refined_points(7, 80));
  const auto b = triangulation::periodic_delaunay(pts);
  REQUIRE(a.cells.size() == b.cells.size());
  for (size_t c = 0; c < a.cells.size(); ++c) {
    REQUIRE(a.cells[c].vertex == b.cells[c].vertex);
    REQUIRE(a.cells[c].offset == b.cells[c].offset);
    REQUIRE(a.cells[c].neighbor == b.cells[c].neighbor);
  }
}
