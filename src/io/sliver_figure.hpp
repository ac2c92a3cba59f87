// SPDX-License-Identifier: MIT
// The experimental paper's Fig. 10: a bounded domain's boundary as transparent edges and,
// panel by panel (the stages I, R, X of the pipeline), its slivers as opaque tetrahedra.
// Rendered to PNG by gnuplot (io/gnuplot.hpp).
#pragma once
#include "geometry/vec3.hpp"
#include "io/gnuplot.hpp"

#include <array>
#include <string>
#include <vector>

namespace sliverkit::io {

struct SliverPanel {
  std::string name;  ///< panel title before ": N slivers"
  std::string file;  ///< its data file's name inside gnuplot's directory ("I.dat")
  std::vector<std::array<geometry::Vec3<double>, 4>> slivers;
};

/// The boundary (`points`, `triangles`; at most about 20,000 triangles drawn, evenly
/// strided) in a first panel titled with `boundary_triangles`, then one panel per entry of
/// `panels`.  Throws PlotError.
std::string sliver_figure_png(const std::vector<geometry::Vec3<double>>& points,
                              const std::vector<std::array<int, 3>>& triangles, size_t boundary_triangles,
                              const std::vector<SliverPanel>& panels);

}  // namespace sliverkit::io
