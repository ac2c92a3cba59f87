// SPDX-License-Identifier: MIT
// Mesh surgery at a pumped vertex p: a region around p (its star, or what the weight reset
// put there) is replaced by new cells and the adjacency rebuilt, purely combinatorially
// (the decisions were taken by the sweep, or by the reset's exact predicates).
#pragma once
#include "exudation/frame.hpp"

#include <map>
#include <set>
#include <utility>
#include <vector>

namespace sliverkit::exudation {

/// Replaces the cells `removed` (a region around p: its star, or what reset_weight_to_zero
/// put there) by `created` (cells in p's frame, positively oriented) and rebuilds the
/// adjacency: facets of created cells are matched among themselves, else with the cells
/// outside the region (`outside`: the region's boundary facets, keyed in p's frame, with the
/// outer cell and the translation of its stored frame into p's frame), else they must be
/// `walls`.  Returns the indices given to the created cells.
std::vector<int> replace_region(Mesh& mesh, const std::vector<int>& removed, std::vector<PeriodicCell> created,
                                const std::map<FacetKey, std::pair<int, Offset>>& outside,
                                const std::set<FacetKey>& walls);

/// Applies a pump: the cells `absorbed` (in the sweep's order, the first steps of a
/// trajectory) join C, p's star becomes the cone over the boundary of C (replay.hpp), and
/// p's weight becomes `weight`.  Returns the indices of the new star's cells.
std::vector<int> apply_pump(Mesh& mesh, int p, const std::vector<int>& absorbed, double weight);

}  // namespace sliverkit::exudation
