// SPDX-License-Identifier: MIT
// p's frame (mesh.hpp): all pumping geometry happens with the pumped vertex p at offset 0.
// The star of p in that frame, the vertex copies of a cell brought into it, their positions
// in every number type, and the key of a facet (its vertex copies in sorted order), shared
// by the sweep, its replay, the star surgery and the weight reset.
#pragma once
#include "exudation/mesh.hpp"
#include "geometry/number.hpp"
#include "geometry/vec3.hpp"

#include <array>
#include <type_traits>
#include <utility>
#include <vector>

namespace sliverkit::exudation {

/// Interval arithmetic without per-operation rounding-mode switches: valid only inside a
/// CGAL::Protect_FPU_rounding scope (pump_vertex<Certified> holds one for its whole sweep).
using FastInterval = CGAL::Interval_nt<false>;

/// A facet as its three vertex copies in sorted order (in one frame).
using FacetKey = std::array<Ref, 3>;

/// The position of a vertex copy, in FT = double, Exact or an interval type (exact
/// conversion of the stored double, then the integer offset added).
template <class FT>
geometry::Vec3<FT> position(const PeriodicMesh& m, const Ref& r) {
  const auto& x = m.points[r.v];
  if constexpr (std::is_same_v<FT, double>) {
    return {x.x + r.o[0], x.y + r.o[1], x.z + r.o[2]};
  } else {
    return {FT(x.x) + r.o[0], FT(x.y) + r.o[1], FT(x.z) + r.o[2]};
  }
}

/// The cells incident to p, each with the translation bringing it into p's frame (p at
/// offset 0), sorted by cell index.
std::vector<std::pair<int, Offset>> star_cells(const Mesh& mesh, int p);

/// The four vertex copies of cell c translated by `shift`.
std::array<Ref, 4> cell_refs(const Mesh& mesh, int c, const Offset& shift);

/// The facet of a cell opposite slot `without`.
FacetKey facet_key(const std::array<Ref, 4>& refs, int without);
FacetKey facet_key(const PeriodicCell& c, int without);

/// A cell with these vertex copies (neighbour fields left to the caller).
PeriodicCell periodic_cell(const std::array<Ref, 4>& refs);

}  // namespace sliverkit::exudation
