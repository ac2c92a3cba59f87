// SPDX-License-Identifier: MIT
// The report of `sliverkit claims` (issue 6: Claims 1-5, 12-14, and every family registered
// in registry.cpp): for each claim and each step of its proof, configurations tried,
// verdicts, the supremum of LHS/RHS, a shrunk exact counterexample when violated; with
// search, the adversarial tightness search.  A function of the options only (timing only
// when asked for).
#pragma once
#include "claims/claim_check.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace sliverkit::claims {

struct ClaimsReportOptions {
  std::vector<const ClaimCheck*> checks;  ///< in report order
  std::vector<Context> grid;              ///< the (rho0, omega0) points, rho0-major
  std::string rho0_text, omega0_text;     ///< the grid as the user gave it (echoed)
  long samples = 1000;                    ///< configurations per grid point
  long iterations = 3000;                 ///< search evaluations per bound and grid point
  std::uint64_t seed = 1;
  bool search = false, timing = false;
  /// `claims --errata`: only the repair steps (StepRole::repair) of the checks, one row per repair,
  /// with the claim's conclusions beside them (paper-constants/ERRATA.md's "Check" lines).
  bool errata = false;
};

struct ClaimsReport {
  std::string text;     ///< the table per claim and step
  nlohmann::json json;  ///< the same as JSON (`claims --json`)
};

ClaimsReport claims_report(const ClaimsReportOptions& options);

/// Does `check` have a repair step (a checked repair of paper-constants/ERRATA.md)?
bool has_repairs(const ClaimCheck& check);

/// The registered claims and their steps (`claims --list`).
std::string render_claim_list();

}  // namespace sliverkit::claims
