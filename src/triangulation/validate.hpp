// SPDX-License-Identifier: MIT
// Exact validators of periodic (weighted) Delaunay triangulations (DESIGN.md, "after a run,
// validation is exact"), reading only the PeriodicMesh snapshot, never CGAL:
//  - adjacency rebuilt independently by matching facets (each facet of one period shared by
//    exactly two cells), compared with the snapshot's (CGAL's) adjacency;
//  - every cell positively oriented, and the cells' volumes summing exactly to 1, the volume
//    of the period: with a closed adjacency this makes the cells a triangulation of the torus;
//  - every facet locally regular: the opposite vertex of the neighbouring cell is not inside
//    the cell's orthosphere (circumsphere when unweighted), decided exactly.
// A locally regular triangulation of the torus is the regular triangulation, so together
// these prove the snapshot is Del S (or Del S^).  Decisions are exact: an interval filter
// (CGAL::Interval_nt) decides when it can, integer arithmetic (GMP, every coordinate an
// integer multiple of a common power of two) otherwise; both counts are reported.
#pragma once
#include "triangulation/periodic_mesh.hpp"

#include <string>
#include <vector>

namespace sliverkit::triangulation {

struct ValidationReport {
  bool ok = false;
  size_t cells = 0;
  size_t facets = 0;                ///< facets tested (one per adjacent pair)
  size_t non_regular_facets = 0;    ///< opposite vertex strictly inside the orthosphere
  size_t cospherical_facets = 0;    ///< opposite vertex on the orthosphere (degenerate; allowed)
  size_t non_positive_cells = 0;    ///< orientation <= 0
  size_t adjacency_errors = 0;      ///< unmatched facets, or disagreement with the snapshot
  size_t missing_vertices = 0;      ///< points of S0 that are vertices of no cell
  bool volume_is_one = false;       ///< sum of cell volumes == 1, exactly
  size_t filter_failures = 0;       ///< decisions the interval filter left to exact arithmetic
  std::string first_problem;        ///< "" when ok
};

/// Validates a periodic Delaunay triangulation (all weights must be 0).
ValidationReport is_delaunay_exact(const PeriodicMesh& mesh);
/// Validates a periodic regular triangulation with the snapshot's weights.  Points that are
/// vertices of no cell are counted in missing_vertices (hidden points are legal in a regular
/// triangulation; the caller decides whether they are acceptable).
ValidationReport is_regular_exact(const PeriodicMesh& mesh);

/// Validates a triangulated bounded domain (experimental paper, Section 2; offsets all 0):
/// the same exact tests, except that the facets matched by one cell only must be exactly the
/// boundary triangles `walls` (outward), each once and stored as kWall, the volumes must sum
/// to the volume the walls enclose, and every point must be a vertex.  With every interior
/// facet locally regular, the cells form the constrained regular triangulation of the domain;
/// that it is the part of the regular triangulation inside the boundary needs, in addition,
/// every wall to be a face of the latter (bounded/protection.hpp, certify_conformity).
ValidationReport is_regular_exact_bounded(const PeriodicMesh& mesh, const std::vector<std::array<int, 3>>& walls);

/// Do two snapshots have the same cells (as sets of vertex copies, up to periodic
/// translation)?  E.g. an incrementally maintained triangulation against one rebuilt from
/// scratch.  `differences` (optional) receives the number of cells in one but not the other.
bool same_cells(const PeriodicMesh& a, const PeriodicMesh& b, size_t* differences = nullptr);

/// Recomputes every cell's neighbour / opposite-vertex fields by facet matching (e.g. after
/// editing cells).  Returns the number of facets that are not shared by exactly two cells.
size_t rebuild_adjacency(PeriodicMesh& mesh);

/// Weight Property [omega0] (Section 4): 0 <= P^2 <= omega0^2 N(p)^2 for every p, with N(p)
/// the distance to the nearest other point of S = S0 + Z^3 (an edge of Del S, so `delaunay`
/// must be the unweighted periodic Delaunay triangulation of the same points).  Exact.
struct WeightPropertyReport {
  bool ok = false;
  size_t violations = 0;
  int first_violation = -1;  ///< index of a violating point, -1 if none
  Exact max_usage;           ///< max over p of P^2 / (omega0^2 N(p)^2)  (<= 1 iff ok, with P^2 >= 0)
};
WeightPropertyReport check_weight_property(const PeriodicMesh& delaunay, const std::vector<double>& weights,
                                           double omega0);

/// N(p)^2 for every point (exact), from the edges of the periodic Delaunay triangulation.
std::vector<Exact> nearest_neighbour_distance2(const PeriodicMesh& delaunay);

/// The exact maximum radius-edge ratio (as (X/L)^2) and the cells violating Ratio Property
/// [rho0] (exactly: (X/L)^2 > rho0^2 with rho0 the exact value of the double).
struct RadiusEdgeCertificate {
  Exact max_ratio2;
  int worst_cell = -1;
  std::vector<int> violating;
  size_t exact_evaluations = 0;  ///< cells the interval filter could not settle
};
RadiusEdgeCertificate certify_radius_edge(const PeriodicMesh& mesh, double rho0);

}  // namespace sliverkit::triangulation
