// SPDX-License-Identifier: MIT
// JSON pieces that several reports share, so that a quantity has one key in all of them: the
// exact validator's counts (stats, mesh) and the exudation's decision counters and mismatch
// log (exude and run through studies/periodic_run, mesh through studies/mesh_report).
#pragma once
#include "exudation/exude.hpp"
#include "triangulation/validate.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace sliverkit::studies {

/// The validator's counts under their own names: cells, non_regular_facets,
/// cospherical_facets, non_positive_cells, adjacency_errors, missing_vertices.
nlohmann::json validation_counts_json(const triangulation::ValidationReport& v);

/// Each kind of compared decision, its count and its mismatches: pops, pop_mismatches,
/// invariant_checks, invariant_violations, argmax(_mismatches), inside(_mismatches),
/// limit(_mismatches).
nlohmann::json decision_counters_json(const exudation::DecisionCounters& c);

/// The disagreements kept in a run's log: [{vertex, kind, detail}, ...].
nlohmann::json mismatch_log_json(const std::vector<exudation::MismatchRecord>& log);

}  // namespace sliverkit::studies
