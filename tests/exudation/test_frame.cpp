// SPDX-License-Identifier: MIT
// p's frame (frame.hpp): star_cells finds exactly the cells incident to p, each translated
// so that p sits at offset 0; facet keys do not depend on the order of a cell's slots.
#include "exudation/frame.hpp"
#include "support/periodic_sets.hpp"
#include "support/seed.hpp"
#include "support/star_oracle.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

using namespace sliverkit;
using namespace sliverkit::exudation;
using sliverkit::testing::CellKey;

TEST_CASE("star_cells is p's star in p's frame, and facet keys are canonical", "[exudation][frame]") {
  const auto set = sliverkit::testing::periodic_set(sliverkit::testing::test_seed("star_cells"), 100);
  const Mesh mesh(set.del);
  for (int p = 0; p < static_cast<int>(set.pts.size()); p += 7) {
    const auto star = star_cells(mesh, p);
    std::set<CellKey> found;
    for (const auto& [c, shift] : star) {
      const auto refs = cell_refs(mesh, c, shift);
      REQUIRE(refs[mesh.index_of(c, p)] == (Ref{p, {0, 0, 0}}));
      found.insert(sliverkit::testing::key_in_frame(refs));
      // The same facet from a permuted cell has the same key.
      std::array<Ref, 4> permuted{refs[2], refs[0], refs[3], refs[1]};
      REQUIRE(facet_key(permuted, 2) == facet_key(refs, 3));
      REQUIRE(facet_key(periodic_cell(refs), 3) == facet_key(refs, 3));
    }
    REQUIRE(std::is_sorted(star.begin(), star.end(), [](const auto& a, const auto& b) { return a.first < b.first; }));
    INFO("p = " << p);
    REQUIRE(found == sliverkit::testing::star_of(set.del, p));
    REQUIRE(found.size() == star.size());
  }
}
