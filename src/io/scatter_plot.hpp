// SPDX-License-Identifier: MIT
// The ratio-angle scatter plot of the experimental paper's Fig. 3: every tetrahedron as a
// point (r/l, zeta) in the ratio-angle plane, r/l on a logarithmic axis, zeta in degrees;
// coloured by the shape class of the theory paper's taxonomy (shape_taxonomy.hpp), so the
// regions of Fig. 3 show: good tetrahedra near the upper left corner, slivers reaching the
// left boundary at small angle, needles at large ratio.  Rendered to PNG by gnuplot.
#pragma once
#include "io/gnuplot.hpp"
#include "quality/statistics.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace sliverkit::io {

/// The PNG bytes of the ratio-angle plot of `cells` (flat cells are skipped), zeta in
/// `convention`.  Data and script go to a private temporary directory, removed afterwards.
std::string ratio_angle_plot_png(const std::vector<quality::CellMeasures>& cells, geometry::DihedralConvention convention,
                                 const std::string& title);

}  // namespace sliverkit::io
