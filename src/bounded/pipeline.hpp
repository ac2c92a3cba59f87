// SPDX-License-Identifier: MIT
// The experimental paper's pipeline on a bounded domain (Sections 2-4): the boundary
// triangulation B (protected, protection.hpp), its conforming Delaunay triangulation I
// (tetrahedra outside removed), the Delaunay refinement R by sink insertion, and sliver
// exudation X with the paper's boundary limits -- on the same pumping engine as the periodic
// case (exudation/sweep.hpp: one pump_vertex; a boundary triangle is a wall, kWall).  Every
// stage is validated exactly; statistics count tetrahedra next to the boundary (a vertex on
// it) and interior ones apart, as in the paper's tables.
#pragma once
#include "bounded/delaunay.hpp"
#include "bounded/protection.hpp"
#include "bounded/remesh.hpp"
#include "bounded/surface.hpp"
#include "exudation/exude.hpp"
#include "quality/statistics.hpp"
#include "triangulation/validate.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace sliverkit::bounded {

struct PipelineOptions {
  double ratio = 1.0;      ///< R: refine r/l above this
  double omega0 = 0.45;    ///< X: weights below omega0^2 N(p)^2
  exudation::Criterion criterion = exudation::Criterion::zeta;
  exudation::Order order = exudation::Order::worst_first;
  exudation::Check check = exudation::Check::cross;
  std::uint64_t seed = 1;
  size_t max_splits = 0;           ///< protection: edge-split cap (0: 10 x the input's triangles + 1000)
  ProtectingSphere protecting = ProtectingSphere::equator;  ///< protection: equator or pencil spheres (issue 16)
  ProtectionRule protection = ProtectionRule::automatic;    ///< protection: bisection, facet refinement, or bisection then refinement (issue 16)
  size_t max_insertions = 2000000; ///< R: sink cap
  /// Beyond the experimental paper (issue 16): where X leaves a sliver, the boundary triangle
  /// whose protecting sphere holds its circumcentre is split (its circumcentre inserted in its
  /// facet by protect_by_refinement's rules, which then restore protection), else its boundary
  /// facets, else its circumcentre is added as an interior point; then R and X run again,
  /// keeping R's sinks outside the new protecting spheres.  Where the paper's X cannot reach:
  /// a sliver whose vertices lie on the boundary, or whose vertices' weights are capped by
  /// protecting spheres, cannot be exuded; the new point destroys it.  false: the paper's
  /// pipeline (the boundary stays as protection left it).
  bool refine_slivers = true;
  size_t max_sliver_passes = 16;   ///< refine_slivers: cap on the runs of R and X
  bool keep_cells = false;         ///< keep per-cell measures (mesh files, figures)
  /// Beyond the paper: also run X from the same R with shifted protecting spheres
  /// (EquatorSpheres::shift_outward) and report it as X+ beside the paper's X.
  bool boundary_aware = false;
  /// Not the surface as given (issue 16): replace it first by CGAL's isotropic remeshing with
  /// its sharp edges kept (remesh.hpp); the report says so and how far the two surfaces lie.
  std::optional<RemeshOptions> remesh;
  std::function<void(const std::string&)> progress;
};

/// A stage's statistics: all cells, and interior / next-to-the-boundary apart.
struct StageStatistics {
  quality::Statistics all, interior, boundary;
};

/// The boundary row B: the triangles' circumradius over shortest edge, exact extremes.
struct SurfaceRow {
  size_t vertices = 0, triangles = 0;
  double ratio_min = 0, ratio_avg = 0, ratio_max = 0;
};

/// The exact end-of-stage checks.
struct StageValidation {
  triangulation::ValidationReport regular;  ///< triangulation of the domain, locally regular
  ConformityReport conformity;              ///< every boundary triangle a face of Del / Reg (ties counted)
  bool ok() const { return regular.ok && conformity.ok(); }
};

/// Boundary limits of X (experimental paper, Section 3), checked exactly for every vertex:
/// weight <= |x - c|^2 - R^2 for every protecting sphere (non-incident ones for boundary
/// vertices), and the Weight Property 0 <= P^2 <= omega0^2 N(p)^2.
struct WeightLimitsReport {
  size_t vertices = 0, capped_by_boundary = 0;  ///< vertices whose limit is a protecting sphere
  size_t violations = 0;                        ///< must stay 0
  size_t weight_property_violations = 0;        ///< must stay 0
  size_t changed = 0;                           ///< vertices with a positive weight
};

/// One run of X on R: the exuded mesh, its statistics and exact checks.
struct ExudationStage {
  BoundedMesh mesh;
  exudation::ExudeResult exude;
  StageStatistics stats;
  StageValidation valid;
  WeightLimitsReport limits;
  SphereShiftReport shift;  ///< X+ only: how the protecting spheres were shifted
  double seconds = 0;
  bool ok() const {
    return valid.ok() && limits.violations == 0 && limits.weight_property_violations == 0 &&
           exude.counters.exact_invariant_violations == 0;
  }
};

/// The refinement where X leaves slivers (PipelineOptions::refine_slivers).
struct SliverRefinementReport {
  size_t passes = 0;               ///< runs of R and X (1: no sliver was refined)
  size_t kept_pass = 0;            ///< the pass whose R and X are the result (1: the paper's pipeline)
  size_t slivers_kept = 0;         ///< slivers in its X (proposed in doubles)
  /// Slivers, all passes, by what was done: a triangle whose sphere holds the circumcentre split,
  /// the cell's boundary facets split, its circumcentre added inside, or nothing.
  size_t by_sphere = 0, by_facet = 0, by_interior_point = 0, untreated = 0;
  size_t triangles_split = 0;      ///< triangles given to protect_by_refinement before the pass kept
  size_t vertices_added = 0;       ///< boundary vertices they added (with the protection after them)
  size_t sinks_dropped = 0;        ///< sinks of a pass not kept: inside a new protecting sphere
  std::string stopped;             ///< why the splits stopped with slivers left ("" otherwise)
};

struct PipelineResult {
  Surface input, boundary;  ///< as read (remeshed with PipelineOptions::remesh); after protection and R's boundary splits (B)
  std::optional<RemeshReport> remesh;  ///< PipelineOptions::remesh: what the remeshing did
  ProtectionReport protection;
  InitialReport initial;
  RefineReport refine;  ///< all passes: rounds in order, sinks inserted summed; the last pass's bad_left
  SliverRefinementReport sliver_refinement;
  exudation::ExudeResult exude;
  BoundedMesh I, R, X;
  SurfaceRow B;
  StageStatistics stats_I, stats_R, stats_X;
  StageValidation valid_I, valid_R, valid_X;
  WeightLimitsReport limits;
  /// seconds_R: R, and with refine_slivers every pass but the kept run of X (in seconds_X).
  double seconds_B = 0, seconds_I = 0, seconds_R = 0, seconds_X = 0, seconds_total = 0;
  /// Beyond the paper (PipelineOptions::boundary_aware): X from the same R with shifted
  /// protecting spheres.
  std::optional<ExudationStage> X_plus;
  bool ok() const {
    return valid_I.ok() && valid_R.ok() && valid_X.ok() && limits.violations == 0 &&
           limits.weight_property_violations == 0 && exude.counters.exact_invariant_violations == 0 &&
           (!X_plus || X_plus->ok());
  }
};

/// The weight cap of every vertex from the protecting spheres: min over triangles (not
/// incident to it) of |x - c|^2 - R^2, only below omega0^2 N(p)^2 (else that value).  Exact.
/// `spheres` are the protecting spheres of mesh.boundary over mesh.mesh.points.
std::vector<Exact> boundary_weight_caps(const BoundedMesh& mesh, const EquatorSpheres& spheres,
                                        const std::vector<Exact>& nn2, double omega0);

/// X on R under the boundary limits of `spheres` (the paper's equator spheres, or shifted
/// ones for X+), with (`evaluate`) its statistics, exact validation and the exact check of the
/// limits and the Weight Property for every vertex.
ExudationStage exudation_stage(const BoundedMesh& R, const EquatorSpheres& spheres, const std::vector<Exact>& nn2,
                               const PipelineOptions& options, bool evaluate = true);
/// The statistics and exact checks of an exudation_stage run without them.
void evaluate_exudation_stage(ExudationStage& x, const EquatorSpheres& spheres, const std::vector<Exact>& nn2,
                              const PipelineOptions& options);

/// Runs B -> I -> R -> X on a checked surface (remeshed first with options.remesh).  Throws
/// ProtectionError when the boundary cannot be protected (the report says what is left), and
/// SurfaceError when the remeshing gives an invalid surface.
PipelineResult run_pipeline(const Surface& input, const PipelineOptions& options);

/// Statistics of a bounded mesh, interior and next-to-the-boundary apart.
StageStatistics stage_statistics(const BoundedMesh& m, bool keep_cells);

/// The paper's table (Tables 1-5 layout): rows B, I, R, X, then the distribution tables
/// int/bd; as markdown and as CSV.
std::string table_markdown(const PipelineResult& r);
std::string table_csv(const PipelineResult& r);

}  // namespace sliverkit::bounded
