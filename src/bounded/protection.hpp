// SPDX-License-Identifier: MIT
// Protection of the domain boundary (experimental paper, Section 2): every boundary
// triangle's equator sphere -- its smallest circumscribing sphere, centred in its plane --
// must be empty of other vertices; then every Delaunay triangulation of the vertices contains
// the triangle (a conforming Delaunay triangulation).  "Empty" is decided exactly: a vertex
// strictly inside offends; a vertex on the sphere (a tie, e.g. the fourth corner of a square
// split in two) leaves the face to the triangulation's tie breaking, so the Delaunay
// triangulation is then asked which triangles it contains, and the missing ones are split
// like offending ones.
//
// The same spheres give the boundary limits of sliver exudation (Section 3): an interior
// vertex's weight never gives it a negative weighted square distance to any protecting
// sphere, a boundary vertex's likewise for the non-incident boundary triangles.
#pragma once
#include "bounded/grid.hpp"
#include "bounded/surface.hpp"
#include "geometry/vec3.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sliverkit::bounded {

using geometry::Sphere;

/// The equator sphere of triangle t: the circumcircle's centre and squared radius, exact.
Sphere<Exact> equator_sphere(const std::vector<Vec3<double>>& points, const Triangle& t);

/// The equator spheres of a set of boundary triangles, with a grid for "which spheres are near
/// this point".
/// What EquatorSpheres::shift_outward did.
struct SphereShiftReport {
  size_t triangles = 0, shifted = 0;  ///< spheres moved (s > 0)
  size_t at_most = 0;                 ///< spheres moved the whole way (s |n| = R)
  double mean_shift = 0;              ///< mean of s |n| / R over the triangles
};

/// Which sphere protects a boundary triangle (issue 16).
///  - equator: its equator sphere, the smallest sphere through its three vertices (the
///    experimental paper, Section 2): a triangle whose equator sphere has a vertex strictly
///    inside is split.
///  - pencil: the equator sphere where it is empty; else a sphere of the pencil through the
///    triangle's circumcircle, centre c + s n (n the outward normal), |s| |n| <= 2 R (radius at
///    most sqrt 5 R), with every other vertex strictly outside, found by the exact
///    one-variable LP of certify_conformity (weights 0): the midpoint of the admissible open
///    interval of s (s = 0 when 0 is admissible).  Such a sphere exists iff the triangle has an
///    empty circumsphere of that size (a Delaunay face): the equator condition is sufficient,
///    not necessary.  Only triangles with no such sphere are split.  Not a termination
///    guarantee: it protects some surfaces bisection alone does not (issue 16's note: the kit's
///    hog_small, CGAL's cactus, blob-closed), others still cascade (a thin torus tube, sharp
///    creases).  Experimental: `sliverkit mesh --protecting-sphere pencil`.
enum class ProtectingSphere { equator, pencil };
/// The pencil spheres considered, by protection and by certify_conformity: |s| |n| <= k R.
inline constexpr double kPencilReach = 2;
ProtectingSphere parse_protecting_sphere(const std::string& s);
const char* to_string(ProtectingSphere p);

/// A protecting sphere with an interval enclosure of its centre and squared radius (for the
/// filtered tests) and its exact value, constructed on first use (most tests are decided by the
/// enclosure alone; constructing every exact equator sphere in rationals was a large part of X).
/// Not thread-safe: the exact value is cached on first use.
struct FilteredSphere;

class EquatorSpheres {
 public:
  /// With ProtectingSphere::pencil, a triangle whose equator sphere has a vertex strictly inside
  /// gets its pencil sphere instead (if there is none, it keeps the equator sphere: such a
  /// triangle is unprotected, which protect() never leaves).
  EquatorSpheres(const std::vector<Vec3<double>>& points, const std::vector<Triangle>& triangles,
                 ProtectingSphere kind = ProtectingSphere::equator);
  ~EquatorSpheres();
  size_t pencil_spheres() const { return pencil_; }  ///< triangles protected by a pencil sphere
  EquatorSpheres(EquatorSpheres&&) noexcept;

  /// A triangle whose equator sphere contains x (strictly inside or on it), or -1.  Triangles
  /// incident to vertex `self` are skipped (-1: none skipped).  Exact.
  int containing(const Vec3<double>& x, int self = -1) const;

  /// min(bound, min over triangles not incident to `self` of |x - c|^2 - R^2), exact.  Only
  /// spheres that can go below `bound` are visited; `bound` must be >= 0.
  Exact min_power(const Vec3<double>& x, int self, const Exact& bound) const;

  /// Beyond the paper (issue 10): replaces each triangle's equator sphere by another sphere
  /// through its three vertices, centre c + s n (n = (b - a) x (c - a), the outward normal
  /// of the outward-oriented triangle; s >= 0 moves the centre out of the domain), radius^2
  /// R^2 + s^2 |n|^2.  For a vertex x the power is pi_s(x) = pi_0(x) - 2 s n . (x - c): it
  /// grows for the vertices on the inner side of the triangle's plane (the interior and,
  /// where the boundary is convex, its neighbours) and shrinks for those on the outer side.
  /// s is half the largest value keeping every outer-side vertex outside (so they keep at
  /// least half their power), at most s |n| = R (radius sqrt 2 R).  Exact.  Every vertex is
  /// still strictly outside every sphere, and a triangle whose vertices have weight 0 stays
  /// protected by it; with weighted boundary vertices, as with the paper's limits, the end
  /// of the run certifies every boundary triangle exactly (certify_conformity).
  SphereShiftReport shift_outward();

  size_t size() const;
  /// The exact sphere of triangle t.
  const Sphere<Exact>& sphere(int t) const;

 private:
  const std::vector<Vec3<double>>& points_;
  const std::vector<Triangle>& triangles_;
  std::vector<FilteredSphere> spheres_;
  size_t pencil_ = 0;
  double h_ = 1;
  std::unique_ptr<BoxGrid> grid_;
  void build_grid();
};

/// Triangles of s whose equator sphere contains a vertex of `points` strictly inside, other than the triangle's own, as (triangle, vertex) pairs, one per offending
/// triangle (the vertex of smallest index).  Exact.
std::vector<std::pair<int, int>> unprotected_triangles(const std::vector<Vec3<double>>& points,
                                                       const std::vector<Triangle>& triangles);

/// How protection makes the boundary triangles Delaunay faces (issue 16).
///  - bisection: edge splits at midpoints only (each input triangle keeps a bisection
///    structure); the experimental paper's setting, the kit's data sets' published tables.
///  - refinement: Delaunay refinement of the surface's facets (protect_by_refinement).
///  - automatic (the default): bisection; where it reaches its cap, refinement from the input
///    surface instead (a surface bisection protects keeps its bisection result, and the kit's
///    published tables with it).
enum class ProtectionRule { bisection, refinement, automatic };
ProtectionRule parse_protection_rule(const std::string& s);
const char* to_string(ProtectionRule r);

struct ProtectionReport {
  ProtectionRule rule = ProtectionRule::bisection;
  size_t facets = 0;        ///< refinement: maximal coplanar regions of the input
  size_t facet_points = 0;  ///< refinement: circumcentres inserted inside facets
  size_t bisection_tried = 0;  ///< automatic: the splits bisection made before its cap (0: not tried or it protected)
  size_t initial_vertices = 0, initial_triangles = 0;
  size_t initial_unprotected = 0;
  ProtectingSphere kind = ProtectingSphere::equator;
  size_t pencil_protected = 0;  ///< at the end: triangles protected by a pencil sphere (kind pencil)
  size_t splits = 0;       ///< edges split (each adds one vertex and two triangles)
  size_t flips = 0;        ///< coplanar surface edges flipped to the Delaunay triangulation's tie breaking
  size_t planar_flips = 0; ///< Lawson flips in the input's planar regions (edges not locally Delaunay)
  size_t rounds = 0;
  size_t unprotected = 0;  ///< offending (or missing) triangles left (0 = conforming)
  size_t missing_faces = 0;  ///< at the last check: protected triangles the Delaunay triangulation left out (ties)
  int example_triangle = -1, example_vertex = -1;
  bool capped = false;     ///< stopped by the split cap
  std::string summary() const;
};

/// Makes the surface protected by edge bisection.  First the input's planar regions are made
/// Delaunay by Lawson flips (exactly coplanar neighbours only: the geometry is unchanged, and
/// the flips terminate).  Then, per round: find every offending
/// triangle (exactly) and choose one edge of each: the longest edge whose diametral sphere
/// contains the offending vertex (the edge it encroaches), else the longest edge; visit them
/// by decreasing length (ties by index) and mark each chosen edge for splitting unless a
/// triangle on either side already has a marked edge; split every marked edge at its midpoint (the double nearest (a + b) / 2), each of its
/// two triangles into two.  Rounds repeat until no triangle offends or `max_splits` is
/// reached.  When no triangle offends but the Delaunay triangulation leaves some out (ties),
/// a left-out triangle whose neighbour is coplanar with it, forming a strictly convex
/// quadrilateral, has their shared edge flipped if the Delaunay triangulation holds the other
/// diagonal's two triangles (exact; the surface's geometry is unchanged): a box's cocircular
/// faces need no split.  Only the left-out triangles no flip mends are split.  Sharp input
/// angles (two sheets of the surface meeting at a small angle) can
/// defeat bisection: the cap stops it and the report says what is left.  The surface is
/// re-checked (check_surface) after splitting.
/// The boundary triangles that are not faces of the Delaunay triangulation of the surface's
/// vertices (bounded/delaunay.hpp, delaunay_missing_faces); empty function: not checked.
using MissingFaces = std::function<std::vector<int>(const Surface&)>;
ProtectionReport protect(Surface& s, size_t max_splits, const MissingFaces& missing_faces = {},
                         const std::function<void(const std::string&)>& progress = {},
                         ProtectingSphere kind = ProtectingSphere::equator);

/// Protection by Delaunay refinement of the surface as a piecewise linear complex (issue 16;
/// after Shewchuk, Tetrahedral mesh generation by Delaunay refinement, SoCG 1998, without the
/// tetrahedron-quality rule).  Facets are the maximal edge-connected sets of exactly coplanar,
/// equally oriented input triangles; subsegments are the pieces of the edges between facets.
/// Each facet's triangles are kept Delaunay inside the facet by Lawson's flips (exact; a
/// subsegment is never flipped, so every facet keeps its region and every new point lies on
/// the input surface up to its rounding to doubles).  Per round, every boundary triangle with
/// a vertex strictly inside its equator sphere (or, when there is none, left out of the
/// Delaunay triangulation by a tie) gets its circumcentre, the centre of that sphere,
/// inserted in its facet -- unless the circumcentre lies beyond the facet (the subsegment the
/// walk towards it crosses is split) or strictly inside a subsegment's diametral sphere (those
/// subsegments are split instead).  A subsegment is split at its midpoint, or, when exactly
/// one of its ends is an input vertex, on the concentric shell (a power of two of the input's
/// unit from that vertex) nearest its midpoint (Ruppert 1995): subsegments that meet at a
/// small angle are then split at equal distances and stop encroaching each other.  No point
/// equal to an existing vertex is placed.  Stops when every boundary triangle is a Delaunay
/// face, or when `max_points` vertices were added or a round placed none (capped).  Not a
/// termination guarantee: Delaunay refinement's argument needs the input's angles between
/// adjacent facets and segments to be at least 90 degrees; below that (sharp creases, small
/// angles between input edges) a cascade is stopped by the cap, and the report says so.
/// `split_first`: triangles of s that get their circumcentre (by the same rules) in the first
/// round although they may be protected -- where the pipeline refines for a sliver
/// (PipelineOptions::refine_slivers); the rounds after it restore protection.  (Bisection's
/// longest-edge splits were tried for this on bisection-protected surfaces: they cascade, e.g.
/// CGAL's pipe.off and sphere966.off could not be protected again.)
/// `complex`: the piecewise linear complex a call refines, kept for the next call on its
/// result.  Empty on entry: the facets are found from s (as above) and s's vertices are the
/// input's; on return (when protection succeeded) it holds every triangle's facet, the facets'
/// normals and the input's vertex count, so that a later call on the refined surface (the
/// sliver refinement's passes) refines the same facets, subsegments and concentric shells.
/// Without it, a second call would take the refined surface as its input: a point inserted in
/// a facet is rounded off its plane, every triangle around it becomes a facet of its own, and
/// the new edges, subsegments meeting at small angles, cascade (CGAL's hog_small reached the
/// vertex cap after 41,000 points).
struct FacetComplex {
  std::vector<int> facet;            ///< per triangle of the surface
  std::vector<Vec3<double>> normal;  ///< per facet
  size_t input_vertices = 0;         ///< the surface's first vertices are the input's
  bool empty() const { return facet.empty(); }
};
ProtectionReport protect_by_refinement(Surface& s, size_t max_points, const MissingFaces& missing_faces = {},
                                       const std::function<void(const std::string&)>& progress = {},
                                       const std::vector<int>& split_first = {}, FacetComplex* complex = nullptr);

/// Certifies, exactly, that each boundary triangle is a face of the regular triangulation of
/// the weighted vertices: a sphere orthogonal to its three weighted vertices with positive
/// weighted square distance to every other weighted vertex exists (non-negative: a tie,
/// counted in `tied`: the triangle is then a face of a regular triangulation, chosen by tie
/// breaking).  The spheres orthogonal to
/// the three form a pencil, centres c0 + s n on the normal line through the orthocircle's
/// centre c0, and pi(q, s) = pi(q, 0) - 2 s n . (q - c0) is affine in s: the admissible s
/// form an open interval, intersected here with |s| |n| <= k R0 (k = kPencilReach = 2: spheres
/// at most sqrt 5 times the orthocircle, the range protection's pencil spheres use), which
/// bounds the vertices that need testing.  A triangle outside this
/// certificate may still be a face (a larger sphere may work); it is reported, not hidden.
struct ConformityReport {
  size_t triangles = 0, certified = 0;
  size_t at_equator = 0;  ///< certified by s = 0 (the weighted equator sphere) itself
  size_t tied = 0;        ///< certified only with a vertex on the sphere (a face by tie breaking)
  int first_failure = -1;
  bool ok() const { return certified == triangles; }
};
ConformityReport certify_conformity(const std::vector<Vec3<double>>& points, const std::vector<double>& weights,
                                    const std::vector<Triangle>& triangles);

}  // namespace sliverkit::bounded
