// SPDX-License-Identifier: MIT
#include "exudation/exude.hpp"

#include "exudation/certified.hpp"

#include "geometry/enum_names.hpp"
#include "geometry/number.hpp"
#include "geometry/tetra_quality.hpp"
#include "io/atomic_file.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <queue>
#include <random>
#include <sstream>
#include <stdexcept>

namespace sliverkit::exudation {

namespace {

constexpr std::array<geometry::EnumName<Order>, 4> kOrderNames{{
    {Order::input, "input"}, {Order::random, "random"}, {Order::worst_first, "worst-first"}, {Order::worst_cell, "worst-cell"}}};
constexpr std::array<geometry::EnumName<Check>, 3> kCheckNames{{
    {Check::exact, "exact"}, {Check::cross, "cross"}, {Check::none, "none"}}};

}  // namespace

Order parse_order(const std::string& s) { return geometry::parse_name(kOrderNames, s, "order"); }
const char* to_string(Order o) { return geometry::name_of(kOrderNames, o); }
Check parse_check(const std::string& s) { return geometry::parse_name(kCheckNames, s, "check"); }
const char* to_string(Check c) { return geometry::name_of(kCheckNames, c); }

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

/// Keeps a disagreement between the double and the exact path in the run's log (the first
/// 100), with the configuration (p's exact position) and both answers.
void log_mismatch(ExudeResult& r, const Mesh& mesh, int p, const char* kind, const std::string& detail) {
  if (r.log.size() < 100) r.log.push_back({p, kind, describe(mesh, p) + ": " + detail});
}

/// The pumping decision for vertex p from its current weight; nothing is applied yet.
struct Decision {
  double current = 0, weight = 0;
  int steps = 0;                    ///< cells absorbed before the chosen interval
  std::vector<int> absorbed;        ///< those cells, in the sweep's order
  std::optional<Certified> height;  ///< the chosen interval's height (exact, certified modes)
  double height_double = 0;         ///< the double sweep's (none, cross)
};

/// The end of p's weight range W(p) = [0, omega0^2 N(p)^2] (theory paper, Section 7; the
/// Weight Property), lowered on bounded domains to the cap of the protecting spheres
/// (experimental paper, Section 3), never below 0.  Exact.
Exact weight_limit(int p, const Exact& omega0_squared, const std::vector<Exact>& nn2, const ExudeOptions& o) {
  Exact limit = omega0_squared * nn2[p];
  if (o.weight_cap && (*o.weight_cap)[p] < limit) limit = sgn((*o.weight_cap)[p]) > 0 ? (*o.weight_cap)[p] : Exact(0);
  return limit;
}

/// --check none: the double sweep alone decides (uncertified; the exact validation at the
/// end of the run still runs).  The chosen weight must still be a double strictly inside the
/// chosen interval and at most the limit, exactly; else p keeps its weight.
Decision fast_decision(const Mesh& mesh, int p, const Exact& limit, const ExudeOptions& o,
                       const std::vector<int>* watched, ExudeResult& r) {
  Decision out;
  out.current = out.weight = mesh.weight(p);
  const auto fast = pump_vertex<double>(mesh, p, geometry::nearest_double(limit), o.criterion, false, watched);
  r.flat_cone_cells_double += fast.flat_cone_cells;
  const auto& chosen = fast.skyline[fast.best];
  out.steps = chosen.steps;
  if (fast.best > 0) {
    const auto w = weight_inside(Exact(chosen.lo), Exact(chosen.hi));
    if (w && Exact(*w) <= limit) out.weight = *w;
    else out.steps = 0, ++r.no_double_inside;
  }
  out.absorbed = absorbed_cells(fast, out.steps);
  out.height_double = chosen.height;
  return out;
}

/// --check cross: every decision of the double sweep (`fast`) compared with the certified
/// sweep's (`exact`, which decides), counted in r.counters and logged when they disagree.
/// The decisions are those of the prestar sweep (theory paper, Section 7, "Searching the
/// skyline"): which frontier cell is absorbed at each pop; that the popped keys never
/// decrease (C only grows with the weight); which skyline interval is highest; and that the
/// weight the double path would choose lies strictly inside the exact chosen interval and
/// at most the limit, both checked in exact arithmetic.
void cross_check_pump(const Mesh& mesh, int p, const PumpTrajectory<double>& fast,
                      const PumpTrajectory<Certified>& exact, double current, const Exact& limit, ExudeResult& r) {
  DecisionCounters& count = r.counters;
  const size_t outcome_mismatches_before = count.argmax_mismatches + count.inside_mismatches + count.limit_mismatches;
  // Which cell is absorbed, in order (over the pops both made below the limit).
  const size_t pops = std::max(fast.steps.size(), exact.steps.size());
  for (size_t i = 0; i < pops; ++i) {
    ++count.pops;
    const bool fast_pops = i < fast.steps.size(), exact_pops = i < exact.steps.size();
    if (fast_pops && exact_pops && fast.steps[i].cell == exact.steps[i].cell) continue;
    ++count.pop_mismatches;
    std::ostringstream os;
    os << "pop " << i << ": double absorbs " << (fast_pops ? std::to_string(fast.steps[i].cell) : "none")
       << ", exact absorbs " << (exact_pops ? std::to_string(exact.steps[i].cell) : "none");
    if (exact_pops) os << " at critical weight " << exact.steps[i].key;
    log_mismatch(r, mesh, p, "pop", os.str());
  }
  // Non-decreasing popped keys, on the double path (the exact one is counted by the caller).
  count.invariant_checks += fast.steps.size();
  count.invariant_violations += fast.invariant_violations;
  if (fast.invariant_violations) log_mismatch(r, mesh, p, "invariant", "double popped a smaller key after a larger one");
  // The skyline's highest interval (ties: the smallest weight), by the pops before it.
  const auto& fast_chosen = fast.skyline[fast.best];
  const auto& exact_chosen = exact.skyline[exact.best];
  ++count.argmax;
  if (fast_chosen.steps != exact_chosen.steps) {
    ++count.argmax_mismatches;
    std::ostringstream os;
    os << "double chooses the interval after " << fast_chosen.steps << " pops, exact after " << exact_chosen.steps
       << " (exact height " << exact_chosen.height << ")";
    log_mismatch(r, mesh, p, "argmax", os.str());
  }
  // The double path's weight, checked exactly against the exact interval and limit.
  const std::optional<double> fast_weight =
      fast.best > 0 ? weight_inside(Exact(fast_chosen.lo), Exact(fast_chosen.hi)) : std::optional<double>(current);
  ++count.inside;
  const Exact& exact_lo = exact_chosen.lo.exact();
  const Exact& exact_hi = exact_chosen.hi.exact();
  // The first interval means "keep the current weight" (its width may be 0 when the
  // limit is the current weight, e.g. a vertex on a protecting sphere).
  const bool inside = fast_weight && (exact_chosen.steps == 0 ? *fast_weight == current
                                                              : Exact(*fast_weight) > exact_lo && Exact(*fast_weight) < exact_hi);
  if (!inside) {
    ++count.inside_mismatches;
    std::ostringstream os;
    os << "double weight " << (fast_weight ? std::to_string(*fast_weight) : std::string("none"))
       << " not inside the exact interval [" << exact_lo << ", " << exact_hi << ")";
    log_mismatch(r, mesh, p, "inside", os.str());
  }
  ++count.limit;
  if (fast_weight && Exact(*fast_weight) > limit) {
    ++count.limit_mismatches;
    log_mismatch(r, mesh, p, "limit", "double weight above the limit min(omega0^2 N(p)^2, cap) = " + limit.get_str());
  }
  // The pump's outcome (the cells absorbed, the weight within its interval and the limit):
  // had double been trusted here, this pump would have ended otherwise.  A pop-order
  // mismatch alone need not change the outcome (e.g. equal keys popped in another order).
  ++count.outcomes;
  if (count.argmax_mismatches + count.inside_mismatches + count.limit_mismatches > outcome_mismatches_before)
    ++count.outcome_changes;
}

/// --check exact and cross: the certified sweep decides (interval filter, exact rationals on
/// demand: every comparison exact); in cross mode the double sweep runs too and
/// cross_check_pump compares it (optionally corrupted, to show that the counters fire).
Decision certified_decision(const Mesh& mesh, int p, const Exact& limit, const ExudeOptions& o,
                            const std::vector<int>* watched, ExudeResult& r) {
  Decision out;
  out.current = out.weight = mesh.weight(p);
  const auto exact = pump_vertex<Certified>(mesh, p, Certified(limit), o.criterion, false, watched);
  r.counters.exact_invariant_violations += exact.invariant_violations;
  const auto& chosen = exact.skyline[exact.best];
  out.steps = chosen.steps;
  if (exact.best > 0) {
    const auto w = weight_inside(chosen.lo.exact(), chosen.hi.exact());
    if (w) out.weight = *w;
    else out.steps = 0, ++r.no_double_inside;
  }
  if (o.check == Check::cross) {
    auto fast = pump_vertex<double>(mesh, p, geometry::nearest_double(limit), o.criterion, false, watched);
    if (o.corrupt_fast_path_for_testing && !fast.steps.empty()) {
      std::reverse(fast.steps.begin(), fast.steps.end());  // a wrong pop order
      fast.best = static_cast<int>(fast.skyline.size()) - 1;
    }
    r.flat_cone_cells_double += fast.flat_cone_cells;
    out.height_double = fast.skyline[fast.best].height;
    cross_check_pump(mesh, p, fast, exact, out.current, limit, r);
  }
  if (Exact(out.weight) > limit) throw std::logic_error("exude: exact weight above the limit");
  out.absorbed = absorbed_cells(exact, out.steps);
  out.height = chosen.height;
  return out;
}

}  // namespace

ExudeResult exude(Mesh& mesh, const std::vector<Exact>& nn2, const ExudeOptions& o) {
  if (!(o.omega0 > 0 && o.omega0 < 0.5)) throw std::invalid_argument("omega0 must lie in (0, 1/2)");
  for (size_t v = 0; v < mesh.data().points.size(); ++v)
    if (mesh.weight(static_cast<int>(v)) != 0) throw std::invalid_argument("exude: all weights must start at 0");
  ExudeResult r;
  const auto t0 = std::chrono::steady_clock::now();
  // Certified's counter runs per thread over every run in it: this run's count is its rise.
  const size_t exact_evaluations_before = Certified::exact_evaluations();
  const Exact w0 = Exact(o.omega0) * Exact(o.omega0);
  const auto log = [&](int p, const char* kind, const std::string& detail) { log_mismatch(r, mesh, p, kind, detail); };
  // The pumping decision for vertex p from its current weight (every floating-point decision
  // cross-checked in --check cross); nothing is applied yet.
  // With --check none, double alone decides which cells a pump absorbs; a wrong decision can
  // leave a region that is not p's star, and the mesh's own consistency checks then stop the
  // run: said so, as a result of trusting double, not as an internal error.
  const auto trusting_double = [&](int p, const auto& step) {
    if (o.check != Check::none) return step();
    try {
      return step();
    } catch (const std::logic_error& e) {
      throw io::InputError("--check none: the double-precision pumping decisions left the triangulation "
                               "inconsistent at vertex " + std::to_string(p) + " (" + e.what() +
                               "); --check cross or exact decide exactly");
    }
  };
  const auto decide = [&](int p, const std::vector<int>* watched) -> Decision {
    const Exact limit = weight_limit(p, w0, nn2, o);
    return o.check == Check::none
               ? trusting_double(p, [&] { return fast_decision(mesh, p, limit, o, watched, r); })
               : certified_decision(mesh, p, limit, o, watched, r);
  };
  // Applies a decision; returns the new star's cells if the weight changed, nothing otherwise.
  const auto apply = [&](int p, const Decision& d) -> std::vector<int> {
    std::vector<int> new_cells;
    if (d.steps > 0 || d.weight != d.current)
      new_cells = trusting_double(p, [&] { return apply_pump(mesh, p, d.absorbed, d.weight); });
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
  r.exact_evaluations = Certified::exact_evaluations() - exact_evaluations_before;
  r.weights = mesh.data().weights;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace sliverkit::exudation
