// SPDX-License-Identifier: MIT
#include "exudation/mesh.hpp"

#include <stdexcept>

namespace sliverkit::exudation {

Mesh::Mesh(PeriodicMesh mesh) : mesh_(std::move(mesh)) {
  alive_.assign(mesh_.cells.size(), 1);
  live_ = mesh_.cells.size();
  if (mesh_.weights.size() != mesh_.points.size()) mesh_.weights.assign(mesh_.points.size(), 0.0);
  vertex_cell_.assign(mesh_.points.size(), -1);
  for (size_t c = 0; c < mesh_.cells.size(); ++c)
    for (int v : mesh_.cells[c].vertex) vertex_cell_[v] = static_cast<int>(c);
}

int Mesh::index_of(int c, int v) const {
  for (int i = 0; i < 4; ++i)
    if (mesh_.cells[c].vertex[i] == v) return i;
  return -1;
}

Offset Mesh::neighbour_shift(int from, const Offset& from_shift, int facet, int to) const {
  const PeriodicCell& a = mesh_.cells[from];
  const int j = (facet + 1) % 4;  // a vertex of the shared facet
  const int k = index_of(to, a.vertex[j]);
  if (k < 0) throw std::logic_error("neighbour_shift: cells do not share the facet");
  return sub(add(a.offset[j], from_shift), mesh_.cells[to].offset[k]);
}

std::vector<int> Mesh::replace(const std::vector<int>& removed, std::vector<PeriodicCell> created) {
  for (int c : removed) {
    if (!alive_[c]) throw std::logic_error("Mesh::replace: cell removed twice");
    alive_[c] = 0;
    free_.push_back(c);
    --live_;
  }
  std::vector<int> ids;
  ids.reserve(created.size());
  for (auto& cell : created) {
    int id;
    if (!free_.empty()) {
      id = free_.back();
      free_.pop_back();
      mesh_.cells[id] = cell;
    } else {
      id = static_cast<int>(mesh_.cells.size());
      mesh_.cells.push_back(cell);
      alive_.push_back(0);
    }
    alive_[id] = 1;
    ++live_;
    ids.push_back(id);
  }
  for (int id : ids)
    for (int v : mesh_.cells[id].vertex) vertex_cell_[v] = id;
  return ids;
}

PeriodicMesh Mesh::snapshot() const {
  PeriodicMesh out;
  out.points = mesh_.points;
  out.weights = mesh_.weights;
  std::vector<int> renumber(mesh_.cells.size(), -1);
  for (size_t c = 0; c < mesh_.cells.size(); ++c)
    if (alive_[c]) {
      renumber[c] = static_cast<int>(out.cells.size());
      out.cells.push_back(mesh_.cells[c]);
    }
  for (auto& c : out.cells)
    for (int& n : c.neighbor) n = n == kWall ? kWall : renumber[n];
  return out;
}

}  // namespace sliverkit::exudation
