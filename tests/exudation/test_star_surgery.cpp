// SPDX-License-Identifier: MIT
// The star surgery (star_surgery.hpp): apply_pump with a trajectory's first steps and a
// weight inside that interval leaves the mesh equal to CGAL's regular triangulation rebuilt
// from scratch with p at that weight, exactly regular, its returned cells p's new star.
#include "exudation/star_surgery.hpp"
#include "exudation/sweep.hpp"
#include "exudation/weight_choice.hpp"
#include "support/periodic_sets.hpp"
#include "support/seed.hpp"
#include "triangulation/periodic_triangulation.hpp"
#include "triangulation/validate.hpp"

#include <catch2/catch.hpp>

using namespace sliverkit;
using namespace sliverkit::exudation;
using geometry::Exact;

TEST_CASE("apply_pump gives CGAL's regular triangulation rebuilt with p at the new weight", "[exudation][star_surgery]") {
  const auto set = sliverkit::testing::periodic_set(sliverkit::testing::test_seed("apply_pump_vs_cgal"), 120);
  int pumps_checked = 0;
  for (int p : {1, 17, 38, 54, 77, 99}) {
    const Exact t_max = Exact(0.45) * Exact(0.45) * set.nn2[p];
    const auto tr = pump_vertex<Exact>(Mesh(set.del), p, t_max, Criterion::sigma);
    // The chosen interval, and the last one (the most cells absorbed).
    for (size_t k : {static_cast<size_t>(tr.best), tr.skyline.size() - 1}) {
      const auto& iv = tr.skyline[k];
      const auto w = weight_inside(iv.lo, iv.hi);
      if (!w || iv.steps == 0) continue;
      Mesh mesh(set.del);
      const auto created = apply_pump(mesh, p, absorbed_cells(tr, iv.steps), *w);
      INFO("p = " << p << ", after " << iv.steps << " steps, weight " << *w);
      REQUIRE(mesh.weight(p) == *w);
      for (int c : created) REQUIRE(mesh.index_of(c, p) >= 0);
      std::vector<double> weights(set.pts.size(), 0.0);
      weights[p] = *w;
      const auto snap = mesh.snapshot();
      REQUIRE(triangulation::is_regular_exact(snap).ok);
      REQUIRE(triangulation::same_cells(snap, triangulation::periodic_regular(set.pts, weights)));
      ++pumps_checked;
    }
  }
  CHECK(pumps_checked >= 6);
}
