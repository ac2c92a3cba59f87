// SPDX-License-Identifier: MIT
// pump_vertex: the prestar sweep of Section 7 of the theory paper ("Searching the skyline")
// and of the experimental paper's PUMP.  Let T0 be the triangulation without p.  At weight P^2
// the star of p is the cone from p over the boundary of C(P^2) = {cells c of T0 :
// pi(p, c) < P^2}, pi(p, c) = |p - z_c|^2 - Z_c^2 the cell's critical weight.  Starting from
// p's star at weight 0 (the current triangulation, p at weight 0), the cells of T0 just
// outside C sit in a frontier priority queue keyed by their critical weights; popping the
// smallest absorbs that cell into C (the star changes by flips; ties are degenerate moments
// and are popped together), so the popped keys are non-decreasing (an invariant checked).
// The skyline is the list of intervals [t_i, t_{i+1}) of W(p) = [0, omega0^2 N(p)^2] between
// pops, each with its height: the minimum quality over the star's cells (the quality of a
// tetrahedron does not depend on weights).  The chosen weight is at a highest interval
// (ties: the smallest weight).
//
// The sweep is written once, for a number type FT: double (the fast path, proposing) and
// Exact (the truth).  `--check cross` runs both and compares every decision.
#pragma once
#include "exudation/mesh.hpp"
#include "geometry/number.hpp"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace sliverkit::exudation {

using geometry::Exact;

/// Quality criteria (all weight-independent).  The score of a tetrahedron is a number whose
/// order is the criterion's order (larger = better), exact when FT is.
enum class Criterion {
  sigma,  ///< sigma = V / L^3 (theory paper); score sigma^2
  zeta,   ///< true minimum dihedral angle (experimental paper); score -cos(theta_min)|cos|
  sine,   ///< min over edges of min(theta, 180 - theta) (CGAL's exuder); score sin^2
};
Criterion parse_criterion(const std::string& s);  ///< throws std::invalid_argument
const char* to_string(Criterion c);

/// One absorbed cell of T0: its stored index and critical weight.
template <class FT>
struct PumpStep {
  int cell;
  FT key;
};

/// [lo, hi) with the star's minimum score; the last interval is closed at t_max.
template <class FT>
struct SkylineInterval {
  FT lo, hi;
  FT height;
  int steps;  ///< cells absorbed before this interval
};

/// A cell of p's star during the sweep: the cone from p (slot `apex`, offset 0) over a facet,
/// present for weights in [from, to) (to = t_max if it survives the sweep).
template <class FT>
struct ConeLifetime {
  std::array<Ref, 4> cone;
  int apex;
  FT from, to;
};

template <class FT>
struct PumpTrajectory {
  int vertex = -1;
  FT t_max;                                   ///< omega0^2 N(p)^2
  std::vector<PumpStep<FT>> steps;            ///< absorbed cells, in pop order
  std::vector<SkylineInterval<FT>> skyline;   ///< intervals of W(p)
  int best = 0;                               ///< index of the chosen interval
  size_t invariant_violations = 0;            ///< popped keys that decreased
  size_t flat_cone_cells = 0;                 ///< cone cells whose orientation was not positive
  size_t star_cells = 0;                      ///< cells of p's star at weight 0
  std::vector<ConeLifetime<FT>> lifetimes;    ///< filled when asked (tests, plots)
};

/// Sweeps the weight of vertex p over [w, t_max] in the mesh, w its current weight (0 in the
/// papers' single pass; a repeated pass continues upward from the weight it has), for
/// FT = double, Exact or Certified.
/// `watched` (the polish mode, BEYOND THE PAPERS): cells of the mesh not incident to p whose
/// scores also count in every interval's height until the sweep absorbs them: after
/// reset_weight_to_zero, the cells of the triangulation without p that a weight of p below
/// its old one leaves in the mesh.
template <class FT>
PumpTrajectory<FT> pump_vertex(const Mesh& mesh, int p, const FT& t_max, Criterion criterion,
                               bool record_lifetimes = false, const std::vector<int>* watched = nullptr);

/// A double strictly inside the open interval (lo, hi) of exact end points (the midpoint
/// when it is strictly inside, else the double next above lo), or nullopt if none exists.
/// For the first interval [w, t_1) the current weight itself (no change) is used.
std::optional<double> weight_inside(const Exact& lo, const Exact& hi);

/// Applies a pump: the cells `absorbed` (in the sweep's order, the first steps of a
/// trajectory) join C, p's star becomes the cone over the boundary of C, and p's weight
/// becomes `weight`.  Purely combinatorial: the decisions were taken by the sweep.
/// Returns the indices of the new star's cells.
std::vector<int> apply_pump(Mesh& mesh, int p, const std::vector<int>& absorbed, double weight);

/// The first `steps` absorbed cells of a trajectory.
template <class FT>
std::vector<int> absorbed_cells(const PumpTrajectory<FT>& tr, int steps) {
  std::vector<int> out;
  for (int i = 0; i < steps && i < static_cast<int>(tr.steps.size()); ++i) out.push_back(tr.steps[i].cell);
  return out;
}

/// The star's height at p's current weight: the minimum score over the cells incident to p
/// (FT = double or Certified).
template <class FT>
FT star_height(const Mesh& mesh, int p, Criterion criterion);

/// BEYOND THE PAPERS (the polish mode of exude): p's weight set back to 0, so that a sweep
/// can start from 0 again (the papers' pump only goes up from the current weight).  The
/// triangulation without p inside p's star is the part of the regular triangulation of the
/// star's link vertices that fills the star (triangulation/local_regular.hpp); C(0) are its
/// cells with critical weight < 0 (exact); the star at weight 0 is the cone over C(0)'s
/// boundary.  Returns what undo_reset needs, or nullopt (mesh unchanged) when the star
/// touches a wall or its link is degenerate (a link facet missing from the link's regular
/// triangulation).
struct WeightReset {
  std::vector<int> cells;                ///< the cells now filling p's old star
  std::vector<int> released;             ///< those of them not incident to p (outside C(0))
  std::vector<PeriodicCell> old_star;    ///< p's star before the reset, in p's frame
  double old_weight = 0;
  std::map<std::array<Ref, 3>, std::pair<int, Offset>> outside;  ///< link facet -> (outer cell, shift)
};
std::optional<WeightReset> reset_weight_to_zero(Mesh& mesh, int p);
/// Puts back p's star and weight from before reset_weight_to_zero (nothing else may have
/// changed in between).
void undo_reset(Mesh& mesh, int p, const WeightReset& reset);

/// The criterion's score of a live cell of the mesh, in double (for schedules).
double cell_score(const Mesh& mesh, int cell, Criterion criterion);

}  // namespace sliverkit::exudation
