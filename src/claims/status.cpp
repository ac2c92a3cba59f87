// SPDX-License-Identifier: MIT
// The verdict vocabulary (issue 15), see the header.
#include "claims/status.hpp"

#include "geometry/enum_names.hpp"

#include <cmath>
#include <cstdio>

namespace sliverkit::claims {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string of_samples(long k, long n) { return std::to_string(k) + " of " + std::to_string(n) + " samples"; }

std::string sup_text(double l) {
  return l == -kInf ? "sup LHS/RHS < 1e-308 (0, or below the double range)" : "sup LHS/RHS " + format_ratio(l);
}

std::string threshold_text() {
  char b[32];
  std::snprintf(b, sizeof b, "%g", kTightRatio);
  return b;
}

}  // namespace

std::string to_string(Status s) {
  using geometry::EnumName;
  static constexpr std::array<EnumName<Status>, 8> kNames{{{Status::violated, "violated"},
                                                          {Status::undecided, "undecided"},
                                                          {Status::not_exercised, "not_exercised"},
                                                          {Status::vacuous, "vacuous"},
                                                          {Status::bound_only, "bound_only"},
                                                          {Status::held_tight, "held_tight"},
                                                          {Status::held_loose, "held_loose"},
                                                          {Status::identity_verified, "identity_verified"}}};
  return geometry::name_of(kNames, s);
}

double tight_log10() { return std::log10(kTightRatio); }

std::string ClaimStatus::text() const { return detail.empty() ? to_string(status) : to_string(status) + " (" + detail + ")"; }

Tally tally_of_maximum(long items, double log10_ratio, double margin) {
  Tally t;
  if (items <= 0) return t;
  if (log10_ratio < -margin) t.held = items;
  else if (log10_ratio > margin) t.violated = 1;  // the maximum; how many others is not known
  else t.undecided = 1;
  t.sup_log10_ratio = log10_ratio;
  return t;
}

ClaimStatus decide_status(const Tally& t, bool identity, const Approximation& a) {
  using Side = Approximation::Side;
  const long n = t.evaluated();
  if (t.violated > 0) {
    if (a.side == Side::upper_bound)
      return {Status::bound_only, "upper bound: " + a.what + "; violated by the over-approximation on " +
                                      of_samples(t.violated, n) + ", so not decided for the claim"};
    return {Status::violated, of_samples(t.violated, n)};
  }
  if (t.undecided > 0) return {Status::undecided, of_samples(t.undecided, n) + " inside a constant's enclosure"};
  if (t.held == 0)
    return {Status::not_exercised,
            "no sample met the hypothesis: " + std::to_string(t.not_applicable) + " not applicable"};
  if (a.side == Side::lower_bound)
    return {Status::bound_only,
            "lower bound: " + a.what + "; held on " + of_samples(t.held, n) + ", " + sup_text(t.sup_log10_ratio), true,
            t.sup_log10_ratio};
  if (identity) return {Status::identity_verified, "LHS = RHS on " + of_samples(t.held, n), true, t.sup_log10_ratio};
  if (t.sup_log10_ratio >= tight_log10())
    return {Status::held_tight, sup_text(t.sup_log10_ratio) + " >= " + threshold_text(), true, t.sup_log10_ratio};
  return {Status::held_loose, sup_text(t.sup_log10_ratio) + " < " + threshold_text(), true, t.sup_log10_ratio};
}

ClaimStatus combine_statuses(const std::vector<ClaimStatus>& cs, const std::vector<std::string>& ids) {
  if (cs.empty()) return {Status::not_exercised, "no conclusion"};
  const auto named = [&](size_t i) {
    ClaimStatus s = cs[i];
    if (cs.size() > 1 && i < ids.size()) s.detail = ids[i] + ": " + s.detail;
    return s;
  };
  for (Status first : {Status::violated, Status::undecided, Status::not_exercised, Status::vacuous, Status::bound_only})
    for (size_t i = 0; i < cs.size(); ++i)
      if (cs[i].status == first) return named(i);
  bool all_identity = true;
  for (const auto& c : cs) all_identity = all_identity && c.status == Status::identity_verified;
  if (all_identity) return named(0);
  for (Status first : {Status::held_tight, Status::identity_verified, Status::held_loose}) {
    size_t best = cs.size();
    for (size_t i = 0; i < cs.size(); ++i)
      if (cs[i].status == first && (best == cs.size() || cs[i].sup_log10_ratio > cs[best].sup_log10_ratio)) best = i;
    if (best == cs.size()) continue;
    ClaimStatus s = named(best);
    s.status = first == Status::held_loose ? Status::held_loose : Status::held_tight;
    return s;
  }
  return named(0);
}

ClaimStatus apply_baseline(ClaimStatus s, const std::string& name, const Tally& b, const std::string& extreme) {
  if (!s.held || b.evaluated() == 0) return s;
  if (b.violated == 0 && b.undecided == 0) {
    return {Status::vacuous,
            "also met by " + name + " on all " + std::to_string(b.held) + " of its samples" +
                (extreme.empty() ? "" : ", " + extreme) + "; without the baseline: " + to_string(s.status),
            true, s.sup_log10_ratio};
  }
  const std::string how = b.violated > 0 ? "discriminates: " + name + " fails it on " +
                                              std::to_string(b.violated) + " of " + std::to_string(b.evaluated()) +
                                              " baseline samples"
                                        : "baseline " + name + " undecided on " + std::to_string(b.undecided) +
                                              " of " + std::to_string(b.evaluated()) + " samples";
  s.detail += (s.detail.empty() ? "" : "; ") + how;
  return s;
}

std::string extremes_text(const std::string& quantity, bool smallest, double baseline, double own) {
  const std::string what = (smallest ? "min " : "max ") + quantity + " ";
  char b[64];
  std::snprintf(b, sizeof b, "%.5g", baseline);
  std::string out = what + b;
  if (!std::isnan(own)) {
    std::snprintf(b, sizeof b, "%.5g", own);
    out += " (the check's own samples: " + what + b + ")";
  }
  return out;
}

std::string format_ratio(double l) {
  char buf[64];
  if (l == -kInf) return "0";
  if (l == kInf) return "inf";
  if (l > -300 && l < 300) std::snprintf(buf, sizeof buf, "%.7g", std::pow(10.0, l));
  else std::snprintf(buf, sizeof buf, "1e%.1f", l);
  return buf;
}

}  // namespace sliverkit::claims
