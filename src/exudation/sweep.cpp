// SPDX-License-Identifier: MIT
#include "exudation/sweep.hpp"

#include "exudation/certified.hpp"
#include "exudation/critical_weight.hpp"
#include "exudation/prestar.hpp"

#include <map>
#include <optional>
#include <queue>
#include <set>
#include <type_traits>

namespace sliverkit::exudation {
namespace {

/// The prestar sweep of p in FT: the prestar (prestar.hpp) with a frontier priority queue
/// keyed by critical weights, the cone cells' scores (their multiset gives the star's
/// height) and, when asked, their lifetimes.
template <class FT>
class Sweep {
  /// What the sweep attaches to a boundary facet: its cone cell's score and the weight at
  /// which that cell entered the star.
  struct Scored {
    FT score;
    FT since;
  };
  using Facet = typename Prestar<Scored>::Facet;

 public:
  Sweep(const Mesh& mesh, int p, Criterion criterion) : mesh_(mesh), p_(p), criterion_(criterion), prestar_(mesh, p) {}

  /// p's star at its current weight: the cells incident to p, and the cells of T0 just outside it.
  void init() {
    Hooks hooks{this};
    prestar_.init(hooks);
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

  /// Absorbs the frontier cell with the smallest critical weight into C.
  PumpStep<FT> step() {
    const Entry e = frontier_.top();
    frontier_.pop();
    now_ = e.key;
    if (const auto w = watched_.find(e.cell); w != watched_.end()) {
      heights_.erase(heights_.find(w->second));
      watched_.erase(w);
    }
    Hooks hooks{this};
    prestar_.absorb(e.cell, hooks);
    return {e.cell, e.key};
  }

  /// Records the cone cells' lifetimes into `out` (cells alive at the end get `to` = t_max).
  void record_lifetimes(std::vector<ConeLifetime<FT>>* out) { lifetimes_ = out; }
  void close_lifetimes(const FT& t_max) {
    if (!lifetimes_) return;
    for (const auto& [k, f] : prestar_.boundary()) lifetimes_->push_back({f.cone, f.apex, f.payload.since, t_max});
  }

  FT height() const { return *heights_.begin(); }

  size_t flat() const { return flat_; }
  size_t star_size() const { return prestar_.star_size(); }

 private:
  /// The prestar's visitor: scores entering cone cells, retires leaving ones, keys the
  /// cells reaching the frontier.
  struct Hooks {
    Sweep* sweep;
    Scored entered(const std::array<Ref, 4>& cone) {
      const FT sc = sweep->score(cone);
      sweep->heights_.insert(sc);
      return {sc, sweep->now_};
    }
    void left(const Facet& f) {
      if (sweep->lifetimes_) sweep->lifetimes_->push_back({f.cone, f.apex, f.payload.since, sweep->now_});
      sweep->heights_.erase(sweep->heights_.find(f.payload.score));
    }
    void reached(int cell, const Offset& shift) { sweep->frontier_.push({sweep->key_of(cell, shift), cell}); }
  };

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
      return certified_score(mesh_.data(), cone, criterion_);
    } else {
      std::array<geometry::Vec3<FT>, 4> v;
      for (int i = 0; i < 4; ++i) v[i] = position<FT>(mesh_.data(), cone[i]);
      bool flat = false;
      const FT sc = criterion_score(v, criterion_, &flat);
      if (flat) ++flat_;
      return sc;
    }
  }

  /// The frontier key of cell c (stored frame + shift = p's frame): its critical weight.
  FT key_of(int c, const Offset& shift) const {
    if constexpr (std::is_same_v<FT, Certified>) return certified_critical_weight(mesh_, p_, cell_refs(mesh_, c, shift));
    else return critical_weight<FT>(mesh_, p_, cell_refs(mesh_, c, shift));
  }

  const Mesh& mesh_;
  int p_;
  Criterion criterion_;
  Prestar<Scored> prestar_;
  std::multiset<FT> heights_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> frontier_;
  std::map<int, FT> watched_;
  size_t flat_ = 0;
  FT now_ = FT(0);
  std::vector<ConeLifetime<FT>>* lifetimes_ = nullptr;
};

}  // namespace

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

}  // namespace sliverkit::exudation
