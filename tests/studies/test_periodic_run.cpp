// SPDX-License-Identifier: MIT
// studies::run_periodic (the periodic pipeline in memory) and exude_report: the result is
// validated exactly, the report says what the typed result holds, the statistics taken on
// CGAL's rebuild equal those of the maintained mesh (same cells, exact extremes), and the
// validation passes only when each of its parts holds.
#include "studies/periodic_run.hpp"

#include "pointsets/generators.hpp"
#include "support/seed.hpp"
#include "triangulation/periodic_triangulation.hpp"
#include "triangulation/refine.hpp"

#include <catch2/catch.hpp>

using namespace sliverkit;

namespace {

std::vector<geometry::Vec3<double>> refined_points(std::uint64_t seed) {
  pointsets::GeneratorOptions g;
  g.n = 150;
  g.seed = seed;
  triangulation::RefinementOptions ro;
  ro.rho0 = 1.5;
  return triangulation::refine_to_ratio(pointsets::generate_points(g), ro).points;
}

}  // namespace

TEST_CASE("run_periodic: exact validation passes and the report mirrors the result", "[studies][periodic]") {
  const auto seed = testing::test_seed("run_periodic");
  const auto pts = refined_points(seed);
  studies::PeriodicRunOptions o;
  o.exude.criterion = exudation::Criterion::zeta;
  o.exude.order = exudation::Order::worst_first;
  o.exude.seed = seed;
  o.keep_cells_before = true;
  const auto run = studies::run_periodic(pts, o);
  CHECK(run.vertices == pts.size());
  REQUIRE(run.validation.passed());
  CHECK(run.exude.weights.size() == pts.size());
  CHECK(run.before.cells.size() == static_cast<size_t>(run.before.tetrahedra));  // kept
  CHECK(run.after.cells.empty());                                                 // not asked
  // Exudation never lowers the minimum of its own criterion (the papers' single pass keeps
  // every star's minimum at least as high).
  CHECK(run.after.zeta_true.min.value >= run.before.zeta_true.min.value);

  const auto r = studies::exude_report(run, {{"input", "test"}});
  CHECK(r["input"] == "test");
  CHECK(r["vertices"] == pts.size());
  CHECK(r["criterion"] == "zeta");
  CHECK(r["order"] == "worst-first");
  CHECK(r["check"] == "cross");
  CHECK(r["validation"]["regular_exact"] == true);
  CHECK(r["validation"]["equals_cgal_rebuild"] == true);
  CHECK(r["validation"]["weight_property_exact"] == true);
  CHECK(r["decisions"] == run.exude.counters.total());
  CHECK(r["mismatches"] == run.exude.counters.mismatches());
  CHECK(r["weights_changed"] == run.exude.changed);
  CHECK(r["after"]["tetrahedra"] == run.after.tetrahedra);
  CHECK(r["min_dihedral_after_deg"] == run.after.zeta_true.min.value);
  CHECK(r["beyond_the_papers"] == false);
  CHECK_FALSE(r.contains("polish"));
}

TEST_CASE("run_periodic: statistics on CGAL's rebuild equal those of the maintained mesh", "[studies][periodic]") {
  const auto seed = testing::test_seed("run_periodic rebuild");
  const auto pts = refined_points(seed + 1);
  studies::PeriodicRunOptions o;
  o.exude.seed = seed;
  o.keep_cells_after = true;
  const auto maintained = studies::run_periodic(pts, o);
  o.statistics_on_rebuild = true;
  const auto rebuilt = studies::run_periodic(pts, o);
  REQUIRE(maintained.validation.passed());
  REQUIRE(rebuilt.validation.passed());
  CHECK(rebuilt.exude.weights == maintained.exude.weights);  // the same run, bit for bit
  CHECK(rebuilt.after.tetrahedra == maintained.after.tetrahedra);
  CHECK(rebuilt.after.sigma.min.value == maintained.after.sigma.min.value);
  CHECK(rebuilt.after.zeta_true.min.value == maintained.after.zeta_true.min.value);
  CHECK(rebuilt.after.zeta_folded.min.value == maintained.after.zeta_folded.min.value);
  CHECK(rebuilt.after.slivers_sigma == maintained.after.slivers_sigma);
  CHECK(rebuilt.after.zeta_true_bins.count == maintained.after.zeta_true_bins.count);
  CHECK(rebuilt.after.cells.size() == maintained.after.cells.size());
  // The option takes effect: the per-cell list follows CGAL's cell order, the default the
  // maintained mesh's (the two orders differ on this input, so the check discriminates).
  const auto sigmas = [](const quality::Statistics& st) {
    std::vector<double> v;
    for (const auto& c : st.cells) v.push_back(c.sigma);
    return v;
  };
  quality::StatisticsOptions keep;
  keep.keep_cells = true;
  const auto cgal = quality::compute_statistics(triangulation::periodic_regular(pts, rebuilt.exude.weights), keep);
  const auto own = quality::compute_statistics(maintained.result, keep);
  REQUIRE(sigmas(cgal) != sigmas(own));
  CHECK(sigmas(rebuilt.after) == sigmas(cgal));
  CHECK(sigmas(maintained.after) == sigmas(own));
}

TEST_CASE("PeriodicValidation: passed only when every part holds", "[studies][periodic]") {
  studies::PeriodicValidation v;
  v.regular.ok = true;
  v.weight_property.ok = true;
  v.equals_cgal_rebuild = true;
  CHECK(v.ok());
  CHECK(v.passed());
  v.hidden_points = 1;  // CGAL's rebuild hides a point: not the same triangulation
  CHECK(v.ok());
  CHECK_FALSE(v.passed());
  v.hidden_points = 0;
  v.equals_cgal_rebuild = false;
  CHECK_FALSE(v.passed());
  v.equals_cgal_rebuild = true;
  v.weight_property.ok = false;  // a weight beyond omega0^2 N(p)^2
  CHECK_FALSE(v.ok());
  CHECK_FALSE(v.passed());
  v.weight_property.ok = true;
  v.regular.ok = false;
  CHECK_FALSE(v.ok());
}
