// SPDX-License-Identifier: MIT
// bounded/pipeline: the refinement where X leaves slivers (PipelineOptions::refine_slivers,
// beyond the paper; issue 16).  Against the paper's pipeline on the same surface: the result
// validates exactly, has no more slivers, keeps the input surface's geometry (every new
// boundary vertex on it, by an independent brute-force distance) and its enclosed volume, and
// the report's counts agree with the meshes.
#include "bounded/pipeline.hpp"
#include "bounded/protection.hpp"
#include "bounded/surface.hpp"
#include "bounded/surfaces.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <string>

using namespace sliverkit;
using bounded::PipelineResult;
using bounded::Surface;

namespace {

PipelineResult run(const Surface& s, bool refine, std::uint64_t seed) {
  bounded::PipelineOptions o;
  o.seed = seed;
  o.refine_slivers = refine;
  return bounded::run_pipeline(s, o);
}

long slivers(const PipelineResult& r) { return r.stats_X.all.slivers_zeta_true; }

/// Surfaces where the paper's X leaves slivers: the first two of 30 jittered tori (seeds seed,
/// seed + 1, ...; a third of a step of jitter) that protection protects and on which the
/// paper's X leaves a sliver (about half of them; protection fails on about one in five,
/// issue 16), and a jittered torus whatever X leaves on it.
std::vector<std::pair<std::string, Surface>> hard_surfaces(std::uint64_t seed) {
  std::vector<std::pair<std::string, Surface>> out{{"jittered torus", testing::torus(30, 12, seed, 1.0, 0.35, 0.2)}};
  size_t found = 0;
  for (std::uint64_t k = 0; k < 30 && found < 2; ++k) {
    Surface s;
    try {
      s = bounded::check_surface(testing::torus(30, 12, seed + k, 1.0, 0.35, 0.3));
      if (slivers(run(s, false, seed)) == 0) continue;
    } catch (const bounded::SurfaceError&) {
      continue;  // self-intersecting, or not protected (issue 16)
    }
    out.push_back({"jittered torus, seed + " + std::to_string(k), s});
    ++found;
  }
  return out;
}

}  // namespace

TEST_CASE("bounded: refinement where X leaves slivers removes them, keeps the surface, and validates", "[bounded][heavy]") {
  const auto seed = testing::test_seed("sliver refinement");
  const auto surfaces = hard_surfaces(seed);
  size_t exercised = 0;
  for (const auto& [name, s] : surfaces) {
    INFO(name);
    const Surface input = bounded::check_surface(Surface(s));
    const PipelineResult paper = run(input, false, seed);
    const PipelineResult r = run(input, true, seed);
    const auto& sr = r.sliver_refinement;
    INFO("paper's pipeline: " << slivers(paper) << " slivers; refined: " << slivers(r) << " in " << sr.passes
                              << " passes, stopped: " << sr.stopped);
    REQUIRE(paper.ok());
    REQUIRE(r.ok());
    CHECK(paper.sliver_refinement.passes == 1);
    CHECK(paper.boundary.points.size() == paper.B.vertices);
    // Its first pass is the paper's pipeline, and the pass kept has the fewest slivers.
    CHECK(slivers(r) <= slivers(paper));
    CHECK(static_cast<long>(sr.slivers_kept) == slivers(r));  // the proposal agrees with the statistics
    if (slivers(paper) == 0) {
      CHECK(sr.passes == 1);
      CHECK(r.X.mesh.points == paper.X.mesh.points);
      continue;
    }
    ++exercised;
    CHECK(sr.passes > 1);
    CHECK(sr.by_sphere + sr.by_facet + sr.by_interior_point + sr.untreated >= static_cast<size_t>(slivers(paper)));
    // The boundary: protection's, then split on the input surface.
    CHECK(r.B.vertices == paper.B.vertices + sr.vertices_added);
    CHECK(r.boundary.points.size() == r.B.vertices);
    CHECK(testing::largest_distance(input, r.boundary) <= 1e-12);
    // (The split points are rounded to doubles, so the volume moves by rounding only.)
    const double v0 = bounded::six_volume(input).get_d(), v1 = bounded::six_volume(r.boundary).get_d();
    CHECK(std::abs(v1 - v0) <= 1e-12 * std::abs(v0));
    CHECK(bounded::unprotected_triangles(r.boundary.points, r.boundary.triangles).empty());
    std::set<std::array<double, 3>> at;
    for (const auto& p : r.boundary.points) at.insert({p.x, p.y, p.z});
    for (const auto& p : paper.boundary.points) CHECK(at.count({p.x, p.y, p.z}) == 1);  // nothing removed
    CHECK(r.X.boundary_vertices == r.B.vertices);
  }
  CHECK(exercised >= 1);  // at least one surface left slivers to the paper's X
}

TEST_CASE("bounded: refinement where X leaves slivers is deterministic", "[bounded][heavy]") {
  const auto seed = testing::test_seed("sliver refinement determinism");
  const auto surfaces = hard_surfaces(seed);
  {
    const auto& [name, s] = surfaces.back();  // (one the refinement runs on, if any was found)
    INFO(name);
    const Surface input = bounded::check_surface(Surface(s));
    const PipelineResult a = run(input, true, seed), b = run(input, true, seed);
    CHECK(a.X.mesh.points == b.X.mesh.points);
    CHECK(a.X.mesh.weights == b.X.mesh.weights);
    CHECK(a.sliver_refinement.passes == b.sliver_refinement.passes);
    CHECK(a.sliver_refinement.vertices_added == b.sliver_refinement.vertices_added);
  }
}
