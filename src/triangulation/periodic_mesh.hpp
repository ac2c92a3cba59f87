// SPDX-License-Identifier: MIT
// A snapshot of a periodic (weighted) Delaunay triangulation of S = S0 + Z^3 (the theory
// paper's setting, Section 5): one period's cells, each with its four vertices as indices
// into S0 and integer periodic offsets, so that cell vertex i is the point
// points[vertex[i]] + offset[i] of R^3.  No CGAL header here: the snapshot is what the
// validators, the statistics and the pumping engine read; CGAL builds it
// (periodic_triangulation.hpp).
#pragma once
#include "geometry/vec3.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace sliverkit::triangulation {

using geometry::Exact;
using geometry::Vec3;
using geometry::WeightedPoint;

using Offset = std::array<int, 3>;

/// The neighbour index across a wall: a boundary triangle of a bounded domain (the periodic
/// triangulation has none).  Its opposite vertex is -1.
inline constexpr int kWall = -1;

struct PeriodicCell {
  std::array<int, 4> vertex;     ///< indices into PeriodicMesh::points
  std::array<Offset, 4> offset;  ///< periodic offsets: vertex i is points[vertex[i]] + offset[i]
  std::array<int, 4> neighbor;   ///< index of the cell across the facet opposite vertex i, or kWall
  /// The vertex of neighbor[i] opposite the shared facet, as (index, offset) in *this*
  /// cell's frame: the fifth point of the local regularity test of facet i.
  std::array<int, 4> opposite_vertex;
  std::array<Offset, 4> opposite_offset;
};

struct PeriodicMesh {
  std::vector<Vec3<double>> points;  ///< S0, in [0, 1)^3
  std::vector<double> weights;       ///< P^2 per point (all 0 for a Delaunay triangulation)
  std::vector<PeriodicCell> cells;   ///< the cells of one period (1-sheeted covering)

  bool weighted() const {
    for (double w : weights)
      if (w != 0) return true;
    return false;
  }
  /// Vertex i of cell c in R^3 as a double (rounded: points + offsets need not be doubles).
  Vec3<double> point(const PeriodicCell& c, int i) const {
    const auto& p = points[c.vertex[i]];
    return {p.x + c.offset[i][0], p.y + c.offset[i][1], p.z + c.offset[i][2]};
  }
  /// Vertex i of cell c in R^3, exactly.
  Vec3<Exact> exact_point(const PeriodicCell& c, int i) const {
    return exact_point(c.vertex[i], c.offset[i]);
  }
  Vec3<Exact> exact_point(int v, const Offset& o) const {
    const auto& p = points[v];
    return {Exact(p.x) + o[0], Exact(p.y) + o[1], Exact(p.z) + o[2]};
  }
  WeightedPoint<Exact> exact_weighted_point(int v, const Offset& o) const {
    return {exact_point(v, o), Exact(weights.empty() ? 0.0 : weights[v])};
  }
  std::array<Vec3<Exact>, 4> exact_tetrahedron(const PeriodicCell& c) const {
    return {exact_point(c, 0), exact_point(c, 1), exact_point(c, 2), exact_point(c, 3)};
  }
  std::array<Vec3<double>, 4> tetrahedron(const PeriodicCell& c) const {
    return {point(c, 0), point(c, 1), point(c, 2), point(c, 3)};
  }
};

}  // namespace sliverkit::triangulation
