// SPDX-License-Identifier: MIT
#include "quality/sample_statistics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace sliverkit::quality {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// splitmix64: a tiny generator whose output is fixed by its definition (unlike the
/// distributions of <random>), so the bootstrap intervals are reproducible everywhere.
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, n) by rejection (no modulo bias).
  size_t below(size_t n) {
    const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
    std::uint64_t r;
    do r = next();
    while (r >= limit);
    return static_cast<size_t>(r % n);
  }
};

/// Standard normal upper tail P(Z >= z).
double normal_upper(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

}  // namespace

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return kNaN;
  if (!(q >= 0 && q <= 1)) throw std::invalid_argument("quantile: q must lie in [0, 1]");
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1) * q;
  const size_t i = static_cast<size_t>(std::floor(h));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (h - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

Interval95 bootstrap_interval(const std::vector<double>& values,
                              const std::function<double(const std::vector<double>&)>& statistic, double level,
                              int resamples, std::uint64_t seed) {
  if (values.empty()) return {kNaN, kNaN};
  if (values.size() == 1) return {statistic(values), statistic(values)};
  if (resamples < 1) throw std::invalid_argument("bootstrap_interval: resamples must be at least 1");
  SplitMix64 g{seed};
  std::vector<double> stats;
  stats.reserve(static_cast<size_t>(resamples));
  std::vector<double> sample(values.size());
  for (int b = 0; b < resamples; ++b) {
    for (auto& s : sample) s = values[g.below(values.size())];
    stats.push_back(statistic(sample));
  }
  const double a = (1 - level) / 2;
  return {quantile(stats, a), quantile(stats, 1 - a)};
}

Interval95 bootstrap_median_interval(const std::vector<double>& values, double level, int resamples,
                                     std::uint64_t seed) {
  return bootstrap_interval(values, [](const std::vector<double>& v) { return median(v); }, level, resamples, seed);
}

double hodges_lehmann(const std::vector<double>& d) {
  std::vector<double> walsh;
  walsh.reserve(d.size() * (d.size() + 1) / 2);
  for (size_t i = 0; i < d.size(); ++i)
    for (size_t j = i; j < d.size(); ++j) walsh.push_back(0.5 * (d[i] + d[j]));
  return median(std::move(walsh));
}

std::vector<double> holm_adjust(const std::vector<double>& p) {
  for (double x : p)
    if (!(x >= 0 && x <= 1)) throw std::invalid_argument("holm_adjust: a p-value outside [0, 1]");
  const size_t m = p.size();
  std::vector<size_t> order(m);
  for (size_t i = 0; i < m; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return p[a] < p[b]; });
  std::vector<double> adj(m);
  double running = 0;
  for (size_t j = 0; j < m; ++j) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - j) * p[order[j]]));
    adj[order[j]] = running;
  }
  return adj;
}

SignedRankResult wilcoxon_signed_rank(const std::vector<double>& d, size_t exact_limit) {
  SignedRankResult r;
  r.pairs = d.size();
  r.median_difference = median(d);
  std::vector<double> nz;
  for (double x : d) {
    if (std::isnan(x)) throw std::invalid_argument("wilcoxon_signed_rank: NaN difference");
    if (x > 0) ++r.positive;
    if (x < 0) ++r.negative;
    if (x != 0) nz.push_back(x);
  }
  const size_t n = nz.size();
  r.nonzero = n;
  if (n == 0) return r;
  std::sort(nz.begin(), nz.end(), [](double a, double b) { return std::fabs(a) < std::fabs(b); });
  // Doubled mid-ranks (integers): a tie group occupying ranks i+1..j gets (i+1+j)/2, doubled i+1+j.
  std::vector<long> rank2(n);
  double tie_term = 0;  // sum over tie groups of t^3 - t
  for (size_t i = 0; i < n;) {
    size_t j = i;
    while (j < n && std::fabs(nz[j]) == std::fabs(nz[i])) ++j;
    for (size_t k = i; k < j; ++k) rank2[k] = static_cast<long>(i + 1 + j);
    const double t = static_cast<double>(j - i);
    tie_term += t * t * t - t;
    i = j;
  }
  long w2 = 0, total2 = 0;
  for (size_t k = 0; k < n; ++k) {
    total2 += rank2[k];
    if (nz[k] > 0) w2 += rank2[k];
  }
  r.w_plus = w2 / 2.0;
  r.w_minus = (total2 - w2) / 2.0;
  r.rank_biserial = (r.w_plus - r.w_minus) / (r.w_plus + r.w_minus);
  if (n <= exact_limit) {
    // count[s] = number of sign assignments with doubled W+ = s; all 2^n equally likely under H0.
    std::vector<double> count(static_cast<size_t>(total2) + 1, 0.0);
    count[0] = 1;
    long reach = 0;
    for (size_t k = 0; k < n; ++k) {
      reach += rank2[k];
      for (long s = reach; s >= rank2[k]; --s) count[static_cast<size_t>(s)] += count[static_cast<size_t>(s - rank2[k])];
    }
    double le = 0, ge = 0, all = 0;
    for (long s = 0; s <= total2; ++s) {
      const double c = count[static_cast<size_t>(s)];
      all += c;
      if (s <= w2) le += c;
      if (s >= w2) ge += c;
    }
    r.p_two_sided = std::min(1.0, 2 * std::min(le, ge) / all);
    r.exact = true;
  } else {
    const double nn = static_cast<double>(n);
    const double mean = nn * (nn + 1) / 4;
    const double var = nn * (nn + 1) * (2 * nn + 1) / 24 - tie_term / 48;
    const double dev = std::max(0.0, std::fabs(r.w_plus - mean) - 0.5);
    r.p_two_sided = var > 0 ? std::min(1.0, 2 * normal_upper(dev / std::sqrt(var))) : 1.0;
    r.exact = false;
  }
  return r;
}

KendallResult kendall_trend(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("kendall_trend: x and y differ in length");
  KendallResult r;
  const size_t n = x.size();
  r.n = n;
  if (n < 2) return r;
  double s = 0, n1 = 0, n2 = 0;  // S, pairs tied in x, pairs tied in y
  std::vector<double> slopes;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      const double dx = x[j] - x[i], dy = y[j] - y[i];
      if (dx == 0) ++n1;
      if (dy == 0) ++n2;
      if (dx != 0) slopes.push_back(dy / dx);
      s += (dx > 0 ? 1 : dx < 0 ? -1 : 0) * (dy > 0 ? 1 : dy < 0 ? -1 : 0);
    }
  const double n0 = static_cast<double>(n) * (n - 1) / 2;
  const double den = std::sqrt((n0 - n1) * (n0 - n2));
  r.tau = den > 0 ? s / den : 0;
  r.theil_sen_slope = slopes.empty() ? 0 : median(slopes);
  // Variance of S with ties (Kendall 1970): groups of tied x (t) and tied y (u).
  const auto groups = [](const std::vector<double>& v) {
    std::map<double, double> m;
    for (double a : v) m[a] += 1;
    double a1 = 0, a2 = 0, a3 = 0;  // sum t(t-1)(2t+5), t(t-1)(t-2), t(t-1)
    for (const auto& [_, t] : m) a1 += t * (t - 1) * (2 * t + 5), a2 += t * (t - 1) * (t - 2), a3 += t * (t - 1);
    return std::array<double, 3>{a1, a2, a3};
  };
  const auto tx = groups(x), ty = groups(y);
  const double nn = static_cast<double>(n);
  double var = (nn * (nn - 1) * (2 * nn + 5) - tx[0] - ty[0]) / 18;
  if (n > 2) var += tx[1] * ty[1] / (9 * nn * (nn - 1) * (nn - 2));
  var += tx[2] * ty[2] / (2 * nn * (nn - 1));
  r.p_two_sided = var > 0 ? std::min(1.0, 2 * normal_upper(std::max(0.0, std::fabs(s) - 1) / std::sqrt(var))) : 1.0;
  return r;
}

}  // namespace sliverkit::quality
