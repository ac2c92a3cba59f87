// SPDX-License-Identifier: MIT
// The prestar sweep (pump_vertex) against independent oracles: the star at every interval
// of the sweep equals p's star in CGAL's regular triangulation rebuilt from scratch with p at
// a weight inside that interval; each star cell's lifetime equals its existence interval
// computed by src/geometry (against all periodic copies of the points); the chosen interval
// is never lower than weight 0's; the certified sweep takes the exact sweep's decisions.
#include "exudation/certified.hpp"
#include "exudation/sweep.hpp"
#include "exudation/weight_choice.hpp"
#include "geometry/existence_interval.hpp"
#include "support/periodic_sets.hpp"
#include "support/seed.hpp"
#include "support/star_oracle.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

using namespace sliverkit;
using namespace sliverkit::exudation;
using geometry::Exact;
using sliverkit::testing::CellKey;
using sliverkit::testing::key_in_frame;
using sliverkit::testing::periodic_set;
using sliverkit::testing::star_of;

TEST_CASE("the sweep's star equals CGAL's regular triangulation rebuilt at a weight inside each interval",
          "[exudation][pump]") {
  const auto [pts, del, nn2] = periodic_set(sliverkit::testing::test_seed("pump_vs_cgal"), 120);
  Mesh mesh(del);
  int intervals_checked = 0;
  for (int p : {0, 7, 19, 33, 58, 71, 90, 101}) {
    const Exact t_max = Exact(0.45) * Exact(0.45) * nn2[p];
    const auto tr = pump_vertex<Exact>(mesh, p, t_max, Criterion::sigma, true);
    for (const auto& iv : tr.skyline) {
      if (!(iv.lo < iv.hi)) continue;
      const auto w = weight_inside(iv.lo, iv.hi);
      if (!w) continue;
      std::set<CellKey> sweep_star;
      for (const auto& l : tr.lifetimes)
        if (l.from <= Exact(*w) && Exact(*w) < l.to) sweep_star.insert(key_in_frame(l.cone));
      std::vector<double> weights(pts.size(), 0.0);
      weights[p] = *w;
      const auto reg = triangulation::periodic_regular(pts, weights);
      REQUIRE(star_of(reg, p) == sweep_star);
      ++intervals_checked;
    }
    // the quality at the chosen interval is at least the quality at weight 0
    REQUIRE(tr.skyline[tr.best].height >= tr.skyline[0].height);
    REQUIRE(tr.invariant_violations == 0);
  }
  CHECK(intervals_checked >= 10);
}

TEST_CASE("each star cell lives exactly for its existence interval", "[exudation][pump][existence]") {
  const auto [pts, del, nn2] = periodic_set(sliverkit::testing::test_seed("pump_existence"), 120);
  Mesh mesh(del);
  int compared = 0;
  for (int p : {3, 11, 42}) {
    const Exact t_max = Exact(0.45) * Exact(0.45) * nn2[p];
    const auto tr = pump_vertex<Exact>(mesh, p, t_max, Criterion::sigma, true);
    const auto& x = pts[p];
    for (const auto& l : tr.lifetimes) {
      if (!(l.from < l.to)) continue;  // degenerate moment
      // the other three vertices, and every other point copy near p, as weighted points (all 0)
      std::vector<geometry::WeightedPoint<Exact>> qrs;
      for (int i = 0; i < 4; ++i)
        if (i != l.apex) qrs.push_back(del.exact_weighted_point(l.cone[i].v, l.cone[i].o));
      std::vector<geometry::WeightedPoint<Exact>> others;
      for (size_t v = 0; v < pts.size(); ++v)
        for (int ox = -1; ox <= 1; ++ox)
          for (int oy = -1; oy <= 1; ++oy)
            for (int oz = -1; oz <= 1; ++oz) {
              if (static_cast<int>(v) == p && ox == 0 && oy == 0 && oz == 0) continue;
              const auto& y = pts[v];
              const double dx = y.x + ox - x.x, dy = y.y + oy - x.y, dz = y.z + oz - x.z;
              if (dx * dx + dy * dy + dz * dz > 0.25) continue;  // far points cannot bind
              others.push_back(del.exact_weighted_point(static_cast<int>(v), {ox, oy, oz}));
            }
      const auto w = geometry::existence_interval(del.exact_point(p, {0, 0, 0}), qrs[0], qrs[1], qrs[2], others,
                                                  Exact(0.45));
      REQUIRE(w.ok());
      const auto& U = w->unrestricted;
      REQUIRE_FALSE(U.empty);
      const Exact lo = U.lo ? std::max(*U.lo, Exact(0)) : Exact(0);
      const Exact hi = U.hi ? std::min(*U.hi, t_max) : t_max;
      REQUIRE(lo == l.from);
      REQUIRE(hi == l.to);
      ++compared;
    }
  }
  CHECK(compared > 50);
}

TEST_CASE("the certified sweep (interval filter + exact fallback) takes the exact sweep's decisions",
          "[exudation][certified]") {
  const auto [pts, del, nn2] = periodic_set(sliverkit::testing::test_seed("certified_vs_exact"), 150);
  Mesh mesh(del);
  size_t compared = 0;
  for (auto crit : {Criterion::sigma, Criterion::zeta, Criterion::sine})
    for (int p = 0; p < 60; p += 3) {
      const Exact t_max = Exact(0.45) * Exact(0.45) * nn2[p];
      const auto e = pump_vertex<Exact>(mesh, p, t_max, crit);
      const auto c = pump_vertex<Certified>(mesh, p, Certified(t_max), crit);
      REQUIRE(e.steps.size() == c.steps.size());
      for (size_t i = 0; i < e.steps.size(); ++i) {
        REQUIRE(e.steps[i].cell == c.steps[i].cell);
        REQUIRE(e.steps[i].key == c.steps[i].key.exact());
      }
      REQUIRE(e.skyline.size() == c.skyline.size());
      for (size_t i = 0; i < e.skyline.size(); ++i) REQUIRE(e.skyline[i].height == c.skyline[i].height.exact());
      REQUIRE(e.best == c.best);
      ++compared;
    }
  CHECK(compared == 60);
}
