// SPDX-License-Identifier: MIT
// The weight reset (beyond the papers, polish): reset_weight_to_zero gives the regular
// triangulation with p at weight 0 (CGAL's rebuild), and undo_reset restores the cells.
#include "exudation/exude.hpp"
#include "exudation/weight_reset.hpp"
#include "support/periodic_sets.hpp"
#include "support/seed.hpp"
#include "triangulation/validate.hpp"

#include <catch2/catch.hpp>

using namespace sliverkit;
using namespace sliverkit::exudation;
using sliverkit::testing::periodic_set;

TEST_CASE("reset_weight_to_zero (beyond the papers) gives the regular triangulation with p at weight 0, and undo restores it",
          "[exudation][polish]") {
  const auto [pts, del, nn2] = periodic_set(sliverkit::testing::test_seed("reset_weight"), 150);
  ExudeOptions o;
  o.criterion = Criterion::sine;
  Mesh mesh(del);
  const auto r = exude(mesh, nn2, o);
  size_t tried = 0;
  for (int p = 0; p < static_cast<int>(pts.size()) && tried < 12; ++p) {
    if (r.weights[p] == 0) continue;
    ++tried;
    const auto before = mesh.snapshot();
    const auto reset = reset_weight_to_zero(mesh, p);
    REQUIRE(reset);
    CHECK(mesh.weight(p) == 0);
    std::vector<double> w0 = r.weights;
    w0[p] = 0;
    const auto at0 = mesh.snapshot();
    INFO("vertex " << p);
    REQUIRE(triangulation::is_regular_exact(at0).ok);
    REQUIRE(triangulation::same_cells(at0, triangulation::periodic_regular(pts, w0)));
    // The kept cells of the triangulation without p are not incident to p.
    for (int c : reset->released) CHECK(mesh.index_of(c, p) < 0);
    undo_reset(mesh, p, *reset);
    CHECK(mesh.weight(p) == r.weights[p]);
    const auto after = mesh.snapshot();
    REQUIRE(triangulation::is_regular_exact(after).ok);
    REQUIRE(triangulation::same_cells(after, before));
  }
  CHECK(tried == 12);
}
