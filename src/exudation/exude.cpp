// SPDX-License-Identifier: MIT
#include "exudation/exude.hpp"

#include "exudation/certified.hpp"

#include "io/parse_number.hpp"
#include "quality/tetra_quality.hpp"

#include <algorithm>
#include <chrono>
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
      auto q = quality::tetra_quality(t);
      double score = -1;
      if (q) {
        score = criterion == Criterion::sigma ? q->sigma.to_double()
                : criterion == Criterion::zeta ? q->min_dihedral_degrees(quality::DihedralConvention::true_angle)
                                               : q->min_dihedral_degrees(quality::DihedralConvention::folded);
      }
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
  // One pump of vertex p from its current weight; returns the new star's cells if the
  // weight changed, nothing otherwise.
  const auto pump_one = [&](int p) -> std::vector<int> {
    Exact t_max_exact = w0 * nn2[p];
    if (o.weight_cap && (*o.weight_cap)[p] < t_max_exact)
      t_max_exact = sgn((*o.weight_cap)[p]) > 0 ? (*o.weight_cap)[p] : Exact(0);
    const double t_max_double = io::nearest_double(t_max_exact);
    int steps = 0;
    const double current = mesh.weight(p);
    double weight = current;
    std::vector<int> new_cells;
    if (o.check == Check::none) {
      const auto d = pump_vertex<double>(mesh, p, t_max_double, o.criterion);
      r.flat_cone_cells_double += d.flat_cone_cells;
      const auto& iv = d.skyline[d.best];
      steps = iv.steps;
      if (d.best > 0) {
        const auto w = weight_inside(Exact(iv.lo), Exact(iv.hi));
        if (w && Exact(*w) <= t_max_exact) weight = *w;
        else steps = 0, ++r.no_double_inside;
      }
      if (steps > 0 || weight != current) new_cells = apply_pump(mesh, p, absorbed_cells(d, steps), weight);
    } else {
      // The exact sweep: certified numbers (interval filter, exact rationals on demand).
      const auto e = pump_vertex<Certified>(mesh, p, Certified(t_max_exact), o.criterion);
      r.counters.exact_invariant_violations += e.invariant_violations;
      const auto& iv = e.skyline[e.best];
      steps = iv.steps;
      if (e.best > 0) {
        const auto w = weight_inside(iv.lo.exact(), iv.hi.exact());
        if (w) weight = *w;
        else steps = 0, ++r.no_double_inside;
      }
      if (o.check == Check::cross) {
        auto d = pump_vertex<double>(mesh, p, t_max_double, o.criterion);
        if (o.corrupt_fast_path_for_testing && !d.steps.empty()) {
          std::reverse(d.steps.begin(), d.steps.end());  // a wrong pop order
          d.best = static_cast<int>(d.skyline.size()) - 1;
        }
        r.flat_cone_cells_double += d.flat_cone_cells;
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
      if (steps > 0 || weight != current) new_cells = apply_pump(mesh, p, absorbed_cells(e, steps), weight);
    }
    r.exact_evaluations = Certified::exact_evaluations();
    ++r.pumped;
    if (weight == current) return {};
    ++r.changed;
    return new_cells;
  };
  if (o.passes < 1) throw std::invalid_argument("passes must be at least 1");
  if (o.order == Order::worst_cell) {
    // BEYOND THE PAPERS (CGAL's exuder's strategy): the worst cell first, dynamically; try
    // its vertices in turn, keep the first pump that raises the vertex's star minimum, queue
    // the new cells; a cell none of whose vertices improves is dropped.
    struct Entry {
      double score;
      int cell;
      std::array<int, 4> v;
      bool operator>(const Entry& e) const { return score != e.score ? score > e.score : cell > e.cell; }
    };
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> q;
    const auto push = [&](int c) { q.push({cell_score(mesh, c, o.criterion), c, mesh.cell(c).vertex}); };
    for (size_t c = 0; c < mesh.cell_slots(); ++c)
      if (mesh.alive(static_cast<int>(c))) push(static_cast<int>(c));
    const size_t cap = 20 * mesh.data().points.size() + 100;
    size_t pops = 0;
    while (!q.empty() && r.pumped < cap) {
      const Entry e = q.top();
      q.pop();
      if (!mesh.alive(e.cell) || mesh.cell(e.cell).vertex != e.v) continue;  // gone
      std::array<int, 4> vs = e.v;
      std::sort(vs.begin(), vs.end());
      for (int v : vs) {
        const auto created = pump_one(v);
        if (!created.empty()) {
          for (int c : created) push(c);
          break;
        }
      }
      if (o.progress && ++pops % 5000 == 0) o.progress(r.pumped, cap);
    }
    r.passes_run = 1;
    r.changed_per_pass.push_back(r.changed);
    r.weights = mesh.data().weights;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }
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
  r.weights = mesh.data().weights;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace sliverkit::exudation
