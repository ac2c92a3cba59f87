// SPDX-License-Identifier: MIT
// The statistics of the sigma0 study (quality/sample_statistics.hpp) against hand-computed
// values and against a brute-force enumeration of the signed-rank distribution.
#include "quality/sample_statistics.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace sliverkit::quality;

namespace {

/// Two-sided exact signed-rank p-value by enumerating all 2^n sign patterns of the
/// (mid-)ranks: an implementation independent of the dynamic programme.
double brute_force_p(const std::vector<double>& d) {
  std::vector<double> nz;
  for (double x : d)
    if (x != 0) nz.push_back(x);
  const size_t n = nz.size();
  std::vector<double> rank(n);
  for (size_t i = 0; i < n; ++i) {
    double less = 0, equal = 0;
    for (size_t j = 0; j < n; ++j) {
      if (std::fabs(nz[j]) < std::fabs(nz[i])) ++less;
      if (std::fabs(nz[j]) == std::fabs(nz[i])) ++equal;
    }
    rank[i] = less + (equal + 1) / 2;
  }
  double w = 0;
  for (size_t i = 0; i < n; ++i)
    if (nz[i] > 0) w += rank[i];
  double le = 0, ge = 0;
  const size_t all = size_t{1} << n;
  for (size_t mask = 0; mask < all; ++mask) {
    double s = 0;
    for (size_t i = 0; i < n; ++i)
      if (mask >> i & 1) s += rank[i];
    if (s <= w + 1e-9) ++le;
    if (s >= w - 1e-9) ++ge;
  }
  return std::min(1.0, 2 * std::min(le, ge) / static_cast<double>(all));
}

}  // namespace

TEST_CASE("median and type-7 quantiles by hand", "[sigma0][statistics]") {
  CHECK(median({3, 1, 2}) == 2);
  CHECK(median({4, 1, 3, 2}) == 2.5);
  CHECK(std::isnan(median({})));
  CHECK(quantile({1, 2, 3, 4}, 0.25) == Approx(1.75));
  CHECK(quantile({1, 2, 3, 4}, 0) == 1);
  CHECK(quantile({1, 2, 3, 4}, 1) == 4);
  CHECK(quantile({10, 20}, 0.5) == 15);
}

TEST_CASE("signed-rank: all differences positive, n = 3, 5, 6", "[sigma0][statistics]") {
  // W+ = n(n+1)/2, reached by one of the 2^n sign patterns: p = 2 / 2^n.
  CHECK(wilcoxon_signed_rank({1, 2, 3}).p_two_sided == Approx(0.25));
  const auto r5 = wilcoxon_signed_rank({0.1, 0.3, 0.2, 0.5, 0.4});
  CHECK(r5.w_plus == 15);
  CHECK(r5.w_minus == 0);
  CHECK(r5.p_two_sided == Approx(2.0 / 32));
  CHECK(r5.exact);
  CHECK(r5.median_difference == Approx(0.3));
  CHECK(wilcoxon_signed_rank({1, 2, 3, 4, 5, 6}).p_two_sided == Approx(2.0 / 64));
}

TEST_CASE("signed-rank: {1, -2, 3, 4} by hand", "[sigma0][statistics]") {
  // W+ = 1 + 3 + 4 = 8.  The null distribution of W+ for n = 4 has counts
  // 1,1,1,2,2,2,2,2,1,1,1 on 0..10, so P(W+ >= 8) = 3/16 and p = 6/16.
  const auto r = wilcoxon_signed_rank({1, -2, 3, 4});
  CHECK(r.w_plus == 8);
  CHECK(r.w_minus == 2);
  CHECK(r.positive == 3);
  CHECK(r.negative == 1);
  CHECK(r.p_two_sided == Approx(6.0 / 16));
}

TEST_CASE("signed-rank: the textbook example with a zero and a tie", "[sigma0][statistics]") {
  // Pairs (125,110) (115,122) (130,125) (140,120) (140,140) (115,124) (140,123) (125,137)
  // (140,135) (135,145): the zero is dropped (n = 9), |5| is tied (mid-rank 1.5),
  // W+ = 7 + 1.5 + 9 + 8 + 1.5 = 27, W- = 3 + 4 + 6 + 5 = 18.
  const std::vector<double> d{15, -7, 5, 20, 0, -9, 17, -12, 5, -10};
  const auto r = wilcoxon_signed_rank(d);
  CHECK(r.pairs == 10);
  CHECK(r.nonzero == 9);
  CHECK(r.w_plus == 27);
  CHECK(r.w_minus == 18);
  CHECK(r.exact);
  CHECK(r.p_two_sided == Approx(brute_force_p(d)));
  CHECK(r.p_two_sided > 0.5);  // not significant, as the textbook says
  CHECK(r.median_difference == Approx(2.5));  // sorted: ..., -7, 0, 5, 5, ... (zero included)
  // Normal approximation by hand: mean 22.5, variance 9*10*19/24 - (2^3-2)/48 = 71.125,
  // continuity-corrected |27 - 22.5| - 0.5 = 4.
  const auto a = wilcoxon_signed_rank(d, 0);
  CHECK_FALSE(a.exact);
  CHECK(a.p_two_sided == Approx(std::erfc(4 / std::sqrt(71.125) / std::sqrt(2.0))));
}

TEST_CASE("signed-rank: exact DP equals brute force on random samples with ties", "[sigma0][statistics]") {
  std::uint64_t state = 12345;  // seed printed by the assertion context
  INFO("seed 12345");
  const auto next = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<int>((state >> 33) % 11) - 5;  // -5..5: many ties and zeros
  };
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> d(static_cast<size_t>(3 + trial % 12));
    for (auto& x : d) x = next();
    INFO("trial " << trial);
    CHECK(wilcoxon_signed_rank(d).p_two_sided == Approx(brute_force_p(d)));
  }
}

TEST_CASE("signed-rank: exact and normal approximation agree for moderate n", "[sigma0][statistics]") {
  std::vector<double> d;
  for (int i = 1; i <= 40; ++i) d.push_back((i % 3 == 0 ? -1.0 : 1.0) * i);
  const double e = wilcoxon_signed_rank(d).p_two_sided, a = wilcoxon_signed_rank(d, 0).p_two_sided;
  CHECK(std::fabs(e - a) < 0.01);
  CHECK(wilcoxon_signed_rank({0, 0}).p_two_sided == 1);
}

TEST_CASE("bootstrap interval of the median: deterministic, inside the data range", "[sigma0][statistics]") {
  const std::vector<double> v{0.031, 0.044, 0.029, 0.050, 0.038};
  const auto a = bootstrap_median_interval(v, 0.95, 10000, 7), b = bootstrap_median_interval(v, 0.95, 10000, 7);
  CHECK(a.lo == b.lo);
  CHECK(a.hi == b.hi);
  CHECK(a.lo <= median(v));
  CHECK(a.hi >= median(v));
  CHECK(a.lo >= 0.029);
  CHECK(a.hi <= 0.050);
  CHECK(a.lo < a.hi);
  const auto c = bootstrap_median_interval({0.2, 0.2, 0.2});
  CHECK(c.lo == 0.2);
  CHECK(c.hi == 0.2);
  const auto one = bootstrap_median_interval({0.5});
  CHECK(one.lo == 0.5);
  CHECK(one.hi == 0.5);
}

TEST_CASE("Kendall's tau and the Theil-Sen slope by hand", "[sigma0][statistics]") {
  const auto up = kendall_trend({1, 2, 3, 4, 5}, {2, 4, 6, 8, 10});
  CHECK(up.tau == Approx(1));
  CHECK(up.theil_sen_slope == Approx(2));
  CHECK(kendall_trend({1, 2, 3, 4, 5}, {5, 4, 3, 2, 1}).tau == Approx(-1));
  // x = 1..4, y = 1,3,2,4: S = 4 (one discordant pair of six), tau = 2/3; Var S = 4*3*13/18,
  // z = (4 - 1)/sqrt(26/3); slopes -1, .5, .5, 1, 2, 2 -> median .75.
  const auto r = kendall_trend({1, 2, 3, 4}, {1, 3, 2, 4});
  CHECK(r.tau == Approx(2.0 / 3));
  CHECK(r.theil_sen_slope == Approx(0.75));
  CHECK(r.p_two_sided == Approx(std::erfc(3 / std::sqrt(26.0 / 3) / std::sqrt(2.0))));
  // Ties in x (repeated n, several seeds) are allowed: tau-b.
  const auto t = kendall_trend({1, 1, 2, 2}, {1, 2, 3, 4});
  CHECK(t.tau == Approx(4 / std::sqrt(4.0 * 6)));  // S = 4, 6 pairs, 2 tied in x
}

TEST_CASE("Hodges-Lehmann estimate: the median of the Walsh averages, by hand", "[sigma0][statistics]") {
  // {1, 2, 4}: Walsh averages 1, 1.5, 2.5, 2, 3, 4 -> median (2 + 2.5) / 2.
  CHECK(hodges_lehmann({1, 2, 4}) == 2.25);
  // {-1, 0, 5}: -1, -0.5, 2, 0, 2.5, 5 -> sorted -1, -0.5, 0, 2, 2.5, 5 -> 1.
  CHECK(hodges_lehmann({-1, 0, 5}) == 1);
  CHECK(hodges_lehmann({3}) == 3);
  CHECK(std::isnan(hodges_lehmann({})));
  // Shift equivariant and sign-symmetric.
  CHECK(hodges_lehmann({11, 12, 14}) == 12.25);
  CHECK(hodges_lehmann({-1, -2, -4}) == -2.25);
}

TEST_CASE("matched-pairs rank-biserial correlation by hand", "[sigma0][statistics]") {
  // {1, -2, 3, 4}: ranks 1, 2, 3, 4; W+ = 8, W- = 2 -> (8 - 2) / 10.
  CHECK(wilcoxon_signed_rank({1, -2, 3, 4}).rank_biserial == Approx(0.6));
  CHECK(wilcoxon_signed_rank({1, 2, 3}).rank_biserial == 1);
  CHECK(wilcoxon_signed_rank({-1, -2, 0}).rank_biserial == -1);
  // {1, 2, -3}: W+ = 3 = W-.
  CHECK(wilcoxon_signed_rank({1, 2, -3}).rank_biserial == 0);
  CHECK(wilcoxon_signed_rank({0, 0}).rank_biserial == 0);
}

TEST_CASE("Holm's step-down adjustment against R's p.adjust(method = \"holm\")", "[sigma0][statistics]") {
  // p.adjust(c(0.01, 0.04, 0.03, 0.005), "holm") = 0.03 0.06 0.06 0.02
  const auto a = holm_adjust({0.01, 0.04, 0.03, 0.005});
  REQUIRE(a.size() == 4);
  CHECK(a[0] == Approx(0.03));
  CHECK(a[1] == Approx(0.06));
  CHECK(a[2] == Approx(0.06));
  CHECK(a[3] == Approx(0.02));
  // p.adjust(c(0.5, 0.2, 0.01), "holm") = 0.5 0.4 0.03
  const auto b = holm_adjust({0.5, 0.2, 0.01});
  CHECK(b[0] == Approx(0.5));
  CHECK(b[1] == Approx(0.4));
  CHECK(b[2] == Approx(0.03));
  // Capped at 1, monotone in the sorted order; a single p is its own adjustment.
  const auto c = holm_adjust({0.6, 0.7});
  CHECK(c[0] == 1);
  CHECK(c[1] == 1);
  CHECK(holm_adjust({0.02}) == std::vector<double>{0.02});
  CHECK(holm_adjust({}).empty());
  // Never below the raw p.
  const std::vector<double> raw{0.001, 0.2, 0.049, 0.05, 0.0001, 1, 0.3};
  const auto adj = holm_adjust(raw);
  for (size_t i = 0; i < raw.size(); ++i) CHECK(adj[i] >= raw[i]);
  CHECK_THROWS(holm_adjust({0.1, std::nan("")}));
  CHECK_THROWS(holm_adjust({1.5}));
}

TEST_CASE("bootstrap interval of any statistic: deterministic in its seed, exact where it can be", "[sigma0][statistics]") {
  const auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  // Resamples of {0, 1}: means 0, 1/2, 1 with probabilities 1/4, 1/2, 1/4, so with 10000
  // resamples the 2.5% and 97.5% quantiles are 0 and 1.
  const auto two = bootstrap_interval({0, 1}, mean, 0.95, 10000, 3);
  CHECK(two.lo == 0);
  CHECK(two.hi == 1);
  // The median's interval is this one with the median.
  const std::vector<double> v{0.031, 0.044, 0.029, 0.050, 0.038, 0.041, 0.027};
  const auto med = [](const std::vector<double>& x) { return median(x); };
  const auto g = bootstrap_interval(v, med, 0.95, 5000, 11), m = bootstrap_median_interval(v, 0.95, 5000, 11);
  CHECK(g.lo == m.lo);
  CHECK(g.hi == m.hi);
  // Same seed, same bytes; another seed, another interval (on this sample).
  const std::vector<double> d{0.004, -0.001, 0.012, 0.003, 0.007, -0.002, 0.009, 0.001, 0.006, 0.010};
  const auto h1 = bootstrap_interval(d, hodges_lehmann, 0.95, 2000, 5);
  const auto h2 = bootstrap_interval(d, hodges_lehmann, 0.95, 2000, 5);
  const auto h3 = bootstrap_interval(d, hodges_lehmann, 0.95, 2000, 6);
  CHECK(h1.lo == h2.lo);
  CHECK(h1.hi == h2.hi);
  CHECK((h1.lo != h3.lo || h1.hi != h3.hi));
  CHECK(h1.lo <= hodges_lehmann(d));
  CHECK(h1.hi >= hodges_lehmann(d));
  CHECK(h1.lo > -0.002);
  CHECK(h1.hi < 0.012);
  CHECK(bootstrap_interval({0.3}, hodges_lehmann).lo == 0.3);
  CHECK(std::isnan(bootstrap_interval({}, hodges_lehmann).lo));
}
