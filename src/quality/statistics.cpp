// SPDX-License-Identifier: MIT
#include "quality/statistics.hpp"

#include "constants/interval.hpp"

#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace sliverkit::quality {

const std::array<const char*, 5> kRadiusEdgeBinLabels{"0-1", "1-2", "2-3", "3-10", ">10"};
const std::array<const char*, 5> kZetaBinLabels{"0-5", "5-10", "10-20", "20-40", "40-71"};

namespace {

using triangulation::PeriodicMesh;
using EQ = TetraQuality<Exact>;

constexpr double kUnitRoundoff = 0x1p-53;
constexpr double kSafety = 1024;           // generous factor over the forward error estimate
constexpr double kIllConditioned = 1e-3;   // above this relative bound: exact throughout
constexpr double kDegreesPerRelative = 100;  // |d zeta| <= 81 delta degrees for zeta <= 70.6
constexpr double kAngleSlack = 1e-12;        // atan2 / degree conversion rounding, degrees
constexpr std::array<double, 4> kRadiusEdge2Bounds{1, 4, 9, 100};
constexpr std::array<int, 4> kZetaBounds{5, 10, 20, 40};

// ---- exact values to double, through MPFR (128 bits, then rounded to nearest) ----

struct Mpfr {
  mpfr_t x;
  Mpfr() { mpfr_init2(x, 128); }
  ~Mpfr() { mpfr_clear(x); }
  Mpfr(const Mpfr&) = delete;
  Mpfr& operator=(const Mpfr&) = delete;
};

double sqrt_to_double(const Exact& q) {
  Mpfr a;
  mpfr_set_q(a.x, q.get_mpq_t(), MPFR_RNDN);
  mpfr_sqrt(a.x, a.x, MPFR_RNDN);
  return mpfr_get_d(a.x, MPFR_RNDN);
}

/// theta in degrees from exact sin^2 and the sign of cos (folded: min(theta, 180 - theta)).
double degrees_to_double(const DihedralAngle<Exact>& a, DihedralConvention conv) {
  Mpfr s, c, t, pi;
  mpfr_set_q(s.x, a.sin2.get_mpq_t(), MPFR_RNDN);
  mpfr_ui_sub(c.x, 1, s.x, MPFR_RNDN);
  if (mpfr_sgn(c.x) < 0) mpfr_set_ui(c.x, 0, MPFR_RNDN);
  mpfr_sqrt(s.x, s.x, MPFR_RNDN);
  mpfr_sqrt(c.x, c.x, MPFR_RNDN);
  const bool obtuse = a.cos_sign == Sign::negative;
  if (obtuse && conv == DihedralConvention::true_angle) mpfr_neg(c.x, c.x, MPFR_RNDN);
  if (a.cos_sign == Sign::zero) mpfr_set_ui(c.x, 0, MPFR_RNDN);
  mpfr_atan2(t.x, s.x, c.x, MPFR_RNDN);
  mpfr_const_pi(pi.x, MPFR_RNDN);
  mpfr_mul_ui(t.x, t.x, 180, MPFR_RNDN);
  mpfr_div(t.x, t.x, pi.x, MPFR_RNDN);
  return mpfr_get_d(t.x, MPFR_RNDN);
}

Exact sigma_key(const EQ& q) { return geometry::to_int(q.sigma.sign) * q.sigma.square; }

double sigma_to_double(const EQ& q) {
  return geometry::to_int(q.sigma.sign) * sqrt_to_double(q.sigma.square);
}

/// The double view of an exact quality (for the taxonomy of cells evaluated exactly).
TetraQuality<double> to_double_quality(const EQ& e) {
  TetraQuality<double> d{};
  d.volume6 = e.volume6.get_d();
  d.shortest_edge2 = e.shortest_edge2.get_d();
  d.shortest_edge = e.shortest_edge;
  d.circumradius2 = e.circumradius2.get_d();
  d.sigma = {e.sigma.sign, e.sigma.square.get_d()};
  d.radius_edge2 = e.radius_edge2.get_d();
  for (int k = 0; k < 6; ++k) d.dihedral[k] = {e.dihedral[k].sin2.get_d(), e.dihedral[k].cos_sign};
  return d;
}

/// Per-cell double record.
struct CellRecord {
  double r2 = 0;        // (r/l)^2
  double sigma = 0;     // signed sigma
  double zt = 0, zf = 0;  // min dihedral, degrees, true / folded
  double delta = 0;     // relative error bound of r2 and sigma
  bool degenerate = false;
  double angle_tol() const { return kDegreesPerRelative * delta + kAngleSlack; }
};

class ExactCache {
 public:
  explicit ExactCache(const PeriodicMesh& mesh) : mesh_(mesh) {}
  /// Exact quality of cell i (nullptr if exactly flat).
  const EQ* get(int i) {
    auto it = cache_.find(i);
    if (it == cache_.end()) {
      auto q = tetra_quality<Exact>(mesh_.exact_tetrahedron(mesh_.cells[static_cast<size_t>(i)]));
      it = cache_.emplace(i, q ? std::optional<EQ>(*q) : std::nullopt).first;
    }
    return it->second ? &*it->second : nullptr;
  }
  long size() const { return static_cast<long>(cache_.size()); }

 private:
  const PeriodicMesh& mesh_;
  std::unordered_map<int, std::optional<EQ>> cache_;
};

/// The exact extreme of a measure.  lo/hi: certified double bounds of the cell's value;
/// cmp(a, b): exact sign of value(a) - value(b).
Extreme find_extreme(const std::vector<CellRecord>& rec, ExactCache& cache, bool want_max,
                     const std::function<double(const CellRecord&)>& lo,
                     const std::function<double(const CellRecord&)>& hi,
                     const std::function<Sign(const EQ&, const EQ&)>& cmp) {
  Extreme x;
  double bound = want_max ? -HUGE_VAL : HUGE_VAL;
  for (const auto& r : rec) {
    if (r.degenerate) continue;
    bound = want_max ? std::max(bound, lo(r)) : std::min(bound, hi(r));
  }
  const EQ* best = nullptr;
  for (size_t i = 0; i < rec.size(); ++i) {
    const auto& r = rec[i];
    if (r.degenerate) continue;
    if (want_max ? !(hi(r) >= bound) : !(lo(r) <= bound)) continue;
    ++x.candidates;
    const EQ* q = cache.get(static_cast<int>(i));
    if (!q) continue;  // cannot happen for a non-degenerate record
    const Sign s = best ? cmp(*q, *best) : (want_max ? Sign::positive : Sign::negative);
    if ((want_max && s == Sign::positive) || (!want_max && s == Sign::negative)) {
      best = q;
      x.cell = static_cast<int>(i);
      x.ties = 1;
    } else if (s == Sign::zero) {
      ++x.ties;
    }
  }
  return x;
}

/// The exact k-th smallest value (k >= 1, 1-based, among the non-degenerate cells) of a
/// measure.  The k-th smallest exact value x* lies in [A, B], A (B) the k-th smallest lower
/// (upper) bound; cells with hi < A lie strictly below x*, cells with lo > B strictly above,
/// so x* is the (k - below)-th smallest of the remaining candidates, ordered exactly.
Extreme find_order_statistic(const std::vector<CellRecord>& rec, ExactCache& cache, long k,
                             const std::function<double(const CellRecord&)>& lo,
                             const std::function<double(const CellRecord&)>& hi,
                             const std::function<Sign(const EQ&, const EQ&)>& cmp) {
  Extreme x;
  std::vector<double> los, his;
  for (const auto& r : rec)
    if (!r.degenerate) los.push_back(lo(r)), his.push_back(hi(r));
  if (k < 1 || static_cast<size_t>(k) > los.size()) return x;
  std::nth_element(los.begin(), los.begin() + (k - 1), los.end());
  std::nth_element(his.begin(), his.begin() + (k - 1), his.end());
  const double a = los[static_cast<size_t>(k - 1)], b = his[static_cast<size_t>(k - 1)];
  long below = 0;
  std::vector<int> cand;
  for (size_t i = 0; i < rec.size(); ++i) {
    const auto& r = rec[i];
    if (r.degenerate) continue;
    if (hi(r) < a) {
      ++below;
    } else if (!(lo(r) > b)) {
      cand.push_back(static_cast<int>(i));
    }
  }
  std::vector<const EQ*> q;
  for (int c : cand) q.push_back(cache.get(c));  // never null for a non-degenerate record
  std::vector<size_t> order(cand.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t i, size_t j) { return cmp(*q[i], *q[j]) == Sign::negative; });
  const size_t pick = order.at(static_cast<size_t>(k - below - 1));
  x.candidates = static_cast<long>(cand.size());
  x.cell = cand[pick];
  for (size_t i = 0; i < cand.size(); ++i)
    if (cmp(*q[i], *q[pick]) == Sign::zero) {
      ++x.ties;
      x.cell = std::min(x.cell, cand[i]);
    }
  return x;
}

bool near(double v, double tol, double b) { return std::abs(v - b) <= tol; }

}  // namespace

Sign compare_with_degrees(const DihedralAngle<Exact>& angle, int t, DihedralConvention conv) {
  if (t <= 0 || t >= 90) throw std::invalid_argument("compare_with_degrees: t must lie in (0, 90)");
  // True angle: theta >= 90 > t unless cos > 0.  Folded angles lie in (0, 90], where sin is
  // increasing, and so does an acute true angle: compare sin^2 with sin^2(t).
  if (conv == DihedralConvention::true_angle && angle.cos_sign != Sign::positive) return Sign::positive;
  // sin^2(t deg) = (1 - cos(2t deg)) / 2 is rational only where cos(2t deg) is (Niven):
  // t = 30, 45, 60.
  if (t == 30 || t == 45 || t == 60) {
    const Exact s2 = t == 30 ? Exact(1, 4) : (t == 45 ? Exact(1, 2) : Exact(3, 4));
    return sign_of(Exact(angle.sin2 - s2));
  }
  for (mpfr_prec_t prec = 128; prec <= (1 << 16); prec *= 2) {
    using constants::Interval;
    const Interval x = Interval::pi(prec) * Interval::from_long(t, prec) / 180;
    const Interval s2 = constants::sqr(constants::sin(x));
    mpq_class lo, hi;
    mpfr_get_q(lo.get_mpq_t(), s2.lo());
    mpfr_get_q(hi.get_mpq_t(), s2.hi());
    if (angle.sin2 < lo) return Sign::negative;
    if (angle.sin2 > hi) return Sign::positive;
  }
  throw std::runtime_error("compare_with_degrees: undecided at 65536 bits");
}

Statistics compute_statistics(const PeriodicMesh& mesh, const StatisticsOptions& options) {
  if (!valid_fuzzy_epsilon(options.fuzzy_epsilon))
    throw std::invalid_argument("the fuzzy threshold eps must lie in (0, 1/3)");
  Statistics st;
  st.options = options;
  st.vertices = static_cast<long>(mesh.points.size());
  st.tetrahedra = static_cast<long>(mesh.cells.size());
  const size_t n = mesh.cells.size();
  std::vector<CellRecord> rec(n);
  if (options.keep_cells) st.cells.resize(n);
  ExactCache cache(mesh);

  double sum_rl = 0, sum_zt = 0, sum_zf = 0, sum_sigma = 0;
  long good_cells = 0;
  for (size_t i = 0; i < n; ++i) {
    const auto& c = mesh.cells[i];
    // The cell translated so that vertex 0 is the origin: every coordinate difference is
    // within one rounding (absolute error <= 2^-52) of the exact one.
    const auto& p0 = mesh.points[static_cast<size_t>(c.vertex[0])];
    std::array<Vec3<double>, 4> v;
    for (int k = 1; k < 4; ++k) {
      const auto& p = mesh.points[static_cast<size_t>(c.vertex[k])];
      v[k] = {(p.x - p0.x) + double(c.offset[k][0] - c.offset[0][0]),
              (p.y - p0.y) + double(c.offset[k][1] - c.offset[0][1]),
              (p.z - p0.z) + double(c.offset[k][2] - c.offset[0][2])};
    }
    CellRecord& r = rec[i];
    const auto qd = tetra_quality<double>(v);
    TetraQuality<double> q{};
    bool exact_only = !qd;
    if (qd) {
      q = *qd;
      double emax2 = 0;
      for (const auto& e : kEdges) emax2 = std::max(emax2, squared_distance(v[e[0]], v[e[1]]));
      const double emax = std::sqrt(emax2), lmin = std::sqrt(q.shortest_edge2);
      r.delta = kSafety * kUnitRoundoff * (emax * emax2 / std::abs(q.volume6)) * (1 + 4 / lmin);
      if (!(r.delta < kIllConditioned)) exact_only = true;
    }
    if (exact_only) {
      const EQ* e = cache.get(static_cast<int>(i));
      if (!e) {
        r.degenerate = true;
        ++st.degenerate;
        if (options.keep_cells) {
          const double nan = std::numeric_limits<double>::quiet_NaN();
          st.cells[i] = {nan, nan, nan, nan, ShapeClass::sliver, true};
        }
        continue;
      }
      q = to_double_quality(*e);
      r.r2 = e->radius_edge2.get_d();
      r.sigma = sigma_to_double(*e);
      r.zt = degrees_to_double(e->min_dihedral(DihedralConvention::true_angle), DihedralConvention::true_angle);
      r.zf = degrees_to_double(e->min_dihedral(DihedralConvention::folded), DihedralConvention::folded);
      r.delta = 4 * kUnitRoundoff;  // the conversions' rounding only
    } else {
      r.r2 = q.radius_edge2;
      r.sigma = q.sigma.to_double();
      r.zt = q.min_dihedral_degrees(DihedralConvention::true_angle);
      r.zf = q.min_dihedral_degrees(DihedralConvention::folded);
    }
    if (q.sigma.sign == Sign::negative) ++st.negative;
    const ShapeClass shape = classify_shape(v, q, options.fuzzy_epsilon);
    ++st.shape[static_cast<size_t>(shape)];
    const double rl = std::sqrt(r.r2);
    sum_rl += rl;
    sum_zt += r.zt;
    sum_zf += r.zf;
    sum_sigma += r.sigma;
    ++good_cells;
    if (options.keep_cells) st.cells[i] = {r.sigma, rl, r.zt, r.zf, shape, false};
  }
  if (good_cells > 0) {
    st.radius_edge.avg = sum_rl / good_cells;
    st.zeta_true.avg = sum_zt / good_cells;
    st.zeta_folded.avg = sum_zf / good_cells;
    st.sigma.avg = sum_sigma / good_cells;
  }

  // ---- bins and thresholds, exact near every boundary ----
  const auto exact_of = [&](size_t i) { return cache.get(static_cast<int>(i)); };
  const Exact sigma_t = options.sliver_sigma;
  const Exact sigma_t_key = sigma_t * abs(sigma_t);
  const double sigma_td = sigma_t.get_d();
  for (size_t i = 0; i < n; ++i) {
    const auto& r = rec[i];
    if (r.degenerate) continue;
    // r/l: bin = number of bounds b with r^2/l^2 > b.
    int bin = 0;
    bool exact_used = false;
    for (double b : kRadiusEdge2Bounds) {
      bool above;
      if (near(r.r2, r.delta * r.r2, b)) {
        above = exact_of(i)->radius_edge2 > b;
        exact_used = true;
      } else {
        above = r.r2 > b;
      }
      bin += above;
    }
    ++st.radius_edge_bins.count[static_cast<size_t>(bin)];
    st.radius_edge_bins.exact_decisions += exact_used;
    // zeta: bin = number of bounds t with zeta >= t.
    for (int conv = 0; conv < 2; ++conv) {
      const auto dc = conv == 0 ? DihedralConvention::true_angle : DihedralConvention::folded;
      const double z = conv == 0 ? r.zt : r.zf;
      Bins& bins = conv == 0 ? st.zeta_true_bins : st.zeta_folded_bins;
      int zb = 0;
      bool ex = false;
      for (int t : kZetaBounds) {
        bool at_least;
        if (near(z, r.angle_tol(), t)) {
          at_least = compare_with_degrees(exact_of(i)->min_dihedral(dc), t, dc) != Sign::negative;
          ex = true;
        } else {
          at_least = z >= t;
        }
        zb += at_least;
      }
      ++bins.count[static_cast<size_t>(zb)];
      bins.exact_decisions += ex;
    }
    // sigma < threshold.
    bool below;
    if (near(r.sigma, r.delta * std::abs(r.sigma) + 1e-15 * std::abs(sigma_td) + 1e-300, sigma_td)) {
      below = sigma_key(*exact_of(i)) < sigma_t_key;
      ++st.sigma_threshold_exact_decisions;
    } else {
      below = r.sigma < sigma_td;
    }
    st.slivers_sigma += below;
  }
  static_assert(kZetaBounds[0] == kSliverDegrees, "the first zeta bin counts the slivers");
  st.slivers_zeta_true = st.zeta_true_bins.count[0];
  st.slivers_zeta_folded = st.zeta_folded_bins.count[0];

  // ---- exact extremes ----
  const auto rel_lo = [](double v, double d) { return v - d * std::abs(v); };
  const auto rel_hi = [](double v, double d) { return v + d * std::abs(v); };
  const auto r2_lo = [&](const CellRecord& r) { return rel_lo(r.r2, r.delta); };
  const auto r2_hi = [&](const CellRecord& r) { return rel_hi(r.r2, r.delta); };
  const auto r2_cmp = [](const EQ& a, const EQ& b) { return sign_of(Exact(a.radius_edge2 - b.radius_edge2)); };
  const auto finish_r2 = [&](Extreme x) {
    if (x.cell >= 0) {
      const EQ& e = *cache.get(x.cell);
      x.value = sqrt_to_double(e.radius_edge2);
      x.exact = e.radius_edge2.get_str();
      x.quantity = "(r/l)^2";
    }
    return x;
  };
  st.radius_edge.min = finish_r2(find_extreme(rec, cache, false, r2_lo, r2_hi, r2_cmp));
  st.radius_edge.max = finish_r2(find_extreme(rec, cache, true, r2_lo, r2_hi, r2_cmp));

  const auto s_lo = [&](const CellRecord& r) { return rel_lo(r.sigma, r.delta); };
  const auto s_hi = [&](const CellRecord& r) { return rel_hi(r.sigma, r.delta); };
  const auto s_cmp = [](const EQ& a, const EQ& b) { return sign_of(Exact(sigma_key(a) - sigma_key(b))); };
  const auto finish_s = [&](Extreme x) {
    if (x.cell >= 0) {
      const EQ& e = *cache.get(x.cell);
      x.value = sigma_to_double(e);
      x.exact = sigma_key(e).get_str();
      x.quantity = "sign(sigma)*sigma^2";
    }
    return x;
  };
  st.sigma.min = finish_s(find_extreme(rec, cache, false, s_lo, s_hi, s_cmp));
  st.sigma.max = finish_s(find_extreme(rec, cache, true, s_lo, s_hi, s_cmp));
  // The nearest-rank percentile, from the same per-cell values and bounds as the minimum.
  if (options.sigma_percentile < 1 || options.sigma_percentile > 100)
    throw std::invalid_argument("the sigma percentile must lie in [1, 100]");
  const long good = st.tetrahedra - st.degenerate;
  st.sigma_percentile.percent = options.sigma_percentile;
  if (good > 0) {
    st.sigma_percentile.rank = std::max(1L, (options.sigma_percentile * good + 99) / 100);
    st.sigma_percentile.value =
        finish_s(find_order_statistic(rec, cache, st.sigma_percentile.rank, s_lo, s_hi, s_cmp));
  }

  for (int conv = 0; conv < 2; ++conv) {
    const auto dc = conv == 0 ? DihedralConvention::true_angle : DihedralConvention::folded;
    const auto z = [conv](const CellRecord& r) { return conv == 0 ? r.zt : r.zf; };
    const auto z_lo = [&](const CellRecord& r) { return z(r) - r.angle_tol(); };
    const auto z_hi = [&](const CellRecord& r) { return z(r) + r.angle_tol(); };
    const auto z_cmp = [dc](const EQ& a, const EQ& b) {
      return compare_angles(a.min_dihedral(dc), b.min_dihedral(dc), dc);
    };
    const auto finish_z = [&](Extreme x) {
      if (x.cell >= 0) {
        const auto& a = cache.get(x.cell)->min_dihedral(dc);
        x.value = degrees_to_double(a, dc);
        x.exact = a.sin2.get_str();
        x.quantity = dc == DihedralConvention::folded
                         ? "sin^2(zeta)"
                         : std::string("sin^2(zeta), cos(zeta) ") +
                               (a.cos_sign == Sign::positive ? "> 0" : a.cos_sign == Sign::zero ? "= 0" : "< 0");
      }
      return x;
    };
    MeasureSummary& m = conv == 0 ? st.zeta_true : st.zeta_folded;
    m.min = finish_z(find_extreme(rec, cache, false, z_lo, z_hi, z_cmp));
    m.max = finish_z(find_extreme(rec, cache, true, z_lo, z_hi, z_cmp));
  }
  st.exact_cells = cache.size();
  return st;
}

// ---- reports ----

namespace {

nlohmann::json extreme_json(const Extreme& x) {
  if (x.cell < 0) return nullptr;
  return {{"value", x.value}, {"exact", x.exact}, {"quantity", x.quantity}, {"cell", x.cell},
          {"ties", x.ties}, {"exact_candidates", x.candidates}};
}

/// The mean over the non-degenerate cells; null when there are none (like the extremes).
nlohmann::json avg_or_null(const Statistics& s, const MeasureSummary& m) {
  if (s.tetrahedra - s.degenerate <= 0) return nullptr;
  return m.avg;
}

nlohmann::json summary_json(const Statistics& s, const MeasureSummary& m) {
  return {{"min", extreme_json(m.min)}, {"avg", avg_or_null(s, m)}, {"max", extreme_json(m.max)}};
}

nlohmann::json bins_json(const Bins& b, const std::array<const char*, 5>& labels) {
  nlohmann::json counts = nlohmann::json::object();
  for (size_t k = 0; k < 5; ++k) counts[labels[k]] = b.count[k];
  return {{"labels", labels}, {"counts", b.count}, {"by_label", counts}, {"exact_decisions", b.exact_decisions}};
}

nlohmann::json value_or_null(const Extreme& x) {
  if (x.cell < 0) return nullptr;
  return x.value;
}

}  // namespace

nlohmann::json to_json(const Statistics& s, DihedralConvention convention) {
  const MeasureSummary& z = convention == DihedralConvention::true_angle ? s.zeta_true : s.zeta_folded;
  nlohmann::json tax = nlohmann::json::object();
  for (int k = 0; k < kShapeClassCount; ++k) tax[to_string(static_cast<ShapeClass>(k))] = s.shape[static_cast<size_t>(k)];
  return {
      {"vertices", s.vertices},
      {"tetrahedra", s.tetrahedra},
      {"degenerate_tetrahedra", s.degenerate},
      {"negatively_oriented_tetrahedra", s.negative},
      {"max_radius_edge", value_or_null(s.radius_edge.max)},
      {"min_radius_edge", value_or_null(s.radius_edge.min)},
      {"avg_radius_edge", avg_or_null(s, s.radius_edge)},
      {"min_sigma", value_or_null(s.sigma.min)},
      {"max_sigma", value_or_null(s.sigma.max)},
      {"avg_sigma", avg_or_null(s, s.sigma)},
      {"dihedral_convention", to_string(convention)},
      {"min_dihedral_deg", value_or_null(z.min)},
      {"max_dihedral_deg", value_or_null(z.max)},
      {"avg_dihedral_deg", avg_or_null(s, z)},
      {"radius_edge", summary_json(s, s.radius_edge)},
      {"sigma", summary_json(s, s.sigma)},
      {"sigma_percentile",
       {{"percent", s.sigma_percentile.percent},
        {"definition", "nearest rank: the k-th smallest sigma, k = ceil(percent N / 100), N non-degenerate cells"},
        {"rank", s.sigma_percentile.rank},
        {"value", extreme_json(s.sigma_percentile.value)}}},
      {"dihedral_true", summary_json(s, s.zeta_true)},
      {"dihedral_folded", summary_json(s, s.zeta_folded)},
      {"radius_edge_bins", bins_json(s.radius_edge_bins, kRadiusEdgeBinLabels)},
      {"dihedral_true_bins", bins_json(s.zeta_true_bins, kZetaBinLabels)},
      {"dihedral_folded_bins", bins_json(s.zeta_folded_bins, kZetaBinLabels)},
      {"slivers",
       {{"dihedral_below_5_deg_true", s.slivers_zeta_true},
        {"dihedral_below_5_deg_folded", s.slivers_zeta_folded},
        {"sigma_threshold", s.options.sliver_sigma.get_str()},
        {"sigma_below_threshold", s.slivers_sigma},
        {"sigma_threshold_exact_decisions", s.sigma_threshold_exact_decisions}}},
      {"taxonomy", {{"epsilon", s.options.fuzzy_epsilon}, {"counts", tax}}},
      {"exact_cells", s.exact_cells},
  };
}

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string ext(const Extreme& x, const char* f) { return x.cell < 0 ? "-" : fmt(f, x.value); }

}  // namespace

std::string render_statistics(const Statistics& s, DihedralConvention convention) {
  std::ostringstream o;
  o << "vertices " << s.vertices << ", tetrahedra " << s.tetrahedra;
  if (s.degenerate) o << " (" << s.degenerate << " flat, left out)";
  if (s.negative) o << " (" << s.negative << " negatively oriented)";
  o << "\n\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-22s %12s %12s %12s\n", "", "min", "avg", "max");
  o << line;
  const auto row = [&](const char* name, const MeasureSummary& m, const char* f) {
    std::snprintf(line, sizeof line, "%-22s %12s %12s %12s\n", name, ext(m.min, f).c_str(),
                  s.tetrahedra - s.degenerate > 0 ? fmt(f, m.avg).c_str() : "-", ext(m.max, f).c_str());
    o << line;
  };
  row("r/l", s.radius_edge, "%.4f");
  row(convention == DihedralConvention::true_angle ? "zeta (deg, true) *" : "zeta (deg, true)", s.zeta_true, "%.4f");
  row(convention == DihedralConvention::folded ? "zeta (deg, folded) *" : "zeta (deg, folded)", s.zeta_folded, "%.4f");
  row("sigma = V/L^3", s.sigma, "%.6g");
  o << "(min and max decided exactly; * = the convention of min_dihedral_deg)\n\n";
  const auto bins = [&](const char* name, const Bins& b, const std::array<const char*, 5>& labels) {
    o << name << "\n ";
    for (const char* l : labels) {
      std::snprintf(line, sizeof line, " %10s", l);
      o << line;
    }
    o << "\n ";
    for (long c : b.count) {
      std::snprintf(line, sizeof line, " %10ld", c);
      o << line;
    }
    o << "\n";
  };
  bins("r/l distribution (bins (a,b])", s.radius_edge_bins, kRadiusEdgeBinLabels);
  bins("zeta distribution, true angle (bins [a,b), degrees)", s.zeta_true_bins, kZetaBinLabels);
  bins("zeta distribution, folded (bins [a,b), degrees)", s.zeta_folded_bins, kZetaBinLabels);
  o << "\nslivers: zeta < 5 deg: " << s.slivers_zeta_true << " (true), " << s.slivers_zeta_folded
    << " (folded); sigma < " << s.options.sliver_sigma.get_str() << ": " << s.slivers_sigma << "\n";
  o << "taxonomy (theory paper, Section 2; eps = " << s.options.fuzzy_epsilon << "):";
  for (int k = 0; k < kShapeClassCount; ++k)
    o << (k ? ", " : " ") << to_string(static_cast<ShapeClass>(k)) << " " << s.shape[static_cast<size_t>(k)];
  o << "\nexact evaluations: " << s.exact_cells << " cells\n";
  return o.str();
}

}  // namespace sliverkit::quality
