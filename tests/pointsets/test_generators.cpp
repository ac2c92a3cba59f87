// SPDX-License-Identifier: MIT
// pointsets/generators: seeded, deterministic, in the unit cube.
#include "pointsets/generators.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

using namespace sliverkit;

TEST_CASE("generators are seeded, deterministic and in the unit cube", "[pointsets]") {
  const std::uint64_t seed = sliverkit::testing::test_seed("generators");
  for (auto gen : {pointsets::Generator::uniform, pointsets::Generator::jittered, pointsets::Generator::bcc}) {
    pointsets::GeneratorOptions g;
    g.generator = gen;
    g.n = 500;
    g.seed = seed;
    const auto a = pointsets::generate_points(g), b = pointsets::generate_points(g);
    REQUIRE(a.size() == b.size());
    for (size_t i = 0; i < a.size(); ++i) REQUIRE((a[i] == b[i]));
    for (const auto& p : a)
      for (double c : {p.x, p.y, p.z}) REQUIRE((c >= 0.0 && c < 1.0));
    g.seed = seed + 1;
    const auto c = pointsets::generate_points(g);
    CHECK_FALSE((c[0] == a[0]));
  }
}
