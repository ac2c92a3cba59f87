// SPDX-License-Identifier: MIT
#include "exudation/criterion.hpp"

#include "geometry/enum_names.hpp"
#include "geometry/tetra_quality.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

namespace sliverkit::exudation {

using geometry::Sign;
using geometry::sign_of;
using geometry::Vec3;

constexpr double kPi = 3.14159265358979323846;

namespace {

/// Each criterion's names: on the command line and in reports, of the quality it orders, of
/// its score.
struct CriterionNames {
  Criterion value;
  const char* name;
  const char* quality;
  const char* score;
};
constexpr std::array<CriterionNames, 3> kCriterionNames{{
    {Criterion::sigma, "sigma", "sigma = V/L^3", "sigma^2"},
    {Criterion::zeta, "zeta", "min dihedral angle, true (deg)", "-cos(theta)|cos(theta)|"},
    {Criterion::sine, "sine", "min dihedral angle, folded (deg)", "sin^2(theta)"},
}};

}  // namespace

Criterion parse_criterion(const std::string& s) { return geometry::parse_name(kCriterionNames, s, "criterion"); }

const char* to_string(Criterion c) { return geometry::name_of(kCriterionNames, c); }

namespace {

template <class FT>
FT raw_criterion_score(const std::array<Vec3<FT>, 4>& v, Criterion criterion, bool* flat) {
  const FT d = geometry::det3(v[1] - v[0], v[2] - v[0], v[3] - v[0]);
  if (sign_of(d) != Sign::positive) {
    *flat = true;
    return FT(-2);  // below every real score
  }
  if (criterion == Criterion::sigma) {
    FT l2 = squared_distance(v[0], v[1]);
    for (const auto& e : geometry::kEdges) {
      const FT x = squared_distance(v[e[0]], v[e[1]]);
      if (x < l2) l2 = x;
    }
    return FT(d * d / FT(FT(36) * l2 * l2 * l2));
  }
  const auto q = geometry::tetra_quality(v);
  if (!q) {
    *flat = true;
    return FT(-2);
  }
  if (criterion == Criterion::zeta)
    return FT(-q->min_dihedral(geometry::DihedralConvention::true_angle).cos2_signed());
  return q->min_dihedral(geometry::DihedralConvention::folded).sin2;
}

}  // namespace

template <class FT>
FT criterion_score(const std::array<Vec3<FT>, 4>& v, Criterion criterion, bool* flat) {
  const FT s = raw_criterion_score(v, criterion, flat);
  // In double, a cell of positive orientation can still have no quality: with edges of an
  // ulp or so, V^2 and L^6 both underflow and sigma^2 is 0/0 (issue 18's ulp pairs).  NaN
  // would break the sweep's ordered sets (it equals nothing: the multiset could not find the
  // score it erases, and --check none freed memory it never held), so it scores as flat.
  if constexpr (std::is_same_v<FT, double>) {
    if (std::isnan(s)) {
      *flat = true;
      return FT(-2);
    }
  }
  return s;
}
template double criterion_score(const std::array<Vec3<double>, 4>&, Criterion, bool*);
template Exact criterion_score(const std::array<Vec3<Exact>, 4>&, Criterion, bool*);

FastInterval criterion_score_enclosure(const std::array<Vec3<FastInterval>, 4>& v, Criterion criterion) {
  const FastInterval whole(-HUGE_VAL, HUGE_VAL);
  const FastInterval d = geometry::det3(v[1] - v[0], v[2] - v[0], v[3] - v[0]);
  if (!(d.inf() > 0)) return whole;
  double lo = HUGE_VAL, hi = HUGE_VAL;
  if (criterion == Criterion::sigma) {
    for (const auto& e : geometry::kEdges) {
      const FastInterval x = squared_distance(v[e[0]], v[e[1]]);
      lo = std::min(lo, x.inf());
      hi = std::min(hi, x.sup());
    }
    if (!(lo > 0)) return whole;
    const FastInterval l2(lo, hi);
    return d * d / (FastInterval(36) * l2 * l2 * l2);
  }
  for (const auto& k : geometry::kEdges) {
    const Vec3<FastInterval> ab = v[k[1]] - v[k[0]];
    const Vec3<FastInterval> n1 = cross(ab, v[k[2]] - v[k[0]]), n2 = cross(ab, v[k[3]] - v[k[0]]);
    const FastInterval q = squared_norm(n1) * squared_norm(n2);
    if (!(q.inf() > 0)) return whole;
    FastInterval x;
    if (criterion == Criterion::sine) {
      x = d * d * squared_norm(ab) / q;
    } else {
      const FastInterval c = dot(n1, n2);
      const FastInterval c2 = c * c / q;
      x = c.inf() > 0 ? -c2 : (c.sup() < 0 ? c2 : FastInterval(-c2.sup(), c2.sup()));
    }
    lo = std::min(lo, x.inf());
    hi = std::min(hi, x.sup());
  }
  return FastInterval(lo, hi);
}

Certified certified_score(const PeriodicMesh& m, const std::array<Ref, 4>& cell, Criterion criterion) {
  std::array<Vec3<FastInterval>, 4> vi;
  for (int i = 0; i < 4; ++i) vi[i] = position<FastInterval>(m, cell[i]);
  const FastInterval si = criterion_score_enclosure(vi, criterion);
  const PeriodicMesh* mp = &m;
  return Certified(geometry::Interval(si.inf(), si.sup()), [mp, cell, criterion] {
    std::array<Vec3<Exact>, 4> v;
    for (int i = 0; i < 4; ++i) v[i] = position<Exact>(*mp, cell[i]);
    bool flat = false;
    return criterion_score(v, criterion, &flat);
  });
}

double cell_score(const Mesh& mesh, int cell, Criterion criterion) {
  std::array<Vec3<double>, 4> v;
  for (int i = 0; i < 4; ++i) v[i] = position<double>(mesh.data(), mesh.ref(cell, i, {0, 0, 0}));
  bool flat = false;
  return criterion_score(v, criterion, &flat);
}

double criterion_quality(const geometry::TetraQuality<double>& q, Criterion criterion) {
  return criterion == Criterion::sigma  ? q.sigma.to_double()
         : criterion == Criterion::zeta ? q.min_dihedral_degrees(geometry::DihedralConvention::true_angle)
                                        : q.min_dihedral_degrees(geometry::DihedralConvention::folded);
}

double display_quality(const Exact& score, Criterion c) {
  if (score < -1) return 0;
  const double s = score.get_d();
  switch (c) {
    case Criterion::sigma:
      return std::sqrt(std::max(0.0, s));
    case Criterion::zeta: {
      const double cos = (s > 0 ? -1.0 : 1.0) * std::sqrt(std::min(1.0, std::fabs(s)));
      return std::acos(cos) * 180 / kPi;
    }
    case Criterion::sine:
      return std::asin(std::sqrt(std::clamp(s, 0.0, 1.0))) * 180 / kPi;
  }
  return 0;
}

const char* quality_name(Criterion c) {
  const CriterionNames* r = geometry::row_of(kCriterionNames, c);
  return r ? r->quality : "";
}

const char* score_name(Criterion c) {
  const CriterionNames* r = geometry::row_of(kCriterionNames, c);
  return r ? r->score : "";
}

}  // namespace sliverkit::exudation
