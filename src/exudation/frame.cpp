// SPDX-License-Identifier: MIT
#include "exudation/frame.hpp"

#include <algorithm>
#include <set>

namespace sliverkit::exudation {

std::vector<std::pair<int, Offset>> star_cells(const Mesh& mesh, int p) {
  const int c0 = mesh.vertex_cell(p);
  const int i0 = mesh.index_of(c0, p);
  std::vector<std::pair<int, Offset>> star, stack{{c0, sub({0, 0, 0}, mesh.cell(c0).offset[i0])}};
  std::set<int> seen{c0};
  while (!stack.empty()) {
    const auto [s, ds] = stack.back();
    stack.pop_back();
    star.push_back({s, ds});
    const int ip = mesh.index_of(s, p);
    for (int i = 0; i < 4; ++i) {
      if (i == ip) continue;
      const int n = mesh.cell(s).neighbor[i];
      if (n == kWall) continue;  // a boundary facet through p (bounded domains)
      if (seen.insert(n).second) stack.push_back({n, mesh.neighbour_shift(s, ds, i, n)});
    }
  }
  std::sort(star.begin(), star.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return star;
}

std::array<Ref, 4> cell_refs(const Mesh& mesh, int c, const Offset& shift) {
  std::array<Ref, 4> r;
  for (int i = 0; i < 4; ++i) r[i] = mesh.ref(c, i, shift);
  return r;
}

FacetKey facet_key(const std::array<Ref, 4>& refs, int without) {
  FacetKey k;
  for (int i = 0, n = 0; i < 4; ++i)
    if (i != without) k[n++] = refs[i];
  std::sort(k.begin(), k.end());
  return k;
}

FacetKey facet_key(const PeriodicCell& c, int without) {
  std::array<Ref, 4> refs;
  for (int j = 0; j < 4; ++j) refs[j] = {c.vertex[j], c.offset[j]};
  return facet_key(refs, without);
}

PeriodicCell periodic_cell(const std::array<Ref, 4>& refs) {
  PeriodicCell c;
  for (int i = 0; i < 4; ++i) {
    c.vertex[i] = refs[i].v;
    c.offset[i] = refs[i].o;
  }
  return c;
}

}  // namespace sliverkit::exudation
