// SPDX-License-Identifier: MIT
// bounded/protection: splits until every equator sphere is empty and every boundary triangle
// is a face of the Delaunay triangulation (experimental paper, Section 2); the split cap on a
// wedge that defeats bisection.
#include "bounded/delaunay.hpp"
#include "bounded/pipeline.hpp"
#include "bounded/protection.hpp"
#include "bounded/surface.hpp"
#include "bounded/surfaces.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

using namespace sliverkit;
using bounded::Surface;

TEST_CASE("bounded: protection splits until every equator sphere is empty and every triangle is a face",
          "[bounded]") {
  const auto seed = testing::test_seed("bounded protection");
  // A coarse torus tube: many equator spheres reach vertices across the tube.
  Surface s = bounded::check_surface(testing::torus(40, 16, seed));
  const size_t before = bounded::unprotected_triangles(s.points, s.triangles).size();
  REQUIRE(before > 0);
  const auto rep = bounded::protect(s, 100000, bounded::delaunay_missing_faces);
  INFO(rep.summary());
  CHECK(rep.initial_unprotected == before);
  CHECK(rep.splits > 0);
  CHECK(rep.unprotected == 0);
  CHECK(bounded::unprotected_triangles(s.points, s.triangles).empty());
  CHECK(bounded::delaunay_missing_faces(s).empty());
  // A 45-degree wedge: ties at its corners, missing faces split.
  Surface w = bounded::check_surface(testing::wedge(45));
  CHECK(bounded::protect(w, 1000, bounded::delaunay_missing_faces).unprotected == 0);
}

TEST_CASE("bounded: a sharp wedge defeats bisection and the cap says so", "[bounded]") {
  Surface s = bounded::check_surface(testing::wedge(5.0));
  const auto rep = bounded::protect(s, 300, bounded::delaunay_missing_faces);
  CHECK(rep.unprotected > 0);
  CHECK(rep.capped);
  CHECK(rep.splits >= 300);
  CHECK(rep.summary().find("split cap reached") != std::string::npos);
  bounded::PipelineOptions o;
  o.max_splits = 300;
  CHECK_THROWS_AS(bounded::run_pipeline(bounded::check_surface(testing::wedge(5.0)), o), bounded::SurfaceError);
}
