// SPDX-License-Identifier: MIT
// The geometry calculator's report on one weighted tetrahedron: every quantity of
// src/geometry/ and src/quality/, exact (as fractions) and as decimals, for each choice of
// apex.  Shared by `sliverkit tet` and the built-in worked example of `sliverkit run`.
#pragma once
#include "geometry/vec3.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace sliverkit::studies {

using geometry::Exact;
using geometry::WeightedPoint;

struct TetInput {
  std::array<WeightedPoint<Exact>, 4> tet;
  std::vector<WeightedPoint<Exact>> others;  ///< for emptiness, W_qrs and N(p)
  Exact omega0;                              ///< Weight Property [omega0], in (0, 1/2)
};

/// Parses "x,y,z" or "x,y,z,w" (exact fractions or decimals); throws InputError.
WeightedPoint<Exact> parse_weighted_point(const std::string& text, const std::string& what);

/// Validates the input (omega0 in (0, 1/2), non-negative weights within omega0^2 N(p)^2,
/// no coincident points, a non-degenerate tetrahedron); throws InputError naming the problem.
void validate(const TetInput& in, bool allow_any_weight);

/// The full report as JSON (exact values as "p/q" strings, decimals as numbers).
nlohmann::json tet_report(const TetInput& in);

/// Human-readable rendering of tet_report().
std::string render_tet_report(const nlohmann::json& report);

/// Every coordinate and weight rounded to the nearest double (`tet --as-double`: the kit's
/// contract is that doubles are the inputs and their exact values the truth).
TetInput rounded_to_doubles(TetInput in);

}  // namespace sliverkit::studies
