// SPDX-License-Identifier: MIT
// BEYOND THE PAPERS (the polish mode of exude): p's weight set back to 0, so that a sweep
// can start from 0 again (the papers' pump only goes up from the current weight), and the
// undo of it.
#pragma once
#include "exudation/frame.hpp"

#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace sliverkit::exudation {

/// What undo_reset needs to put p's star back.
struct WeightReset {
  std::vector<int> cells;                ///< the cells now filling p's old star
  std::vector<int> released;             ///< those of them not incident to p (outside C(0))
  std::vector<PeriodicCell> old_star;    ///< p's star before the reset, in p's frame
  double old_weight = 0;
  std::map<FacetKey, std::pair<int, Offset>> outside;  ///< link facet -> (outer cell, shift)
};

/// The triangulation without p inside p's star is the part of the regular triangulation of
/// the star's link vertices that fills the star (triangulation/local_regular.hpp); C(0) are
/// its cells with critical weight < 0 (exact); the star at weight 0 is the cone over C(0)'s
/// boundary.  Returns what undo_reset needs, or nullopt (mesh unchanged) when the star
/// touches a wall or its link is degenerate (a link facet missing from the link's regular
/// triangulation).
std::optional<WeightReset> reset_weight_to_zero(Mesh& mesh, int p);

/// Puts back p's star and weight from before reset_weight_to_zero (nothing else may have
/// changed in between).
void undo_reset(Mesh& mesh, int p, const WeightReset& reset);

}  // namespace sliverkit::exudation
