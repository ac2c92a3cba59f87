// SPDX-License-Identifier: MIT
#include "exudation/pump.hpp"

#include "exudation/certified.hpp"

#include "geometry/vec3.hpp"
#include "io/parse_number.hpp"
#include "quality/tetra_quality.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>

namespace sliverkit::exudation {
namespace {

using geometry::Sign;
using geometry::sign_of;
using geometry::Vec3;
using geometry::Interval;
/// Interval arithmetic without per-operation rounding-mode switches: valid only inside a
/// CGAL::Protect_FPU_rounding scope (pump_vertex<Certified> holds one for its whole sweep).
using FastInterval = CGAL::Interval_nt<false>;

template <class FT>
Vec3<FT> position(const PeriodicMesh& m, const Ref& r) {
  const auto& x = m.points[r.v];
  if constexpr (std::is_same_v<FT, double>) {
    return {x.x + r.o[0], x.y + r.o[1], x.z + r.o[2]};
  } else if constexpr (std::is_same_v<FT, Interval> || std::is_same_v<FT, FastInterval>) {
    return {FT(x.x) + r.o[0], FT(x.y) + r.o[1], FT(x.z) + r.o[2]};
  } else {
    return {Exact(x.x) + r.o[0], Exact(x.y) + r.o[1], Exact(x.z) + r.o[2]};
  }
}

/// The weight-independent score of a tetrahedron (larger = better) in the criterion's order.
template <class FT>
FT score_of(const std::array<Vec3<FT>, 4>& v, Criterion criterion, bool* flat) {
  const FT d = geometry::det3(v[1] - v[0], v[2] - v[0], v[3] - v[0]);
  if (sign_of(d) != Sign::positive) {
    *flat = true;
    return FT(-2);  // below every real score
  }
  if (criterion == Criterion::sigma) {
    FT l2 = squared_distance(v[0], v[1]);
    for (const auto& e : quality::kEdges) {
      const FT x = squared_distance(v[e[0]], v[e[1]]);
      if (x < l2) l2 = x;
    }
    return FT(d * d / FT(FT(36) * l2 * l2 * l2));
  }
  const auto q = quality::tetra_quality(v);
  if (!q) {
    *flat = true;
    return FT(-2);
  }
  if (criterion == Criterion::zeta)
    return FT(-q->min_dihedral(quality::DihedralConvention::true_angle).cos2_signed());
  return q->min_dihedral(quality::DihedralConvention::folded).sin2;
}

/// Enclosure of the score (a true interval minimum over edges; flat-or-uncertain cells get
/// the whole line, so that every comparison with them is decided exactly).
FastInterval score_interval(const std::array<Vec3<FastInterval>, 4>& v, Criterion criterion) {
  const FastInterval whole(-HUGE_VAL, HUGE_VAL);
  const FastInterval d = geometry::det3(v[1] - v[0], v[2] - v[0], v[3] - v[0]);
  if (!(d.inf() > 0)) return whole;
  double lo = HUGE_VAL, hi = HUGE_VAL;
  if (criterion == Criterion::sigma) {
    for (const auto& e : quality::kEdges) {
      const FastInterval x = squared_distance(v[e[0]], v[e[1]]);
      lo = std::min(lo, x.inf());
      hi = std::min(hi, x.sup());
    }
    if (!(lo > 0)) return whole;
    const FastInterval l2(lo, hi);
    return d * d / (FastInterval(36) * l2 * l2 * l2);
  }
  for (const auto& k : quality::kEdges) {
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

template <class FT>
FT det4(const std::array<std::array<FT, 4>, 4>& m) {
  const auto d3 = [&](int r0, int r1, int r2, int c0, int c1, int c2) {
    return FT(m[r0][c0] * (m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1]) -
              m[r0][c1] * (m[r1][c0] * m[r2][c2] - m[r1][c2] * m[r2][c0]) +
              m[r0][c2] * (m[r1][c0] * m[r2][c1] - m[r1][c1] * m[r2][c0]));
  };
  // expansion along the last column
  return FT(-m[0][3] * d3(1, 2, 3, 0, 1, 2) + m[1][3] * d3(0, 2, 3, 0, 1, 2) - m[2][3] * d3(0, 1, 3, 0, 1, 2) +
            m[3][3] * d3(0, 1, 2, 0, 1, 2));
}

template <class FT>
class Sweep {
 public:
  Sweep(const Mesh& mesh, int p, Criterion criterion) : mesh_(mesh), m_(mesh.data()), p_(p), criterion_(criterion) {}

  /// p's star at weight 0: the cells incident to p, and the cells of T0 just outside it.
  void init() {
    const int c0 = mesh_.vertex_cell(p_);
    const int i0 = mesh_.index_of(c0, p_);
    std::vector<std::pair<int, Offset>> stack{{c0, sub({0, 0, 0}, mesh_.cell(c0).offset[i0])}};
    std::set<int> seen{c0};
    while (!stack.empty()) {
      const auto [s, ds] = stack.back();
      stack.pop_back();
      star_.push_back({s, ds});
      const int ip = mesh_.index_of(s, p_);
      for (int i = 0; i < 4; ++i) {
        if (i == ip) continue;
        const int n = mesh_.cell(s).neighbor[i];
        if (n == kWall) continue;  // a boundary facet through p (bounded domains)
        if (seen.insert(n).second) stack.push_back({n, mesh_.neighbour_shift(s, ds, i, n)});
      }
    }
    std::sort(star_.begin(), star_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [s, ds] : star_) {
      const int ip = mesh_.index_of(s, p_);
      std::array<Ref, 4> cone;
      for (int i = 0; i < 4; ++i) cone[i] = mesh_.ref(s, i, ds);
      if (!(cone[ip].o == Offset{0, 0, 0})) throw std::logic_error("pump: p is not at offset 0 in its star");
      const int outer = mesh_.cell(s).neighbor[ip];
      add_boundary(cone, ip, outer, outer == kWall ? Offset{0, 0, 0} : mesh_.neighbour_shift(s, ds, ip, outer));
    }
  }

  bool has_next() const { return !frontier_.empty(); }
  const FT& next_key() const { return frontier_.top().key; }

  /// Combinatorial mode (replaying a known sequence of absorbed cells): no critical weights,
  /// no scores.
  void set_combinatorial() { combinatorial_ = true; }

  /// Absorbs a given frontier cell (combinatorial replay).
  void absorb(int cell) { absorb_entry(Entry{FT(0), cell}); }

  /// Absorbs the frontier cell with the smallest critical weight into C.
  PumpStep<FT> step() {
    const Entry e = frontier_.top();
    frontier_.pop();
    return absorb_entry(e);
  }

 private:
  struct Entry;
  PumpStep<FT> absorb_entry(const Entry& e) {
    now_ = e.key;
    const Offset dc = frontier_shift_.at(e.cell);
    frontier_shift_.erase(e.cell);
    absorbed_.push_back({e.cell, dc});
    in_c_.insert(e.cell);
    for (int k = 0; k < 4; ++k) {
      std::array<Ref, 4> cone;
      for (int i = 0; i < 4; ++i) cone[i] = mesh_.ref(e.cell, i, dc);
      const auto key = facet_key(cone, k);
      auto it = boundary_.find(key);
      if (it != boundary_.end()) {  // the facet becomes interior to C
        if (lifetimes_) lifetimes_->push_back({it->second.cone, it->second.apex, it->second.since, e.key});
        if (!combinatorial_) heights_.erase(heights_.find(it->second.score));
        boundary_.erase(it);
        continue;
      }
      cone[k] = Ref{p_, {0, 0, 0}};
      const int outer = mesh_.cell(e.cell).neighbor[k];
      add_boundary(cone, k, outer, outer == kWall ? Offset{0, 0, 0} : mesh_.neighbour_shift(e.cell, dc, k, outer));
    }
    return {e.cell, e.key};
  }

 public:
  /// Records the cone cells' lifetimes into `out` (cells alive at the end get `to` = t_max).
  void record_lifetimes(std::vector<ConeLifetime<FT>>* out) { lifetimes_ = out; }
  void close_lifetimes(const FT& t_max) {
    if (!lifetimes_) return;
    for (const auto& [k, f] : boundary_) lifetimes_->push_back({f.cone, f.apex, f.since, t_max});
  }

  FT height() const { return *heights_.begin(); }
  size_t flat() const { return flat_; }
  size_t star_size() const { return star_.size(); }

  /// The cone cells over the boundary of C (p's star at the current weight) and the cells
  /// they replace; used by apply_pump.
  struct BoundaryFacet {
    std::array<Ref, 4> cone;  ///< p in slot `apex`, offsets in p's frame
    int apex;
    int outer;
    Offset outer_shift;
    FT score;
    FT since;  ///< weight at which this cone cell entered the star
  };
  const std::map<std::array<Ref, 3>, BoundaryFacet>& boundary() const { return boundary_; }
  std::vector<int> replaced_cells() const {
    std::vector<int> r;
    for (const auto& s : star_) r.push_back(s.first);
    for (const auto& a : absorbed_) r.push_back(a.first);
    return r;
  }

 private:
  struct Entry {
    FT key;
    int cell;
    bool operator>(const Entry& o) const {
      if (key != o.key) return key > o.key;
      return cell > o.cell;  // deterministic tie order
    }
  };

  static std::array<Ref, 3> facet_key(const std::array<Ref, 4>& refs, int without) {
    std::array<Ref, 3> k;
    for (int i = 0, n = 0; i < 4; ++i)
      if (i != without) k[n++] = refs[i];
    std::sort(k.begin(), k.end());
    return k;
  }

  FT score(const std::array<Ref, 4>& cone) {
    if constexpr (std::is_same_v<FT, Certified>) {
      std::array<Vec3<FastInterval>, 4> vi;
      for (int i = 0; i < 4; ++i) vi[i] = position<FastInterval>(m_, cone[i]);
      const PeriodicMesh* m = &m_;
      const Criterion crit = criterion_;
      const FastInterval si = score_interval(vi, crit);
      return Certified(Interval(si.inf(), si.sup()), [m, cone, crit] {
        std::array<Vec3<Exact>, 4> v;
        for (int i = 0; i < 4; ++i) v[i] = position<Exact>(*m, cone[i]);
        bool flat = false;
        return score_of(v, crit, &flat);
      });
    } else {
      std::array<Vec3<FT>, 4> v;
      for (int i = 0; i < 4; ++i) v[i] = position<FT>(m_, cone[i]);
      bool flat = false;
      const FT sc = score_of(v, criterion_, &flat);
      if (flat) ++flat_;
      return sc;
    }
  }

  void add_boundary(const std::array<Ref, 4>& cone, int apex, int outer, const Offset& outer_shift) {
    const FT sc = combinatorial_ ? FT(0) : score(cone);
    if (!combinatorial_) heights_.insert(sc);
    boundary_[facet_key(cone, apex)] = {cone, apex, outer, outer_shift, sc, now_};
    // A wall (a protected boundary triangle of a bounded domain) is never crossed: nothing
    // lies behind it in the triangulated domain.
    if (outer == kWall || in_c_.count(outer) || frontier_shift_.count(outer)) return;
    frontier_shift_[outer] = outer_shift;
    if (!combinatorial_) frontier_.push({critical_weight(outer, outer_shift), outer});
  }

  /// pi(p, c) = |p - z_c|^2 - Z_c^2 for the orthosphere (z_c, Z_c^2) of cell c: with
  /// e_i = x_i - p and c_i = |e_i|^2 - w_i, (y = z - p, kappa) solves 2 e_i . y - kappa = c_i.
  template <class T>
  static T critical_weight_in(const Mesh& mesh, int p, int c, const Offset& shift) {
    const Vec3<T> pp = position<T>(mesh.data(), Ref{p, {0, 0, 0}});
    std::array<std::array<T, 4>, 4> a, ac;
    for (int i = 0; i < 4; ++i) {
      const Ref r = mesh.ref(c, i, shift);
      const Vec3<T> e = position<T>(mesh.data(), r) - pp;
      const T ci = T(squared_norm(e) - T(mesh.weight(r.v)));
      a[i] = {T(2 * e.x), T(2 * e.y), T(2 * e.z), T(-1)};
      ac[i] = {a[i][0], a[i][1], a[i][2], ci};
    }
    const T den = det4(a);
    if (sign_of(den) == Sign::zero) throw std::logic_error("pump: a flat cell in the triangulation");
    return T(det4(ac) / den);
  }

  FT critical_weight(int c, const Offset& shift) const {
    if constexpr (std::is_same_v<FT, Certified>) {
      const Mesh* mesh = &mesh_;
      const int p = p_;
      // The enclosure may be unbounded (a denominator straddling 0): comparisons then fall
      // back to the exact value.
      FastInterval iv(-HUGE_VAL, HUGE_VAL);
      const Vec3<FastInterval> pp = position<FastInterval>(m_, Ref{p_, {0, 0, 0}});
      std::array<std::array<FastInterval, 4>, 4> a, ac;
      for (int i = 0; i < 4; ++i) {
        const Ref r = mesh_.ref(c, i, shift);
        const Vec3<FastInterval> e = position<FastInterval>(m_, r) - pp;
        const FastInterval ci = squared_norm(e) - FastInterval(mesh_.weight(r.v));
        a[i] = {2 * e.x, 2 * e.y, 2 * e.z, FastInterval(-1)};
        ac[i] = {a[i][0], a[i][1], a[i][2], ci};
      }
      const FastInterval den = det4(a);
      if (den.inf() > 0 || den.sup() < 0) iv = det4(ac) / den;
      return Certified(Interval(iv.inf(), iv.sup()), [mesh, p, c, shift] { return critical_weight_in<Exact>(*mesh, p, c, shift); });
    } else {
      return critical_weight_in<FT>(mesh_, p_, c, shift);
    }
  }

  const Mesh& mesh_;
  const PeriodicMesh& m_;
  int p_;
  Criterion criterion_;
  std::vector<std::pair<int, Offset>> star_, absorbed_;
  std::map<std::array<Ref, 3>, BoundaryFacet> boundary_;
  std::multiset<FT> heights_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> frontier_;
  std::map<int, Offset> frontier_shift_;
  std::set<int> in_c_;
  size_t flat_ = 0;
  FT now_ = FT(0);
  std::vector<ConeLifetime<FT>>* lifetimes_ = nullptr;
  bool combinatorial_ = false;
};

}  // namespace

Criterion parse_criterion(const std::string& s) {
  if (s == "sigma") return Criterion::sigma;
  if (s == "zeta") return Criterion::zeta;
  if (s == "sine") return Criterion::sine;
  throw std::invalid_argument("unknown criterion '" + s + "' (sigma, zeta, sine)");
}

const char* to_string(Criterion c) {
  switch (c) {
    case Criterion::sigma: return "sigma";
    case Criterion::zeta: return "zeta";
    case Criterion::sine: return "sine";
  }
  return "?";
}

template <class FT>
PumpTrajectory<FT> pump_vertex(const Mesh& mesh, int p, const FT& t_max, Criterion criterion,
                               bool record_lifetimes) {
  // Certified sweeps do their interval arithmetic in one rounding-mode scope (upward).
  std::optional<CGAL::Protect_FPU_rounding<true>> rounding;
  if constexpr (std::is_same_v<FT, Certified>) rounding.emplace();
  Sweep<FT> sweep(mesh, p, criterion);
  PumpTrajectory<FT> tr;
  if (record_lifetimes) sweep.record_lifetimes(&tr.lifetimes);
  sweep.init();
  tr.vertex = p;
  tr.t_max = t_max;
  tr.star_cells = sweep.star_size();
  // The sweep starts at p's current weight w (0 in the papers' single pass): the current star
  // is C(w), and every frontier key exceeds w.
  FT w(0);
  if constexpr (std::is_same_v<FT, double>) w = mesh.weight(p);
  else w = FT(Exact(mesh.weight(p)));
  FT lo = w;
  int steps = 0;
  FT last_key(0);
  bool first = true;
  while (sweep.has_next() && sweep.next_key() < t_max) {
    const FT h = sweep.height();
    const PumpStep<FT> s = sweep.step();
    if (!first && s.key < last_key) ++tr.invariant_violations;
    first = false;
    last_key = s.key;
    // Keys below w (cells in conflict with p at its current weight) cannot occur in a regular
    // triangulation; counted as invariant violations, clamped.
    if (s.key < w) ++tr.invariant_violations;
    const FT hi = s.key < w ? w : s.key;
    tr.skyline.push_back({lo, hi, h, steps});
    tr.steps.push_back(s);
    lo = hi;
    ++steps;
  }
  tr.skyline.push_back({lo, t_max, sweep.height(), steps});
  sweep.close_lifetimes(t_max);
  tr.flat_cone_cells = sweep.flat();
  // Highest interval of positive width; ties: the smallest weight.
  int best = -1;
  for (size_t i = 0; i < tr.skyline.size(); ++i) {
    const auto& iv = tr.skyline[i];
    if (!(iv.lo < iv.hi)) continue;
    if (best < 0 || tr.skyline[best].height < iv.height) best = static_cast<int>(i);
  }
  tr.best = best < 0 ? 0 : best;
  return tr;
}

template PumpTrajectory<double> pump_vertex(const Mesh&, int, const double&, Criterion, bool);
template PumpTrajectory<Certified> pump_vertex(const Mesh&, int, const Certified&, Criterion, bool);
template PumpTrajectory<Exact> pump_vertex(const Mesh&, int, const Exact&, Criterion, bool);

std::optional<double> weight_inside(const Exact& lo, const Exact& hi) {
  if (!(lo < hi)) return std::nullopt;
  const double mid = io::nearest_double(Exact((lo + hi) / 2));
  if (Exact(mid) > lo && Exact(mid) < hi) return mid;
  double x = io::nearest_double(lo);
  while (!(Exact(x) > lo)) x = std::nextafter(x, HUGE_VAL);
  if (Exact(x) < hi) return x;
  return std::nullopt;
}

std::vector<int> apply_pump(Mesh& mesh, int p, const std::vector<int>& absorbed, double weight) {
  Sweep<double> sweep(mesh, p, Criterion::sigma);
  sweep.set_combinatorial();
  sweep.init();
  for (int c : absorbed) sweep.absorb(c);
  std::vector<PeriodicCell> created;
  struct OuterLink {
    int outer, k;
    Offset p_offset;  // p's offset in the outer cell's stored frame
  };
  std::vector<OuterLink> links;
  for (const auto& [key, f] : sweep.boundary()) {
    PeriodicCell c;
    for (int i = 0; i < 4; ++i) {
      c.vertex[i] = f.cone[i].v;
      c.offset[i] = f.cone[i].o;
    }
    if (f.outer == kWall) {  // the cone's base is a boundary triangle
      c.neighbor[f.apex] = kWall;
      c.opposite_vertex[f.apex] = -1;
      c.opposite_offset[f.apex] = {0, 0, 0};
      created.push_back(c);
      links.push_back({kWall, -1, {0, 0, 0}});
      continue;
    }
    // Across the facet opposite p: the outer cell, whose vertex off the facet is found by
    // translating it into p's frame.
    const PeriodicCell& o = mesh.cell(f.outer);
    int k = -1;
    for (int i = 0; i < 4; ++i) {
      const Ref r{o.vertex[i], add(o.offset[i], f.outer_shift)};
      if (std::find(key.begin(), key.end(), r) == key.end()) k = i;
    }
    if (k < 0) throw std::logic_error("apply_pump: outer cell does not match its facet");
    c.neighbor[f.apex] = f.outer;
    c.opposite_vertex[f.apex] = o.vertex[k];
    c.opposite_offset[f.apex] = add(o.offset[k], f.outer_shift);
    links.push_back({f.outer, k, sub({0, 0, 0}, f.outer_shift)});
    created.push_back(c);
  }
  // Walls through p (boundary triangles at a boundary vertex of a bounded domain) stay walls
  // of the new star; only bounded meshes have walls, and their offsets are all 0.
  std::set<std::array<Ref, 3>> walls;
  for (int r : sweep.replaced_cells())
    for (int i = 0; i < 4; ++i)
      if (mesh.cell(r).neighbor[i] == kWall) {
        std::array<Ref, 3> key;
        for (int j = 0, m = 0; j < 4; ++j)
          if (j != i) key[m++] = {mesh.cell(r).vertex[j], mesh.cell(r).offset[j]};
        std::sort(key.begin(), key.end());
        walls.insert(key);
      }
  const std::vector<int> ids = mesh.replace(sweep.replaced_cells(), created);
  // Neighbours among the cone cells: facets through p, matched by their sorted vertex refs.
  std::map<std::array<Ref, 3>, std::pair<int, int>> open;
  for (size_t n = 0; n < ids.size(); ++n) {
    PeriodicCell& c = mesh.mutable_cell(ids[n]);
    for (int i = 0; i < 4; ++i) {
      if (c.vertex[i] == p && c.offset[i] == Offset{0, 0, 0}) continue;
      std::array<Ref, 3> key;
      for (int j = 0, m = 0; j < 4; ++j)
        if (j != i) key[m++] = {c.vertex[j], c.offset[j]};
      std::sort(key.begin(), key.end());
      auto it = open.find(key);
      if (it == open.end()) {
        open[key] = {ids[n], i};
        continue;
      }
      const auto [other, oi] = it->second;
      open.erase(it);
      PeriodicCell& d = mesh.mutable_cell(other);
      c.neighbor[i] = other;
      c.opposite_vertex[i] = d.vertex[oi];
      c.opposite_offset[i] = d.offset[oi];
      d.neighbor[oi] = ids[n];
      d.opposite_vertex[oi] = c.vertex[i];
      d.opposite_offset[oi] = c.offset[i];
    }
  }
  for (const auto& [key, side] : open) {
    if (!walls.count(key)) throw std::logic_error("apply_pump: the new star is not closed");
    PeriodicCell& c = mesh.mutable_cell(side.first);
    c.neighbor[side.second] = kWall;
    c.opposite_vertex[side.second] = -1;
    c.opposite_offset[side.second] = {0, 0, 0};
  }
  for (size_t n = 0; n < links.size(); ++n) {
    if (links[n].outer == kWall) continue;
    PeriodicCell& o = mesh.mutable_cell(links[n].outer);
    o.neighbor[links[n].k] = ids[n];
    o.opposite_vertex[links[n].k] = p;
    o.opposite_offset[links[n].k] = links[n].p_offset;
  }
  mesh.set_weight(p, weight);
  return ids;
}


double cell_score(const Mesh& mesh, int cell, Criterion criterion) {
  std::array<Vec3<double>, 4> v;
  for (int i = 0; i < 4; ++i) v[i] = position<double>(mesh.data(), mesh.ref(cell, i, {0, 0, 0}));
  bool flat = false;
  return score_of(v, criterion, &flat);
}

}  // namespace sliverkit::exudation
