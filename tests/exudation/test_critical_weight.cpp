// SPDX-License-Identifier: MIT
// The pump's critical weights on a mesh (exudation/critical_weight.hpp): for cells brought
// into p's frame, the exact value equals the power distance from p to the cell's
// orthosphere (geometry/orthosphere.hpp, the weights of the mesh); the certified value's
// enclosure contains it and, where it is bounded, so does the double value (the same
// formula rounded to nearest lies inside its outward-rounded evaluation).
#include "exudation/critical_weight.hpp"
#include "exudation/frame.hpp"
#include "geometry/orthosphere.hpp"
#include "support/periodic_sets.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace sliverkit;
using namespace sliverkit::exudation;
using geometry::Exact;

TEST_CASE("critical weights of mesh cells equal the orthosphere's power distance to p", "[exudation][critical_weight]") {
  const std::uint64_t seed = sliverkit::testing::test_seed("critical_weight_mesh");
  const auto set = sliverkit::testing::periodic_set(seed, 120);
  Mesh mesh(set.del);
  std::mt19937_64 rng(seed);
  // Weights as after a pump (within the Weight Property), so that the weighted formula is exercised.
  for (size_t v = 0; v < set.pts.size(); ++v)
    mesh.set_weight(static_cast<int>(v), 0.2 * 0.2 * set.nn2[v].get_d() * (rng() % 1000) / 1000.0);
  size_t compared = 0, bounded = 0;
  for (int k = 0; k < 400; ++k) {
    const int p = static_cast<int>(rng() % set.pts.size());
    const int c = static_cast<int>(rng() % mesh.cell_slots());
    const Offset shift{static_cast<int>(rng() % 3) - 1, static_cast<int>(rng() % 3) - 1, 0};
    const auto cell = cell_refs(mesh, c, shift);
    std::array<geometry::WeightedPoint<Exact>, 4> x;
    for (int i = 0; i < 4; ++i) x[i] = {position<Exact>(mesh.data(), cell[i]), Exact(mesh.weight(cell[i].v))};
    const auto z = geometry::orthosphere(x[0], x[1], x[2], x[3]);
    REQUIRE(z.ok());  // mesh cells are not flat
    const Exact expected =
        geometry::power_distance(geometry::WeightedPoint<Exact>{position<Exact>(mesh.data(), Ref{p, {0, 0, 0}}), 0}, *z);
    INFO("p = " << p << ", cell " << c);
    REQUIRE(critical_weight<Exact>(mesh, p, cell) == expected);
    const double fast = critical_weight<double>(mesh, p, cell);  // rounding to nearest
    geometry::Interval enclosure;
    {
      CGAL::Protect_FPU_rounding<true> rounding;  // the certified enclosures' scope
      const Certified certified = certified_critical_weight(mesh, p, cell);
      enclosure = certified.enclosure();
      REQUIRE(certified.exact() == expected);
    }
    REQUIRE(Exact(enclosure.inf()) <= expected);
    REQUIRE(expected <= Exact(enclosure.sup()));
    if (std::isfinite(enclosure.inf()) && std::isfinite(enclosure.sup())) {
      CHECK(enclosure.inf() <= fast);
      CHECK(fast <= enclosure.sup());
      ++bounded;
    }
    ++compared;
  }
  CHECK(compared == 400);
  CHECK(bounded > 300);
}
