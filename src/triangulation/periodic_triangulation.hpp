// SPDX-License-Identifier: MIT
// Periodic Delaunay and periodic regular triangulations of S0 + Z^3 through CGAL
// (Periodic_3_Delaunay_triangulation_3, Periodic_3_regular_triangulation_3), returned as
// PeriodicMesh snapshots.  CGAL's headers stay in periodic_triangulation.cpp.
#pragma once
#include "triangulation/periodic_mesh.hpp"

#include <stdexcept>
#include <string>

namespace sliverkit::triangulation {

/// Thrown when the input cannot be triangulated as asked (duplicate points, a point outside
/// [0,1)^3, weights too large for CGAL's periodic regular triangulation, not 1-sheeted).
struct TriangulationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Periodic Delaunay triangulation of S0 (points in [0,1)^3) in the 1-sheeted covering.
/// Throws TriangulationError if S0 is too sparse for a 1-sheeted covering.
PeriodicMesh periodic_delaunay(const std::vector<Vec3<double>>& points);

/// Periodic regular (weighted Delaunay) triangulation of (S0, weights).  CGAL requires every
/// weight in [0, 1/64) of the squared domain size (1 here) for its 1-sheeted covering
/// criterion; larger weights throw TriangulationError saying so.  Points whose power cell
/// is empty (hidden) are reported in `hidden` and are not vertices of any cell.
PeriodicMesh periodic_regular(const std::vector<Vec3<double>>& points,
                              const std::vector<double>& weights, std::vector<int>* hidden = nullptr);

/// CGAL's own validity check of the triangulation it built (is_valid()), run at
/// construction when `check` is true; throws TriangulationError on failure.
void set_cgal_validity_check(bool check);

}  // namespace sliverkit::triangulation
