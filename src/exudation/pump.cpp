// SPDX-License-Identifier: MIT
#include "exudation/pump.hpp"

#include "exudation/certified.hpp"

#include "geometry/vec3.hpp"
#include "geometry/number.hpp"
#include "geometry/tetra_quality.hpp"
#include "triangulation/local_regular.hpp"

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

/// Enclosure of the score (a true interval minimum over edges; flat-or-uncertain cells get
/// the whole line, so that every comparison with them is decided exactly).
FastInterval score_interval(const std::array<Vec3<FastInterval>, 4>& v, Criterion criterion) {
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

/// The cells incident to p, each with the translation bringing it into p's frame (p at
/// offset 0), sorted by cell index.
std::vector<std::pair<int, Offset>> star_cells(const Mesh& mesh, int p) {
  const int c0 = mesh.vertex_cell(p);
  const int i0 = mesh.index_of(c0, p);
  std::vector<std::pair<int, Offset>> star, stack{{c0, sub({0, 0, 0}, mesh.cell(c0).offset[i0])}};
  std::set<int> seen{c0};
  while (!stack.empty()) {
    const auto [s, ds] = stack.back();
    stack.pop_back();
    star.push_back({s, ds});
    const int ip = mesh.index_of(s, p);
    for (int i = 0; i < 4; ++i) {
      if (i == ip) continue;
      const int n = mesh.cell(s).neighbor[i];
      if (n == kWall) continue;  // a boundary facet through p (bounded domains)
      if (seen.insert(n).second) stack.push_back({n, mesh.neighbour_shift(s, ds, i, n)});
    }
  }
  std::sort(star.begin(), star.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return star;
}

/// The four vertex copies of cell c translated by `shift`.
std::array<Ref, 4> cell_refs(const Mesh& mesh, int c, const Offset& shift) {
  std::array<Ref, 4> r;
  for (int i = 0; i < 4; ++i) r[i] = mesh.ref(c, i, shift);
  return r;
}

/// The facet of a cell opposite slot `without`, as its vertex copies in sorted order.
std::array<Ref, 3> facet_key(const std::array<Ref, 4>& refs, int without) {
  std::array<Ref, 3> k;
  for (int i = 0, n = 0; i < 4; ++i)
    if (i != without) k[n++] = refs[i];
  std::sort(k.begin(), k.end());
  return k;
}

/// pi(p, c) = |p - z_c|^2 - Z_c^2 for the orthosphere (z_c, Z_c^2) of the cell with vertex
/// copies `refs` (p's frame): with e_i = x_i - p and c_i = |e_i|^2 - w_i, (y = z - p, kappa)
/// solves 2 e_i . y - kappa = c_i.
template <class T>
T critical_weight_in(const Mesh& mesh, int p, const std::array<Ref, 4>& refs) {
  const Vec3<T> pp = position<T>(mesh.data(), Ref{p, {0, 0, 0}});
  std::array<std::array<T, 4>, 4> a, ac;
  for (int i = 0; i < 4; ++i) {
    const Ref& r = refs[i];
    const Vec3<T> e = position<T>(mesh.data(), r) - pp;
    const T ci = T(squared_norm(e) - T(mesh.weight(r.v)));
    a[i] = {T(2 * e.x), T(2 * e.y), T(2 * e.z), T(-1)};
    ac[i] = {a[i][0], a[i][1], a[i][2], ci};
  }
  const T den = det4(a);
  if (sign_of(den) == Sign::zero) throw std::logic_error("pump: a flat cell in the triangulation");
  return T(det4(ac) / den);
}

/// The same, certified: an interval enclosure (inside a Protect_FPU_rounding scope) and the
/// exact value on demand.
Certified certified_critical_weight(const Mesh& mesh, int p, const std::array<Ref, 4>& refs) {
  const auto& m = mesh.data();
  // The enclosure may be unbounded (a denominator straddling 0): comparisons then fall
  // back to the exact value.
  FastInterval iv(-HUGE_VAL, HUGE_VAL);
  const Vec3<FastInterval> pp = position<FastInterval>(m, Ref{p, {0, 0, 0}});
  std::array<std::array<FastInterval, 4>, 4> a, ac;
  for (int i = 0; i < 4; ++i) {
    const Vec3<FastInterval> e = position<FastInterval>(m, refs[i]) - pp;
    const FastInterval ci = squared_norm(e) - FastInterval(mesh.weight(refs[i].v));
    a[i] = {2 * e.x, 2 * e.y, 2 * e.z, FastInterval(-1)};
    ac[i] = {a[i][0], a[i][1], a[i][2], ci};
  }
  const FastInterval den = det4(a);
  if (den.inf() > 0 || den.sup() < 0) iv = det4(ac) / den;
  const Mesh* mp = &mesh;
  return Certified(Interval(iv.inf(), iv.sup()), [mp, p, refs] { return critical_weight_in<Exact>(*mp, p, refs); });
}

template <class FT>
class Sweep {
 public:
  Sweep(const Mesh& mesh, int p, Criterion criterion) : mesh_(mesh), m_(mesh.data()), p_(p), criterion_(criterion) {}

  /// p's star at its current weight: the cells incident to p, and the cells of T0 just outside it.
  void init() {
    star_ = star_cells(mesh_, p_);
    for (const auto& [s, ds] : star_) {
      const int ip = mesh_.index_of(s, p_);
      std::array<Ref, 4> cone;
      for (int i = 0; i < 4; ++i) cone[i] = mesh_.ref(s, i, ds);
      if (!(cone[ip].o == Offset{0, 0, 0})) throw std::logic_error("pump: p is not at offset 0 in its star");
      const int outer = mesh_.cell(s).neighbor[ip];
      add_boundary(cone, ip, outer, outer == kWall ? Offset{0, 0, 0} : mesh_.neighbour_shift(s, ds, ip, outer));
    }
  }

  /// Cells of the mesh not incident to p whose scores count in the skyline's heights until
  /// the sweep absorbs them (the cells a lower weight of p leaves in the mesh).
  void watch(const std::vector<int>& cells) {
    for (int c : cells) {
      const FT sc = score(cell_refs(mesh_, c, {0, 0, 0}));
      watched_.emplace(c, sc);
      heights_.insert(sc);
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
    if (const auto w = watched_.find(e.cell); w != watched_.end()) {
      heights_.erase(heights_.find(w->second));
      watched_.erase(w);
    }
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

  FT critical_weight(int c, const Offset& shift) const {
    if constexpr (std::is_same_v<FT, Certified>) return certified_critical_weight(mesh_, p_, cell_refs(mesh_, c, shift));
    else return critical_weight_in<FT>(mesh_, p_, cell_refs(mesh_, c, shift));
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
  std::map<int, FT> watched_;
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
                               bool record_lifetimes, const std::vector<int>* watched) {
  // Certified sweeps do their interval arithmetic in one rounding-mode scope (upward).
  std::optional<CGAL::Protect_FPU_rounding<true>> rounding;
  if constexpr (std::is_same_v<FT, Certified>) rounding.emplace();
  Sweep<FT> sweep(mesh, p, criterion);
  PumpTrajectory<FT> tr;
  if (record_lifetimes) sweep.record_lifetimes(&tr.lifetimes);
  sweep.init();
  if (watched) sweep.watch(*watched);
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

template PumpTrajectory<double> pump_vertex(const Mesh&, int, const double&, Criterion, bool, const std::vector<int>*);
template PumpTrajectory<Certified> pump_vertex(const Mesh&, int, const Certified&, Criterion, bool, const std::vector<int>*);
template PumpTrajectory<Exact> pump_vertex(const Mesh&, int, const Exact&, Criterion, bool, const std::vector<int>*);

std::optional<double> weight_inside(const Exact& lo, const Exact& hi) {
  if (!(lo < hi)) return std::nullopt;
  const double mid = geometry::nearest_double(Exact((lo + hi) / 2));
  if (Exact(mid) > lo && Exact(mid) < hi) return mid;
  double x = geometry::nearest_double(lo);
  while (!(Exact(x) > lo)) x = std::nextafter(x, HUGE_VAL);
  if (Exact(x) < hi) return x;
  return std::nullopt;
}

namespace {

using FacetKey = std::array<Ref, 3>;

FacetKey facet_key_of(const PeriodicCell& c, int without) {
  std::array<Ref, 4> refs;
  for (int j = 0; j < 4; ++j) refs[j] = {c.vertex[j], c.offset[j]};
  return facet_key(refs, without);
}

/// Replaces the cells `removed` (a region around p: its star, or what reset_weight_to_zero
/// put there) by `created` (cells in p's frame, positively oriented) and rebuilds the
/// adjacency: facets of created cells are matched among themselves, else with the cells
/// outside the region (`outside`: the region's boundary facets, keyed in p's frame, with the
/// outer cell and the translation of its stored frame into p's frame), else they must be
/// walls.  Returns the indices given to the created cells.
std::vector<int> replace_region(Mesh& mesh, const std::vector<int>& removed, std::vector<PeriodicCell> created,
                                const std::map<FacetKey, std::pair<int, Offset>>& outside,
                                const std::set<FacetKey>& walls) {
  struct OuterLink {
    int outer, k;
    Offset shift;
    size_t created, i;
  };
  std::vector<OuterLink> links;
  for (size_t n = 0; n < created.size(); ++n) {
    PeriodicCell& c = created[n];
    for (int i = 0; i < 4; ++i) {
      const auto it = outside.find(facet_key_of(c, i));
      if (it == outside.end()) continue;
      const auto& [outer, shift] = it->second;
      // Across the facet: the outer cell, whose vertex off the facet is found by translating
      // it into p's frame.
      const PeriodicCell& o = mesh.cell(outer);
      int k = -1;
      for (int j = 0; j < 4; ++j) {
        const Ref r{o.vertex[j], add(o.offset[j], shift)};
        if (std::find(it->first.begin(), it->first.end(), r) == it->first.end()) k = j;
      }
      if (k < 0) throw std::logic_error("replace_region: outer cell does not match its facet");
      c.neighbor[i] = outer;
      c.opposite_vertex[i] = o.vertex[k];
      c.opposite_offset[i] = add(o.offset[k], shift);
      links.push_back({outer, k, shift, n, static_cast<size_t>(i)});
    }
  }
  const std::vector<int> ids = mesh.replace(removed, std::move(created));
  // Facets inside the region, matched by their sorted vertex copies.
  std::map<FacetKey, std::pair<int, int>> open;
  for (size_t n = 0; n < ids.size(); ++n) {
    PeriodicCell& c = mesh.mutable_cell(ids[n]);
    for (int i = 0; i < 4; ++i) {
      const FacetKey key = facet_key_of(c, i);
      if (outside.count(key)) continue;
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
    if (!walls.count(key)) throw std::logic_error("replace_region: the new region is not closed");
    PeriodicCell& c = mesh.mutable_cell(side.first);
    c.neighbor[side.second] = kWall;
    c.opposite_vertex[side.second] = -1;
    c.opposite_offset[side.second] = {0, 0, 0};
  }
  for (const auto& l : links) {
    const PeriodicCell& c = mesh.cell(ids[l.created]);
    PeriodicCell& o = mesh.mutable_cell(l.outer);
    o.neighbor[l.k] = ids[l.created];
    o.opposite_vertex[l.k] = c.vertex[l.i];
    o.opposite_offset[l.k] = sub(c.offset[l.i], l.shift);
  }
  return ids;
}

}  // namespace

std::vector<int> apply_pump(Mesh& mesh, int p, const std::vector<int>& absorbed, double weight) {
  Sweep<double> sweep(mesh, p, Criterion::sigma);
  sweep.set_combinatorial();
  sweep.init();
  for (int c : absorbed) sweep.absorb(c);
  std::vector<PeriodicCell> created;
  std::map<FacetKey, std::pair<int, Offset>> outside;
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
    } else {
      outside[key] = {f.outer, f.outer_shift};
    }
    created.push_back(c);
  }
  // Walls through p (boundary triangles at a boundary vertex of a bounded domain) stay walls
  // of the new star, and so do the walls under the cones; only bounded meshes have walls,
  // and their offsets are all 0.
  std::set<FacetKey> walls;
  for (const auto& [key, f] : sweep.boundary())
    if (f.outer == kWall) walls.insert(key);
  for (int r : sweep.replaced_cells())
    for (int i = 0; i < 4; ++i)
      if (mesh.cell(r).neighbor[i] == kWall) walls.insert(facet_key_of(mesh.cell(r), i));
  const std::vector<int> ids = replace_region(mesh, sweep.replaced_cells(), std::move(created), outside, walls);
  mesh.set_weight(p, weight);
  return ids;
}

template <class FT>
FT star_height(const Mesh& mesh, int p, Criterion criterion) {
  std::optional<CGAL::Protect_FPU_rounding<true>> rounding;
  if constexpr (std::is_same_v<FT, Certified>) rounding.emplace();
  Sweep<FT> sweep(mesh, p, criterion);
  sweep.init();
  return sweep.height();
}
template double star_height(const Mesh&, int, Criterion);
template Certified star_height(const Mesh&, int, Criterion);

namespace {

/// +1 or -1: on which side of its facet opposite slot i the vertex in slot i of a positively
/// oriented cell lies, relative to the facet's vertex copies in sorted order.  Two cells
/// sharing a facet lie on the same side of it iff their signs agree (no arithmetic needed).
int apex_side(const std::array<Ref, 4>& cell, int i) {
  std::array<Ref, 3> f;
  for (int j = 0, m = 0; j < 4; ++j)
    if (j != i) f[m++] = cell[j];
  int parity = (3 - i) % 2 ? -1 : 1;  // moving slot i to slot 3
  for (int a = 0; a < 3; ++a)  // bubble sort, counting transpositions
    for (int b = 0; b + 1 < 3 - a; ++b)
      if (f[b + 1] < f[b]) std::swap(f[b], f[b + 1]), parity = -parity;
  return parity;
}

PeriodicCell cell_of(const std::array<Ref, 4>& refs) {
  PeriodicCell c;
  for (int i = 0; i < 4; ++i) {
    c.vertex[i] = refs[i].v;
    c.offset[i] = refs[i].o;
  }
  return c;
}

}  // namespace

std::optional<WeightReset> reset_weight_to_zero(Mesh& mesh, int p) {
  WeightReset r;
  r.old_weight = mesh.weight(p);
  const auto star = star_cells(mesh, p);
  std::vector<int> star_ids;
  std::vector<Ref> link;
  std::map<FacetKey, int> link_side;  // link facet -> the side p lies on
  for (const auto& [s, ds] : star) {
    const auto refs = cell_refs(mesh, s, ds);
    const int ip = mesh.index_of(s, p);
    for (int i = 0; i < 4; ++i)
      if (mesh.cell(s).neighbor[i] == kWall) return std::nullopt;  // bounded domains: not here
    const FacetKey key = facet_key(refs, ip);
    r.outside[key] = {mesh.cell(s).neighbor[ip], mesh.neighbour_shift(s, ds, ip, mesh.cell(s).neighbor[ip])};
    link_side[key] = apex_side(refs, ip);
    for (int i = 0; i < 4; ++i)
      if (i != ip) link.push_back(refs[i]);
    star_ids.push_back(s);
    r.old_star.push_back(cell_of(refs));
  }
  std::sort(link.begin(), link.end());
  link.erase(std::unique(link.begin(), link.end()), link.end());
  // T0 inside the star: the cells of the regular triangulation of the link that fill it.
  // They are cells of T0 (their orthospheres are empty of S \ {p}: T0's cells there have
  // only link vertices), and T0's cells fill the star, so no other cell can be inside.
  std::vector<triangulation::LocalWeightedPoint> local;
  for (const Ref& x : link) local.push_back({mesh.data().points[x.v], x.o, mesh.weight(x.v)});
  const auto tets = triangulation::local_regular_cells(local);
  if (!tets) return std::nullopt;
  std::vector<std::array<Ref, 4>> cells;
  std::map<FacetKey, std::vector<std::pair<int, int>>> by_facet;  // facet -> (cell, slot)
  for (const auto& t : *tets) {
    std::array<Ref, 4> c;
    for (int i = 0; i < 4; ++i) c[i] = link[t[i]];
    for (int i = 0; i < 4; ++i) by_facet[facet_key(c, i)].push_back({static_cast<int>(cells.size()), i});
    cells.push_back(c);
  }
  // Flood fill from the link facets (each a facet of the local triangulation, the hole on
  // p's side), never crossing a link facet.
  std::vector<char> in_hole(cells.size(), 0);
  std::vector<int> stack;
  for (const auto& [key, side] : link_side) {
    const auto it = by_facet.find(key);
    if (it == by_facet.end()) return std::nullopt;  // not a facet there: degenerate, give up
    int found = -1;
    for (const auto& [c, i] : it->second)
      if (apex_side(cells[c], i) == side) found = c;
    if (found < 0) return std::nullopt;  // the hole side is outside the link's hull
    if (!in_hole[found]) in_hole[found] = 1, stack.push_back(found);
  }
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    for (int i = 0; i < 4; ++i) {
      const FacetKey key = facet_key(cells[c], i);
      if (link_side.count(key)) continue;
      const auto& sides = by_facet.at(key);
      if (sides.size() != 2) return std::nullopt;  // the hole leaks to the hull: inconsistent
      const int n = sides[0].first == c ? sides[1].first : sides[0].first;
      if (!in_hole[n]) in_hole[n] = 1, stack.push_back(n);
    }
  }
  // C(0): the hole's cells in conflict with p at weight 0 (critical weight < 0, exactly);
  // p's star at weight 0 is the cone over its boundary, the rest of the hole stays.
  std::vector<char> in_c0(cells.size(), 0);
  {
    CGAL::Protect_FPU_rounding<true> rounding;
    const Certified zero(0);
    for (size_t c = 0; c < cells.size(); ++c)
      if (in_hole[c]) in_c0[c] = certified_critical_weight(mesh, p, cells[c]) < zero;
  }
  std::vector<PeriodicCell> created;
  std::vector<size_t> kept;  // indices into created of the hole's cells outside C(0)
  size_t cones = 0;
  for (size_t c = 0; c < cells.size(); ++c) {
    if (!in_hole[c]) continue;
    if (!in_c0[c]) {
      kept.push_back(created.size());
      created.push_back(cell_of(cells[c]));
      continue;
    }
    for (int i = 0; i < 4; ++i) {
      const auto& sides = by_facet.at(facet_key(cells[c], i));
      bool interior = false;
      for (const auto& [n, j] : sides) interior |= n != static_cast<int>(c) && in_c0[n];
      if (interior) continue;
      std::array<Ref, 4> cone = cells[c];
      cone[i] = Ref{p, {0, 0, 0}};  // p lies on the side of the vertex it replaces
      created.push_back(cell_of(cone));
      ++cones;
    }
  }
  if (cones == 0) return std::nullopt;  // p would be hidden at weight 0 (cannot happen under the Weight Property)
  r.cells = replace_region(mesh, star_ids, std::move(created), r.outside, {});
  for (size_t k : kept) r.released.push_back(r.cells[k]);
  mesh.set_weight(p, 0);
  return r;
}

void undo_reset(Mesh& mesh, int p, const WeightReset& r) {
  replace_region(mesh, r.cells, r.old_star, r.outside, {});
  mesh.set_weight(p, r.old_weight);
}

double cell_score(const Mesh& mesh, int cell, Criterion criterion) {
  std::array<Vec3<double>, 4> v;
  for (int i = 0; i < 4; ++i) v[i] = position<double>(mesh.data(), mesh.ref(cell, i, {0, 0, 0}));
  bool flat = false;
  return score_of(v, criterion, &flat);
}

}  // namespace sliverkit::exudation
