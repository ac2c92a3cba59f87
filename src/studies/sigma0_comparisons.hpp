// SPDX-License-Identifier: MIT
// The paired comparisons of the sigma0 sweep (theory paper, Section 8, "Experiments": "how
// sigma0 depends on rho0 and on omega0" and "whether some orderings perform better than
// others"; issue 15, deliverable 6), computed from the CSV's rows alone.  One family of
// tests, every (comparison, stratum, endpoint) one member, Holm-corrected together:
//  - orders: every pair of orders A, B at equal (rho0, n, omega0, generator, criterion),
//    paired by seed (the same point set exuded twice);
//  - rho0: adjacent rho0 levels, at each pair of n whose median vertex counts agree within
//    kVertexMatch (so size does not confound rho0; --pair-n-rho0 makes such pairs), at equal
//    (omega0, generator, order, criterion), paired by seed (different point sets: the seed
//    only blocks);
//  - omega0: adjacent omega0 levels at equal (rho0, n, generator, order, criterion), paired
//    by seed (the same point set).
// Per test: the Wilcoxon signed-rank test (exact p), the Hodges-Lehmann estimate of the
// paired difference d = A - B with a seeded percentile-bootstrap interval over pairs, the
// matched-pairs rank-biserial correlation, and Holm's adjusted p over the whole family
// (quality/sample_statistics.hpp).
#pragma once
#include "studies/sigma0_csv.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace sliverkit::studies::sigma0 {

/// Vertex counts of two (rho0, n) groups are matched when their medians differ by at most
/// this fraction of the smaller.
constexpr double kVertexMatch = 0.05;

/// An endpoint of a run: a CSV column of the exuded triangulation.
struct Endpoint {
  const char* column;
  const char* name;
  bool higher_is_better;
};
/// min sigma (the empirical sigma0), the 1st percentile of sigma, the cells with sigma < 0.01
/// and those with zeta < 5 degrees, after exudation.
extern const std::vector<Endpoint> kEndpoints;

struct PairedTest {
  std::string kind;      ///< "order", "rho0", "omega0"
  std::string a, b;      ///< the levels: d = endpoint(a) - endpoint(b)
  std::string stratum;   ///< what is held equal, as text
  std::string endpoint;  ///< the column
  double vertices_a = 0, vertices_b = 0;  ///< median vertex counts of the two sides
  size_t pairs = 0, a_better = 0, b_better = 0;  ///< better in the endpoint's direction
  double median_difference = 0, hodges_lehmann = 0, hl_lo = 0, hl_hi = 0, rank_biserial = 0;
  double w_plus = 0, w_minus = 0, p = 1, p_holm = 1;
  bool exact = true;
};

struct Family {
  std::vector<PairedTest> tests;    ///< in the report's order; p_holm over all of them
  std::vector<std::string> notes;   ///< comparisons not made, and why
};

/// The family over the finished rows `ok` (status "ok"), bootstrap intervals at `level` with
/// `resamples` resamples seeded with `seed` (every test the same seed: the report is a
/// function of the CSV).  An endpoint whose column is empty in a row (a CSV written before
/// the column existed) is left out of that stratum, with a note.
Family paired_comparisons(const std::vector<Row>& ok, double level, int resamples, std::uint64_t seed);

}  // namespace sliverkit::studies::sigma0
