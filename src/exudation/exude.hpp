// SPDX-License-Identifier: MIT
// Sliver exudation (theory paper, Section 7; experimental paper, SLIVER EXUDATION): every
// vertex pumped once, in a schedule, with every floating-point pumping decision certified
// against the exact one (DESIGN.md, "The exactness contract").
#pragma once
#include "exudation/mesh.hpp"
#include "exudation/pump.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace sliverkit::exudation {

enum class Order {
  input,        ///< vertex index order
  random,       ///< seeded permutation
  worst_first,  ///< by the score of the worst incident cell at the start, worst first
  /// BEYOND THE PAPERS: CGAL's exuder's strategy, the worst cell first, dynamically, its
  /// vertices re-pumped upward until no cell improves (vertices may be pumped many times).
  /// As read in CGAL's Mesh_3/Slivers_exuder.h (pump_vertices, pump_vertex, get_best_weight):
  /// a priority queue of the cells below the sliver bound (exude_mesh_3's default bound:
  /// every cell), worst first; the front cell's vertices are tried in turn, the first whose
  /// best weight (the search upward from its current weight for a strictly larger star
  /// minimum) exceeds its current weight is pumped, the cells it destroys leave the queue
  /// and its new cells below the bound enter; a cell none of whose vertices moves is popped.
  /// Here: every pumping decision is the certified one of the other orders (--check cross /
  /// exact), the queue's order is a schedule (double scores, ties by cell index, like
  /// worst-first's), vertices are tried by increasing index (CGAL: the cell's storage order,
  /// address-dependent), the weight is the one PUMP chooses in the best interval (CGAL: the
  /// interval's midpoint), and the loop stops after 20 n + 100 tries (CGAL: a time limit).
  worst_cell,
};
Order parse_order(const std::string& s);
const char* to_string(Order o);

enum class Check {
  exact,  ///< decide in exact arithmetic only
  cross,  ///< double proposes, exact decides; every decision compared and counted
  none,   ///< double only (uncertified; the final exact validation still runs)
};
Check parse_check(const std::string& s);
const char* to_string(Check c);

struct ExudeOptions {
  double omega0 = 0.45;
  Criterion criterion = Criterion::sigma;
  Order order = Order::random;
  std::uint64_t seed = 1;
  Check check = Check::cross;
  /// Passes over the vertices.  1 = the papers' single pass ("pumping each vertex once is
  /// enough").  More passes are BEYOND THE PAPERS: each re-pumps every vertex upward from its
  /// current weight (as CGAL's exuder does), worst first by the current mesh, and stops early
  /// when a pass changes no weight.
  int passes = 1;
  /// Bounded domains (experimental paper, Section 3): a per-vertex cap on the weight from the
  /// protecting equator spheres (bounded/boundary_limits); the weight limit of p becomes
  /// min(omega0^2 N(p)^2, (*weight_cap)[p]).  Null: no cap (the periodic case).
  const std::vector<Exact>* weight_cap = nullptr;
  /// BEYOND THE PAPERS: after the passes, polish the worst cells by monotone coordinate
  /// ascent on the global minimum (see exude.cpp): the vertices of the `polish_cells` worst
  /// cells, worst first, are re-pumped over their whole weight range (from 0, so lower
  /// weights too) and a re-pump is kept only if it raises that vertex's star minimum
  /// strictly; rounds repeat while the global minimum rises.
  bool polish = false;
  size_t polish_cells = 100;
  std::function<void(size_t done, size_t total)> progress;  ///< called now and then
  /// Test hook: corrupts the double path's critical weights (to show the mismatch counter
  /// fires).  Never set by the command line.
  bool corrupt_fast_path_for_testing = false;
};

/// Counts of compared decisions and of disagreements between the double and exact paths.
struct DecisionCounters {
  size_t pops = 0, pop_mismatches = 0;              ///< which cell is absorbed, in order
  size_t invariant_checks = 0, invariant_violations = 0;  ///< non-decreasing popped keys (double)
  size_t argmax = 0, argmax_mismatches = 0;          ///< the skyline's highest interval
  size_t inside = 0, inside_mismatches = 0;          ///< proposed weight strictly inside the exact interval
  size_t limit = 0, limit_mismatches = 0;            ///< weight <= the limit (omega0^2 N(p)^2, cap), exactly
  size_t accept = 0, accept_mismatches = 0;          ///< polish: new star minimum > current (beyond the papers)
  size_t exact_invariant_violations = 0;             ///< must stay 0: the mathematics
  /// Pumps compared, and those whose outcome double alone would have changed (an argmax,
  /// inside or limit mismatch: other cells absorbed, or a weight outside the exact interval
  /// or above the limit).  Not decisions of their own: not in total() or mismatches().
  size_t outcomes = 0, outcome_changes = 0;
  size_t total() const { return pops + invariant_checks + argmax + inside + limit + accept; }
  size_t mismatches() const {
    return pop_mismatches + invariant_violations + argmax_mismatches + inside_mismatches + limit_mismatches +
           accept_mismatches;
  }
};

struct MismatchRecord {
  int vertex;
  std::string kind;    ///< "pop", "argmax", "inside", "limit", "invariant", "accept"
  std::string detail;  ///< the configuration and both answers, exact values as fractions
};

struct ExudeResult {
  std::vector<double> weights;
  DecisionCounters counters;
  std::vector<MismatchRecord> log;  ///< the first mismatches (at most 100)
  size_t pumped = 0, changed = 0;
  int passes_run = 0;
  std::vector<size_t> changed_per_pass;
  size_t no_double_inside = 0;  ///< best interval too narrow for a double: weight kept at 0
  size_t flat_cone_cells_double = 0;
  size_t exact_evaluations = 0;  ///< certified values the interval filter could not settle
  size_t polish_attempts = 0, polish_improved = 0, polish_rounds = 0;
  size_t polish_reset_failures = 0;  ///< stars whose weight could not be set back to 0 (walls, degenerate link)
  double seconds = 0;
};

/// Pumps every vertex once per pass (one pass: the papers' algorithm).  `nn2[v]` = N(v)^2,
/// exact.  All weights must be 0 at the start.
ExudeResult exude(Mesh& mesh, const std::vector<Exact>& nn2, const ExudeOptions& options);

/// The vertex schedule for an order.
std::vector<int> schedule(const Mesh& mesh, Order order, std::uint64_t seed, Criterion criterion);

}  // namespace sliverkit::exudation
