// SPDX-License-Identifier: MIT
// triangulation/validate: CGAL's periodic Delaunay triangulation passes the exact validator,
// agrees with a brute-force empty-sphere oracle over all periodic copies, and the validator
// rejects a triangulation with one facet flipped (mutation test).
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

TEST_CASE("CGAL's periodic Delaunay triangulation passes the exact validator", "[triangulation]") {
  const auto pts = testing::uniform_points(400, sliverkit::testing::test_seed("delaunay_valid"));
  const PeriodicMesh mesh = periodic_delaunay(pts);
  const ValidationReport r = is_delaunay_exact(mesh);
  INFO(r.first_problem);
  CHECK(r.ok);
  CHECK(r.volume_is_one);
  CHECK(r.adjacency_errors == 0);
  CHECK(r.facets == 2 * mesh.cells.size());
  CHECK(r.missing_vertices == 0);
}

TEST_CASE("brute force: every cell's circumsphere is empty of all periodic copies", "[triangulation]") {
  pointsets::GeneratorOptions g;
  g.generator = pointsets::Generator::bcc;
  g.n = 54;  // 2 * 3^3
  g.jitter = 0.2;
  g.seed = sliverkit::testing::test_seed("delaunay_brute_force");
  const PeriodicMesh mesh = periodic_delaunay(pointsets::generate_points(g));
  // Cell vertices carry offsets in {0, 1}, so the circumcentres lie within [-1, 2]^3 and the
  // copies with offsets in {-1, 0, 1, 2}^3 include every point a circumsphere can reach.
  size_t violations = 0, tests = 0;
  for (const auto& c : mesh.cells) {
    const auto t = mesh.exact_tetrahedron(c);
    const auto s = geometry::circumsphere(t[0], t[1], t[2], t[3]);
    REQUIRE(s.ok());
    for (size_t v = 0; v < mesh.points.size(); ++v)
      for (int ox = -1; ox <= 2; ++ox)
        for (int oy = -1; oy <= 2; ++oy)
          for (int oz = -1; oz <= 2; ++oz) {
            const auto x = mesh.exact_point(static_cast<int>(v), {ox, oy, oz});
            ++tests;
            if (geometry::squared_distance(x, s->point) < s->weight) ++violations;
          }
  }
  CHECK(tests > 100000);
  CHECK(violations == 0);
  CHECK(is_delaunay_exact(mesh).ok);
}

TEST_CASE("the validator rejects a triangulation with one facet flipped", "[triangulation][mutation]") {
  const auto pts = testing::uniform_points(300, sliverkit::testing::test_seed("flip_mutation"));
  PeriodicMesh mesh = periodic_delaunay(pts);
  REQUIRE(is_delaunay_exact(mesh).ok);
  // Find a facet whose 2-3 flip is a valid triangulation (the three new cells positively
  // oriented), flip it, and rebuild the adjacency: a valid triangulation of the torus that is
  // not Delaunay.
  bool flipped = false;
  for (size_t ci = 0; ci < mesh.cells.size() && !flipped; ++ci) {
    const PeriodicCell c = mesh.cells[ci];
    for (int i = 0; i < 4 && !flipped; ++i) {
      std::vector<PeriodicCell> created;
      for (int k = 0; k < 4; ++k) {
        if (k == i) continue;
        PeriodicCell n = c;
        n.vertex[k] = c.opposite_vertex[i];
        n.offset[k] = c.opposite_offset[i];
        created.push_back(n);
      }
      bool positive = true;
      for (const auto& n : created) {
        const auto t = mesh.exact_tetrahedron(n);
        positive = positive && geometry::det3(t[1] - t[0], t[2] - t[0], t[3] - t[0]) > 0;
      }
      if (!positive) continue;
      const int other = c.neighbor[i];
      std::vector<PeriodicCell> cells;
      for (size_t j = 0; j < mesh.cells.size(); ++j)
        if (j != ci && static_cast<int>(j) != other) cells.push_back(mesh.cells[j]);
      // The neighbour's copy may be in another frame: the three new cells are in c's frame.
      cells.insert(cells.end(), created.begin(), created.end());
      PeriodicMesh mutated = mesh;
      mutated.cells = cells;
      REQUIRE(rebuild_adjacency(mutated) == 0);
      const ValidationReport r = is_delaunay_exact(mutated);
      CHECK_FALSE(r.ok);
      CHECK(r.non_regular_facets >= 1);
      CHECK(r.non_positive_cells == 0);
      CHECK(r.volume_is_one);
      CHECK(r.adjacency_errors == 0);
      flipped = true;
    }
  }
  REQUIRE(flipped);
}
