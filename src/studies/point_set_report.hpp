// SPDX-License-Identifier: MIT
// `sliverkit points` as a study: a seeded periodic point set S0, refined to Ratio Property
// [rho0] (Section 2) by circumcentre insertion, triangulated (CGAL's periodic Delaunay
// triangulation) and certified exactly (max X/L; optionally is_delaunay_exact).
#pragma once
#include "geometry/vec3.hpp"
#include "pointsets/generators.hpp"
#include "triangulation/refine.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sliverkit::studies {

struct PointSetStudy {
  pointsets::GeneratorOptions generator;
  triangulation::RefinementOptions refinement;  ///< rho0 = 0: no refinement
  bool self_check = false;                      ///< validate the final triangulation exactly
};

struct PointSetReport {
  std::vector<geometry::Vec3<double>> points;
  nlohmann::json report;  ///< `points --json` (without "out"), timings in "time_*_s"
};

/// Generates, refines, triangulates and certifies.  Throws io::InputError when the points
/// cannot be triangulated or the exact validation fails.
PointSetReport point_set_report(const PointSetStudy& study);

/// The report as text (a few lines; the exact (X/L)^2 only in the JSON).
std::string render_point_set_report(const nlohmann::json& report);

}  // namespace sliverkit::studies
