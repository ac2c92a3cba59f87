// SPDX-License-Identifier: MIT
// The regular (weighted Delaunay) triangulation of a handful of weighted points of R^3,
// through CGAL's Regular_triangulation_3 on an exact-constructions kernel (the points are
// periodic copies points[v] + offset, which need not be doubles).  The pumping engine's
// polish mode (BEYOND THE PAPERS, exudation/exude.hpp) uses it to fill the star of a vertex
// with the triangulation without that vertex.  CGAL's headers stay in local_regular.cpp.
#pragma once
#include "triangulation/periodic_mesh.hpp"

#include <optional>
#include <vector>

namespace sliverkit::triangulation {

/// The weighted point x + shift (exactly) with weight P^2 = `weight`.
struct LocalWeightedPoint {
  Vec3<double> x;
  Offset shift;
  double weight;
};

/// The finite cells of the regular triangulation of `points`, each positively oriented, as
/// indices into `points`; nullopt if the points do not span R^3 or one of them is hidden
/// (its power cell empty).  Decided exactly (CGAL's Epeck, filtered exact predicates);
/// deterministic for a given input order.
std::optional<std::vector<std::array<int, 4>>> local_regular_cells(const std::vector<LocalWeightedPoint>& points);

}  // namespace sliverkit::triangulation
