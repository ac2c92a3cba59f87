// SPDX-License-Identifier: MIT
// A PeriodicMesh written for viewers: Medit `.mesh` (ASCII, MeshVersionFormatted 2) and VTK
// `.vtu` (XML UnstructuredGrid, ASCII; opens in ParaView), chosen by the extension.
// Periodic cells that cross the domain's boundary are written with their unwrapped vertices
// points[v] + offset: one output vertex per distinct (index, offset) pair, numbered in order
// of first appearance over the cells, so the file is one period of S0 + Z^3 laid out as a
// connected solid (a vertex of S0 may appear several times, once per offset).
// Per-cell fields (from quality::compute_statistics with keep_cells):
//  - .vtu CellData: sigma (V/L^3, signed), zeta (true minimum dihedral angle, degrees),
//    zeta_folded (min over edges of min(theta, 180 - theta), degrees), radius_edge (X/L),
//    shape_class (0 good, 1 spire, 2 spear, 3 spindle, 4 spike, 5 splinter, 6 wedge,
//    7 spade, 8 cap, 9 sliver); PointData: point_index (index into S0);
//  - .mesh has no field section: each tetrahedron's reference is its shape_class, each
//    vertex's reference its index into S0 plus 1.
// Flat cells carry NaN fields ("nan" in the .vtu).  Writers return the file content; the
// caller writes it atomically.
#pragma once
#include "io/file_extension.hpp"
#include "quality/statistics.hpp"
#include "triangulation/periodic_mesh.hpp"

#include <string>
#include <vector>

namespace sliverkit::io {

enum class MeshFormat { medit, vtu };

/// ".mesh" -> medit, ".vtu" -> vtu; throws io::FileExtensionError otherwise.
MeshFormat mesh_format_from_path(const std::string& path);

/// An additional integer per-cell field of the .vtu (e.g. the bounded pipeline's sliver and
/// next-to-boundary flags); ignored by .mesh.
struct CellField {
  std::string name;
  std::vector<int> values;  ///< one per cell
};

/// `cells` (and every extra field) must hold one entry per mesh cell (throws
/// std::invalid_argument otherwise).
std::string format_mesh(const triangulation::PeriodicMesh& mesh,
                        const std::vector<quality::CellMeasures>& cells, MeshFormat format,
                        const std::vector<CellField>& extra = {});

}  // namespace sliverkit::io
