// SPDX-License-Identifier: MIT
// Runs claim checks: samples configurations over a (rho0, omega0) grid, decides every step
// exactly, tallies verdicts and the supremum of LHS/RHS, keeps a shrunk exact counterexample
// for every violated step; and the adversarial tightness search (hill climbing over
// coordinates and weight fractions, every candidate evaluated exactly).
#pragma once
#include "claims/claim_check.hpp"

#include <optional>

namespace sliverkit::claims {

struct StepTally {
  long held = 0, violated = 0, undecided = 0, not_applicable = 0;
  double sup_log10_ratio = -std::numeric_limits<double>::infinity();
  Exact sup_rho0, sup_omega0;            ///< parameters where the supremum was found
  std::optional<Configuration> worst;    ///< configuration attaining sup_log10_ratio
  std::optional<Configuration> counterexample;  ///< first violation, shrunk
  Exact cx_rho0, cx_omega0;
  long evaluated() const { return held + violated + undecided; }
};

struct ClaimRun {
  const ClaimCheck* check = nullptr;
  long samples = 0;   ///< configurations evaluated (satisfying the hypotheses)
  long rejected = 0;  ///< sampled configurations that missed a hypothesis (not evaluated)
  std::vector<StepTally> steps;
  double seconds = 0;
};

/// Evaluates `samples_per_point` configurations at each context of `grid`.  Deterministic
/// in `seed`.  Violations are shrunk (shrink_counterexample) unless shrink is false.
ClaimRun run_claim(const ClaimCheck& check, const std::vector<Context>& grid, long samples_per_point,
                   std::uint64_t seed, bool shrink = true);

/// Greedy shrinking of a violating configuration: every coordinate and weight is replaced
/// by the simplest rational (0, integers, k/2^j for small j) that keeps the hypotheses and
/// the violation of step `step`.
Configuration shrink_counterexample(const ClaimCheck& check, const Context& ctx, Configuration cf, int step);

/// Status words shared by the CLI, the JSON and proofs/: "identity_verified", "held",
/// "held_loose", "violated", "undecided", "not_exercised".
std::string step_status(const StepSpec& spec, const StepTally& t);
std::string claim_status(const ClaimCheck& check, const ClaimRun& run);
/// Supremum over the conclusion steps (log10).
double claim_sup_log10_ratio(const ClaimCheck& check, const ClaimRun& run);
long claim_violations(const ClaimCheck& check, const ClaimRun& run);

struct SearchResult {
  int step = 0;
  Exact rho0, omega0;
  double best_log10_ratio = -std::numeric_limits<double>::infinity();
  Verdict verdict = Verdict::not_applicable;  ///< exact verdict at the best configuration
  std::optional<Configuration> best;
  long evaluations = 0;
};

/// Adversarial search for sup LHS/RHS of conclusion step `step` at one context.
/// `iterations` candidate evaluations in total (restarts included).  Deterministic.
SearchResult search_bound(const ClaimCheck& check, const Context& ctx, int step, std::uint64_t seed,
                          long iterations);

/// log10 ratio as text: "0.8660254" or "1e-830.4" when outside the double range.
std::string format_ratio(double log10_ratio);

}  // namespace sliverkit::claims
