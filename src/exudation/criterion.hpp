// SPDX-License-Identifier: MIT
// The quality criterion of the pump, in one home: its name, its score of a tetrahedron in
// every number type the sweep runs on (double proposing, Exact deciding, an interval
// enclosure filtering for Certified), and the score of a live cell of the mesh.  The quality
// of a tetrahedron does not depend on the weights, so a score is computed once per cone
// cell.  The score is a number whose order is the criterion's order (larger = better), exact
// when FT is; it avoids square roots and arc cosines.
#pragma once
#include "exudation/certified.hpp"
#include "exudation/frame.hpp"
#include "geometry/tetra_quality.hpp"

#include <array>
#include <string>

namespace sliverkit::exudation {

/// Quality criteria (all weight-independent).
enum class Criterion {
  sigma,  ///< sigma = V / L^3 (theory paper); score sigma^2
  zeta,   ///< true minimum dihedral angle (experimental paper); score -cos(theta_min)|cos|
  sine,   ///< min over edges of min(theta, 180 - theta) (CGAL's exuder); score sin^2
};
Criterion parse_criterion(const std::string& s);  ///< throws std::invalid_argument
const char* to_string(Criterion c);

/// The score of the tetrahedron v (FT = double or Exact).  A cell whose orientation is not
/// positive (or whose quality does not exist) scores -2, below every real score, and sets
/// *flat.
template <class FT>
FT criterion_score(const std::array<geometry::Vec3<FT>, 4>& v, Criterion criterion, bool* flat);

/// An enclosure of the score (a true interval minimum over edges); flat-or-uncertain cells
/// get the whole line, so that every comparison with them is decided exactly.  Valid inside
/// a CGAL::Protect_FPU_rounding scope (FastInterval).
FastInterval criterion_score_enclosure(const std::array<geometry::Vec3<FastInterval>, 4>& v, Criterion criterion);

/// The score of the tetrahedron with these vertex copies, certified: the enclosure, and the
/// exact score on demand (inside a Protect_FPU_rounding scope).
Certified certified_score(const PeriodicMesh& m, const std::array<Ref, 4>& cell, Criterion criterion);

/// The criterion's score of a live cell of the mesh, in double (for schedules).
double cell_score(const Mesh& mesh, int cell, Criterion criterion);

/// The quality the criterion orders, in double, from a tetrahedron's measures (the
/// worst-first schedule): sigma, or the minimum dihedral angle in degrees (true for zeta,
/// folded for sine).
double criterion_quality(const geometry::TetraQuality<double>& q, Criterion criterion);

/// The criterion's score as the quality it orders, for display: sigma for sigma (score
/// sigma^2); the minimum true dihedral angle in degrees for zeta (score
/// -cos(theta)|cos(theta)|); the minimum folded angle in degrees for sine (score sin^2).
/// Flat cone cells score -2: shown as 0.
double display_quality(const Exact& score, Criterion criterion);

/// The name of the quality the criterion orders ("sigma = V/L^3", ...), and of its score
/// ("sigma^2", ...).
const char* quality_name(Criterion criterion);
const char* score_name(Criterion criterion);

}  // namespace sliverkit::exudation
