// SPDX-License-Identifier: MIT
// The combinatorial replay (replay.hpp, over prestar.hpp): absorbing a trajectory's first
// steps without any arithmetic gives the star the sweep had in that interval (its cone
// cells alive at a weight inside it), and replaces p's star and exactly the absorbed cells.
#include "exudation/replay.hpp"
#include "exudation/sweep.hpp"
#include "exudation/weight_choice.hpp"
#include "support/periodic_sets.hpp"
#include "support/seed.hpp"
#include "support/star_oracle.hpp"

#include <catch2/catch.hpp>

#include <set>

using namespace sliverkit;
using namespace sliverkit::exudation;
using geometry::Exact;
using sliverkit::testing::CellKey;
using sliverkit::testing::key_in_frame;

TEST_CASE("the replay of a trajectory's first steps is the sweep's star in that interval", "[exudation][replay]") {
  const auto set = sliverkit::testing::periodic_set(sliverkit::testing::test_seed("replay_vs_sweep"), 120);
  Mesh mesh(set.del);
  int intervals_checked = 0;
  for (int p : {2, 13, 29, 47, 66, 85}) {
    const Exact t_max = Exact(0.45) * Exact(0.45) * set.nn2[p];
    const auto tr = pump_vertex<Exact>(mesh, p, t_max, Criterion::sine, true);
    for (const auto& iv : tr.skyline) {
      const auto w = weight_inside(iv.lo, iv.hi);
      if (!w) continue;
      std::set<CellKey> sweep_star;
      for (const auto& l : tr.lifetimes)
        if (l.from <= Exact(*w) && Exact(*w) < l.to) sweep_star.insert(key_in_frame(l.cone));
      const auto absorbed = absorbed_cells(tr, iv.steps);
      const ReplayedPrestar replay = replay_prestar(mesh, p, absorbed);
      std::set<CellKey> replay_star;
      for (const auto& [key, f] : replay.boundary()) {
        REQUIRE(f.cone[f.apex].v == p);
        replay_star.insert(key_in_frame(f.cone));
      }
      INFO("p = " << p << ", after " << iv.steps << " steps");
      REQUIRE(replay_star == sweep_star);
      const auto replaced = replay.replaced_cells();
      REQUIRE(replaced.size() == tr.star_cells + absorbed.size());
      REQUIRE(std::set<int>(replaced.begin(), replaced.end()).size() == replaced.size());
      ++intervals_checked;
    }
  }
  CHECK(intervals_checked >= 10);
}
