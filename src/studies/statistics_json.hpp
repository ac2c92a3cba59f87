// SPDX-License-Identifier: MIT
// The statistics of a triangulation as the exudation reports keep them (`sliverkit exude`,
// the main job, the sigma0 sweep): the summary fields, and the summary with the
// experimental paper's bins.
#pragma once
#include "quality/statistics.hpp"

#include <nlohmann/json.hpp>

namespace sliverkit::studies {

/// tetrahedra, min_sigma, min_dihedral_deg (true angle), min_sine_dihedral_deg (CGAL's
/// convention), max_radius_edge, slivers_zeta_below_5, slivers_sine_below_5, slivers_sigma.
nlohmann::json statistics_summary_json(const quality::Statistics& s);
/// The summary and the bins: dihedral_true_bins, dihedral_folded_bins, radius_edge_bins.
nlohmann::json statistics_bins_json(const quality::Statistics& s);

}  // namespace sliverkit::studies
