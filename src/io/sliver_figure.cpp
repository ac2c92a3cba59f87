// SPDX-License-Identifier: MIT
#include "io/sliver_figure.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace sliverkit::io {
namespace {

/// Every face of every tetrahedron as a closed polygon (gnuplot's "with polygons").
std::string faces(const std::vector<std::array<geometry::Vec3<double>, 4>>& tets) {
  std::string d;
  char buf[160];
  for (const auto& v : tets)
    for (int f = 0; f < 4; ++f) {
      for (int k = 0; k < 4; ++k) {
        if (k == f) continue;
        std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g\n", v[k].x, v[k].y, v[k].z);
        d += buf;
      }
      d += "\n";
    }
  return d.empty() ? std::string("nan nan nan\n\n") : d;
}

}  // namespace

std::string sliver_figure_png(const std::vector<geometry::Vec3<double>>& pts,
                              const std::vector<std::array<int, 3>>& triangles, size_t boundary_triangles,
                              const std::vector<SliverPanel>& panels) {
  std::string edges;
  char buf[160];
  const size_t stride = std::max<size_t>(1, triangles.size() / 20000);
  for (size_t t = 0; t < triangles.size(); t += stride) {
    const auto& tr = triangles[t];
    for (int k = 0; k < 3; ++k) {
      const auto& a = pts[tr[k]];
      const auto& b = pts[tr[(k + 1) % 3]];
      std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g\n%.9g %.9g %.9g\n\n", a.x, a.y, a.z, b.x, b.y, b.z);
      edges += buf;
    }
  }
  const size_t n = panels.size() + 1;
  std::ostringstream gp;
  gp << "set terminal pngcairo size " << 500 * n << ",560 font 'sans,13'\nset output 'plot.png'\n"
        "set view equal xyz\nunset border\nunset tics\nunset key\nset view 60,30\n"
        "set multiplot layout 1," << n << "\n"
     << "set title 'B: " << boundary_triangles << " boundary triangles'\n"
     << "splot 'edges.dat' with lines lc rgb '#404060a0' lw 0.5\n";
  std::vector<std::pair<std::string, std::string>> data{{"edges.dat", edges}};
  for (const auto& p : panels) {
    gp << "set title '" << p.name << ": " << p.slivers.size() << " slivers (ζ < 5°)'\n"
       << "splot 'edges.dat' with lines lc rgb '#c0808080' lw 0.5, '" << p.file
       << "' with polygons fs solid 1.0 fc rgb '#c02020'\n";
    data.push_back({p.file, faces(p.slivers)});
  }
  gp << "unset multiplot\n";
  return gnuplot_png(gp.str(), data);
}

}  // namespace sliverkit::io
