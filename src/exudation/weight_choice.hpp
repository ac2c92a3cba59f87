// SPDX-License-Identifier: MIT
// The weight chosen in the skyline's highest interval: a double proven to lie strictly
// inside the interval's exact end points (a weight on an end point would be a degenerate
// moment, where the star is not the interval's).
#pragma once
#include "geometry/number.hpp"

#include <optional>

namespace sliverkit::exudation {

/// A double strictly inside the open interval (lo, hi) of exact end points (the midpoint
/// when it is strictly inside, else the double next above lo), or nullopt if none exists.
/// For the first interval [w, t_1) the current weight itself (no change) is used.
std::optional<double> weight_inside(const geometry::Exact& lo, const geometry::Exact& hi);

}  // namespace sliverkit::exudation
