// SPDX-License-Identifier: MIT
// Oracles shared by the pumping engine's tests: stars compared as sets of vertex copies in
// p's frame, and the exact end-of-run validation of an exuded mesh against CGAL's rebuild.
#pragma once
#include "exudation/mesh.hpp"
#include "triangulation/periodic_triangulation.hpp"
#include "triangulation/validate.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <set>
#include <vector>

namespace sliverkit::testing {

using CellKey = std::array<int, 16>;

/// A cell as a set of vertex copies, normalised to p's frame: p at offset 0.
inline CellKey key_in_frame(const std::array<exudation::Ref, 4>& refs) {
  std::array<exudation::Ref, 4> r = refs;
  std::sort(r.begin(), r.end());
  CellKey k;
  for (int i = 0; i < 4; ++i) {
    k[4 * i] = r[i].v;
    for (int d = 0; d < 3; ++d) k[4 * i + 1 + d] = r[i].o[d];
  }
  return k;
}

/// p's star in a snapshot, each cell translated so that p has offset 0.
inline std::set<CellKey> star_of(const triangulation::PeriodicMesh& m, int p) {
  std::set<CellKey> out;
  for (const auto& c : m.cells)
    for (int i = 0; i < 4; ++i)
      if (c.vertex[i] == p) {
        std::array<exudation::Ref, 4> r;
        for (int j = 0; j < 4; ++j) r[j] = {c.vertex[j], exudation::sub(c.offset[j], c.offset[i])};
        out.insert(key_in_frame(r));
      }
  return out;
}

/// The exact end-of-run validation: the maintained mesh is regular, equals CGAL's regular
/// triangulation rebuilt from the final weights, and the Weight Property holds exactly.
inline void require_valid_exudation(const exudation::Mesh& mesh, const std::vector<geometry::Vec3<double>>& pts,
                                    const triangulation::PeriodicMesh& del, const std::vector<double>& weights) {
  const auto snap = mesh.snapshot();
  const auto v = triangulation::is_regular_exact(snap);
  INFO(v.first_problem);
  REQUIRE(v.ok);
  REQUIRE(triangulation::same_cells(snap, triangulation::periodic_regular(pts, weights)));
  REQUIRE(triangulation::check_weight_property(del, weights, 0.45).ok);
}

}  // namespace sliverkit::testing
