// SPDX-License-Identifier: MIT
// The volume meshes of the experimental paper's pipeline (Sections 2-4): I, the Delaunay
// triangulation of the boundary vertices with the tetrahedra outside the domain removed, and
// R, its Delaunay refinement by sink insertion, built on CGAL's Delaunay_triangulation_3
// (exact predicates).  CGAL's headers stay in delaunay.cpp.  The result is exported as a
// BoundedMesh: the cells inside the domain, in the pumping engine's snapshot format
// (PeriodicMesh with all offsets 0) where a boundary triangle is a wall (kWall).
#pragma once
#include "bounded/protection.hpp"
#include "bounded/surface.hpp"
#include "triangulation/periodic_mesh.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sliverkit::bounded {

/// A triangulated domain: cells inside the boundary surface; vertices [0, boundary_vertices)
/// are the boundary's (in the surface's order), later ones are interior (inserted sinks).
struct BoundedMesh {
  triangulation::PeriodicMesh mesh;
  size_t boundary_vertices = 0;
  std::vector<Triangle> boundary;  ///< B, oriented outward
  /// Next to the boundary (experimental paper, Section 4): a cell with a boundary vertex.
  bool next_to_boundary(const triangulation::PeriodicCell& c) const {
    for (int v : c.vertex)
      if (static_cast<size_t>(v) < boundary_vertices) return true;
    return false;
  }
};

struct InitialReport {
  size_t finite_cells = 0, inside_cells = 0;
  size_t missing_boundary_faces = 0;  ///< boundary triangles that are not Delaunay faces
  /// Cells whose inside/outside label (by flood fill from the infinite cells, never crossing a
  /// boundary triangle) disagrees with CGAL's Side_of_triangle_mesh at the cell's centroid
  /// (cells flatter than |6V| = 1e-9 L^3, whose rounded centroid can fall on either side, are
  /// not counted).
  size_t label_disagreements = 0;
  double seconds = 0;
};

struct RefineOptions {
  double ratio = 1.0;            ///< refine cells with r/l above this (experimental paper: 1.0)
  size_t max_insertions = 2000000;
  int max_rounds = 100;
  std::function<void(const std::string&)> progress;
};

/// One round: the bad cells at its start, worst first; cells created during the round wait
/// for the next.
struct RefineRound {
  size_t bad_at_start = 0;
  size_t inserted = 0;
  size_t skipped_protected = 0;  ///< the sink lies in (or on) a protecting equator sphere
  size_t skipped_flow_exits = 0; ///< the flow leaves the domain through a boundary triangle
  size_t skipped_other = 0;      ///< duplicate point / conflict region not inside the domain
  size_t exact_decisions = 0;    ///< flow and sink decisions the interval filter left to GMP
};

struct RefineReport {
  std::vector<RefineRound> rounds;
  size_t inserted = 0;
  size_t bad_left = 0;  ///< inside cells with r/l above the threshold at the end
  bool capped = false;
  double seconds = 0;
};

/// The boundary triangles (indices) that are not faces of the Delaunay triangulation of the
/// surface's vertices (CGAL's, exact predicates, symbolic perturbation on ties).
std::vector<int> delaunay_missing_faces(const Surface& boundary);

/// CGAL's Delaunay triangulation of the domain's vertices with inside/outside labels.
class DomainDelaunay {
 public:
  /// I: the Delaunay triangulation of the (protected) boundary's vertices.  Throws
  /// SurfaceError if a boundary triangle is not a face of it (protection incomplete).
  /// `kind`: the protecting spheres that refinement must keep empty (protection.hpp).
  /// `interior`: points strictly inside the domain inserted with the boundary's (the sinks of
  /// an earlier R kept when the pipeline refines for slivers); each must lie strictly outside
  /// every protecting sphere, or the constructor throws SurfaceError.  The labels are checked
  /// against Side_of_triangle_mesh (InitialReport) only without interior points.
  explicit DomainDelaunay(const Surface& boundary, ProtectingSphere kind = ProtectingSphere::equator,
                          const std::vector<Vec3<double>>& interior = {});
  ~DomainDelaunay();
  DomainDelaunay(const DomainDelaunay&) = delete;
  DomainDelaunay& operator=(const DomainDelaunay&) = delete;

  const InitialReport& initial_report() const;

  /// R: Delaunay refinement by sink insertion (experimental paper, Section 2; Edelsbrunner and
  /// Guoy [5]).  Worst first by r/l: from a cell with r/l above the threshold, follow the flow
  /// -- to the neighbour across a facet that separates the cell from its circumcentre -- to a
  /// sink, a cell containing its own circumcentre (closed), and insert that circumcentre
  /// (rounded to double) unless it lies inside or on a protecting equator sphere or the flow
  /// leaves the domain first: then nothing is inserted and the boundary stays untouched.
  /// Flow and sink decisions are exact (interval filter, GMP fallback).
  RefineReport refine(const RefineOptions& options);

  /// The vertices after the boundary's: those given to the constructor, then the inserted sinks.
  std::vector<Vec3<double>> interior_points() const;

  /// The inside cells (sorted canonically) as a BoundedMesh.
  BoundedMesh mesh() const;
  /// N(p)^2 over the whole Delaunay triangulation (the nearest other vertex), exact.
  std::vector<Exact> nearest_neighbour_distance2() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sliverkit::bounded
