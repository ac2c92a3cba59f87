// SPDX-License-Identifier: MIT
// The claim registry and the helpers the claim families share.  A new family (issue 7:
// Claims 6-11) adds one append_*_claims function and one line in build_registry().
#include "claims/claim_check.hpp"
#include "claims/triangulation_claims.hpp"

#include "constants/claim_constants.hpp"
#include "constants/interval.hpp"
#include "constants/parameters.hpp"
#include "geometry/enum_names.hpp"
#include "geometry/orthosphere.hpp"

#include <algorithm>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace sliverkit::claims {
namespace {

Exact to_q(mpfr_srcptr x) {
  Exact q;
  mpfr_get_q(q.get_mpq_t(), x);
  return q;
}

std::vector<ClaimCheck> build_registry() {
  std::vector<ClaimCheck> r;
  append_single_simplex_claims(r);
  append_triangulation_claims(r);  // issue 7: Claims 6-11, 15 (Sliver Theorem) on real triangulations
  std::stable_sort(r.begin(), r.end(),
                   [](const ClaimCheck& a, const ClaimCheck& b) { return a.number < b.number; });
  return r;
}

}  // namespace

Context make_context(const Exact& rho0, const Exact& omega0) {
  constants::check_parameters(rho0, omega0);
  static std::mutex mu;
  static std::map<std::pair<std::string, std::string>, ConstantBounds> cache;
  static std::map<std::pair<std::string, std::string>, double> log10_rho1_cache;
  const auto key = std::make_pair(rho0.get_str(), omega0.get_str());
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(key);
  if (it == cache.end()) {
    // 30 digits: the enclosures are far narrower than any margin a check depends on; a
    // check whose sides fall between the two ends is reported "undecided", never guessed.
    const auto cc = constants::evaluate_claim_constants(rho0, omega0, 30);
    const mpfr_prec_t prec = cc.prec;
    ConstantBounds k;
    const auto pi = constants::Interval::pi(prec);
    k.pi_lo = to_q(pi.lo());
    k.pi_hi = to_q(pi.hi());
    const auto rho1_sq = constants::exp10(2 * cc.get("log10_rho1"));
    k.rho1_sq_lo = to_q(rho1_sq.lo());
    k.rho1_sq_hi = to_q(rho1_sq.hi());
    const Exact shift = omega0 * omega0 - Exact(1, 4);
    k.c12_sq_lo = k.rho1_sq_lo + shift;
    k.c12_sq_hi = k.rho1_sq_hi + shift;
    log10_rho1_cache[key] = cc.get("log10_rho1").mid_double();
    it = cache.emplace(key, k).first;
  }
  return Context{rho0, omega0, it->second, log10_rho1_cache[key]};
}

const std::vector<ClaimCheck>& claim_checks() {
  static const std::vector<ClaimCheck> registry = build_registry();
  return registry;
}

const ClaimCheck* find_claim_check(int number) {
  for (const auto& c : claim_checks())
    if (c.number == number) return &c;
  return nullptr;
}

std::string check_weight_property(const std::vector<WPoint>& pts, const Exact& omega0) {
  const Exact w2 = omega0 * omega0;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (sgn(pts[i].weight) < 0) return "negative weight at point " + std::to_string(i);
    for (size_t j = 0; j < pts.size(); ++j) {
      if (i == j) continue;
      if (pts[i].weight > w2 * geometry::squared_distance(pts[i].point, pts[j].point))
        return "Weight Property [omega0] fails for the pair (" + std::to_string(i) + ", " +
               std::to_string(j) + ")";
    }
  }
  return "";
}

Exact shortest_edge2(const std::vector<WPoint>& pts) {
  Exact best = -1;
  for (size_t i = 0; i < pts.size(); ++i)
    for (size_t j = i + 1; j < pts.size(); ++j) {
      const Exact d2 = geometry::squared_distance(pts[i].point, pts[j].point);
      if (best < 0 || d2 < best) best = d2;
    }
  return best;
}

Exact circumradius2(const std::vector<WPoint>& pts) {
  if (pts.size() == 3) {
    auto c = geometry::circumcircle(pts[0].point, pts[1].point, pts[2].point);
    if (!c) throw std::invalid_argument("circumradius2: collinear triangle");
    return c->weight;
  }
  if (pts.size() == 4) {
    auto c = geometry::circumsphere(pts[0].point, pts[1].point, pts[2].point, pts[3].point);
    if (!c) throw std::invalid_argument("circumradius2: flat tetrahedron");
    return c->weight;
  }
  throw std::invalid_argument("circumradius2: need 3 or 4 points");
}

std::string check_ratio_property(const std::vector<WPoint>& pts, const Exact& rho0) {
  const Exact l2 = shortest_edge2(pts);
  if (sgn(l2) <= 0) return "coincident points";
  if (pts.size() == 3) {
    auto c = geometry::circumcircle(pts[0].point, pts[1].point, pts[2].point);
    if (!c) return "collinear triangle";
    if (c->weight > rho0 * rho0 * l2) return "Ratio Property [rho0] fails (X/L > rho0)";
    return "";
  }
  auto c = geometry::circumsphere(pts[0].point, pts[1].point, pts[2].point, pts[3].point);
  if (!c) return "flat tetrahedron";
  if (c->weight > rho0 * rho0 * l2) return "Ratio Property [rho0] fails (X/L > rho0)";
  return "";
}

std::string to_string(StepRole r) {
  static constexpr std::array<geometry::EnumName<StepRole>, 3> kNames{
      {{StepRole::conclusion, "conclusion"}, {StepRole::step, "step"}, {StepRole::repair, "repair"}}};
  return geometry::name_of(kNames, r);
}

std::string role_label(const StepSpec& s) {
  return s.role == StepRole::repair ? "repair " + s.erratum : to_string(s.role);
}

std::string to_string(Verdict v) {
  using geometry::EnumName;
  static constexpr std::array<EnumName<Verdict>, 4> kNames{
      {{Verdict::held, "held"}, {Verdict::violated, "violated"}, {Verdict::undecided, "undecided"},
       {Verdict::not_applicable, "n/a"}}};
  return geometry::name_of(kNames, v);
}

std::string to_string(const Configuration& c) {
  std::ostringstream os;
  const auto put = [&os](const WPoint& w) {
    os << "(" << w.point.x.get_str() << ", " << w.point.y.get_str() << ", " << w.point.z.get_str()
       << "; w=" << w.weight.get_str() << ")";
  };
  for (size_t i = 0; i < c.points.size(); ++i) {
    if (i) os << " ";
    put(c.points[i]);
  }
  if (!c.others.empty()) {
    os << " others:";
    for (const auto& w : c.others) {
      os << " ";
      put(w);
    }
  }
  return os.str();
}

}  // namespace sliverkit::claims
