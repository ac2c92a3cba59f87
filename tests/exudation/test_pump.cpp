// SPDX-License-Identifier: MIT
// The pumping engine against independent oracles: the star at every interval of the sweep
// equals p's star in CGAL's regular triangulation rebuilt from scratch with p at a weight
// inside that interval; each star cell's lifetime equals its existence interval computed by
// src/geometry (against all periodic copies of the points); the chosen interval is never
// lower than weight 0's; the Weight Property holds exactly; runs are bit-reproducible;
// the mismatch counter fires on a deliberately corrupted fast path; degenerate (lattice)
// input stays exactly regular.
#include "exudation/certified.hpp"
#include "exudation/exude.hpp"
#include "exudation/pump.hpp"
#include "geometry/existence_interval.hpp"
#include "pointsets/generators.hpp"
#include "geometry/tetra_quality.hpp"
#include "support/seed.hpp"
#include "triangulation/periodic_triangulation.hpp"
#include "triangulation/refine.hpp"
#include "triangulation/validate.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <optional>
#include <set>

using namespace sliverkit;
using namespace sliverkit::exudation;
using geometry::Exact;

namespace {

std::vector<geometry::Vec3<double>> refined_points(std::uint64_t seed, size_t n = 120, double rho0 = 2.0) {
  pointsets::GeneratorOptions g;
  g.n = n;
  g.seed = seed;
  triangulation::RefinementOptions o;
  o.rho0 = rho0;
  return triangulation::refine_to_ratio(pointsets::generate_points(g), o).points;
}

using CellKey = std::array<int, 16>;

/// A cell as a set of vertex copies, normalised to p's frame: p at offset 0.
CellKey key_in_frame(const std::array<Ref, 4>& refs) {
  std::array<Ref, 4> r = refs;
  std::sort(r.begin(), r.end());
  CellKey k;
  for (int i = 0; i < 4; ++i) {
    k[4 * i] = r[i].v;
    for (int d = 0; d < 3; ++d) k[4 * i + 1 + d] = r[i].o[d];
  }
  return k;
}

/// p's star in a snapshot, each cell translated so that p has offset 0.
std::set<CellKey> star_of(const triangulation::PeriodicMesh& m, int p) {
  std::set<CellKey> out;
  for (const auto& c : m.cells)
    for (int i = 0; i < 4; ++i)
      if (c.vertex[i] == p) {
        std::array<Ref, 4> r;
        for (int j = 0; j < 4; ++j) r[j] = {c.vertex[j], sub(c.offset[j], c.offset[i])};
        out.insert(key_in_frame(r));
      }
  return out;
}

/// The exact end-of-run validation: the maintained mesh is regular, equals CGAL's regular
/// triangulation rebuilt from the final weights, and the Weight Property holds exactly.
void require_valid_exudation(const Mesh& mesh, const std::vector<geometry::Vec3<double>>& pts,
                             const triangulation::PeriodicMesh& del, const std::vector<double>& weights) {
  const auto snap = mesh.snapshot();
  const auto v = triangulation::is_regular_exact(snap);
  INFO(v.first_problem);
  REQUIRE(v.ok);
  REQUIRE(triangulation::same_cells(snap, triangulation::periodic_regular(pts, weights)));
  REQUIRE(triangulation::check_weight_property(del, weights, 0.45).ok);
}

}  // namespace

TEST_CASE("the sweep's star equals CGAL's regular triangulation rebuilt at a weight inside each interval",
          "[exudation][pump]") {
  const auto pts = refined_points(sliverkit::testing::test_seed("pump_vs_cgal"));
  const auto del = triangulation::periodic_delaunay(pts);
  const auto nn2 = triangulation::nearest_neighbour_distance2(del);
  Mesh mesh(del);
  int intervals_checked = 0;
  for (int p : {0, 7, 19, 33, 58, 71, 90, 101}) {
    const Exact t_max = Exact(0.45) * Exact(0.45) * nn2[p];
    const auto tr = pump_vertex<Exact>(mesh, p, t_max, Criterion::sigma, true);
    for (const auto& iv : tr.skyline) {
      if (!(iv.lo < iv.hi)) continue;
      const auto w = weight_inside(iv.lo, iv.hi);
      if (!w) continue;
      std::set<CellKey> sweep_star;
      for (const auto& l : tr.lifetimes)
        if (l.from <= Exact(*w) && Exact(*w) < l.to) sweep_star.insert(key_in_frame(l.cone));
      std::vector<double> weights(pts.size(), 0.0);
      weights[p] = *w;
      const auto reg = triangulation::periodic_regular(pts, weights);
      REQUIRE(star_of(reg, p) == sweep_star);
      ++intervals_checked;
    }
    // the quality at the chosen interval is at least the quality at weight 0
    REQUIRE(tr.skyline[tr.best].height >= tr.skyline[0].height);
    REQUIRE(tr.invariant_violations == 0);
  }
  CHECK(intervals_checked >= 10);
}

TEST_CASE("each star cell lives exactly for its existence interval", "[exudation][pump][existence]") {
  const auto pts = refined_points(sliverkit::testing::test_seed("pump_existence"));
  const auto del = triangulation::periodic_delaunay(pts);
  const auto nn2 = triangulation::nearest_neighbour_distance2(del);
  Mesh mesh(del);
  int compared = 0;
  for (int p : {3, 11, 42}) {
    const Exact t_max = Exact(0.45) * Exact(0.45) * nn2[p];
    const auto tr = pump_vertex<Exact>(mesh, p, t_max, Criterion::sigma, true);
    const auto& x = pts[p];
    for (const auto& l : tr.lifetimes) {
      if (!(l.from < l.to)) continue;  // degenerate moment
      // the other three vertices, and every other point copy near p, as weighted points (all 0)
      std::vector<geometry::WeightedPoint<Exact>> qrs;
      for (int i = 0; i < 4; ++i)
        if (i != l.apex) qrs.push_back(del.exact_weighted_point(l.cone[i].v, l.cone[i].o));
      std::vector<geometry::WeightedPoint<Exact>> others;
      for (size_t v = 0; v < pts.size(); ++v)
        for (int ox = -1; ox <= 1; ++ox)
          for (int oy = -1; oy <= 1; ++oy)
            for (int oz = -1; oz <= 1; ++oz) {
              if (static_cast<int>(v) == p && ox == 0 && oy == 0 && oz == 0) continue;
              const auto& y = pts[v];
              const double dx = y.x + ox - x.x, dy = y.y + oy - x.y, dz = y.z + oz - x.z;
              if (dx * dx + dy * dy + dz * dz > 0.25) continue;  // far points cannot bind
              others.push_back(del.exact_weighted_point(static_cast<int>(v), {ox, oy, oz}));
            }
      const auto w = geometry::existence_interval(del.exact_point(p, {0, 0, 0}), qrs[0], qrs[1], qrs[2], others,
                                                  Exact(0.45));
      REQUIRE(w.ok());
      const auto& U = w->unrestricted;
      REQUIRE_FALSE(U.empty);
      const Exact lo = U.lo ? std::max(*U.lo, Exact(0)) : Exact(0);
      const Exact hi = U.hi ? std::min(*U.hi, t_max) : t_max;
      REQUIRE(lo == l.from);
      REQUIRE(hi == l.to);
      ++compared;
    }
  }
  CHECK(compared > 50);
}

TEST_CASE("exudation: exact regularity, Weight Property, reproducibility", "[exudation]") {
  const std::uint64_t seed = sliverkit::testing::test_seed("exude_runs");
  const auto pts = refined_points(seed, 150);
  const auto del = triangulation::periodic_delaunay(pts);
  const auto nn2 = triangulation::nearest_neighbour_distance2(del);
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
  const auto pts = refined_points(sliverkit::testing::test_seed("exude_corrupt"), 100);
  const auto del = triangulation::periodic_delaunay(pts);
  const auto nn2 = triangulation::nearest_neighbour_distance2(del);
  ExudeOptions o;
  Mesh honest(del), corrupt(del);
  const auto r0 = exude(honest, nn2, o);
  o.corrupt_fast_path_for_testing = true;
  const auto r1 = exude(corrupt, nn2, o);
  CHECK(r1.counters.mismatches() > 0);
  CHECK(r1.counters.pop_mismatches > 0);
  CHECK_FALSE(r1.log.empty());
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

TEST_CASE("the certified sweep (interval filter + exact fallback) takes the exact sweep's decisions",
          "[exudation][certified]") {
  const auto pts = refined_points(sliverkit::testing::test_seed("certified_vs_exact"), 150);
  const auto del = triangulation::periodic_delaunay(pts);
  const auto nn2 = triangulation::nearest_neighbour_distance2(del);
  Mesh mesh(del);
  size_t compared = 0;
  for (auto crit : {Criterion::sigma, Criterion::zeta, Criterion::sine})
    for (int p = 0; p < 60; p += 3) {
      const Exact t_max = Exact(0.45) * Exact(0.45) * nn2[p];
      const auto e = pump_vertex<Exact>(mesh, p, t_max, crit);
      const auto c = pump_vertex<Certified>(mesh, p, Certified(t_max), crit);
      REQUIRE(e.steps.size() == c.steps.size());
      for (size_t i = 0; i < e.steps.size(); ++i) {
        REQUIRE(e.steps[i].cell == c.steps[i].cell);
        REQUIRE(e.steps[i].key == c.steps[i].key.exact());
      }
      REQUIRE(e.skyline.size() == c.skyline.size());
      for (size_t i = 0; i < e.skyline.size(); ++i) REQUIRE(e.skyline[i].height == c.skyline[i].height.exact());
      REQUIRE(e.best == c.best);
      ++compared;
    }
  CHECK(compared == 60);
}

TEST_CASE("repeated passes (beyond the papers) re-pump upward and stay exactly regular", "[exudation][passes]") {
  const auto pts = refined_points(sliverkit::testing::test_seed("exude_passes"), 150);
  const auto del = triangulation::periodic_delaunay(pts);
  const auto nn2 = triangulation::nearest_neighbour_distance2(del);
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
  const auto pts = refined_points(sliverkit::testing::test_seed("exude_worst_cell"), 120);
  const auto del = triangulation::periodic_delaunay(pts);
  const auto nn2 = triangulation::nearest_neighbour_distance2(del);
  ExudeOptions o;
  o.criterion = Criterion::sine;
  o.order = Order::worst_cell;
  Mesh m(del);
  const auto r = exude(m, nn2, o);
  CHECK(r.changed > 0);
  require_valid_exudation(m, pts, del, r.weights);
  CHECK(r.counters.exact_invariant_violations == 0);
}

TEST_CASE("snapshots do not depend on CGAL's internal cell order", "[triangulation][determinism]") {
  const auto pts = refined_points(sliverkit::testing::test_seed("snapshot_order"), 120);
  const auto a = triangulation::periodic_delaunay(pts);
  // an unrelated triangulation in between changes CGAL's allocation and random state
  (void)triangulation::periodic_delaunay(refined_points(7, 80));
  const auto b = triangulation::periodic_delaunay(pts);
  REQUIRE(a.cells.size() == b.cells.size());
  for (size_t c = 0; c < a.cells.size(); ++c) {
    REQUIRE(a.cells[c].vertex == b.cells[c].vertex);
    REQUIRE(a.cells[c].offset == b.cells[c].offset);
    REQUIRE(a.cells[c].neighbor == b.cells[c].neighbor);
  }
}

namespace {

/// A refined random periodic set with its Delaunay triangulation and N(p)^2.
struct PeriodicSet {
  std::vector<geometry::Vec3<double>> pts;
  triangulation::PeriodicMesh del;
  std::vector<Exact> nn2;
};
PeriodicSet periodic_set(std::uint64_t seed, size_t n) {
  PeriodicSet s;
  s.pts = refined_points(seed, n);
  s.del = triangulation::periodic_delaunay(s.pts);
  s.nn2 = triangulation::nearest_neighbour_distance2(s.del);
  return s;
}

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

TEST_CASE("reset_weight_to_zero (beyond the papers) gives the regular triangulation with p at weight 0, and undo restores it",
          "[exudation][polish]") {
  const auto [pts, del, nn2] = periodic_set(sliverkit::testing::test_seed("reset_weight"), 150);
  ExudeOptions o;
  o.criterion = Criterion::sine;
  Mesh mesh(del);
  const auto r = exude(mesh, nn2, o);
  size_t tried = 0;
  for (int p = 0; p < static_cast<int>(pts.size()) && tried < 12; ++p) {
    if (r.weights[p] == 0) continue;
    ++tried;
    const auto before = mesh.snapshot();
    const auto reset = reset_weight_to_zero(mesh, p);
    REQUIRE(reset);
    CHECK(mesh.weight(p) == 0);
    std::vector<double> w0 = r.weights;
    w0[p] = 0;
    const auto at0 = mesh.snapshot();
    INFO("vertex " << p);
    REQUIRE(triangulation::is_regular_exact(at0).ok);
    REQUIRE(triangulation::same_cells(at0, triangulation::periodic_regular(pts, w0)));
    // The kept cells of the triangulation without p are not incident to p.
    for (int c : reset->released) CHECK(mesh.index_of(c, p) < 0);
    undo_reset(mesh, p, *reset);
    CHECK(mesh.weight(p) == r.weights[p]);
    const auto after = mesh.snapshot();
    REQUIRE(triangulation::is_regular_exact(after).ok);
    REQUIRE(triangulation::same_cells(after, before));
  }
  CHECK(tried == 12);
}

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
