// SPDX-License-Identifier: MIT
// The report of `sliverkit mesh SURFACE`: the experimental paper's pipeline B -> I -> R -> X
// on a bounded domain (bounded/pipeline.hpp) as the JSON report, the markdown summary (the
// paper's table, Tables 1-5 layout), and the files of the output directory: the meshes of I,
// R and X with per-cell fields, the weights, the figure (Fig. 10: slivers inside the
// transparent boundary).
#pragma once
#include "bounded/pipeline.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace sliverkit::studies {

/// Reads `surface` and runs the pipeline; a bad surface (or one that cannot be protected)
/// throws io::InputError "<surface>: <what>".
bounded::PipelineResult mesh_pipeline(const std::string& surface, const bounded::PipelineOptions& options);

/// report.json (and `mesh --json`).
nlohmann::json mesh_report(const std::string& surface, const bounded::PipelineOptions& options,
                           const bounded::PipelineResult& result);

/// The markdown summary: a title, the paper's table, protection, exact validation, X (and X+).
std::string render_mesh_report(const std::string& surface, const bounded::PipelineResult& result,
                               const nlohmann::json& report);

/// The output directory's files (name, bytes), in writing order: I, R, X (and Xplus) as
/// .mesh and .vtu, boundary.off, the weights, table.csv, report.json, slivers.png (when
/// `figure` and gnuplot draws it) and table.md (`markdown` with the figure's link or why it
/// is missing).
std::vector<std::pair<std::string, std::string>> mesh_output_files(const bounded::PipelineResult& result,
                                                                   const nlohmann::json& report,
                                                                   const std::string& markdown, bool figure);

}  // namespace sliverkit::studies
