// SPDX-License-Identifier: MIT
// bounded/surface: a surface the pipeline cannot mesh is rejected with a one-line reason (open,
// inconsistently oriented, non-manifold, self-intersecting, non-finite, coincident or degenerate
// points); an inward-oriented one is reoriented.
#include "bounded/surface.hpp"
#include "bounded/surfaces.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <utility>

using namespace sliverkit;
using bounded::Surface;

TEST_CASE("bounded: bad surfaces are rejected with a one-line reason", "[bounded]") {
  const auto rejects = [](Surface s, const std::string& what) {
    try {
      bounded::check_surface(std::move(s));
      FAIL("accepted a surface that should be rejected: " << what);
    } catch (const bounded::SurfaceError& e) {
      const std::string msg = e.what();
      INFO(msg);
      CHECK(msg.find(what) != std::string::npos);
      CHECK(msg.find('\n') == std::string::npos);
    }
  };
  Surface open = testing::box(1, 1, 1);
  open.triangles.pop_back();
  rejects(open, "not closed");
  Surface flipped = testing::box(1, 1, 1);
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  rejects(flipped, "inconsistently oriented");
  Surface nonmanifold = testing::box(1, 1, 1);  // a third triangle on edge (0, 1)
  nonmanifold.points.push_back({0.5, -1, 0.5});
  nonmanifold.triangles.push_back({0, 1, 8});
  rejects(nonmanifold, "non-manifold");
  Surface two = testing::box(1, 1, 1);  // two overlapping cubes
  for (const auto& p : testing::box(1, 1, 1).points) two.points.push_back({p.x + 0.5, p.y + 0.5, p.z + 0.5});
  for (const auto& t : testing::box(1, 1, 1).triangles) two.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  rejects(two, "intersects itself");
  Surface nan = testing::box(1, 1, 1);
  nan.points[3].y = std::nan("");
  rejects(nan, "non-finite");
  Surface dup = testing::box(1, 1, 1);
  dup.points[7] = dup.points[6];
  rejects(dup, "coincide");
  Surface flat = testing::box(1, 1, 1);
  flat.points.push_back({0.5, 0, 0});
  flat.triangles.push_back({0, 1, 8});
  rejects(flat, "degenerate");
  Surface inward = testing::box(1, 1, 1);
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);
  CHECK(bounded::check_surface(inward).reoriented);
  CHECK_THROWS_AS(bounded::read_surface("/nonexistent/surface.off"), bounded::SurfaceError);
  CHECK_THROWS_AS(bounded::read_surface("surface.xyz"), bounded::SurfaceError);
}
