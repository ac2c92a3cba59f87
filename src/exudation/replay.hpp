// SPDX-License-Identifier: MIT
// The combinatorial replay of a sweep: the prestar after absorbing a known sequence of
// cells (the first steps of a trajectory, whose order the sweep decided), computing no
// critical weight and no score.  apply_pump (star_surgery.hpp) builds the new star from it.
#pragma once
#include "exudation/prestar.hpp"

#include <vector>

namespace sliverkit::exudation {

struct NoPayload {};
using ReplayedPrestar = Prestar<NoPayload>;

/// p's prestar at its current weight, then the cells `absorbed` absorbed in that order
/// (each must be on the frontier when its turn comes).
ReplayedPrestar replay_prestar(const Mesh& mesh, int p, const std::vector<int>& absorbed);

}  // namespace sliverkit::exudation
