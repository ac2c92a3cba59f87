// SPDX-License-Identifier: MIT
#include "exudation/star_surgery.hpp"

#include "exudation/replay.hpp"

#include <algorithm>
#include <stdexcept>

namespace sliverkit::exudation {

std::vector<int> replace_region(Mesh& mesh, const std::vector<int>& removed, std::vector<PeriodicCell> created,
                                const std::map<FacetKey, std::pair<int, Offset>>& outside,
                                const std::set<FacetKey>& walls) {
  struct OuterLink {
    int outer, k;
    Offset shift;
    size_t created, i;
  };
  std::vector<OuterLink> links;
  for (size_t n = 0; n < created.size(); ++n) {
    PeriodicCell& c = created[n];
    for (int i = 0; i < 4; ++i) {
      const auto it = outside.find(facet_key(c, i));
      if (it == outside.end()) continue;
      const auto& [outer, shift] = it->second;
      // Across the facet: the outer cell, whose vertex off the facet is found by translating
      // it into p's frame.
      const PeriodicCell& o = mesh.cell(outer);
      int k = -1;
      for (int j = 0; j < 4; ++j) {
        const Ref r{o.vertex[j], add(o.offset[j], shift)};
        if (std::find(it->first.begin(), it->first.end(), r) == it->first.end()) k = j;
      }
      if (k < 0) throw std::logic_error("replace_region: outer cell does not match its facet");
      c.neighbor[i] = outer;
      c.opposite_vertex[i] = o.vertex[k];
      c.opposite_offset[i] = add(o.offset[k], shift);
      links.push_back({outer, k, shift, n, static_cast<size_t>(i)});
    }
  }
  const std::vector<int> ids = mesh.replace(removed, std::move(created));
  // Facets inside the region, matched by their sorted vertex copies.
  std::map<FacetKey, std::pair<int, int>> open;
  for (size_t n = 0; n < ids.size(); ++n) {
    PeriodicCell& c = mesh.mutable_cell(ids[n]);
    for (int i = 0; i < 4; ++i) {
      const FacetKey key = facet_key(c, i);
      if (outside.count(key)) continue;
      auto it = open.find(key);
      if (it == open.end()) {
        open[key] = {ids[n], i};
        continue;
      }
      const auto [other, oi] = it->second;
      open.erase(it);
      PeriodicCell& d = mesh.mutable_cell(other);
      c.neighbor[i] = other;
      c.opposite_vertex[i] = d.vertex[oi];
      c.opposite_offset[i] = d.offset[oi];
      d.neighbor[oi] = ids[n];
      d.opposite_vertex[oi] = c.vertex[i];
      d.opposite_offset[oi] = c.offset[i];
    }
  }
  for (const auto& [key, side] : open) {
    if (!walls.count(key)) throw std::logic_error("replace_region: the new region is not closed");
    PeriodicCell& c = mesh.mutable_cell(side.first);
    c.neighbor[side.second] = kWall;
    c.opposite_vertex[side.second] = -1;
    c.opposite_offset[side.second] = {0, 0, 0};
  }
  for (const auto& l : links) {
    const PeriodicCell& c = mesh.cell(ids[l.created]);
    PeriodicCell& o = mesh.mutable_cell(l.outer);
    o.neighbor[l.k] = ids[l.created];
    o.opposite_vertex[l.k] = c.vertex[l.i];
    o.opposite_offset[l.k] = sub(c.offset[l.i], l.shift);
  }
  return ids;
}

std::vector<int> apply_pump(Mesh& mesh, int p, const std::vector<int>& absorbed, double weight) {
  const ReplayedPrestar prestar = replay_prestar(mesh, p, absorbed);
  std::vector<PeriodicCell> created;
  std::map<FacetKey, std::pair<int, Offset>> outside;
  for (const auto& [key, f] : prestar.boundary()) {
    PeriodicCell c = periodic_cell(f.cone);
    if (f.outer == kWall) {  // the cone's base is a boundary triangle
      c.neighbor[f.apex] = kWall;
      c.opposite_vertex[f.apex] = -1;
      c.opposite_offset[f.apex] = {0, 0, 0};
    } else {
      outside[key] = {f.outer, f.outer_shift};
    }
    created.push_back(c);
  }
  // Walls through p (boundary triangles at a boundary vertex of a bounded domain) stay walls
  // of the new star, and so do the walls under the cones; only bounded meshes have walls,
  // and their offsets are all 0.
  std::set<FacetKey> walls;
  for (const auto& [key, f] : prestar.boundary())
    if (f.outer == kWall) walls.insert(key);
  const std::vector<int> replaced = prestar.replaced_cells();
  for (int r : replaced)
    for (int i = 0; i < 4; ++i)
      if (mesh.cell(r).neighbor[i] == kWall) walls.insert(facet_key(mesh.cell(r), i));
  const std::vector<int> ids = replace_region(mesh, replaced, std::move(created), outside, walls);
  mesh.set_weight(p, weight);
  return ids;
}

}  // namespace sliverkit::exudation
