// SPDX-License-Identifier: MIT
// bounded/remesh (`sliverkit mesh --remesh`, issue 16): CGAL's isotropic remeshing with the
// sharp edges kept gives a valid surface on the input (a box stays the box: its corners stay,
// its volume exactly; a torus' vertices stay on the input within the reported distance), the
// same bytes twice, bad options rejected, and the pipeline validates on the result.
#include "bounded/pipeline.hpp"
#include "bounded/remesh.hpp"
#include "bounded/surface.hpp"
#include "bounded/surfaces.hpp"
#include "support/seed.hpp"

#include <rapidcheck/catch.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace sliverkit;
using bounded::RemeshOptions;
using bounded::RemeshReport;
using bounded::Surface;

TEST_CASE("bounded: remeshing a box keeps its 12 edges, 8 corners and its volume", "[bounded]") {
  const Surface box = bounded::check_surface(testing::box(2, 1, 0.5));
  RemeshReport rep;
  const Surface s = bounded::remesh(box, RemeshOptions{0.2}, rep);
  INFO(rep.summary());
  CHECK(rep.sharp_edges == 12);
  CHECK(rep.corners == 8);
  CHECK(rep.input_vertices == 8);
  CHECK(rep.vertices == s.points.size());
  CHECK(rep.triangles == s.triangles.size());
  CHECK(s.points.size() > 100);  // 2 x 1 x 0.5 at edge length 0.2: about 7 / (0.2^2 sqrt(3)/2) / 2 vertices
  for (const auto& c : box.points)  // every corner is still a vertex, exactly
    CHECK(std::count(s.points.begin(), s.points.end(), c) == 1);
  // on the box's faces (oracle: brute-force distance to the input triangles)
  CHECK(testing::largest_distance(box, s) <= 1e-12);
  CHECK(rep.max_distance <= 1e-12);
  const double v0 = bounded::six_volume(box).get_d(), v1 = bounded::six_volume(s).get_d();
  CHECK(std::abs(v1 - v0) <= 1e-12 * v0);
  // edge lengths near the target
  double lo = INFINITY, hi = 0;
  for (const auto& t : s.triangles)
    for (int i = 0; i < 3; ++i) {
      const double l = std::sqrt(squared_norm(s.points[t[(i + 1) % 3]] - s.points[t[i]]));
      lo = std::min(lo, l);
      hi = std::max(hi, l);
    }
  CHECK(lo >= 0.2 * 0.4);
  CHECK(hi <= 0.2 * 1.6);  // CGAL splits edges longer than 4/3 of the target (relaxation moves them a little)
}

TEST_CASE("bounded: remeshing any box keeps its corners, its faces and its volume (RapidCheck)", "[bounded][rapidcheck]") {
  rc::prop("box a x b x c (dyadic) at an edge length from a tenth to the whole of its shortest side", [] {
    const double a = *rc::gen::inRange(2, 17) / 8.0, b = *rc::gen::inRange(2, 17) / 8.0, c = *rc::gen::inRange(2, 17) / 8.0;
    const double h = std::min({a, b, c}) * *rc::gen::inRange(1, 11) / 10.0;
    const Surface box = bounded::check_surface(testing::box(a, b, c));
    RemeshReport rep;
    const Surface s = bounded::remesh(box, RemeshOptions{h}, rep);
    RC_LOG() << rep.summary() << "\n";
    RC_ASSERT(rep.sharp_edges == 12u);
    RC_ASSERT(rep.corners == 8u);
    for (const auto& p : box.points) RC_ASSERT(std::count(s.points.begin(), s.points.end(), p) == 1);
    RC_ASSERT(testing::largest_distance(box, s) <= 1e-12);
    const double v0 = bounded::six_volume(box).get_d(), v1 = bounded::six_volume(s).get_d();
    RC_ASSERT(std::abs(v1 - v0) <= 1e-12 * v0);
  });
}

TEST_CASE("bounded: remeshing a jittered torus stays on it and is deterministic", "[bounded]") {
  const std::uint64_t seed = testing::test_seed("remesh torus");
  const Surface torus = testing::valid_torus(24, 12, seed, 1.0, 0.4, 0.1);
  RemeshReport a, b;
  const Surface s = bounded::remesh(torus, RemeshOptions{}, a);
  const Surface t = bounded::remesh(torus, RemeshOptions{}, b);
  INFO(a.summary());
  CHECK(bounded::format_off(s) == bounded::format_off(t));
  CHECK(a.sharp_edges == 0);  // smooth: no normals 60 degrees apart
  // the default edge length is the input's mean edge length
  double sum = 0;
  size_t n = 0;
  for (const auto& tr : torus.triangles)
    for (int i = 0; i < 3; ++i)
      if (tr[i] < tr[(i + 1) % 3]) {
        sum += std::sqrt(squared_norm(torus.points[tr[(i + 1) % 3]] - torus.points[tr[i]]));
        ++n;
      }
  CHECK(a.edge_length == Approx(sum / double(n)).epsilon(1e-12));
  // vertices projected onto the input: the brute-force distance is at most the reported one
  const double d = testing::largest_distance(torus, s);
  CHECK(d <= 1e-9);
  CHECK(d <= a.max_distance + 1e-15);
  // chords of a faceted tube (12 facets around) at the input's edge length: a few % of volume
  CHECK(a.max_distance < 0.25 * a.edge_length);
  CHECK(std::abs(a.volume_change) < 0.1);
  CHECK(a.edge_factor == 1);
  // at half the mean edge length the remeshed surface lies closer to the input
  RemeshOptions half;
  half.edge_factor = 0.5;
  RemeshReport c;
  const Surface h = bounded::remesh(torus, half, c);
  INFO(c.summary());
  CHECK(c.edge_length == Approx(0.5 * a.edge_length).epsilon(1e-12));
  CHECK(h.points.size() > 3 * s.points.size());
  CHECK(std::abs(c.volume_change) < std::abs(a.volume_change));
}

TEST_CASE("bounded: remeshing rejects bad options with a message naming them", "[bounded]") {
  const Surface box = bounded::check_surface(testing::box(1, 1, 1));
  RemeshReport rep;
  CHECK_THROWS_WITH(bounded::remesh(box, RemeshOptions{-1}, rep), Catch::Contains("edge length must be"));
  CHECK_THROWS_WITH(bounded::remesh(box, RemeshOptions{NAN}, rep), Catch::Contains("edge length must be"));
  CHECK_THROWS_WITH(bounded::remesh(box, RemeshOptions{0.1, 180}, rep), Catch::Contains("sharp angle must be"));
  CHECK_THROWS_WITH(bounded::remesh(box, RemeshOptions{0, 60, 0}, rep), Catch::Contains("edge factor must be"));
  RemeshOptions none;
  none.iterations = 0;
  CHECK_THROWS_WITH(bounded::remesh(box, none, rep), Catch::Contains("iteration"));
}

TEST_CASE("bounded: the pipeline validates on a remeshed surface and reports the remeshing", "[bounded]") {
  bounded::PipelineOptions o;
  o.check = exudation::Check::cross;
  o.remesh = RemeshOptions{0.3};
  const Surface box = bounded::check_surface(testing::box(1, 1, 1));
  const auto r = bounded::run_pipeline(box, o);
  REQUIRE(r.remesh);
  INFO(r.remesh->summary());
  CHECK(r.ok());
  CHECK(r.input.points.size() == r.remesh->vertices);
  CHECK(r.remesh->input_vertices == 8);
  CHECK(r.boundary.points.size() >= r.input.points.size());
  CHECK(r.exude.counters.total() > 0);  // X ran with every decision cross-checked
}
