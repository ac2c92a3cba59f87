// SPDX-License-Identifier: MIT
// Runs claim checks: samples configurations over a (rho0, omega0) grid, decides every step
// exactly, tallies verdicts and the supremum of LHS/RHS, keeps a shrunk exact counterexample
// for every violated step; and the adversarial tightness search (hill climbing over
// coordinates and weight fractions, every candidate evaluated exactly).
#pragma once
#include "claims/claim_check.hpp"

#include <optional>

namespace sliverkit::claims {

/// The verdicts of one step (status.hpp's Tally) and where they were found.
struct StepTally : Tally {
  Exact sup_rho0, sup_omega0;            ///< parameters where the supremum was found
  std::optional<Configuration> worst;    ///< configuration attaining sup_log10_ratio
  std::optional<Configuration> counterexample;  ///< first violation, shrunk
  Exact cx_rho0, cx_omega0;
};

struct ClaimRun {
  const ClaimCheck* check = nullptr;
  long samples = 0;   ///< configurations evaluated (satisfying the hypotheses)
  long rejected = 0;  ///< sampled configurations that missed a hypothesis (not evaluated)
  std::vector<StepTally> steps;
  /// The check's baseline (ClaimCheck::baseline), sampled as many times, its own seed stream;
  /// empty without one.  Violations on it are not shrunk (they are the baseline's, not the claim's).
  long baseline_samples = 0, baseline_rejected = 0;
  std::vector<StepTally> baseline_steps;
  /// Per baseline sample, its conclusions together: held if every one held, violated if one
  /// was, else undecided if one was, else not applicable.
  Tally baseline_conclusions;
  /// Baseline::measure's extreme over the baseline's samples and over the check's own (NaN: none).
  double baseline_extreme = std::numeric_limits<double>::quiet_NaN();
  double own_extreme = std::numeric_limits<double>::quiet_NaN();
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

/// The status (status.hpp) of step `step`: its tally, and for a conclusion or a repair (measured
/// on the same samples, e.g. G ⊂ K) the check's approximation.
ClaimStatus step_status(const ClaimCheck& check, size_t step, const ClaimRun& run);
/// The claim's status: its conclusions' statuses combined, then the baseline (vacuous when the
/// conclusions hold on it too).
ClaimStatus claim_status(const ClaimCheck& check, const ClaimRun& run);
/// The extremes of Baseline::measure as text ("min sigma 0.00244 (the check's own samples: min
/// sigma 0.0426)"), "" without a baseline.
std::string baseline_extremes(const ClaimCheck& check, const ClaimRun& run);
/// Supremum over the conclusion steps (log10).
double claim_sup_log10_ratio(const ClaimCheck& check, const ClaimRun& run);
long claim_violations(const ClaimCheck& check, const ClaimRun& run);

struct SearchResult {
  int step = 0;
  Exact rho0, omega0;
  double best_log10_ratio = -std::numeric_limits<double>::infinity();
  Verdict verdict = Verdict::not_applicable;  ///< exact verdict at the best configuration
  std::optional<Configuration> best;
  long evaluations = 0;  ///< exact evaluations, the draws of random starts included
  long restarts = 0;     ///< climbs started
};

/// Where the search's climbs start: the claim's hard-case sampler (best of 16 of its
/// configurations, which are weighted toward the extremal families), random configurations
/// (points uniform in [-1, 1]^3, weight fractions uniform; away from the extremal families:
/// tests/claims/test_closed_forms.cpp), or alternately one and the other.
enum class SearchStarts { hard_case, random, mixed };
std::string to_string(SearchStarts s);

/// Adversarial search for sup LHS/RHS of step `step` (an inequality) at one context.
/// `iterations` candidate evaluations in total (restarts and random-start draws included).
/// Deterministic in `seed`.
SearchResult search_bound(const ClaimCheck& check, const Context& ctx, int step, std::uint64_t seed,
                          long iterations, SearchStarts starts = SearchStarts::mixed);

}  // namespace sliverkit::claims
