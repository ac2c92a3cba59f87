// SPDX-License-Identifier: MIT
// Quality statistics of a periodic triangulation, as both papers report them (experimental
// paper, Section 4 and Tables 1-5; theory paper, Section 2): n, #tets, r/l min/avg/max,
// the minimum dihedral angle zeta min/avg/max in both conventions (tetra_quality.hpp),
// min sigma, the distribution bins, sliver counts and the nine-class shape taxonomy.
//
// Exactness (DESIGN.md, "The exactness contract"):
//  - every cell is evaluated in double (averages, bins, taxonomy, per-cell fields);
//  - every *extreme* (min/max r/l, min/max zeta in both conventions, min/max sigma) is the
//    exact extreme over all cells: each cell gets a forward error bound delta_c on its double
//    values (a multiple of the unit roundoff times the condition number
//    L_max^3 / |6V| (1 + 4/L_min), with a safety factor 2^10), every cell whose double
//    interval [v(1 - delta_c), v(1 + delta_c)] can reach the double extreme is recomputed
//    exactly (tetra_quality<Exact>, mpq_class on the stored doubles and offsets), and the
//    exact winner is reported (first cell index on exact ties);
//  - every bin boundary and threshold is decided exactly for cells within their error bound
//    of it: r/l against 1, 2, 3, 10 as r^2/l^2 against 1, 4, 9, 100; zeta against 5, 10, 20,
//    40 degrees as the exact sin^2 against outward-rounded MPFR enclosures of sin^2(t)
//    (irrational for these t, so refining the precision always decides); sigma against the
//    sliver threshold as the signed square;
//  - cells with a double error bound above 1e-3 (ill-conditioned) or flat in double are
//    evaluated exactly throughout; exactly flat cells are counted as degenerate and left
//    out of every measure.
// Bins, as in the experimental paper's tables, with the ends chosen so that the first r/l
// bin counts exactly the cells with Ratio Property [1] and the first zeta bin exactly the
// slivers (zeta < 5 degrees, Section 4):
//   r/l:  (0,1]  (1,2]  (2,3]  (3,10]  (10,inf)
//   zeta: [0,5)  [5,10) [10,20) [20,40) [40,71]   (zeta <= arccos(1/3) = 70.53 degrees)
#pragma once
#include "quality/shape_taxonomy.hpp"
#include "geometry/tetra_quality.hpp"
#include "triangulation/periodic_mesh.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace sliverkit::quality {

/// Experimental paper, Section 4: a sliver has zeta < 5 degrees.
inline constexpr int kSliverDegrees = 5;

// The per-tetrahedron names of geometry/ are declared in quality by shape_taxonomy.hpp.

using geometry::Exact;

struct StatisticsOptions {
  /// A cell is a "sigma sliver" if sigma < sliver_sigma (exact rational threshold).
  Exact sliver_sigma = Exact(1, 100);
  /// Fuzzy threshold eps of the shape taxonomy (shape_taxonomy.hpp), in (0, 1/3).
  double fuzzy_epsilon = 0.1;
  /// Keep the per-cell double measures (for the mesh writers and the scatter plot).
  bool keep_cells = false;
  /// The percentile of sigma reported besides its minimum (issue 15: an endpoint that does
  /// not tie across runs the way the minimum, one cell's value, does), in percent, in [1, 100].
  int sigma_percentile = 1;
};

/// An extreme over the cells, decided exactly.
struct Extreme {
  double value = 0;        ///< the exact extreme rounded to double (r/l, degrees or sigma)
  std::string exact;       ///< the exact certificate as a fraction (see `quantity`)
  std::string quantity;    ///< what `exact` is: "(r/l)^2", "sign(sigma)*sigma^2", "sin^2(zeta)"
  int cell = -1;           ///< first cell (index into PeriodicMesh::cells) attaining it
  long ties = 0;           ///< number of cells attaining it exactly
  long candidates = 0;     ///< cells recomputed exactly to decide it
};

/// The nearest-rank P-th percentile of a measure over the N non-degenerate cells: the k-th
/// smallest value, k = ceil(P N / 100) (at least 1), i.e. the smallest value v such that at
/// least P% of the cells have a value <= v.  Decided exactly like the extremes (the cells
/// whose certified double interval can reach rank k are ordered exactly); `extreme.cell` is
/// the first cell holding the k-th value, `extreme.ties` the cells with that exact value.
struct Percentile {
  int percent = 0;
  long rank = 0;  ///< k (0 when there is no non-degenerate cell)
  Extreme value;
};

struct MeasureSummary {
  Extreme min, max;
  double avg = 0;  ///< mean of the double values over the non-degenerate cells
};

/// Bin counts; `exact_decisions` cells were placed by an exact comparison.
struct Bins {
  std::array<long, 5> count{};
  long exact_decisions = 0;
};

/// Double measures of one cell (NaN for exactly flat cells).
struct CellMeasures {
  double sigma, radius_edge, zeta_true_deg, zeta_folded_deg;
  ShapeClass shape;
  bool degenerate;
};

struct Statistics {
  long vertices = 0;          ///< points of S0 (vertices of the periodic triangulation)
  long tetrahedra = 0;        ///< cells of one period
  long degenerate = 0;        ///< exactly flat cells (excluded from every measure)
  long negative = 0;          ///< cells with negative orientation (sigma < 0)
  long exact_cells = 0;       ///< distinct cells evaluated exactly (all reasons)
  MeasureSummary radius_edge;                 ///< X/L
  MeasureSummary zeta_true, zeta_folded;      ///< minimum dihedral angle, degrees
  MeasureSummary sigma;                       ///< V/L^3 (signed)
  Percentile sigma_percentile;                ///< options.sigma_percentile-th percentile of sigma
  Bins radius_edge_bins, zeta_true_bins, zeta_folded_bins;
  long slivers_zeta_true = 0;    ///< zeta < 5 degrees, true angle (= zeta_true_bins.count[0])
  long slivers_zeta_folded = 0;  ///< folded convention
  long slivers_sigma = 0;        ///< sigma < sliver_sigma (exact)
  long sigma_threshold_exact_decisions = 0;
  std::array<long, kShapeClassCount> shape{};  ///< taxonomy counts, indexed by ShapeClass
  StatisticsOptions options;
  std::vector<CellMeasures> cells;  ///< filled when options.keep_cells
};

/// Bin labels, in order.
extern const std::array<const char*, 5> kRadiusEdgeBinLabels;
extern const std::array<const char*, 5> kZetaBinLabels;

Statistics compute_statistics(const triangulation::PeriodicMesh& mesh, const StatisticsOptions& options = {});

/// Exact comparison of an exact angle with t degrees (0 < t < 90, t an integer): the sign of
/// angle - t in the convention.  Exposed for tests.
Sign compare_with_degrees(const DihedralAngle<Exact>& angle, int t, DihedralConvention conv);

/// The statistics as JSON: the one schema every command reports statistics in (`stats`,
/// `exude`/`run`/`sigma0` before and after, every stage of `mesh`; keys documented in the
/// README's "Statistics JSON" section).  `convention` picks which zeta the flat keys
/// min/avg/max_dihedral_deg report (named by "dihedral_convention"); both conventions are
/// always there as dihedral_true and dihedral_folded, with their exact certificates.
nlohmann::json to_json(const Statistics& s, DihedralConvention convention = DihedralConvention::true_angle);

/// Human-readable table in the layout of the experimental paper's tables.
std::string render_statistics(const Statistics& s, DihedralConvention convention);

}  // namespace sliverkit::quality
