// SPDX-License-Identifier: MIT
// The prestar of the pumped vertex p (theory paper, Section 7): T0 is the triangulation
// without p; at weight P^2 the star of p is the cone from p over the boundary of
// C(P^2) = {cells c of T0 : pi(p, c) < P^2}.  This is the combinatorial part of the sweep:
// C as cells are absorbed into it one at a time, its boundary facets (each the base of a
// cone cell of p's star), and the frontier (the cells of T0 just outside C).  It computes
// no number: the sweep (sweep.cpp) attaches a score and a birth weight to each boundary
// facet and keys the frontier by critical weights; the replay (replay.hpp) absorbs a known
// sequence of cells.  Header-only: written once for both, over the facet's Payload.
#pragma once
#include "exudation/frame.hpp"

#include <array>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

namespace sliverkit::exudation {

template <class Payload>
class Prestar {
 public:
  /// A facet of the boundary of C and the cone cell of p's star over it.
  struct Facet {
    std::array<Ref, 4> cone;  ///< p in slot `apex`, offsets in p's frame
    int apex;
    int outer;           ///< the cell of T0 beyond the facet (kWall: a boundary triangle)
    Offset outer_shift;  ///< the translation of outer's stored frame into p's frame
    Payload payload;
  };

  Prestar(const Mesh& mesh, int p) : mesh_(mesh), p_(p) {}

  /// C at p's current weight: the star is the current one, the cells incident to p; its
  /// link facets form the boundary and the cells beyond them the frontier.  The visitor is
  /// told of each boundary facet and frontier cell as it appears (see absorb).
  template <class Visitor>
  void init(Visitor& visitor) {
    star_ = star_cells(mesh_, p_);
    for (const auto& [s, ds] : star_) {
      const int ip = mesh_.index_of(s, p_);
      const std::array<Ref, 4> cone = cell_refs(mesh_, s, ds);
      if (!(cone[ip].o == Offset{0, 0, 0})) throw std::logic_error("pump: p is not at offset 0 in its star");
      const int outer = mesh_.cell(s).neighbor[ip];
      add_facet(cone, ip, outer, outer == kWall ? Offset{0, 0, 0} : mesh_.neighbour_shift(s, ds, ip, outer), visitor);
    }
  }

  /// Absorbs the frontier cell `cell` into C: each of its facets on the boundary becomes
  /// interior (visitor.left(facet), the cone cell over it leaves the star), each other
  /// facet joins the boundary (visitor.entered(cone) gives its payload) and the cell beyond
  /// it, if new, the frontier (visitor.reached(cell, shift)).
  template <class Visitor>
  void absorb(int cell, Visitor& visitor) {
    const Offset dc = frontier_shift_.at(cell);
    frontier_shift_.erase(cell);
    absorbed_.push_back({cell, dc});
    in_c_.insert(cell);
    for (int k = 0; k < 4; ++k) {
      std::array<Ref, 4> cone = cell_refs(mesh_, cell, dc);
      const auto key = facet_key(cone, k);
      auto it = boundary_.find(key);
      if (it != boundary_.end()) {  // the facet becomes interior to C
        visitor.left(it->second);
        boundary_.erase(it);
        continue;
      }
      cone[k] = Ref{p_, {0, 0, 0}};
      const int outer = mesh_.cell(cell).neighbor[k];
      add_facet(cone, k, outer, outer == kWall ? Offset{0, 0, 0} : mesh_.neighbour_shift(cell, dc, k, outer), visitor);
    }
  }

  /// The boundary of C, keyed by facet (p's star: the cone cells over it).
  const std::map<FacetKey, Facet>& boundary() const { return boundary_; }
  /// The cells of the mesh the cone over the boundary replaces: p's star at the start and
  /// the absorbed cells.
  std::vector<int> replaced_cells() const {
    std::vector<int> r;
    for (const auto& s : star_) r.push_back(s.first);
    for (const auto& a : absorbed_) r.push_back(a.first);
    return r;
  }
  size_t star_size() const { return star_.size(); }

 private:
  template <class Visitor>
  void add_facet(const std::array<Ref, 4>& cone, int apex, int outer, const Offset& outer_shift, Visitor& visitor) {
    boundary_[facet_key(cone, apex)] = {cone, apex, outer, outer_shift, visitor.entered(cone)};
    // A wall (a protected boundary triangle of a bounded domain) is never crossed: nothing
    // lies behind it in the triangulated domain.
    if (outer == kWall || in_c_.count(outer) || frontier_shift_.count(outer)) return;
    frontier_shift_[outer] = outer_shift;
    visitor.reached(outer, outer_shift);
  }

  const Mesh& mesh_;
  int p_;
  std::vector<std::pair<int, Offset>> star_, absorbed_;
  std::map<FacetKey, Facet> boundary_;
  std::map<int, Offset> frontier_shift_;  ///< frontier cells, with their shifts into p's frame
  std::set<int> in_c_;
};

}  // namespace sliverkit::exudation
