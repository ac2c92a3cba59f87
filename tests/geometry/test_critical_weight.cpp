// SPDX-License-Identifier: MIT
// The critical weight pi(p, c) = |p - z_c|^2 - Z_c^2 (Section 7) from its fast formula
// (Cramer's rule for kappa alone) equals, exactly, the power distance from p to the
// orthosphere of c computed by geometry/orthosphere.hpp, on random configurations of every
// kind (well-shaped, slivers, caps, exactly coplanar); the interval version encloses it.
#include "geometry/critical_weight.hpp"
#include "geometry/orthosphere.hpp"
#include "geometry/random_configuration.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

using namespace sliverkit::geometry;

TEST_CASE("critical weight equals the power distance to the orthosphere, exactly", "[geometry][critical_weight]") {
  ConfigurationSampler sampler(sliverkit::testing::test_seed("critical_weight_vs_orthosphere"));
  int compared = 0, degenerate = 0;
  for (int i = 0; i < 4000; ++i) {
    const ConfigurationKind kind = std::array<ConfigurationKind, 4>{ConfigurationKind::general, ConfigurationKind::sliver,
                                                                    ConfigurationKind::cap, ConfigurationKind::coplanar}[i % 4];
    const auto c = sampler.sample(kind, 0);
    std::array<WeightedPoint<Exact>, 4> cell;
    for (int j = 0; j < 4; ++j) cell[j] = convert<Exact>(c.tet[j]);
    const Vec3<double> pd = sampler.point_in_box(-0.5, 1.5);
    const Vec3<Exact> p = convert<Exact>(pd);
    const auto fast = critical_weight(p, cell);
    const auto z = orthosphere(cell[0], cell[1], cell[2], cell[3]);
    INFO("configuration " << i);
    REQUIRE(fast.status() == z.status());
    if (!z.ok()) {
      ++degenerate;
      continue;
    }
    REQUIRE(*fast == power_distance(WeightedPoint<Exact>{p, Exact(0)}, *z));
    // The interval evaluation of the same formula encloses the exact value.
    std::array<WeightedPoint<Interval>, 4> cell_iv;
    for (int j = 0; j < 4; ++j) cell_iv[j] = convert<Interval>(c.tet[j]);
    const auto iv = critical_weight(convert<Interval>(pd), cell_iv);
    if (iv.ok()) {
      REQUIRE(Exact(iv->inf()) <= *fast);
      REQUIRE(*fast <= Exact(iv->sup()));
    }
    ++compared;
  }
  CHECK(compared > 2500);
  CHECK(degenerate > 0);  // the exactly coplanar kind
}
