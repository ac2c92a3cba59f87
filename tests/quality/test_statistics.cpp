// SPDX-License-Identifier: MIT
// compute_statistics against a brute-force recomputation: every cell evaluated exactly
// (tetra_quality<Exact>), extremes by exact comparison over all cells, zeta bins by an
// independent 512-bit MPFR evaluation of the angle, on hand-built periodic meshes with
// cells placed on and next to every boundary (r/l = 1 exactly, zeta within 1e-15 of 5 deg,
// sigma equal to the threshold, flat and ill-conditioned cells, exact ties).
#include "quality/statistics.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>
#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace sliverkit;
using namespace sliverkit::quality;
using triangulation::PeriodicCell;
using triangulation::PeriodicMesh;
using V = Vec3<double>;

namespace {

/// Adds the cell with unwrapped vertices p_i = points[v_i] + o_i (the points are added).
void add_cell(PeriodicMesh& m, const std::array<V, 4>& unwrapped) {
  PeriodicCell c{};
  for (int i = 0; i < 4; ++i) {
    const V& u = unwrapped[i];
    const triangulation::Offset o{static_cast<int>(std::floor(u.x)), static_cast<int>(std::floor(u.y)),
                                  static_cast<int>(std::floor(u.z))};
    // The cell's geometry is p + o exactly, whatever u's rounding; keep p in [0, 1).
    const auto wrap = [](double x, int k) { return std::min(x - k, std::nextafter(1.0, 0.0)); };
    const V p{wrap(u.x, o[0]), wrap(u.y, o[1]), wrap(u.z, o[2])};
    c.vertex[i] = static_cast<int>(m.points.size());
    c.offset[i] = o;
    m.points.push_back(p);
    m.weights.push_back(0);
  }
  m.cells.push_back(c);
}

/// theta in degrees at 512 bits from exact sin^2 and the cos sign, folded if asked.
double angle_512(const DihedralAngle<Exact>& a, DihedralConvention conv, mpfr_t out) {
  mpfr_t s, c, pi;
  mpfr_inits2(512, s, c, pi, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_q(s, a.sin2.get_mpq_t(), MPFR_RNDN);
  mpfr_ui_sub(c, 1, s, MPFR_RNDN);
  mpfr_sqrt(s, s, MPFR_RNDN);
  mpfr_sqrt(c, c, MPFR_RNDN);
  if (a.cos_sign == geometry::Sign::negative) mpfr_neg(c, c, MPFR_RNDN);
  mpfr_atan2(out, s, c, MPFR_RNDN);
  mpfr_const_pi(pi, MPFR_RNDN);
  mpfr_mul_ui(out, out, 180, MPFR_RNDN);
  mpfr_div(out, out, pi, MPFR_RNDN);
  if (conv == DihedralConvention::folded && mpfr_cmp_ui(out, 90) > 0) mpfr_ui_sub(out, 180, out, MPFR_RNDN);
  const double d = mpfr_get_d(out, MPFR_RNDN);
  mpfr_clears(s, c, pi, static_cast<mpfr_ptr>(nullptr));
  return d;
}

struct Brute {
  long degenerate = 0;
  int max_rl = -1, min_rl = -1, min_sigma = -1, max_sigma = -1, min_zt = -1, min_zf = -1, max_zt = -1;
  std::array<long, 5> rl_bins{}, zt_bins{}, zf_bins{};
  long sigma_below = 0;
  double sum_rl = 0, sum_zt = 0;
  long cells = 0;
};

Exact key(const TetraQuality<Exact>& q) { return geometry::to_int(q.sigma.sign) * q.sigma.square; }

Brute brute_force(const PeriodicMesh& m, const Exact& sigma_t) {
  Brute b;
  std::vector<std::optional<TetraQuality<Exact>>> q;
  for (const auto& c : m.cells) {
    auto e = tetra_quality<Exact>(m.exact_tetrahedron(c));
    q.push_back(e ? std::optional<TetraQuality<Exact>>(*e) : std::nullopt);
  }
  const auto T = DihedralConvention::true_angle, F = DihedralConvention::folded;
  mpfr_t ang;
  mpfr_init2(ang, 512);
  for (size_t i = 0; i < q.size(); ++i) {
    if (!q[i]) {
      ++b.degenerate;
      continue;
    }
    const auto& e = *q[i];
    const int k = static_cast<int>(i);
    const auto better = [&](int cur, auto less) { return cur < 0 || less(e, *q[static_cast<size_t>(cur)]); };
    if (better(b.max_rl, [](auto& a, auto& c) { return a.radius_edge2 > c.radius_edge2; })) b.max_rl = k;
    if (better(b.min_rl, [](auto& a, auto& c) { return a.radius_edge2 < c.radius_edge2; })) b.min_rl = k;
    if (better(b.min_sigma, [](auto& a, auto& c) { return key(a) < key(c); })) b.min_sigma = k;
    if (better(b.max_sigma, [](auto& a, auto& c) { return key(a) > key(c); })) b.max_sigma = k;
    if (better(b.min_zt, [&](auto& a, auto& c) { return compare_angles(a.min_dihedral(T), c.min_dihedral(T), T) == Sign::negative; })) b.min_zt = k;
    if (better(b.max_zt, [&](auto& a, auto& c) { return compare_angles(a.min_dihedral(T), c.min_dihedral(T), T) == Sign::positive; })) b.max_zt = k;
    if (better(b.min_zf, [&](auto& a, auto& c) { return compare_angles(a.min_dihedral(F), c.min_dihedral(F), F) == Sign::negative; })) b.min_zf = k;
    int rb = 0;
    for (int bound : {1, 4, 9, 100}) rb += e.radius_edge2 > bound;
    ++b.rl_bins[static_cast<size_t>(rb)];
    for (int conv = 0; conv < 2; ++conv) {
      // The minimum over the six edges of the 512-bit angles (no use of min_dihedral).
      double best = 1e9;
      mpfr_t mn;
      mpfr_init2(mn, 512);
      mpfr_set_ui(mn, 1000, MPFR_RNDN);
      for (const auto& d : e.dihedral) {
        angle_512(d, conv == 0 ? T : F, ang);
        if (mpfr_cmp(ang, mn) < 0) mpfr_set(mn, ang, MPFR_RNDN);
      }
      best = mpfr_get_d(mn, MPFR_RNDN);
      int zb = 0;
      for (int t : {5, 10, 20, 40}) zb += mpfr_cmp_ui(mn, static_cast<unsigned long>(t)) >= 0;
      ++(conv == 0 ? b.zt_bins : b.zf_bins)[static_cast<size_t>(zb)];
      if (conv == 0) b.sum_zt += best;
      mpfr_clear(mn);
    }
    b.sigma_below += key(e) < sigma_t * abs(sigma_t);
    b.sum_rl += std::sqrt(e.radius_edge2.get_d());
    ++b.cells;
  }
  mpfr_clear(ang);
  return b;
}

PeriodicMesh boundary_mesh(std::mt19937_64& g, int random_cells) {
  PeriodicMesh m;
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  std::uniform_real_distribution<double> small(-0.1, 0.1);
  for (int k = 0; k < random_cells; ++k) {
    // Random small cells anywhere in [-0.5, 1.5)^3 (crossing the domain's faces).
    const V a{u(g), u(g), u(g)};
    std::array<V, 4> t{a, a, a, a};
    for (int i = 1; i < 4; ++i) t[i] = {a.x + small(g), a.y + small(g), a.z + small(g)};
    add_cell(m, t);
  }
  const double h = 1.0 / 8;
  const auto sc = [&](double x, double y, double z) { return V{0.5 + h * x, 0.5 + h * y, 0.5 + h * z}; };
  // r/l = 1 exactly: four points of the sphere |x|^2 = 2 with shortest edge sqrt 2.
  add_cell(m, {sc(1, 1, 0), sc(1, 0, 1), sc(0, 1, 1), sc(1, -1, 0)});
  // The same cell twice, translated by a period (an exact tie for every measure).
  add_cell(m, {sc(1, 1, 0), sc(1, 0, 1), sc(0, 1, 1), sc(1, -1, 0)});
  // sigma = 1/6 exactly (corner tetrahedron, L = 1/4), the threshold of the test.
  add_cell(m, {V{0.25, 0.25, 0.25}, V{0.5, 0.25, 0.25}, V{0.25, 0.5, 0.25}, V{0.25, 0.25, 0.5}});
  // Dihedral angle at ab within rounding of 5 degrees (and of 10, 20, 40 degrees).
  for (double deg : {5.0, 10.0, 20.0, 40.0}) {
    const double r = deg * M_PI / 180;
    const V a{0.1, 0.1, 0.1};
    add_cell(m, {a, V{0.6, 0.1, 0.1}, V{0.35, 0.4, 0.1}, V{0.35, 0.1 + 0.3 * std::cos(r), 0.1 + 0.3 * std::sin(r)}});
  }
  // A nearly flat cell (ill-conditioned in double) and an exactly flat one.
  add_cell(m, {V{0.1, 0.1, 0.5}, V{0.9, 0.1, 0.5}, V{0.9, 0.9, 0.5 + 0x1p-45}, V{0.1, 0.9, 0.5}});
  add_cell(m, {V{0.1, 0.1, 0.5}, V{0.9, 0.1, 0.5}, V{0.9, 0.9, 0.5}, V{0.1, 0.9, 0.5}});
  // A negatively oriented copy of the r/l = 1 cell.
  add_cell(m, {sc(1, 0, 1), sc(1, 1, 0), sc(0, 1, 1), sc(1, -1, 0)});
  return m;
}

}  // namespace

TEST_CASE("statistics agree with a brute-force exact recomputation", "[quality][statistics]") {
  std::mt19937_64 g(sliverkit::testing::test_seed("statistics brute force"));
  const PeriodicMesh m = boundary_mesh(g, 300);
  StatisticsOptions opt;
  opt.sliver_sigma = Exact(1, 6);
  const Statistics s = compute_statistics(m, opt);
  const Brute b = brute_force(m, opt.sliver_sigma);
  const auto exact_q = [&](int cell) { return *tetra_quality<Exact>(m.exact_tetrahedron(m.cells[static_cast<size_t>(cell)])); };

  CHECK(s.tetrahedra == static_cast<long>(m.cells.size()));
  CHECK(s.vertices == static_cast<long>(m.points.size()));
  CHECK(s.degenerate == b.degenerate);
  CHECK(s.degenerate == 1);
  // The extremes are the exact ones (compared by value: ties may pick another cell).
  CHECK(exact_q(s.radius_edge.max.cell).radius_edge2 == exact_q(b.max_rl).radius_edge2);
  CHECK(exact_q(s.radius_edge.min.cell).radius_edge2 == exact_q(b.min_rl).radius_edge2);
  CHECK(s.radius_edge.max.exact == exact_q(b.max_rl).radius_edge2.get_str());
  CHECK(key(exact_q(s.sigma.min.cell)) == key(exact_q(b.min_sigma)));
  CHECK(key(exact_q(s.sigma.max.cell)) == key(exact_q(b.max_sigma)));
  const auto T = DihedralConvention::true_angle, F = DihedralConvention::folded;
  CHECK(compare_angles(exact_q(s.zeta_true.min.cell).min_dihedral(T), exact_q(b.min_zt).min_dihedral(T), T) == Sign::zero);
  CHECK(compare_angles(exact_q(s.zeta_true.max.cell).min_dihedral(T), exact_q(b.max_zt).min_dihedral(T), T) == Sign::zero);
  CHECK(compare_angles(exact_q(s.zeta_folded.min.cell).min_dihedral(F), exact_q(b.min_zf).min_dihedral(F), F) == Sign::zero);
  // The brute force keeps the first cell on ties, as the statistics do.
  CHECK(s.radius_edge.max.cell == b.max_rl);
  CHECK(s.sigma.min.cell == b.min_sigma);
  CHECK(s.zeta_true.min.cell == b.min_zt);
  CHECK(s.radius_edge.min.value == Approx(std::sqrt(exact_q(b.min_rl).radius_edge2.get_d())).epsilon(1e-15));
  // Bins, thresholds and averages.
  CHECK(s.radius_edge_bins.count == b.rl_bins);
  CHECK(s.zeta_true_bins.count == b.zt_bins);
  CHECK(s.zeta_folded_bins.count == b.zf_bins);
  CHECK(s.slivers_zeta_true == b.zt_bins[0]);
  CHECK(s.slivers_sigma == b.sigma_below);
  CHECK(s.radius_edge.avg == Approx(b.sum_rl / b.cells).epsilon(1e-12));
  CHECK(s.zeta_true.avg == Approx(b.sum_zt / b.cells).epsilon(1e-12));
  long tax = 0;
  for (long c : s.shape) tax += c;
  CHECK(tax == s.tetrahedra - s.degenerate);
  // The boundary cells were decided exactly.
  CHECK(s.radius_edge_bins.exact_decisions >= 3);  // the r/l = 1 cell and its copies
  CHECK(s.zeta_true_bins.exact_decisions >= 4);    // the 5, 10, 20, 40 degree cells
  CHECK(s.sigma_threshold_exact_decisions >= 1);   // the sigma = 1/6 cell
  CHECK(s.negative > 0);
}

TEST_CASE("statistics: ulp-perturbed copies of boundary cells (near ties, near bin ends)",
          "[quality][statistics]") {
  // Copies of the r/l = 1 cell and of a cell with a 5-degree dihedral angle, every coordinate
  // moved by a few ulps: exact values straddle the bin ends and nearly tie, closer than the
  // double evaluation can resolve, so only the exact decisions give the brute-force answer.
  std::mt19937_64 g(sliverkit::testing::test_seed("statistics ulp perturbations"));
  const double h = 1.0 / 8;
  const auto sc = [&](double x, double y, double z) { return V{0.5 + h * x, 0.5 + h * y, 0.5 + h * z}; };
  const double r5 = 5 * M_PI / 180;
  const std::array<V, 4> base_rl{sc(1, 1, 0), sc(1, 0, 1), sc(0, 1, 1), sc(1, -1, 0)};
  const std::array<V, 4> base_z{V{0.1, 0.1, 0.1}, V{0.6, 0.1, 0.1}, V{0.35, 0.4, 0.1},
                                V{0.35, 0.1 + 0.3 * std::cos(r5), 0.1 + 0.3 * std::sin(r5)}};
  const auto nudge = [&](double x) {
    for (int k = static_cast<int>(g() % 7) - 3; k != 0; k += k > 0 ? -1 : 1) x = std::nextafter(x, k > 0 ? 2.0 : -1.0);
    return x;
  };
  // A nearly flat sliver (height 2^-27): its double sigma and angles carry relative errors
  // near 1e-8, as large as the spread of the copies, so the double order of the copies is
  // noise and only the error-bounded candidate sets find the exact extremes.
  const double e = 0x1p-27;
  const std::array<V, 4> base_flat{V{0.2, 0.2, 0.5 + e}, V{0.7, 0.2, 0.5 - e}, V{0.7, 0.7, 0.5 + e},
                                   V{0.2, 0.7, 0.5 - e}};
  for (const auto* base : {&base_rl, &base_z, &base_flat}) {
    PeriodicMesh m;
    for (int k = 0; k < 300; ++k) {
      std::array<V, 4> t = *base;
      for (auto& p : t) p = {nudge(p.x), nudge(p.y), nudge(p.z)};
      add_cell(m, t);
    }
    const Statistics s = compute_statistics(m);
    const Brute b = brute_force(m, s.options.sliver_sigma);
    const auto q = [&](int cell) { return *tetra_quality<Exact>(m.exact_tetrahedron(m.cells[static_cast<size_t>(cell)])); };
    const auto T = DihedralConvention::true_angle, F = DihedralConvention::folded;
    INFO((base == &base_rl ? "r/l = 1 copies" : base == &base_z ? "5-degree copies" : "flat copies"));
    CHECK(s.radius_edge_bins.count == b.rl_bins);
    CHECK(s.zeta_true_bins.count == b.zt_bins);
    CHECK(s.zeta_folded_bins.count == b.zf_bins);
    CHECK(q(s.radius_edge.max.cell).radius_edge2 == q(b.max_rl).radius_edge2);
    CHECK(q(s.radius_edge.min.cell).radius_edge2 == q(b.min_rl).radius_edge2);
    CHECK(key(q(s.sigma.min.cell)) == key(q(b.min_sigma)));
    CHECK(key(q(s.sigma.max.cell)) == key(q(b.max_sigma)));
    CHECK(compare_angles(q(s.zeta_true.min.cell).min_dihedral(T), q(b.min_zt).min_dihedral(T), T) == Sign::zero);
    CHECK(compare_angles(q(s.zeta_true.max.cell).min_dihedral(T), q(b.max_zt).min_dihedral(T), T) == Sign::zero);
    CHECK(compare_angles(q(s.zeta_folded.min.cell).min_dihedral(F), q(b.min_zf).min_dihedral(F), F) == Sign::zero);
  }
}

TEST_CASE("statistics: exact ties, the r/l = 1 boundary, JSON keys and determinism", "[quality][statistics]") {
  PeriodicMesh m;
  const double h = 1.0 / 8;
  const auto sc = [&](double x, double y, double z) { return V{0.5 + h * x, 0.5 + h * y, 0.5 + h * z}; };
  add_cell(m, {sc(1, 1, 0), sc(1, 0, 1), sc(0, 1, 1), sc(1, -1, 0)});
  add_cell(m, {V{0.25, 0.25, 0.25}, V{0.5, 0.25, 0.25}, V{0.25, 0.5, 0.25}, V{0.25, 0.25, 0.5}});
  add_cell(m, {sc(1, 1, 0) + V{1, 0, 0}, sc(1, 0, 1) + V{1, 0, 0}, sc(0, 1, 1) + V{1, 0, 0}, sc(1, -1, 0) + V{1, 0, 0}});
  const Statistics s = compute_statistics(m);
  CHECK(s.radius_edge.max.exact == "1");
  CHECK(s.radius_edge.max.value == 1.0);
  CHECK(s.radius_edge.max.cell == 0);
  CHECK(s.radius_edge.max.ties == 2);
  CHECK(s.radius_edge_bins.count[0] == 3);  // r/l = 1 lies in (0, 1]
  CHECK(s.radius_edge.min.exact == "3/4");  // corner tetrahedron: (sqrt(3)/2)^2
  CHECK(s.sigma.max.exact == "1/36");       // sigma = 1/6
  const auto j = to_json(s, DihedralConvention::true_angle);
  for (const char* k : {"vertices", "tetrahedra", "max_radius_edge", "min_sigma", "min_dihedral_deg",
                        "radius_edge_bins", "dihedral_true_bins", "dihedral_folded_bins", "taxonomy", "slivers",
                        "dihedral_true", "dihedral_folded", "radius_edge", "sigma"})
    CHECK(j.contains(k));
  CHECK_FALSE(j.contains("validation"));  // a command's own (stats --self-check), not the schema's
  CHECK(j["vertices"] == 12);
  CHECK(j["max_radius_edge"] == 1.0);
  CHECK(j["radius_edge"]["max"]["exact"] == "1");
  CHECK(j["radius_edge_bins"]["counts"][0] == 3);
  CHECK(j["slivers"]["dihedral_below_5_deg_true"] == s.slivers_zeta_true);
  CHECK(j["dihedral_folded"]["min"]["value"] == s.zeta_folded.min.value);
  // The flat dihedral keys follow the convention; the nested ones are both conventions.
  CHECK(to_json(s, DihedralConvention::folded)["min_dihedral_deg"] == s.zeta_folded.min.value);
  CHECK(to_json(s)["min_dihedral_deg"] == s.zeta_true.min.value);
  CHECK(j.dump() == to_json(compute_statistics(m), DihedralConvention::true_angle).dump());
  CHECK_FALSE(render_statistics(s, DihedralConvention::folded).empty());
}

TEST_CASE("compare_with_degrees decides exactly against irrational thresholds", "[quality][statistics]") {
  const auto T = DihedralConvention::true_angle, F = DihedralConvention::folded;
  // sin^2(5 deg) = 0.00759612349389597031...; rationals just below and above it.
  const Exact below("759612349389597031/100000000000000000000"), above("759612349389597032/100000000000000000000");
  CHECK(compare_with_degrees({below, Sign::positive}, 5, T) == Sign::negative);
  CHECK(compare_with_degrees({above, Sign::positive}, 5, T) == Sign::positive);
  // An obtuse angle with the same sine is 175 degrees: above 5 in the true convention,
  // below it folded.
  CHECK(compare_with_degrees({below, Sign::negative}, 5, T) == Sign::positive);
  CHECK(compare_with_degrees({below, Sign::negative}, 5, F) == Sign::negative);
  CHECK(compare_with_degrees({Exact(1, 4), Sign::positive}, 30, T) == Sign::zero);
  CHECK_THROWS(compare_with_degrees({Exact(1, 4), Sign::positive}, 90, T));
}

namespace {

/// The nearest-rank percentile of sigma by brute force: every cell's exact sign(sigma)
/// sigma^2, sorted exactly, the k-th with k = ceil(percent N / 100) (computed in rationals).
Exact brute_percentile_key(const PeriodicMesh& m, int percent, long* rank) {
  std::vector<Exact> keys;
  for (const auto& c : m.cells)
    if (const auto e = tetra_quality<Exact>(m.exact_tetrahedron(c))) keys.push_back(key(*e));
  std::sort(keys.begin(), keys.end());
  const Exact want = Exact(percent) * Exact(static_cast<long>(keys.size())) / 100;
  long k = 1;
  while (Exact(k) < want) ++k;
  *rank = k;
  return keys[static_cast<size_t>(k - 1)];
}

}  // namespace

TEST_CASE("statistics: the nearest-rank sigma percentile is the exact order statistic", "[quality][statistics]") {
  std::mt19937_64 g(sliverkit::testing::test_seed("statistics sigma percentile"));
  // Random and boundary cells; then 300 ulp-nudged copies of a nearly flat sliver, whose
  // double sigmas are noise at the scale of their spread (only the exact order is right).
  std::vector<PeriodicMesh> meshes{boundary_mesh(g, 400)};
  const double e = 0x1p-27;
  PeriodicMesh flat;
  for (int k = 0; k < 300; ++k) {
    std::array<V, 4> t{V{0.2, 0.2, 0.5 + e}, V{0.7, 0.2, 0.5 - e}, V{0.7, 0.7, 0.5 + e}, V{0.2, 0.7, 0.5 - e}};
    for (auto& p : t)
      for (double* x : {&p.x, &p.y, &p.z})
        for (int s = static_cast<int>(g() % 7) - 3; s != 0; s += s > 0 ? -1 : 1) *x = std::nextafter(*x, s > 0 ? 2.0 : -1.0);
    add_cell(flat, t);
  }
  meshes.push_back(flat);
  for (const auto& m : meshes)
    for (int percent : {1, 5, 37, 50, 100}) {
      INFO("cells " << m.cells.size() << ", percent " << percent);
      StatisticsOptions opt;
      opt.sigma_percentile = percent;
      const Statistics s = compute_statistics(m, opt);
      long rank = 0;
      const Exact want = brute_percentile_key(m, percent, &rank);
      CHECK(s.sigma_percentile.percent == percent);
      CHECK(s.sigma_percentile.rank == rank);
      REQUIRE(s.sigma_percentile.value.cell >= 0);
      CHECK(key(*tetra_quality<Exact>(m.exact_tetrahedron(m.cells[static_cast<size_t>(s.sigma_percentile.value.cell)]))) == want);
      CHECK(s.sigma_percentile.value.exact == want.get_str());
      if (percent == 100) CHECK(s.sigma_percentile.value.exact == s.sigma.max.exact);
    }
  // 1% of fewer than 100 cells is the minimum; the JSON names the definition.
  PeriodicMesh few;
  for (int k = 0; k < 5; ++k) add_cell(few, {V{0.1, 0.1, 0.1}, V{0.3 + 0.01 * k, 0.1, 0.1}, V{0.1, 0.3, 0.1}, V{0.1, 0.1, 0.3}});
  const Statistics s = compute_statistics(few);
  CHECK(s.sigma_percentile.rank == 1);
  CHECK(s.sigma_percentile.value.exact == s.sigma.min.exact);
  const auto j = to_json(s);
  CHECK(j["sigma_percentile"]["percent"] == 1);
  CHECK(j["sigma_percentile"]["value"]["value"].get<double>() == s.sigma.min.value);
  StatisticsOptions bad;
  bad.sigma_percentile = 0;
  CHECK_THROWS(compute_statistics(few, bad));
}
