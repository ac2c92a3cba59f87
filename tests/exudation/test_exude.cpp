// SPDX-License-Identifier: MIT
// exude (the papers' SLIVER EXUDATION, and the modes beyond them): exact regularity, the
// Weight Property and bit-reproducibility of whole runs; the mismatch counter fires on a
// deliberately corrupted fast path; degenerate (lattice) input stays exactly regular;
// repeated passes, the worst-cell order and polish stay exactly valid.
#include "exudation/exude.hpp"
#include "geometry/tetra_quality.hpp"
#include "support/periodic_sets.hpp"
#include "support/seed.hpp"
#include "support/star_oracle.hpp"
#include "triangulation/validate.hpp"

#include <catch2/catch.hpp>

#include <optional>

using namespace sliverkit;
using namespace sliverkit::exudation;
using geometry::Exact;
using sliverkit::testing::periodic_set;
using sliverkit::testing::require_valid_exudation;

TEST_CASE("exudation: exact regularity, Weight Property, reproducibility", "[exudation]") {
  const std::uint64_t seed = sliverkit::testing::test_seed("exude_runs");
  const auto [pts, del, nn2] = periodic_set(seed, 150);
  for (auto crit : {Criterion::sigma, Criterion::zeta, Criterion::sine}) {
    ExudeOptions o;
    o.criterion = crit;
    o.order = Order::random;
    o.seed = seed;
    Mesh a(del), b(del);
    const auto ra = exude(a, nn2, o);
    const auto rb = exude(b, nn2, o);
    REQUIRE(ra.weights == rb.weights);  // bit for bit
    CHECK(ra.counters.exact_invariant_violations == 0);
    CHECK(ra.changed > 0);
    require_valid_exudation(a, pts, del, ra.weights);
  }
}

TEST_CASE("the mismatch counter fires on a corrupted fast path", "[exudation][mismatch]") {
  const auto [pts, del, nn2] = periodic_set(sliverkit::testing::test_seed("exude_corrupt"), 100);
  ExudeOptions o;
  Mesh honest(del), corrupt(del);
  const auto r0 = exude(honest, nn2, o);
  o.corrupt_fast_path_for_testing = true;
  const auto r1 = exude(corrupt, nn2, o);
  CHECK(r1.counters.mismatches() > 0);
  CHECK(r1.counters.pop_mismatches > 0);
  CHECK_FALSE(r1.log.empty());
  // Every pump compared; the corrupted argmax changes outcomes, the honest run's none (this
  // input has no mismatch), and a changed outcome is always a counted argmax/inside/limit one.
  CHECK(r0.counters.outcomes == r0.pumped);
  CHECK(r1.counters.outcomes == r1.pumped);
  CHECK(r0.counters.mismatches() == 0);
  CHECK(r0.counters.outcome_changes == 0);
  CHECK(r1.counters.outcome_changes > 0);
  CHECK(r1.counters.outcome_changes <= r1.counters.argmax_mismatches + r1.counters.inside_mismatches +
                                          r1.counters.limit_mismatches);
  // the exact answer wins: same weights as the honest run
  CHECK(r1.weights == r0.weights);
  CHECK(triangulation::is_regular_exact(corrupt.snapshot()).ok);
}

TEST_CASE("degenerate input: a perfect lattice (cospherical everywhere) stays exactly regular",
          "[exudation][degenerate]") {
  pointsets::GeneratorOptions g;
  g.generator = pointsets::Generator::jittered;
  g.n = 125;
  g.jitter = 0;  // the 5^3 lattice: 8 cospherical points per cube
  const auto pts = pointsets::generate_points(g);
  const auto del = triangulation::periodic_delaunay(pts);
  REQUIRE(triangulation::is_delaunay_exact(del).ok);
  const auto nn2 = triangulation::nearest_neighbour_distance2(del);
  for (auto check : {Check::cross, Check::exact}) {
    ExudeOptions o;
    o.check = check;
    o.criterion = Criterion::zeta;
    Mesh m(del);
    const auto r = exude(m, nn2, o);
    const auto snap = m.snapshot();
    const auto v = triangulation::is_regular_exact(snap);
    INFO(v.first_problem << "; mismatches " << r.counters.mismatches());
    REQUIRE(v.ok);
    REQUIRE(triangulation::check_weight_property(del, r.weights, 0.45).ok);
  }
}

TEST_CASE("repeated passes (beyond the papers) re-pump upward and stay exactly regular", "[exudation][passes]") {
  const auto [pts, del, nn2] = periodic_set(sliverkit::testing::test_seed("exude_passes"), 150);
  ExudeOptions o;
  o.criterion = Criterion::sine;
  o.order = Order::worst_first;
  Mesh once(del);
  const auto r1 = exude(once, nn2, o);
  o.passes = 5;
  Mesh more(del);
  const auto r5 = exude(more, nn2, o);
  CHECK(r5.passes_run >= 2);
  REQUIRE(r5.changed_per_pass.size() == static_cast<size_t>(r5.passes_run));
  CHECK(r5.changed_per_pass[0] == r1.changed);
  for (size_t v = 0; v < pts.size(); ++v) CHECK(r5.weights[v] >= r1.weights[v]);  // upward only
  require_valid_exudation(more, pts, del, r5.weights);
  CHECK(r5.counters.mismatches() == 0);
  CHECK(r5.counters.exact_invariant_violations == 0);
}

TEST_CASE("worst-cell order (beyond the papers, CGAL's strategy) stays exactly regular", "[exudation][passes]") {
  const auto [pts, del, nn2] = periodic_set(sliverkit::testing::test_seed("exude_worst_cell"), 120);
  ExudeOptions o;
  o.criterion = Criterion::sine;
  o.order = Order::worst_cell;
  Mesh m(del);
  const auto r = exude(m, nn2, o);
  CHECK(r.changed > 0);
  require_valid_exudation(m, pts, del, r.weights);
  CHECK(r.counters.exact_invariant_violations == 0);
}

namespace {

/// The exact minimum of the criterion's score over the mesh's cells (sine: sin^2 of the
/// smallest folded dihedral; sigma: sigma^2), from exact coordinates.
Exact exact_min_score(const Mesh& mesh, Criterion crit) {
  const auto snap = mesh.snapshot();
  std::optional<Exact> best;
  for (const auto& c : snap.cells) {
    std::array<geometry::Vec3<Exact>, 4> v;
    for (int i = 0; i < 4; ++i) v[i] = snap.exact_point(c, i);
    const auto q = geometry::tetra_quality(v);
    REQUIRE(q);
    const Exact s = crit == Criterion::sigma ? Exact(q->sigma.square)
                                             : Exact(q->min_dihedral(geometry::DihedralConvention::folded).sin2);
    if (!best || s < *best) best = s;
  }
  return *best;
}

}  // namespace

TEST_CASE("polish (beyond the papers): the global minimum never decreases, the result is exactly valid and reproducible",
          "[exudation][polish]") {
  const std::uint64_t seed = sliverkit::testing::test_seed("exude_polish");
  for (std::uint64_t k = 0; k < 3; ++k) {
    const auto [pts, del, nn2] = periodic_set(seed + k, 150);
    for (auto crit : {Criterion::sine, Criterion::sigma}) {
      INFO("seed " << seed + k << ", criterion " << to_string(crit));
      ExudeOptions o;
      o.criterion = crit;
      o.order = Order::random;
      o.seed = seed + k;
      Mesh plain(del);
      const auto r0 = exude(plain, nn2, o);
      CHECK(r0.polish_attempts == 0);
      o.polish = true;
      o.polish_cells = 30;
      Mesh polished(del), again(del);
      const auto r1 = exude(polished, nn2, o);
      const auto r2 = exude(again, nn2, o);
      REQUIRE(r1.weights == r2.weights);  // bit for bit
      CHECK(r1.polish_attempts > 0);
      CHECK(r1.counters.accept == r1.polish_attempts);  // every accept decision compared (cross)
      CHECK(r1.counters.exact_invariant_violations == 0);
      CHECK(exact_min_score(polished, crit) >= exact_min_score(plain, crit));
      require_valid_exudation(polished, pts, del, r1.weights);
      // Certified decisions are the exact ones: --check exact takes the same decisions.
      o.check = Check::exact;
      Mesh exact(del);
      const auto r3 = exude(exact, nn2, o);
      CHECK(r3.weights == r1.weights);
    }
  }
}

TEST_CASE("polish with --check none stays exactly valid", "[exudation][polish]") {
  const auto [pts, del, nn2] = periodic_set(sliverkit::testing::test_seed("exude_polish_none"), 150);
  ExudeOptions o;
  o.criterion = Criterion::sine;
  o.order = Order::worst_first;
  o.check = Check::none;
  Mesh plain(del);
  exude(plain, nn2, o);
  o.polish = true;
  Mesh m(del);
  const auto r = exude(m, nn2, o);
  CHECK(r.polish_attempts > 0);
  require_valid_exudation(m, pts, del, r.weights);
  CHECK(exact_min_score(m, o.criterion) >= exact_min_score(plain, o.criterion));
}

TEST_CASE("two identical exude runs in one thread report the same exact-evaluation count", "[exudation][counters]") {
  // The lattice forces exact evaluations (its decisions are degenerate, ties the interval
  // filter cannot settle); ExudeResult must count one run's, not the thread's running total.
  pointsets::GeneratorOptions g;
  g.generator = pointsets::Generator::jittered;
  g.n = 125;
  g.jitter = 0;
  const auto del = triangulation::periodic_delaunay(pointsets::generate_points(g));
  const auto nn2 = triangulation::nearest_neighbour_distance2(del);
  ExudeOptions o;
  o.criterion = Criterion::zeta;
  Mesh first(del), second(del);
  const auto r1 = exude(first, nn2, o);
  const auto r2 = exude(second, nn2, o);
  REQUIRE(r1.weights == r2.weights);
  CHECK(r1.exact_evaluations > 0);
  CHECK(r2.exact_evaluations == r1.exact_evaluations);
}
