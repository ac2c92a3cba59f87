// SPDX-License-Identifier: MIT
#include "exudation/exude.hpp"

#include "exudation/certified.hpp"

#include "geometry/number.hpp"
#include "geometry/tetra_quality.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <queue>
#include <random>
#include <sstream>
#include <stdexcept>

namespace sliverkit::exudation {

Order parse_order(const std::string& s) {
  if (s == "input") return Order::input;
  if (s == "random") return Order::random;
  if (s == "worst-first") return Order::worst_first;
  if (s == "worst-cell") return Order::worst_cell;
  throw std::invalid_argument("unknown order '" + s + "' (input, random, worst-first, worst-cell)");
}
const char* to_string(Order o) {
  switch (o) {
    case Order::input: return "input";
    case Order::random: return "random";
    case Order::worst_first: return "worst-first";
    case Order::worst_cell: return "worst-cell";
  }
  return "?";
}
Check parse_check(const std::string& s) {
  if (s == "exact") return Check::exact;
  if (s == "cross") return Check::cross;
  if (s == "none") return Check::none;
  throw std::invalid_argument("unknown check '" + s + "' (exact, cross, none)");
}
const char* to_string(Check c) { return c == Check::exact ? "exact" : c == Check::cross ? "cross" : "none"; }

std::vector<int> schedule(const Mesh& mesh, Order order, std::uint64_t seed, Criterion criterion) {
  const size_t n = mesh.data().points.size();
  std::vector<int> s(n);
  for (size_t i = 0; i < n; ++i) s[i] = static_cast<int>(i);
  if (order == Order::random) {
    std::mt19937_64 rng(seed);
    for (size_t i = n; i > 1; --i) {  // Fisher-Yates with a portable bounded draw
      const size_t j = static_cast<size_t>(rng() % i);
      std::swap(s[i - 1], s[j]);
    }
  } else if (order == Order::worst_first) {
    // Worst incident cell per vertex, in the criterion's score (double, ties by index).
    std::vector<double> worst(n, HUGE_VAL);
    const auto& m = mesh.data();
    for (size_t c = 0; c < mesh.cell_slots(); ++c) {
      if (!mesh.alive(static_cast<int>(c))) continue;
      const auto t = m.tetrahedron(m.cells[c]);
      const auto q = geometry::tetra_quality(t);
      const double score = q ? criterion_quality(*q, criterion) : -1;
      for (int v : m.cells[c].vertex) worst[v] = std::min(worst[v], score);
    }
    std::stable_sort(s.begin(), s.end(), [&](int a, int b) { return worst[a] < worst[b]; });
  }
  return s;
}

namespace {

std::string describe(const Mesh& mesh, int p) {
  const auto& x = mesh.data().points[p];
  std::ostringstream os;
  os << "p = " << p << " at (" << Exact(x.x) << ", " << Exact(x.y) << ", " << Exact(x.z) << ")";
  return os.str();
}

}  // namespace

ExudeResult exude(Mesh& mesh, const std::vector<Exact>& nn2, const ExudeOptions& o) {
  if (!(o.omega0 > 0 && o.omega0 < 0.5)) throw std::invalid_argument("omega0 must lie in (0, 1/2)");
  for (size_t v = 0; v < mesh.data().points.size(); ++v)
    if (mesh.weight(static_cast<int>(v)) != 0) throw std::invalid_argument("exude: all weights must start at 0");
  ExudeResult r;
  const auto t0 = std::chrono::steady_clock::now();
  const Exact w0 = Exact(o.omega0) * Exact(o.omega0);
  const auto log = [&](int p, const char* kind, const std::string& detail) {
    if (r.log.size() < 100) r.log.push_back({p, kind, describe(mesh, p) + ": " + detail});
  };
  // The pumping decision for vertex p from its current weight (every floating-point decision
  // cross-checked in --check cross); nothing is applied yet.
  struct Decision {
    double current = 0, weight = 0;
    int steps = 0;
    std::vector<int> absorbed;
    std::optional<Certified> height;  ///< the chosen interval's height (exact, certified modes)
    double height_double = 0;         ///< the double sweep's (none, cross)
  };
  const auto decide = [&](int p, const std::vector<int>* watched) -> Decision {
    Exact t_max_exact = w0 * nn2[p];
    if (o.weight_cap && (*o.weight_cap)[p] < t_max_exact)
      t_max_exact = sgn((*o.weight_cap)[p]) > 0 ? (*o.weight_cap)[p] : Exact(0);
    const double t_max_double = geometry::nearest_double(t_max_exact);
    int steps = 0;
    const double current = mesh.weight(p);
    double weight = current;
    Decision out;
    if (o.check == Check::none) {
      const auto d = pump_vertex<double>(mesh, p, t_max_double, o.criterion, false, watched);
      r.flat_cone_cells_double += d.flat_cone_cells;
      const auto& iv = d.skyline[d.best];
      steps = iv.steps;
      if (d.best > 0) {
        const auto w = weight_inside(Exact(iv.lo), Exact(iv.hi));
        if (w && Exact(*w) <= t_max_exact) weight = *w;
        else steps = 0, ++r.no_double_inside;
      }
      out.absorbed = absorbed_cells(d, steps);
      out.height_double = d.skyline[d.best].height;
    } else {
      // The exact sweep: certified numbers (interval filter, exact rationals on demand).
      const auto e = pump_vertex<Certified>(mesh, p, Certified(t_max_exact), o.criterion, false, watched);
      r.counters.exact_invariant_violations += e.invariant_violations;
      const auto& iv = e.skyline[e.best];
      steps = iv.steps;
      if (e.best > 0) {
        const auto w = weight_inside(iv.lo.exact(), iv.hi.exact());
        if (w) weight = *w;
        else steps = 0, ++r.no_double_inside;
      }
      if (o.check == Check::cross) {
        auto d = pump_vertex<double>(mesh, p, t_max_double, o.criterion, false, watched);
        if (o.corrupt_fast_path_for_testing && !d.steps.empty()) {
          std::reverse(d.steps.begin(), d.steps.end());  // a wrong pop order
          d.best = static_cast<int>(d.skyline.size()) - 1;
        }
        r.flat_cone_cells_double += d.flat_cone_cells;
        out.height_double = d.skyline[d.best].height;
        // Which cell is absorbed, in order (over the pops both made below t_max).
        const size_t n = std::max(d.steps.size(), e.steps.size());
        for (size_t i = 0; i < n; ++i) {
          ++r.counters.pops;
          const bool same = i < d.steps.size() && i < e.steps.size() && d.steps[i].cell == e.steps[i].cell;
          if (!same) {
            ++r.counters.pop_mismatches;
            std::ostringstream os;
            os << "pop " << i << ": double absorbs " << (i < d.steps.size() ? std::to_string(d.steps[i].cell) : "none")
               << ", exact absorbs " << (i < e.steps.size() ? std::to_string(e.steps[i].cell) : "none");
            if (i < e.steps.size()) os << " at critical weight " << e.steps[i].key;
            log(p, "pop", os.str());
          }
        }
        r.counters.invariant_checks += d.steps.size();
        r.counters.invariant_violations += d.invariant_violations;
        if (d.invariant_violations) log(p, "invariant", "double popped a smaller key after a larger one");
        ++r.counters.argmax;
        if (d.skyline[d.best].steps != iv.steps) {
          ++r.counters.argmax_mismatches;
          std::ostringstream os;
          os << "double chooses the interval after " << d.skyline[d.best].steps << " pops, exact after " << iv.steps
             << " (exact height " << iv.height << ")";
          log(p, "argmax", os.str());
        }
        // The double path's weight, checked exactly against the exact interval and limit.
        const auto& dv = d.skyline[d.best];
        const auto wd = d.best > 0 ? weight_inside(Exact(dv.lo), Exact(dv.hi)) : std::optional<double>(current);
        ++r.counters.inside;
        const Exact& elo = iv.lo.exact();
        const Exact& ehi = iv.hi.exact();
        // The first interval means "keep the current weight" (its width may be 0 when the
        // limit is the current weight, e.g. a vertex on a protecting sphere).
        const bool inside = wd && (iv.steps == 0 ? *wd == current : Exact(*wd) > elo && Exact(*wd) < ehi);
        if (!inside) {
          ++r.counters.inside_mismatches;
          std::ostringstream os;
          os << "double weight " << (wd ? std::to_string(*wd) : std::string("none")) << " not inside the exact interval ["
             << elo << ", " << ehi << ")";
          log(p, "inside", os.str());
        }
        ++r.counters.limit;
        if (wd && Exact(*wd) > t_max_exact) {
          ++r.counters.limit_mismatches;
          log(p, "limit", "double weight above the limit min(omega0^2 N(p)^2, cap) = " + t_max_exact.get_str());
        }
      }
      if (Exact(weight) > t_max_exact) throw std::logic_error("exude: exact weight above the limit");
      out.absorbed = absorbed_cells(e, steps);
      out.height = iv.height;
    }
    out.current = current;
    out.weight = weight;
    out.steps = steps;
    return out;
  };
  // Applies a decision; returns the new star's cells if the weight changed, nothing otherwise.
  const auto apply = [&](int p, const Decision& d) -> std::vector<int> {
    std::vector<int> new_cells;
    if (d.steps > 0 || d.weight != d.current) new_cells = apply_pump(mesh, p, d.absorbed, d.weight);
    r.exact_evaluations = Certified::exact_evaluations();
    ++r.pumped;
    if (d.weight == d.current) return {};
    ++r.changed;
    return new_cells;
  };
  // One pump of vertex p from its current weight (the papers' PUMP).
  const auto pump_one = [&](int p) { return apply(p, decide(p, nullptr)); };
  if (o.passes < 1) throw std::invalid_argument("passes must be at least 1");
  // The dynamic worst-cell queue (CGAL's exuder's loop): the worst live cell first; try its
  // vertices in increasing index, keep the first that `try_vertex` changes, queue the new
  // cells whose score is below `bound`; a cell none of whose vertices changes is dropped.
  struct Entry {
    double score;
    int cell;
    std::array<int, 4> v;
    bool operator>(const Entry& e) const { return score != e.score ? score > e.score : cell > e.cell; }
  };
  const auto worst_cell_loop = [&](const auto& try_vertex, double bound, size_t cap) {
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> q;
    const auto push = [&](int c) {
      const double sc = cell_score(mesh, c, o.criterion);
      if (sc < bound) q.push({sc, c, mesh.cell(c).vertex});
    };
    for (size_t c = 0; c < mesh.cell_slots(); ++c)
      if (mesh.alive(static_cast<int>(c))) push(static_cast<int>(c));
    size_t pops = 0, tries = 0;
    while (!q.empty() && tries < cap) {
      const Entry e = q.top();
      q.pop();
      if (!mesh.alive(e.cell) || mesh.cell(e.cell).vertex != e.v) continue;  // gone
      std::array<int, 4> vs = e.v;
      std::sort(vs.begin(), vs.end());
      for (int v : vs) {
        ++tries;
        const auto created = try_vertex(v);
        if (!created.empty()) {
          for (int c : created) push(c);
          break;
        }
      }
      if (o.progress && ++pops % 5000 == 0) o.progress(tries, cap);
    }
  };
  if (o.order == Order::worst_cell) {
    // BEYOND THE PAPERS (CGAL's exuder's strategy): every cell queued; a vertex is kept when
    // its upward pump raises its star minimum (vertices may be pumped many times).
    worst_cell_loop(pump_one, HUGE_VAL, 20 * mesh.data().points.size() + 100);
    r.passes_run = 1;
    r.changed_per_pass.push_back(r.changed);
  } else {
    for (int pass = 1; pass <= o.passes; ++pass) {
      // Later passes: worst first by the current mesh (random/input orders keep their order).
      const std::vector<int> order = schedule(mesh, o.order, o.seed, o.criterion);
      size_t changed_before = r.changed;
      size_t done = 0;
      for (int p : order) {
        pump_one(p);
        ++done;
        if (o.progress && (done % 1000 == 0 || done == order.size() * o.passes)) o.progress(done, order.size() * o.passes);
      }
      r.passes_run = pass;
      r.changed_per_pass.push_back(r.changed - changed_before);
      if (r.changed == changed_before) break;
    }
  }
  if (o.polish) {
    // BEYOND THE PAPERS: monotone coordinate ascent on the global minimum.  A re-pump of p
    // sweeps its whole weight range from 0 (lower weights too: reset_weight_to_zero) and is
    // kept only if the minimum over the cells it changes (the new star, and the cells of the
    // triangulation without p that a lower weight leaves in the mesh) is strictly above the
    // current star's minimum (decided exactly unless --check none); otherwise p's star and
    // weight are put back.  No other cell changes, so the global minimum never decreases.
    const auto polish_one = [&](int p) -> std::vector<int> {
      ++r.polish_attempts;
      std::optional<Certified> h;
      double hd = 0;
      if (o.check != Check::none) h = star_height<Certified>(mesh, p, o.criterion);
      if (o.check != Check::exact) hd = star_height<double>(mesh, p, o.criterion);
      std::optional<WeightReset> reset;
      if (mesh.weight(p) != 0) {
        reset = reset_weight_to_zero(mesh, p);
        if (!reset) ++r.polish_reset_failures;  // then the sweep goes up from the current weight
      }
      // Below the old weight, cells of the triangulation without p stay in the mesh: their
      // scores count in the heights (watched) until the sweep absorbs them.
      const Decision d = decide(p, reset ? &reset->released : nullptr);
      const bool changes = d.steps > 0 || d.weight != d.current;
      // The double path accepts only a rise beyond rounding: the same tetrahedron scored from
      // another vertex order differs in the last bits, and "improvements" of that size would
      // cycle.  The exact decision (cross, exact) is strict, and strict rises cannot cycle
      // (each raises the multiset of cell scores in leximin order).
      const bool accept_double = changes && d.height_double > hd + 1e-12 * std::fabs(hd);
      const bool accept = o.check == Check::none ? accept_double : changes && *d.height > *h;
      if (o.check == Check::cross) {
        ++r.counters.accept;
        if (accept != accept_double) {
          ++r.counters.accept_mismatches;
          std::ostringstream os;
          os << "polish: double " << (accept_double ? "accepts" : "rejects") << " the re-pump, exact "
             << (accept ? "accepts" : "rejects") << " (star minimum " << *h << ", new " << *d.height << ")";
          log(p, "accept", os.str());
        }
      }
      if (!accept) {
        if (reset) undo_reset(mesh, p, *reset);
        return {};
      }
      ++r.polish_improved;
      return apply(p, d);
    };
    // Rounds over the cells below a bound (the polish_cells worst ones), until a round
    // leaves the global minimum where it was.
    const auto live_scores = [&] {
      std::vector<double> scores;
      for (size_t c = 0; c < mesh.cell_slots(); ++c)
        if (mesh.alive(static_cast<int>(c))) scores.push_back(cell_score(mesh, static_cast<int>(c), o.criterion));
      return scores;
    };
    for (;;) {
      std::vector<double> scores = live_scores();
      const size_t k = std::min(scores.size() - 1, o.polish_cells);
      std::nth_element(scores.begin(), scores.begin() + k, scores.end());
      const double bound = scores[k];
      const double worst = *std::min_element(scores.begin(), scores.begin() + k + 1);
      const size_t improved = r.polish_improved;
      worst_cell_loop(polish_one, bound, 20 * mesh.data().points.size() + 100);
      ++r.polish_rounds;
      scores = live_scores();
      const double now = *std::min_element(scores.begin(), scores.end());
      if (r.polish_improved == improved || !(now > worst) || r.polish_rounds >= 10) break;
    }
  }
  r.weights = mesh.data().weights;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace sliverkit::exudation
