// SPDX-License-Identifier: MIT
// Closed forms of sup LHS/RHS for the bounds of Claims 3, 4 and 5 of "Sliver Exudation"
// (Section 4), as functions of (rho0, omega0) (issue 15, deliverable 3): the value the
// tightness search (runner.hpp search_bound) is compared with, per grid row, in
// `sliverkit claims --search` and in tests/claims/test_closed_forms.cpp.
//
// Every bound is written LHS <= RHS exactly as its step in single_simplex_claims.cpp measures
// it (the same ratio, e.g. Claim 3's upper bound against C3 = pi, not against the best
// constant).  closed_forms.cpp derives each value in a comment: which configuration attains
// it, and why nothing exceeds it (or, where the maximality is only numerical, says so).
// Where no closed form is known, closed_form() returns nothing and the report prints
// "none known".
#pragma once
#include "claims/exact_compare.hpp"

#include <optional>
#include <string>

namespace sliverkit::claims {

struct ClosedForm {
  double value = 0;      ///< sup LHS/RHS at (rho0, omega0), in double precision
  std::string formula;   ///< the formula, e.g. "1/(2 cos alpha), alpha = asin(1/(2 rho0))"
  std::string attained;  ///< the configuration attaining it
  bool proved = true;    ///< false: attained, but its maximality is only numerical (say so)
};

/// The closed form of sup LHS/RHS of step `step` (its StepSpec::id) of claim `claim` at
/// (rho0, omega0), or nothing if none is known there (other claims, identities, the steps
/// that are false, and parameters outside a form's range of validity).
std::optional<ClosedForm> closed_form(int claim, const std::string& step, const Exact& rho0, const Exact& omega0);

/// The text of the report for a closed form: "closed form 0.5773503 = 1/(2 cos alpha) ..."
/// or "closed form: none known".
std::string closed_form_text(const std::optional<ClosedForm>& cf);

}  // namespace sliverkit::claims
