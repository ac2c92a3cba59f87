// SPDX-License-Identifier: MIT
// triangulation/periodic_triangulation: the periodic regular triangulation (validator, hidden
// points, the exact Weight Property limit) and bad point sets rejected with a reason.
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

TEST_CASE("periodic regular triangulation: validator, hidden points, weight limit", "[triangulation][regular]") {
  const std::uint64_t seed = sliverkit::testing::test_seed("regular");
  RefinementOptions o;
  o.rho0 = 1.5;
  const auto pts = refine_to_ratio(testing::uniform_points(200, seed), o).points;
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
  auto pts = testing::uniform_points(100, 9);
  auto dup = pts;
  dup.push_back(pts[3]);
  CHECK_THROWS_WITH(periodic_delaunay(dup), Catch::Contains("coincide"));
  auto out = pts;
  out[5].x = 1.0;
  CHECK_THROWS_WITH(periodic_delaunay(out), Catch::Contains("not in [0,1)^3"));
  out[5].x = std::nan("");
  CHECK_THROWS_WITH(periodic_delaunay(out), Catch::Contains("not in [0,1)^3"));
  CHECK_THROWS_WITH(periodic_delaunay(testing::uniform_points(8, 1)), Catch::Contains("1-sheeted"));
}
