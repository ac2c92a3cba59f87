// SPDX-License-Identifier: MIT
// The critical weight pi(p, c) = |p - z_c|^2 - Z_c^2 of a cell c of the mesh for the pumped
// vertex p (theory paper, Section 7): the key of c in the prestar sweep, the weight of p at
// which c leaves the triangulation.  The formula is geometry/critical_weight.hpp's; this
// brings the cell into p's frame and picks the number type.
#pragma once
#include "exudation/certified.hpp"
#include "exudation/frame.hpp"

#include <array>

namespace sliverkit::exudation {

/// pi(p, c) for the cell with vertex copies `cell` (p's frame), FT = double or Exact.
/// Throws std::logic_error for a flat cell (none exists in a regular triangulation).
template <class FT>
FT critical_weight(const Mesh& mesh, int p, const std::array<Ref, 4>& cell);

/// The same, certified: an interval enclosure (inside a Protect_FPU_rounding scope;
/// unbounded when the denominator's enclosure contains 0) and the exact value on demand.
Certified certified_critical_weight(const Mesh& mesh, int p, const std::array<Ref, 4>& cell);

}  // namespace sliverkit::exudation
