// SPDX-License-Identifier: MIT
// bounded/protection: protection by Delaunay refinement of the surface's facets (issue 16):
// it ends with every boundary triangle a Delaunay face where edge bisection hits its cap, its
// new vertices lie on the input surface, the enclosed volume is the input's, and the pipeline
// validates on its result.
#include "bounded/delaunay.hpp"
#include "bounded/pipeline.hpp"
#include "bounded/protection.hpp"
#include "bounded/surface.hpp"
#include "bounded/surfaces.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace sliverkit;
using bounded::Surface;
using geometry::Vec3;
using testing::largest_distance;

namespace {

double volume(const Surface& s) { return bounded::six_volume(s).get_d() / 6; }

void check_protected(const Surface& input, const Surface& s, const bounded::ProtectionReport& rep) {
  INFO(rep.summary());
  CHECK(rep.rule == bounded::ProtectionRule::refinement);
  CHECK(rep.unprotected == 0);
  CHECK(!rep.capped);
  CHECK(bounded::unprotected_triangles(s.points, s.triangles).empty());  // exact
  CHECK(bounded::delaunay_missing_faces(s).empty());                     // CGAL's Delaunay triangulation holds them
  CHECK(largest_distance(input, s) <= 1e-12);                            // new vertices on the input surface
  CHECK(std::abs(volume(s) - volume(input)) <= 1e-12 * std::abs(volume(input)));
}

}  // namespace

TEST_CASE("bounded: protection by refinement ends where bisection hits its cap (obtuse torus triangles)", "[bounded]") {
  const auto seed = testing::test_seed("bounded protection refinement torus");
  // Jitter of a third of a step: obtuse triangles on a curved surface.
  const Surface input = testing::valid_torus(24, 12, seed, 1.0, 0.4, 0.33);
  Surface bisected = input;
  const size_t cap = 10 * input.triangles.size() + 1000;
  const auto b = bounded::protect(bisected, cap, bounded::delaunay_missing_faces);
  INFO("seed " << seed << "; bisection: " << b.summary());
  Surface s = input;
  const auto rep = bounded::protect_by_refinement(s, cap, bounded::delaunay_missing_faces);
  check_protected(input, s, rep);
  CHECK(rep.splits + rep.facet_points < cap);
  // The comparison this rule exists for; if bisection ends too, refinement must not need more.
  if (b.unprotected == 0) CHECK(rep.splits + rep.facet_points <= 2 * b.splits + 100);
}

TEST_CASE("bounded: protection by refinement on tori, a sphere, boxes and wedges", "[bounded]") {
  const auto seed = testing::test_seed("bounded protection refinement shapes");
  INFO("seed " << seed);
  std::vector<Surface> inputs = {testing::torus(40, 16, seed), testing::icosphere(2, seed, 0.2),
                                 testing::box(1, 2, 3), testing::box(1, 1, 1e-3), testing::wedge(45), testing::wedge(60), testing::wedge(90)};
  for (size_t i = 0; i < inputs.size(); ++i) {
    INFO("surface " << i);
    const Surface input = bounded::check_surface(inputs[i]);
    Surface s = input;
    const auto rep = bounded::protect_by_refinement(s, 10 * input.triangles.size() + 1000, bounded::delaunay_missing_faces);
    check_protected(input, s, rep);
    CHECK(rep.facets <= input.triangles.size());
  }
  // A box's six faces are six facets (coplanar triangles merged).
  Surface box = bounded::check_surface(testing::box(1, 2, 3));
  CHECK(bounded::protect_by_refinement(box, 1000, bounded::delaunay_missing_faces).facets == 6);
}

TEST_CASE("bounded: protection by refinement stops at its vertex cap and says so", "[bounded]") {
  const auto seed = testing::test_seed("bounded protection refinement cap");
  Surface s = testing::valid_torus(24, 12, seed, 1.0, 0.4, 0.33);
  const auto rep = bounded::protect_by_refinement(s, 5, bounded::delaunay_missing_faces);
  INFO("seed " << seed << ": " << rep.summary());
  CHECK(rep.unprotected > 0);
  CHECK(rep.capped);
  CHECK(rep.splits + rep.facet_points >= 5);
  CHECK(rep.summary().find("vertex cap reached") != std::string::npos);
}

TEST_CASE("bounded: the pipeline validates after protection by refinement", "[bounded]") {
  const auto seed = testing::test_seed("bounded protection refinement pipeline");
  bounded::PipelineOptions o;
  o.protection = bounded::ProtectionRule::refinement;
  const auto r = bounded::run_pipeline(testing::valid_torus(24, 12, seed, 1.0, 0.4, 0.33), o);
  INFO("seed " << seed << ": " << r.protection.summary());
  CHECK(r.protection.rule == bounded::ProtectionRule::refinement);
  CHECK(r.ok());  // I, R and X validated exactly, limits and Weight Property held
  CHECK(r.valid_X.conformity.ok());
}

TEST_CASE("bounded: the default protection falls back to refinement where bisection reaches its cap", "[bounded]") {
  const auto seed = testing::test_seed("bounded protection automatic");
  const Surface input = testing::valid_torus(24, 12, seed, 1.0, 0.4, 0.33);
  bounded::PipelineOptions o;  // protection: automatic
  CHECK(o.protection == bounded::ProtectionRule::automatic);
  const auto r = bounded::run_pipeline(input, o);
  INFO("seed " << seed << ": " << r.protection.summary());
  CHECK(r.protection.rule == bounded::ProtectionRule::refinement);
  CHECK(r.protection.bisection_tried > 0);
  CHECK(r.protection.summary().find("bisection reached its cap after") != std::string::npos);
  CHECK(r.ok());
  // Bisection alone is refused with its one-line reason.
  o.protection = bounded::ProtectionRule::bisection;
  CHECK_THROWS_AS(bounded::run_pipeline(input, o), bounded::SurfaceError);
  // Where bisection protects, the default keeps its result.
  const Surface box = bounded::check_surface(testing::box(1, 2, 3));
  o.protection = bounded::ProtectionRule::automatic;
  const auto b = bounded::run_pipeline(box, o);
  CHECK(b.protection.rule == bounded::ProtectionRule::bisection);
  CHECK(b.protection.bisection_tried == 0);
  o.protection = bounded::ProtectionRule::bisection;
  CHECK(bounded::run_pipeline(box, o).boundary.points == b.boundary.points);
}

namespace {

/// Largest distance of a vertex of a facet's triangles from the plane of that facet's normal
/// through its first triangle (each facet is a planar piece of the input).
double largest_off_plane(const Surface& s, const bounded::FacetComplex& c) {
  std::vector<int> first(c.normal.size(), -1);
  double worst = 0;
  for (size_t t = 0; t < s.triangles.size(); ++t) {
    const int f = c.facet[t];
    if (first[f] < 0) first[f] = static_cast<int>(t);
    const Vec3<double> n = c.normal[f];
    const double len = std::sqrt(geometry::squared_norm(n));
    const Vec3<double>& a = s.points[s.triangles[first[f]][0]];
    for (int v : s.triangles[t]) worst = std::max(worst, std::abs(geometry::dot(n, s.points[v] - a)) / len);
  }
  return worst;
}

}  // namespace

TEST_CASE("bounded: a continued protection by refinement refines the first call's facets", "[bounded]") {
  const auto seed = testing::test_seed("bounded protection refinement continued");
  INFO("seed " << seed);
  const Surface input = testing::valid_torus(24, 12, seed, 1.0, 0.4, 0.33);
  const size_t cap = 10 * input.triangles.size() + 1000;
  Surface s = input;
  bounded::FacetComplex complex;
  const auto first = bounded::protect_by_refinement(s, cap, bounded::delaunay_missing_faces, {}, {}, &complex);
  check_protected(input, s, first);
  REQUIRE(complex.facet.size() == s.triangles.size());
  CHECK(complex.normal.size() == first.facets);
  CHECK(complex.input_vertices == input.points.size());
  CHECK(*std::max_element(complex.facet.begin(), complex.facet.end()) + 1 == static_cast<int>(first.facets));
  CHECK(largest_off_plane(s, complex) <= 1e-12);
  // Split a few protected triangles again (as the sliver refinement does), on the same facets.
  std::vector<int> targets;
  for (size_t t = 0; t < s.triangles.size(); t += s.triangles.size() / 5) targets.push_back(static_cast<int>(t));
  Surface again = s;
  bounded::FacetComplex next = complex;
  const auto second =
      bounded::protect_by_refinement(again, cap, bounded::delaunay_missing_faces, {}, targets, &next);
  INFO(second.summary());
  check_protected(input, again, second);
  CHECK(second.facets == first.facets);                         // the first call's facets, not the refined surface's own
  CHECK(again.points.size() > s.points.size());                 // the targets were split
  CHECK(second.splits + second.facet_points <= 8 * targets.size());  // locally: no cascade
  REQUIRE(next.facet.size() == again.triangles.size());
  CHECK(next.input_vertices == input.points.size());
  CHECK(largest_off_plane(again, next) <= 1e-12);
  // The earlier vertices are kept, in their order.
  CHECK(std::equal(s.points.begin(), s.points.end(), again.points.begin()));
}
