// SPDX-License-Identifier: MIT
// The verdict vocabulary of the kit (issue 15, "verdicts that mean something"): the one home
// of the words a check of a Claim (or of one step of its proof) ends with.  The runner
// (`sliverkit claims`, text and --json), proofs/EMPIRICAL.md (empirical_report.cpp) and
// proofs/*.md use these words and nothing else:
//
//   violated           some sample violates the statement; a shrunk exact counterexample is
//                      kept (runner.hpp)
//   undecided          no violation, but some sample fell inside an enclosure of a constant
//   not_exercised      no sample met the hypothesis: nothing was measured, so no ratio, gap
//                      or sentinel value is printed
//   vacuous            held, but the conclusion also holds on a baseline that does not use
//                      the claim's mechanism (the Sliver Theorem's sigma > sigma0 on the
//                      unweighted Delaunay triangulation): the check cannot discriminate
//   bound_only         held on an under-approximation of the measured quantity (Claims
//                      10-11: G ⊂ K, a lower bound), or violated on an over-approximation:
//                      the measurement bounds the claim's quantity only one way
//   held_tight         held, sup LHS/RHS >= kTightRatio (the bound is attained)
//   held_loose         held, sup LHS/RHS < kTightRatio
//   identity_verified  held_tight for a pure identity: LHS = RHS exactly on every sample
//
// A status comes with a detail (what decided it: the threshold, the baseline, the direction
// of the bound), printed beside the word: "held_loose (sup LHS/RHS 0.8660254 < 0.999)".
#pragma once
#include <limits>
#include <string>
#include <vector>

namespace sliverkit::claims {

enum class Status { violated, undecided, not_exercised, vacuous, bound_only, held_tight, held_loose, identity_verified };

std::string to_string(Status s);

/// A supremum of LHS/RHS at or above this is tight (within 0.1% of 1).
inline constexpr double kTightRatio = 0.999;
/// log10(kTightRatio).
double tight_log10();

/// Verdicts of one inequality (or identity) over the samples that were tried.
struct Tally {
  long held = 0, violated = 0, undecided = 0;
  long not_applicable = 0;  ///< samples that did not meet the statement's hypothesis
  double sup_log10_ratio = -std::numeric_limits<double>::infinity();  ///< over the decided samples
  long evaluated() const { return held + violated + undecided; }
};

/// A maximum over `items` measured things against a bound, as a tally: `log10_ratio` is
/// log10(max / bound).  The bound is known only as a rounded midpoint (PaperConstants), so
/// ratios within `margin` of 1 (in log10) are undecided.  items == 0: nothing met.
Tally tally_of_maximum(long items, double log10_ratio, double margin = 1e-9);

/// Which way a measurement approximates the quantity the claim is about.
struct Approximation {
  enum class Side { exact, lower_bound, upper_bound };
  Side side = Side::exact;
  std::string what;  ///< how, e.g. "G ⊂ K"
};

struct ClaimStatus {
  Status status = Status::not_exercised;
  std::string detail;  ///< what decided it ("" for none)
  /// Every decided sample held (held_*, identity_verified, vacuous, and bound_only on an
  /// under-approximation; not bound_only from a violation on an over-approximation).
  bool held = false;
  /// The tally's sup LHS/RHS (log10) where it decided the status, else -inf.
  double sup_log10_ratio = -std::numeric_limits<double>::infinity();
  /// "word (detail)".
  std::string text() const;
};

/// The status of one statement LHS <= RHS (or an identity) from its tally.  Order: violated
/// (bound_only on an over-approximation), undecided, not_exercised, bound_only (held on an
/// under-approximation), identity_verified, held_tight, held_loose.
ClaimStatus decide_status(const Tally& t, bool identity, const Approximation& approximation = {});

/// The status of a claim from those of its conclusions (`ids` name them in the details when
/// there are several): the first of violated, undecided, not_exercised, vacuous, bound_only
/// found; else identity_verified if every conclusion is one, held_tight if one is tight or an
/// identity, else held_loose (the detail of the conclusion closest to tight).  Empty: not_exercised.
ClaimStatus combine_statuses(const std::vector<ClaimStatus>& conclusions, const std::vector<std::string>& ids);

/// A check that held is vacuous if its conclusions also held on every sample of a baseline
/// that does not use the claim's mechanism (`baseline` is their tally over the baseline's
/// samples, `name` the baseline, `extreme` its extreme value as text, e.g. "min sigma
/// 0.00244").  Any other status, or a baseline that fails or was not evaluated, leaves the
/// status (the detail then says that the baseline fails, i.e. the check discriminates).
ClaimStatus apply_baseline(ClaimStatus s, const std::string& name, const Tally& baseline, const std::string& extreme);

/// The extreme of the compared quantity on a baseline and on the check's own samples, as the
/// `extreme` of apply_baseline: "min sigma 0.0024404 (the check's own samples: min sigma 0.042638)"
/// (`own` NaN: left out).
std::string extremes_text(const std::string& quantity, bool smallest, double baseline, double own);

/// log10 ratio as text: "0.8660254", or "1e-830.4" outside the double range, "0" for -inf.
std::string format_ratio(double log10_ratio);

}  // namespace sliverkit::claims
