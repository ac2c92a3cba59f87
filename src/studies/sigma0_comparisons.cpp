// SPDX-License-Identifier: MIT
#include "studies/sigma0_comparisons.hpp"

#include "quality/sample_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

namespace sliverkit::studies::sigma0 {

const std::vector<Endpoint> kEndpoints = {
    {"min_sigma_after", "min sigma", true},
    {"p1_sigma_after", "1st percentile of sigma", true},
    {"slivers_sigma001_after", "cells with sigma < 0.01", false},
    {"slivers_zeta5_after", "cells with zeta < 5 deg", false},
};

namespace {

using RowRef = const Row*;

/// Distinct values of `key` over `rows` in order of first appearance, numeric ones by value.
std::vector<std::string> levels(const std::vector<Row>& rows, const std::string& key, bool numeric) {
  std::vector<std::string> v;
  for (const auto& r : rows)
    if (std::find(v.begin(), v.end(), r.at(key)) == v.end()) v.push_back(r.at(key));
  if (numeric)
    std::stable_sort(v.begin(), v.end(), [&](const std::string& x, const std::string& y) {
      return parse_double(x, key) < parse_double(y, key);
    });
  return v;
}

double median_vertices(const std::vector<RowRef>& rows) {
  std::vector<double> v;
  for (RowRef r : rows) v.push_back(num(*r, "vertices"));
  return quality::median(v);
}

class Builder {
 public:
  Builder(double level, int resamples, std::uint64_t seed) : level_(level), resamples_(resamples), seed_(seed) {}

  /// Pairs the rows of side A with those of side B that have the same stratum and seed; one
  /// test per stratum (in order of first appearance in A) and endpoint.
  void compare(const std::string& kind, const std::string& a, const std::string& b, const std::vector<RowRef>& side_a,
               const std::vector<RowRef>& side_b, const std::function<std::string(const Row&)>& stratum,
               const std::string& suffix = "") {
    std::map<std::string, RowRef> by_key;
    for (RowRef r : side_b) by_key[stratum(*r) + "\x1f" + r->at("seed")] = r;
    std::vector<std::string> order;
    std::map<std::string, std::vector<std::pair<RowRef, RowRef>>> pairs;
    for (RowRef r : side_a) {
      const auto it = by_key.find(stratum(*r) + "\x1f" + r->at("seed"));
      if (it == by_key.end()) continue;
      const std::string s = stratum(*r);
      if (!pairs.count(s)) order.push_back(s);
      pairs[s].push_back({r, it->second});
    }
    for (const auto& s : order) {
      const auto& ps = pairs[s];
      std::vector<RowRef> ra, rb;
      for (const auto& [x, y] : ps) ra.push_back(x), rb.push_back(y);
      for (const auto& e : kEndpoints) {
        std::vector<double> d;
        size_t a_better = 0, b_better = 0;
        bool missing = false;
        for (const auto& [x, y] : ps) {
          const double va = num(*x, e.column), vb = num(*y, e.column);
          if (std::isnan(va) || std::isnan(vb)) {
            missing = true;
            break;
          }
          d.push_back(va - vb);
          if (va != vb) ((va > vb) == e.higher_is_better ? a_better : b_better)++;
        }
        if (missing) {
          missing_.insert(e.column);
          continue;
        }
        PairedTest t;
        t.kind = kind, t.a = a, t.b = b, t.stratum = s + suffix, t.endpoint = e.column;
        t.vertices_a = median_vertices(ra), t.vertices_b = median_vertices(rb);
        t.pairs = d.size(), t.a_better = a_better, t.b_better = b_better;
        const auto w = quality::wilcoxon_signed_rank(d);
        t.median_difference = w.median_difference;
        t.rank_biserial = w.rank_biserial;
        t.w_plus = w.w_plus, t.w_minus = w.w_minus, t.p = w.p_two_sided, t.exact = w.exact;
        t.hodges_lehmann = quality::hodges_lehmann(d);
        const auto ci = quality::bootstrap_interval(d, quality::hodges_lehmann, level_, resamples_, seed_);
        t.hl_lo = ci.lo, t.hl_hi = ci.hi;
        family_.tests.push_back(t);
      }
    }
  }

  void note(const std::string& s) { family_.notes.push_back(s); }

  Family finish() {
    for (const auto& c : missing_)
      family_.notes.push_back("endpoint " + c +
                              ": empty in some rows (a CSV written before the column existed); left out there");
    std::vector<double> p;
    for (const auto& t : family_.tests) p.push_back(t.p);
    const auto adj = quality::holm_adjust(p);
    for (size_t i = 0; i < adj.size(); ++i) family_.tests[i].p_holm = adj[i];
    return family_;
  }

 private:
  double level_;
  int resamples_;
  std::uint64_t seed_;
  Family family_;
  std::set<std::string> missing_;
};

}  // namespace

Family paired_comparisons(const std::vector<Row>& ok, double level, int resamples, std::uint64_t seed) {
  Builder B(level, resamples, seed);
  const auto orders = levels(ok, "order", false), crits = levels(ok, "criterion", false);
  const auto gens = levels(ok, "generator", false);
  const auto rho0s = levels(ok, "rho0_target", true), omegas = levels(ok, "omega0", true);
  // The text of the fields held equal; criterion and generator only when they vary.
  const auto extra = [&](const Row& r) {
    return (crits.size() > 1 ? ", " + r.at("criterion") : std::string()) +
           (gens.size() > 1 ? ", " + r.at("generator") : std::string());
  };
  const auto select = [&](const std::function<bool(const Row&)>& keep) {
    std::vector<RowRef> v;
    for (const auto& r : ok)
      if (keep(r)) v.push_back(&r);
    return v;
  };

  // Orders: every pair, the later order (in order of appearance) as A.
  for (size_t j = 0; j < orders.size(); ++j)
    for (size_t i = 0; i < j; ++i)
      B.compare("order", orders[j], orders[i], select([&](const Row& r) { return r.at("order") == orders[j]; }),
                select([&](const Row& r) { return r.at("order") == orders[i]; }), [&](const Row& r) {
                  return "rho0 = " + r.at("rho0_target") + ", n = " + r.at("n") + ", omega0 = " + r.at("omega0") +
                         extra(r);
                });

  // rho0: adjacent levels, at every pair of n with matched vertex counts.
  for (size_t k = 0; k + 1 < rho0s.size(); ++k) {
    const std::string &lo = rho0s[k], &hi = rho0s[k + 1];
    const auto ns_of = [&](const std::string& rho) {
      std::vector<std::string> v;
      for (const auto& n : levels(ok, "n", true))
        if (!select([&](const Row& r) { return r.at("rho0_target") == rho && r.at("n") == n; }).empty()) v.push_back(n);
      return v;
    };
    bool matched = false;
    std::string medians;
    for (const auto& n_lo : ns_of(lo))
      for (const auto& n_hi : ns_of(hi)) {
        const auto a = select([&](const Row& r) { return r.at("rho0_target") == hi && r.at("n") == n_hi; });
        const auto b = select([&](const Row& r) { return r.at("rho0_target") == lo && r.at("n") == n_lo; });
        const double va = median_vertices(a), vb = median_vertices(b);
        medians += (medians.empty() ? "" : "; ") + std::string("n ") + n_hi + " vs " + n_lo + ": " +
                   fmt("%.0f", va) + " vs " + fmt("%.0f", vb);
        if (!(std::fabs(va - vb) <= kVertexMatch * std::min(va, vb))) continue;
        matched = true;
        B.compare("rho0", hi, lo, a, b,
                  [&](const Row& r) { return "omega0 = " + r.at("omega0") + ", " + r.at("order") + extra(r); },
                  ", n = " + n_hi + " vs " + n_lo);
      }
    if (!matched)
      B.note("rho0 " + hi + " vs " + lo + ": not compared, no n whose median vertex counts agree within " +
             fmt("%.0f", 100 * kVertexMatch) + "% (" + medians + ")");
  }

  // omega0: adjacent levels on the same point sets.
  for (size_t k = 0; k + 1 < omegas.size(); ++k) {
    const std::string &lo = omegas[k], &hi = omegas[k + 1];
    B.compare("omega0", hi, lo, select([&](const Row& r) { return r.at("omega0") == hi; }),
              select([&](const Row& r) { return r.at("omega0") == lo; }), [&](const Row& r) {
                return "rho0 = " + r.at("rho0_target") + ", n = " + r.at("n") + ", " + r.at("order") + extra(r);
              });
  }
  return B.finish();
}

}  // namespace sliverkit::studies::sigma0
