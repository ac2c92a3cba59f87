// SPDX-License-Identifier: MIT
// The tables of `sliverkit constants` (paper-constants/README.md): the enclosures of every
// Claim constant (Claims 2-14, the Sliver Theorem) over a (rho0, omega0) grid, and the
// catalog (name, Claim, formula as printed, dependencies), as a table, CSV, JSON or markdown.
#pragma once
#include "constants/claim_constants.hpp"

#include <string>
#include <vector>

namespace sliverkit::constants {

enum class TableFormat { table, csv, json, markdown };

/// Evaluates every constant at each (rho0, omega0) of rhos x omegas, rho0 outer.  Checks the
/// whole grid first (at most 10^6 pairs, digits in [4, 100000], check_parameters for every
/// pair), so a bad grid costs nothing; throws ParameterError.
std::vector<ClaimConstants> evaluate_grid(const std::vector<mpq_class>& rhos, const std::vector<mpq_class>& omegas,
                                          int digits);

/// The enclosures [lo, hi] (rounded outward) of every result.  json: one object for one
/// result, else an array; markdown: midpoints to 6 digits, one row per result.
std::string render_constants(const std::vector<ClaimConstants>& results, TableFormat format);

/// The catalog (constant_catalog()); table and markdown are the same markdown table.
std::string render_catalog(TableFormat format);

}  // namespace sliverkit::constants
