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
#include "exudation/criterion.hpp"
#include "exudation/mesh.hpp"

#include <array>
#include <vector>

namespace sliverkit::exudation {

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

/// The first `steps` absorbed cells of a trajectory.
template <class FT>
std::vector<int> absorbed_cells(const PumpTrajectory<FT>& tr, int steps) {
  std::vector<int> out;
  for (int i = 0; i < steps && i < static_cast<int>(tr.steps.size()); ++i) out.push_back(tr.steps[i].cell);
  return out;
}

/// The star's height at p's current weight (the skyline's height before the first pop): the
/// minimum score over the cells incident to p (FT = double or Certified).
template <class FT>
FT star_height(const Mesh& mesh, int p, Criterion criterion);

}  // namespace sliverkit::exudation
