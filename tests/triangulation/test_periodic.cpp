// SPDX-License-Identifier: MIT
// Periodic point sets and triangulations: generators, Ratio Property refinement, CGAL's
// periodic Delaunay / regular triangulations against the exact validators and against a
// brute-force empty-sphere oracle, the validator's mutation test (one facet flipped), and
// the exact Weight Property check.
#include "geometry/orthosphere.hpp"
#include "pointsets/generators.hpp"
#include "geometry/tetra_quality.hpp"
#include "support/seed.hpp"
#include "triangulation/periodic_triangulation.hpp"
#include "triangulation/refine.hpp"
#include "triangulation/validate.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace sliverkit;
using namespace sliverkit::triangulation;
using geometry::Exact;

namespace {

std::vector<geometry::Vec3<double>> uniform(size_t n, std::uint64_t seed) {
  pointsets::GeneratorOptions g;
  g.n = n;
  g.seed = seed;
  return pointsets::generate_points(g);
}

}  // namespace

TEST_CASE("generators are seeded, deterministic and in the unit cube", "[pointsets]") {
  const std::uint64_t seed = sliverkit::testing::test_seed("generators");
  for (auto gen : {pointsets::Generator::uniform, pointsets::Generator::jittered, pointsets::Generator::bcc}) {
    pointsets::GeneratorOptions g;
    g.generator = gen;
    g.n = 500;
    g.seed = seed;
    const auto a = pointsets::generate_points(g), b = pointsets::generate_points(g);
    REQUIRE(a.size() == b.size());
    for (size_t i = 0; i < a.size(); ++i) REQUIRE((a[i] == b[i]));
    for (const auto& p : a)
      for (double c : {p.x, p.y, p.z}) REQUIRE((c >= 0.0 && c < 1.0));
    g.seed = seed + 1;
    const auto c = pointsets::generate_points(g);
    CHECK_FALSE((c[0] == a[0]));
  }
}

TEST_CASE("CGAL's periodic Delaunay triangulation passes the exact validator", "[triangulation]") {
  const auto pts = uniform(400, sliverkit::testing::test_seed("delaunay_valid"));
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
  const auto pts = uniform(300, sliverkit::testing::test_seed("flip_mutation"));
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

TEST_CASE("refinement reaches Ratio Property [rho0] for rho0 in {1, 1.5, 2}", "[triangulation][refine]") {
  const std::uint64_t seed = sliverkit::testing::test_seed("refine");
  for (double rho0 : {2.0, 1.5, 1.0}) {
    RefinementOptions o;
    o.rho0 = rho0;
    const auto r = refine_to_ratio(uniform(150, seed), o);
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
  const auto r = refine_to_ratio(uniform(150, 5), o);
  CHECK_FALSE(r.reached);
  CHECK(r.stop_reason == "point cap reached");
  CHECK(r.max_ratio > 0.65);
}

TEST_CASE("periodic regular triangulation: validator, hidden points, weight limit", "[triangulation][regular]") {
  const std::uint64_t seed = sliverkit::testing::test_seed("regular");
  RefinementOptions o;
  o.rho0 = 1.5;
  const auto pts = refine_to_ratio(uniform(200, seed), o).points;
  const PeriodicMesh del = periodic_delaunay(pts);
  const auto n2 = nearest_neighbour_distance2(del);
  // Weights in W(p) = [0, omega0^2 N(p)^2] with omega0 = 0.45 (some at the extremes).
  std::vector<double> w(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    const double cap = 0.45 * 0.45 * n2[i].get_d() * (1 - 1e-12);
    w[i] = i % 3 == 0 ? 0.0 : (i % 3 == 1 ? cap : cap * 0.5);
  }
  const auto wp = check_weight_property(del, w, 0.45);
  CHECK(wp.ok);
  CHECK(wp.max_usage <= 1);
  std::vector<int> hidden;
  const PeriodicMesh reg = periodic_regular(pts, w, &hidden);
  const ValidationReport r = is_regular_exact(reg);
  INFO(r.first_problem);
  CHECK(r.ok);
  CHECK(hidden.empty());  // Weight Property [omega0 < 1/2] keeps every point a vertex
  // The Weight Property check is exact: one ulp above the cap is a violation.
  std::vector<double> w2 = w;
  w2[1] = std::nextafter(0.45 * 0.45 * n2[1].get_d(), 1.0);
  const Exact cap1 = Exact(0.45) * Exact(0.45) * n2[1];
  const auto wp2 = check_weight_property(del, w2, 0.45);
  CHECK(wp2.ok == (Exact(w2[1]) <= cap1));
  w2[1] = -1e-300;
  CHECK_FALSE(check_weight_property(del, w2, 0.45).ok);
  // Zero weights: the regular triangulation is the Delaunay triangulation.
  const PeriodicMesh reg0 = periodic_regular(pts, std::vector<double>(pts.size(), 0.0));
  CHECK(reg0.cells.size() == del.cells.size());
  // CGAL's limit on weights, explained.
  std::vector<double> big(pts.size(), 0.0);
  big[0] = 1.0 / 64;
  CHECK_THROWS_WITH(periodic_regular(pts, big), Catch::Contains("1/64"));
}

TEST_CASE("bad point sets are rejected with a reason", "[triangulation]") {
  auto pts = uniform(100, 9);
  auto dup = pts;
  dup.push_back(pts[3]);
  CHECK_THROWS_WITH(periodic_delaunay(dup), Catch::Contains("coincide"));
  auto out = pts;
  out[5].x = 1.0;
  CHECK_THROWS_WITH(periodic_delaunay(out), Catch::Contains("not in [0,1)^3"));
  out[5].x = std::nan("");
  CHECK_THROWS_WITH(periodic_delaunay(out), Catch::Contains("not in [0,1)^3"));
  CHECK_THROWS_WITH(periodic_delaunay(uniform(8, 1)), Catch::Contains("1-sheeted"));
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
