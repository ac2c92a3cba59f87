// SPDX-License-Identifier: MIT
// Refinement of a periodic point set to Ratio Property [rho0] (Section 3 of the theory paper:
// "adding points at circumcenters of violating tetrahedra"): round after round, the violating
// cells of the periodic Delaunay triangulation are taken worst first and the circumcentre of
// each is inserted, one point at a time, only while the cell's circumsphere is still empty of
// the points inserted in that round (inserting all circumcentres of a round at once explodes:
// DESIGN.md).  It stops when max X/L <= rho0 (decided exactly near the threshold), or at a cap,
// saying so and giving the value reached (rho0 < 1 need not terminate).
#pragma once
#include "geometry/vec3.hpp"
#include "resources/memory_budget.hpp"

#include <string>
#include <vector>

namespace sliverkit::triangulation {

struct RefinementOptions {
  double rho0 = 1.0;
  size_t max_points = 0;  ///< 0: 50 n + 1000
  int max_rounds = 200;
  /// The caller's job's peak bytes per point, for the memory budget checked as the set grows
  /// (resources/memory_budget.hpp): by default a refine-then-exude job's.
  double peak_bytes_per_point = resources::PeakPerVertex::periodic_exudation;
};

struct RoundStats {
  int round;
  size_t cells;      ///< cells at the start of the round
  size_t violating;  ///< cells with X/L > rho0
  double max_ratio;  ///< max X/L at the start of the round
  size_t inserted;   ///< circumcentres inserted
  size_t skipped;    ///< violating cells already destroyed by this round's insertions
};

struct RefinementResult {
  std::vector<geometry::Vec3<double>> points;  ///< initial points first, then the insertions
  bool reached = false;                        ///< max X/L <= rho0 on the final triangulation
  double max_ratio = 0;                        ///< max X/L of the final triangulation (double)
  geometry::Exact max_ratio2 = -1;             ///< (X/L)^2, exact, when certified (reached)
  std::string stop_reason;                     ///< why it stopped early ("" if reached)
  std::vector<RoundStats> rounds;
  size_t exact_threshold_decisions = 0;  ///< cells whose comparison with rho0 was decided exactly
};

RefinementResult refine_to_ratio(const std::vector<geometry::Vec3<double>>& initial,
                                 const RefinementOptions& options);

}  // namespace sliverkit::triangulation
