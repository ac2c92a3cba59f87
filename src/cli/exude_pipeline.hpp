// SPDX-License-Identifier: MIT
// The exudation pipeline behind `sliverkit exude` (and the main job of `sliverkit run`):
// points (file, or generated and refined), periodic Delaunay triangulation, exudation with
// certification, exact validation (regularity, equality with CGAL's rebuilt regular
// triangulation, Weight Property), statistics before and after; one JSON report.
#pragma once
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace sliverkit::cli {

struct ExudeCliOptions {
  std::string points;
  size_t n = 0;
  double rho0 = 1.0;
  std::uint64_t seed = 1;
  std::string generator = "uniform";
  double omega0 = 0.45;
  std::string criterion = "sigma", order = "random", check = "cross";
  std::string weights_out, mesh_out, json_out;
  bool json = false, quiet = false;
  int passes = 1;  ///< 1: the papers' single pass; more: beyond the papers (re-pumping upward)
  bool polish = false;       ///< beyond the papers: monotone ascent on the global minimum afterwards
  size_t polish_cells = 100;  ///< how many of the worst cells each polish round starts from
};


/// Runs the pipeline; throws InputError on bad input or failed validation.  Report keys:
/// vertices, min_sigma_before/after, min_dihedral_before/after_deg (true angle),
/// min_sine_dihedral_before/after_deg (CGAL's convention), decisions, mismatches,
/// decision_counters, validation, seconds (exudation alone), seconds_total, ...
nlohmann::json run_exudation(const ExudeCliOptions& options);

}  // namespace sliverkit::cli
