// SPDX-License-Identifier: MIT
#include "exudation/weight_reset.hpp"

#include "exudation/certified.hpp"
#include "exudation/critical_weight.hpp"
#include "exudation/star_surgery.hpp"
#include "triangulation/local_regular.hpp"

#include <algorithm>

namespace sliverkit::exudation {
namespace {

/// +1 or -1: on which side of its facet opposite slot i the vertex in slot i of a positively
/// oriented cell lies, relative to the facet's vertex copies in sorted order.  Two cells
/// sharing a facet lie on the same side of it iff their signs agree (no arithmetic needed).
int apex_side(const std::array<Ref, 4>& cell, int i) {
  std::array<Ref, 3> f;
  for (int j = 0, m = 0; j < 4; ++j)
    if (j != i) f[m++] = cell[j];
  int parity = (3 - i) % 2 ? -1 : 1;  // moving slot i to slot 3
  for (int a = 0; a < 3; ++a)  // bubble sort, counting transpositions
    for (int b = 0; b + 1 < 3 - a; ++b)
      if (f[b + 1] < f[b]) std::swap(f[b], f[b + 1]), parity = -parity;
  return parity;
}

}  // namespace

std::optional<WeightReset> reset_weight_to_zero(Mesh& mesh, int p) {
  WeightReset r;
  r.old_weight = mesh.weight(p);
  const auto star = star_cells(mesh, p);
  std::vector<int> star_ids;
  std::vector<Ref> link;
  std::map<FacetKey, int> link_side;  // link facet -> the side p lies on
  for (const auto& [s, ds] : star) {
    const auto refs = cell_refs(mesh, s, ds);
    const int ip = mesh.index_of(s, p);
    for (int i = 0; i < 4; ++i)
      if (mesh.cell(s).neighbor[i] == kWall) return std::nullopt;  // bounded domains: not here
    const FacetKey key = facet_key(refs, ip);
    r.outside[key] = {mesh.cell(s).neighbor[ip], mesh.neighbour_shift(s, ds, ip, mesh.cell(s).neighbor[ip])};
    link_side[key] = apex_side(refs, ip);
    for (int i = 0; i < 4; ++i)
      if (i != ip) link.push_back(refs[i]);
    star_ids.push_back(s);
    r.old_star.push_back(periodic_cell(refs));
  }
  std::sort(link.begin(), link.end());
  link.erase(std::unique(link.begin(), link.end()), link.end());
  // T0 inside the star: the cells of the regular triangulation of the link that fill it.
  // They are cells of T0 (their orthospheres are empty of S \ {p}: T0's cells there have
  // only link vertices), and T0's cells fill the star, so no other cell can be inside.
  std::vector<triangulation::LocalWeightedPoint> local;
  for (const Ref& x : link) local.push_back({mesh.data().points[x.v], x.o, mesh.weight(x.v)});
  const auto tets = triangulation::local_regular_cells(local);
  if (!tets) return std::nullopt;
  std::vector<std::array<Ref, 4>> cells;
  std::map<FacetKey, std::vector<std::pair<int, int>>> by_facet;  // facet -> (cell, slot)
  for (const auto& t : *tets) {
    std::array<Ref, 4> c;
    for (int i = 0; i < 4; ++i) c[i] = link[t[i]];
    for (int i = 0; i < 4; ++i) by_facet[facet_key(c, i)].push_back({static_cast<int>(cells.size()), i});
    cells.push_back(c);
  }
  // Flood fill from the link facets (each a facet of the local triangulation, the hole on
  // p's side), never crossing a link facet.
  std::vector<char> in_hole(cells.size(), 0);
  std::vector<int> stack;
  for (const auto& [key, side] : link_side) {
    const auto it = by_facet.find(key);
    if (it == by_facet.end()) return std::nullopt;  // not a facet there: degenerate, give up
    int found = -1;
    for (const auto& [c, i] : it->second)
      if (apex_side(cells[c], i) == side) found = c;
    if (found < 0) return std::nullopt;  // the hole side is outside the link's hull
    if (!in_hole[found]) in_hole[found] = 1, stack.push_back(found);
  }
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    for (int i = 0; i < 4; ++i) {
      const FacetKey key = facet_key(cells[c], i);
      if (link_side.count(key)) continue;
      const auto& sides = by_facet.at(key);
      if (sides.size() != 2) return std::nullopt;  // the hole leaks to the hull: inconsistent
      const int n = sides[0].first == c ? sides[1].first : sides[0].first;
      if (!in_hole[n]) in_hole[n] = 1, stack.push_back(n);
    }
  }
  // C(0): the hole's cells in conflict with p at weight 0 (critical weight < 0, exactly);
  // p's star at weight 0 is the cone over its boundary, the rest of the hole stays.
  std::vector<char> in_c0(cells.size(), 0);
  {
    CGAL::Protect_FPU_rounding<true> rounding;
    const Certified zero(0);
    for (size_t c = 0; c < cells.size(); ++c)
      if (in_hole[c]) in_c0[c] = certified_critical_weight(mesh, p, cells[c]) < zero;
  }
  std::vector<PeriodicCell> created;
  std::vector<size_t> kept;  // indices into created of the hole's cells outside C(0)
  size_t cones = 0;
  for (size_t c = 0; c < cells.size(); ++c) {
    if (!in_hole[c]) continue;
    if (!in_c0[c]) {
      kept.push_back(created.size());
      created.push_back(periodic_cell(cells[c]));
      continue;
    }
    for (int i = 0; i < 4; ++i) {
      const auto& sides = by_facet.at(facet_key(cells[c], i));
      bool interior = false;
      for (const auto& [n, j] : sides) interior |= n != static_cast<int>(c) && in_c0[n];
      if (interior) continue;
      std::array<Ref, 4> cone = cells[c];
      cone[i] = Ref{p, {0, 0, 0}};  // p lies on the side of the vertex it replaces
      created.push_back(periodic_cell(cone));
      ++cones;
    }
  }
  if (cones == 0) return std::nullopt;  // p would be hidden at weight 0 (cannot happen under the Weight Property)
  r.cells = replace_region(mesh, star_ids, std::move(created), r.outside, {});
  for (size_t k : kept) r.released.push_back(r.cells[k]);
  mesh.set_weight(p, 0);
  return r;
}

void undo_reset(Mesh& mesh, int p, const WeightReset& r) {
  replace_region(mesh, r.cells, r.old_star, r.outside, {});
  mesh.set_weight(p, r.old_weight);
}

}  // namespace sliverkit::exudation
