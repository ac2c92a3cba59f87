// SPDX-License-Identifier: MIT
// One vertex's prestar sweep as a report (`sliverkit pump`; theory paper, Section 7,
// "Searching the skyline"; experimental paper, PUMP): on the periodic Delaunay triangulation
// of a point set, decided exactly (pump_vertex<Exact>): every absorbed cell with its critical
// weight, the skyline [t_i, t_{i+1}) with its height (the minimum quality over p's star), and
// the chosen weight: a double strictly inside a highest interval (ties: the smallest
// weight), verified exactly, as `sliverkit exude` would apply it.  The double sweep runs
// beside it and its proposal is compared.
#pragma once
#include "exudation/pump.hpp"
#include "io/skyline_plot.hpp"
#include "studies/point_source.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace sliverkit::studies {

struct PumpStudy {
  long vertex = 0;  ///< 0-based index into the point set
  PointSource points;
  double omega0 = 0.45;  ///< Weight Property [omega0]: W(p) = [0, omega0^2 N(p)^2]
  exudation::Criterion criterion = exudation::Criterion::sigma;
};

/// The sweep of `study.vertex` (the JSON of `pump --json`).  Throws io::InputError for bad
/// points or a vertex index out of range.
nlohmann::json pump_report(const PumpStudy& study);

/// The report as text: the limits, the skyline table (exact bounds and heights), the choice.
std::string render_pump_report(const nlohmann::json& report);

/// The report's skyline as the theory paper's Fig. 12 (io::skyline_png draws it).
io::SkylinePlot skyline_plot(const nlohmann::json& report);

}  // namespace sliverkit::studies
