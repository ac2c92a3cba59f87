// SPDX-License-Identifier: MIT
// Small-sample statistics for the empirical sigma0 study (issue 8; theory paper, Section 8,
// "Experiments"): the median with a seeded percentile-bootstrap interval over seeds, the
// Wilcoxon signed-rank test for paired comparisons (vertex orderings paired by seed), and
// Kendall's tau for a monotone trend (sigma0 against n).  Generic: doubles in, numbers out.
// For the powered study (issue 15, deliverable 6): the effect sizes of paired differences
// (Hodges-Lehmann estimate, matched-pairs rank-biserial correlation) with a seeded
// percentile-bootstrap interval of any statistic, and Holm's step-down correction of a
// family of p-values.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace sliverkit::quality {

/// The median (mean of the two middle values for an even count).  NaN if empty.
double median(std::vector<double> values);

/// The q-quantile, 0 <= q <= 1, by linear interpolation between order statistics
/// (Hyndman-Fan type 7, the default of R and NumPy).  NaN if empty.
double quantile(std::vector<double> values, double q);

struct Interval95 {
  double lo = 0, hi = 0;
};

/// Percentile-bootstrap interval of `statistic` at level `level` (0.95): `resamples`
/// resamples of `values` with replacement (same size) drawn by a splitmix64 generator seeded
/// with `seed`, so the result is the same on every platform; the interval is the type-7
/// (1 - level)/2 and (1 + level)/2 quantiles of the resampled statistic.  With one value the
/// interval is [statistic({v}), statistic({v})]; empty: NaN.  For paired data pass the
/// differences (a resample draws whole pairs).
Interval95 bootstrap_interval(const std::vector<double>& values,
                              const std::function<double(const std::vector<double>&)>& statistic,
                              double level = 0.95, int resamples = 10000, std::uint64_t seed = 1);

/// bootstrap_interval of the median.
Interval95 bootstrap_median_interval(const std::vector<double>& values, double level = 0.95,
                                     int resamples = 10000, std::uint64_t seed = 1);

/// The Hodges-Lehmann estimate of the centre of paired differences (the estimate that goes
/// with the signed-rank test): the median of the n(n+1)/2 Walsh averages (d_i + d_j)/2,
/// i <= j.  NaN if empty.
double hodges_lehmann(const std::vector<double>& differences);

/// Holm's step-down adjustment (Holm 1979) of a family of m p-values, in the given order:
/// with p_(1) <= ... <= p_(m) sorted (ties in input order), adjusted p_(i) =
/// max_{j <= i} min(1, (m - j + 1) p_(j)).  Rejecting where adjusted p <= alpha controls the
/// family-wise error rate at alpha; every adjusted p >= its raw p.  std::invalid_argument
/// on a p outside [0, 1] or NaN.
std::vector<double> holm_adjust(const std::vector<double>& p);

struct SignedRankResult {
  size_t pairs = 0;       ///< pairs given
  size_t nonzero = 0;     ///< pairs with a nonzero difference (zeros dropped: Wilcoxon's method)
  double w_plus = 0;      ///< sum of the ranks of the positive differences (mid-ranks for ties)
  double w_minus = 0;     ///< sum of the ranks of the negative differences
  double p_two_sided = 1; ///< two-sided p-value of "the differences are symmetric about 0"
  bool exact = true;      ///< p from the exact permutation distribution (else normal approximation)
  double median_difference = 0;  ///< effect size: the median of the differences (zeros included)
  /// Effect size: the matched-pairs rank-biserial correlation (W+ - W-) / (W+ + W-) in
  /// [-1, 1] (Kerby 2014; zeros dropped as in the test); 0 when every difference is 0.
  double rank_biserial = 0;
  size_t positive = 0, negative = 0;  ///< counts of positive / negative differences
};

/// Wilcoxon signed-rank test on the paired differences d_i = a_i - b_i.  Zero differences
/// are dropped; ties among |d_i| get mid-ranks.  Exact p-value (the conditional
/// distribution of W+ given the ranks, by dynamic programming over doubled ranks) when
/// nonzero <= exact_limit, otherwise the normal approximation with tie correction and
/// continuity correction 1/2.  p = min(1, 2 min(P(W+ <= w), P(W+ >= w))).
SignedRankResult wilcoxon_signed_rank(const std::vector<double>& differences, size_t exact_limit = 50);

struct KendallResult {
  size_t n = 0;
  double tau = 0;          ///< tau-b (ties in x or y allowed)
  double p_two_sided = 1;  ///< normal approximation of S with the tie-corrected variance
  double theil_sen_slope = 0;  ///< median of the pairwise slopes (y_j - y_i)/(x_j - x_i), x_i != x_j
};

/// Kendall's rank correlation of y against x, and the Theil-Sen slope.
KendallResult kendall_trend(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace sliverkit::quality
