// SPDX-License-Identifier: MIT
// The pumping engine's mutable triangulation: a PeriodicMesh whose cells can be replaced
// (the star of a pumped vertex, Section 7 of the theory paper), with vertex -> incident cell.
// All pumping geometry happens in the frame of the pumped vertex p (p at offset 0); a cell
// is brought into that frame by a translation `shift` of its stored offsets.
#pragma once
#include "triangulation/periodic_mesh.hpp"

#include <vector>

namespace sliverkit::exudation {

using triangulation::kWall;
using triangulation::Offset;
using triangulation::PeriodicCell;
using triangulation::PeriodicMesh;

/// A copy of a vertex of S0 in R^3: points[v] + o.
struct Ref {
  int v;
  Offset o;
  bool operator==(const Ref& r) const { return v == r.v && o == r.o; }
  bool operator<(const Ref& r) const { return v != r.v ? v < r.v : o < r.o; }
};

inline Offset add(const Offset& a, const Offset& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Offset sub(const Offset& a, const Offset& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

class Mesh {
 public:
  explicit Mesh(PeriodicMesh mesh);

  const PeriodicMesh& data() const { return mesh_; }

  const PeriodicCell& cell(int c) const { return mesh_.cells[c]; }
  bool alive(int c) const { return alive_[c] != 0; }
  size_t cell_slots() const { return mesh_.cells.size(); }
  size_t live_cells() const { return live_; }
  int vertex_cell(int v) const { return vertex_cell_[v]; }
  double weight(int v) const { return mesh_.weights[v]; }
  void set_weight(int v, double w) { mesh_.weights[v] = w; }

  /// Vertex i of cell c translated by `shift` (into another frame).
  Ref ref(int c, int i, const Offset& shift) const {
    return {mesh_.cells[c].vertex[i], add(mesh_.cells[c].offset[i], shift)};
  }
  /// The translation taking cell `to`'s stored frame into the frame where cell `from`
  /// (stored frame + from_shift) lives, through a vertex they share.
  Offset neighbour_shift(int from, const Offset& from_shift, int facet, int to) const;
  /// Index in cell c of vertex id v, or -1.
  int index_of(int c, int v) const;

  /// Replaces the cells `removed` by `created` (cells in their own frames, positively
  /// oriented, with neighbour fields filled by the caller) and makes every vertex of the
  /// created cells point at one of them.  Returns the indices given to the created cells.
  std::vector<int> replace(const std::vector<int>& removed, std::vector<PeriodicCell> created);
  PeriodicCell& mutable_cell(int c) { return mesh_.cells[c]; }

  /// The live cells as a compact PeriodicMesh (neighbour indices renumbered).
  PeriodicMesh snapshot() const;

 private:
  PeriodicMesh mesh_;
  std::vector<char> alive_;
  std::vector<int> free_;
  std::vector<int> vertex_cell_;
  size_t live_ = 0;
};

}  // namespace sliverkit::exudation
