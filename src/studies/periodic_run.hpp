// SPDX-License-Identifier: MIT
// The periodic sliver-exudation pipeline, in memory, with a typed result (the bounded
// pipeline's counterpart is bounded::PipelineResult): the periodic Delaunay triangulation of
// S0 + Z^3, exudation with every floating-point pumping decision certified (theory paper,
// Section 7; exudation/exude.hpp), the exact validation of the result (locally regular,
// equal to CGAL's regular triangulation rebuilt from the final weights, Weight Property
// [omega0] exactly), and the statistics before and after.  `sliverkit exude`, the main job
// (`sliverkit run`) and the sigma0 sweep all run it.
#pragma once
#include "exudation/exude.hpp"
#include "geometry/vec3.hpp"
#include "quality/statistics.hpp"
#include "triangulation/periodic_mesh.hpp"
#include "triangulation/validate.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace sliverkit::studies {

struct PeriodicRunOptions {
  exudation::ExudeOptions exude;  ///< criterion, order, check, omega0, seed, passes, polish
  /// Per-cell measures of the exuded triangulation (for mesh files and plots).
  bool keep_cells_after = false;
  /// Per-cell measures of the Delaunay triangulation.
  bool keep_cells_before = false;
  /// Statistics of the exuded triangulation taken on CGAL's rebuild (the triangulation the
  /// validation proved equal to the maintained one, in CGAL's cell order) instead of on the
  /// maintained mesh; per-cell lists then follow CGAL's order.
  bool statistics_on_rebuild = false;
};

/// The exact validation of an exuded triangulation.
struct PeriodicValidation {
  triangulation::ValidationReport regular;       ///< is_regular_exact on the maintained mesh
  bool equals_cgal_rebuild = false;              ///< same cells as CGAL's regular triangulation
  size_t cells_differing_from_cgal = 0;
  size_t hidden_points = 0;                      ///< points CGAL's rebuild hides
  std::string cgal_rebuild_error;                ///< "" unless the rebuild threw
  triangulation::WeightPropertyReport weight_property;
  double seconds = 0;
  bool ok() const { return regular.ok && weight_property.ok; }
  /// ok() and equal to CGAL's rebuild, hiding no point.
  bool passed() const { return ok() && equals_cgal_rebuild && hidden_points == 0; }
};

struct PeriodicRun {
  PeriodicRunOptions options;
  size_t vertices = 0;
  quality::Statistics before, after;
  exudation::ExudeResult exude;                  ///< weights, decision counters, mismatch log
  triangulation::PeriodicMesh result;            ///< the exuded (weighted) triangulation
  PeriodicValidation validation;
  double seconds_delaunay = 0;
  double seconds_total = 0;
};

/// The exudation's progress as "\rexude: done/total vertices" on stderr (exude, run).
std::function<void(size_t done, size_t total)> exude_progress_on_stderr();

/// Runs the pipeline on `points` (in [0,1)^3).  Throws io::InputError when the points admit
/// no periodic Delaunay triangulation; a failed validation is reported in the result, not
/// thrown (the caller decides).
PeriodicRun run_periodic(const std::vector<geometry::Vec3<double>>& points, const PeriodicRunOptions& options);

/// The report of `sliverkit exude` (keys: vertices, criterion, order, check, omega0, seed,
/// before/after statistics, decisions, mismatches, decision_counters, mismatch_log,
/// validation, passes, polish, weights_changed, seconds...).  `input` holds where the points
/// came from (studies::load_points' record) and is merged in first.
nlohmann::json exude_report(const PeriodicRun& run, const nlohmann::json& input);

}  // namespace sliverkit::studies
