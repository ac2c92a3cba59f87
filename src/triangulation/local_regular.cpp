// SPDX-License-Identifier: MIT
#include "triangulation/local_regular.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Regular_triangulation_cell_base_3.h>
#include <CGAL/Regular_triangulation_vertex_base_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>

namespace sliverkit::triangulation {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, K, CGAL::Regular_triangulation_vertex_base_3<K>>;
using Cb = CGAL::Regular_triangulation_cell_base_3<K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using RT = CGAL::Regular_triangulation_3<K, Tds>;

}  // namespace

std::optional<std::vector<std::array<int, 4>>> local_regular_cells(const std::vector<LocalWeightedPoint>& points) {
  RT rt;
  for (size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    // x + shift as a lazily exact sum: the rounded double x + shift would move the point.
    const K::Point_3 x(K::FT(p.x.x) + K::FT(p.shift[0]), K::FT(p.x.y) + K::FT(p.shift[1]),
                       K::FT(p.x.z) + K::FT(p.shift[2]));
    const auto v = rt.insert(K::Weighted_point_3(x, K::FT(p.weight)));
    if (v != RT::Vertex_handle()) v->info() = static_cast<int>(i);
  }
  if (rt.dimension() != 3 || rt.number_of_vertices() != points.size()) return std::nullopt;
  std::vector<std::array<int, 4>> cells;
  cells.reserve(rt.number_of_finite_cells());
  for (auto c = rt.finite_cells_begin(); c != rt.finite_cells_end(); ++c)
    cells.push_back({c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()});
  return cells;
}

}  // namespace sliverkit::triangulation
