// SPDX-License-Identifier: MIT
// Claims 6-11 and the Sliver Theorem on a tiny seeded periodic set (issue 7): the measured
// quantities agree with independent brute-force recomputations (so a wrong formula fails),
// and each respects the paper's constant (they are astronomically loose: a failure here is
// a bug, or a real counterexample to the paper).
#include "claims/claim_check.hpp"
#include "claims/empirical_report.hpp"
#include "claims/runner.hpp"
#include "claims/triangulation_claims.hpp"
#include "geometry/orthosphere.hpp"
#include "support/seed.hpp"
#include "triangulation/periodic_triangulation.hpp"
#include "triangulation/validate.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <set>

using namespace sliverkit::claims;
using sliverkit::geometry::Vec3;
using sliverkit::triangulation::Offset;

namespace {

const TriangulationStudy& tiny_study() {
  static const TriangulationStudy s = [] {
    TriangulationStudyOptions o;
    o.n = 100;
    o.seed = sliverkit::testing::test_seed("claims_triangulation study", 3);
    o.rho0 = 2;
    o.omega0 = Exact(9, 20);
    o.random_assignments = 1;
    o.extreme_assignments = 1;
    o.pairwise_assignments = 1;
    const auto t0 = std::chrono::steady_clock::now();
    auto st = build_triangulation_study(o);
    std::cerr << "tiny study: " << st.delaunay.points.size() << " points, "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
    return st;
  }();
  return s;
}

Vec3<Exact> pt(const PeriodicMesh& m, int v, const Offset& o) { return m.exact_point(v, o); }

/// Orthosphere by Gaussian elimination on the three power-distance equations
/// 2 (p_i - p_0) . z = |p_i|^2 - |p_0|^2 - P_i^2 + P_0^2 (independent of geometry::orthosphere).
Exact brute_orthoradius2(const std::array<WPoint, 4>& w) {
  Exact a[3][4];
  const auto n2 = [](const Vec3<Exact>& v) { return Exact(v.x * v.x + v.y * v.y + v.z * v.z); };
  for (int i = 0; i < 3; ++i) {
    const auto& p = w[i + 1].point;
    const auto& q = w[0].point;
    a[i][0] = 2 * (p.x - q.x);
    a[i][1] = 2 * (p.y - q.y);
    a[i][2] = 2 * (p.z - q.z);
    a[i][3] = n2(p) - n2(q) - w[i + 1].weight + w[0].weight;
  }
  for (int c = 0; c < 3; ++c) {
    int piv = c;
    while (sgn(a[piv][c]) == 0) ++piv;
    for (int k = 0; k < 4; ++k) std::swap(a[c][k], a[piv][k]);
    for (int r = 0; r < 3; ++r) {
      if (r == c) continue;
      const Exact f = a[r][c] / a[c][c];
      for (int k = 0; k < 4; ++k) a[r][k] -= f * a[c][k];
    }
  }
  const Vec3<Exact> z{a[0][3] / a[0][0], a[1][3] / a[1][1], a[2][3] / a[2][2]};
  const auto d = [&](int i) {
    const auto v = w[i].point;
    return Exact((v.x - z.x) * (v.x - z.x) + (v.y - z.y) * (v.y - z.y) + (v.z - z.z) * (v.z - z.z) - w[i].weight);
  };
  for (int i = 1; i < 4; ++i) REQUIRE(d(i) == d(0));  // orthogonal to all four
  return d(0);
}

}  // namespace

TEST_CASE("the tiny study: Ratio Property reached, Weight Property exact", "[claims_triangulation]") {
  const auto& s = tiny_study();
  REQUIRE(s.ratio_reached);
  REQUIRE(s.weighted.size() == 5);  // delaunay, exuded, random-1, extreme-1, pairwise-1
  CHECK(s.weighted[1].label == "exuded");
  CHECK(s.weighted[3].label == "extreme-1");
  CHECK(s.weighted[4].label == "pairwise-1");
  const Exact w2 = s.options.omega0 * s.options.omega0;
  for (const auto& t : s.weighted)
    for (size_t i = 0; i < t.mesh.weights.size(); ++i) {
      CHECK(t.mesh.weights[i] >= 0);
      CHECK(Exact(t.mesh.weights[i]) <= w2 * s.nn2[i]);
    }
  CHECK(s.trajectories.size() == s.delaunay.points.size());
}

TEST_CASE("the tiny study's triangulations are exactly (weighted) Delaunay", "[claims_triangulation]") {
  const auto& s = tiny_study();
  CHECK(sliverkit::triangulation::is_delaunay_exact(s.delaunay).ok);
  size_t diff = 0;
  CHECK(sliverkit::triangulation::same_cells(sliverkit::triangulation::periodic_delaunay(s.delaunay.points),
                                             s.delaunay, &diff));
  for (const auto& t : s.weighted) {
    INFO(t.label);
    const auto v = sliverkit::triangulation::is_regular_exact(t.mesh);
    CHECK(v.ok);
    CHECK(v.missing_vertices == 0);
    CHECK(sliverkit::triangulation::same_cells(
        sliverkit::triangulation::periodic_regular(t.mesh.points, t.mesh.weights, nullptr), t.mesh, &diff));
  }
}

TEST_CASE("Claim 7: max Z/L agrees with brute force and is below rho1", "[claims_triangulation][claim7]") {
  const auto& s = tiny_study();
  const auto k = paper_constants(s.options.rho0, s.options.omega0);
  for (const auto& t : s.weighted) {
    INFO(t.label);
    const RatioMax r = measure_claim7(t.mesh);
    Exact brute = 0;
    for (const auto& c : t.mesh.cells) {
      std::array<WPoint, 4> w;
      for (int i = 0; i < 4; ++i) w[i] = {pt(t.mesh, c.vertex[i], c.offset[i]), Exact(t.mesh.weights[c.vertex[i]])};
      Exact l2 = -1;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          if (i != j) {
            const Exact d2 = sliverkit::geometry::squared_distance(w[i].point, w[j].point);
            if (l2 < 0 || d2 < l2) l2 = d2;
          }
      const Exact ratio2 = brute_orthoradius2(w) / l2;
      if (ratio2 > brute) brute = ratio2;
    }
    CHECK(r.items == static_cast<long>(t.mesh.cells.size()));
    CHECK(r.max_ratio2 == brute);
    // Z/L >= 1/2 for any tetrahedron with small weights (Z is about X >= L/2).
    CHECK(r.max_ratio2 > Exact(1, 4));
    CHECK(0.5 * log10_abs(r.max_ratio2) < k.log10_rho1);
  }
}

TEST_CASE("Claim 8: max edge ratio within triangles agrees with brute force, below C8", "[claims_triangulation][claim8]") {
  const auto& s = tiny_study();
  const auto k = paper_constants(s.options.rho0, s.options.omega0);
  for (const auto& t : s.weighted) {
    INFO(t.label);
    const RatioMax r = measure_claim8(t.mesh);
    // Brute force: the distinct triangles as sets of vertex copies (translated so the smallest
    // copy has offset 0), each edge ratio |p - r| / |p - q| over the ordered pairs at p.
    std::set<std::vector<std::pair<int, Offset>>> seen;
    Exact brute = 0;
    for (const auto& c : t.mesh.cells)
      for (int f = 0; f < 4; ++f) {
        std::vector<std::pair<int, Offset>> tri;
        for (int i = 0; i < 4; ++i)
          if (i != f) tri.push_back({c.vertex[i], c.offset[i]});
        std::sort(tri.begin(), tri.end());
        const Offset base = tri[0].second;
        for (auto& x : tri)
          for (int d = 0; d < 3; ++d) x.second[d] -= base[d];
        if (!seen.insert(tri).second) continue;
        for (int p = 0; p < 3; ++p)
          for (int q = 0; q < 3; ++q)
            for (int u = 0; u < 3; ++u) {
              if (p == q || p == u || q == u) continue;
              const auto P = pt(t.mesh, tri[p].first, tri[p].second);
              const Exact a = sliverkit::geometry::squared_distance(P, pt(t.mesh, tri[q].first, tri[q].second));
              const Exact b = sliverkit::geometry::squared_distance(P, pt(t.mesh, tri[u].first, tri[u].second));
              if (a / b > brute) brute = a / b;
            }
      }
    // Each triangle is a facet of two cells.
    CHECK(static_cast<long>(seen.size()) * 2 == r.items);
    CHECK(r.max_ratio2 == brute);
    CHECK(r.max_ratio2 >= 1);
    CHECK(0.5 * log10_abs(r.max_ratio2) < k.log10_C8);
  }
}

TEST_CASE("Claim 6: N(z) from Delaunay neighbours equals brute force over S, below c_T", "[claims_triangulation][claim6]") {
  const auto& s = tiny_study();
  const auto& m = s.delaunay;
  const auto r = measure_claim6(m, s.nn2, 3, 7);
  CHECK(r.cavity > 0);
  CHECK(r.spheres == 8 * static_cast<long>(m.cells.size()) + 3 * static_cast<long>(m.points.size()) + r.cavity);
  CHECK(r.sampled == 3 * static_cast<long>(m.points.size()));
  CHECK(r.max_ratio2 >= r.max_ratio2_sampled);
  // At a circumcentre, N(z) = Z and N(x) <= an edge <= 2Z: the ratio is at least 1/2.
  CHECK(r.max_ratio2_circumcentres >= Exact(1, 4));
  CHECK(r.max_ratio2 >= r.max_ratio2_circumcentres);
  const auto k = paper_constants(s.options.rho0, s.options.omega0);
  CHECK(0.5 * log10_abs(r.max_ratio2) < k.log10_cT);
  // Brute force N(z) at the circumcentres of the first cells: second-smallest distance to
  // all 27 periodic copies of S0.
  for (size_t ci = 0; ci < std::min<size_t>(10, m.cells.size()); ++ci) {
    const auto t = m.exact_tetrahedron(m.cells[ci]);
    auto cs = sliverkit::geometry::circumsphere(t[0], t[1], t[2], t[3]);
    REQUIRE(cs);
    std::vector<Exact> d;
    for (size_t v = 0; v < m.points.size(); ++v)
      for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b)
          for (int c = -1; c <= 1; ++c) {
            Offset o{a + m.cells[ci].offset[0][0], b + m.cells[ci].offset[0][1], c + m.cells[ci].offset[0][2]};
            d.push_back(sliverkit::geometry::squared_distance(cs->point, pt(m, static_cast<int>(v), o)));
          }
    std::sort(d.begin(), d.end());
    CHECK(d[1] == cs->weight);  // N(z) = Z at a Voronoi vertex
  }
}

namespace {
/// The two smallest squared distances from x to the 27 periodic copies of S0 around it.
std::pair<Exact, Exact> brute_two(const Vec3<Exact>& x, const PeriodicMesh& m) {
  std::vector<Exact> d;
  const int fx = static_cast<int>(std::floor(x.x.get_d())), fy = static_cast<int>(std::floor(x.y.get_d())),
            fz = static_cast<int>(std::floor(x.z.get_d()));
  for (size_t v = 0; v < m.points.size(); ++v)
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int c = -1; c <= 1; ++c)
          d.push_back(sliverkit::geometry::squared_distance(x, pt(m, static_cast<int>(v), Offset{fx + a, fy + b, fz + c})));
  std::partial_sort(d.begin(), d.begin() + 2, d.end());
  return {d[0], d[1]};
}
}  // namespace

TEST_CASE("Claim 6 off S: the two nearest points by the Delaunay walk equal brute force; edge midpoints and facet "
          "circumcentres give R/N(x), exact",
          "[claims_triangulation][claim6][heavy]") {
  const auto& s = tiny_study();
  const auto& m = s.delaunay;
  EdgeGraph g(m.points.size());
  add_triangulation_edges(g, m);
  // Random exact points of [0,1)^3, the walk started at a vertex far away (vertex 0 and the
  // copy of the last vertex at offset (1,1,1)): the walk must cross the set.
  const std::uint64_t seed = sliverkit::testing::test_seed("claim6 off-site walk", 5);
  Rng rng(seed);
  for (int k = 0; k < 200; ++k) {
    const auto u = [&] { return Exact(static_cast<long>(rng.next() % (1u << 20)), 1L << 20); };
    const Vec3<Exact> x{u(), u(), u()};
    const SiteRef start = k % 2 ? SiteRef{0, Offset{0, 0, 0}}
                                : SiteRef{static_cast<int>(m.points.size()) - 1, Offset{1, 1, 1}};
    const NearestTwo nt = nearest_two(x, m, g, start);
    const auto [b1, b2] = brute_two(x, m);
    INFO("seed " << seed << ", point " << k);
    CHECK(nt.d1 == b1);
    CHECK(nt.d2 == b2);
    CHECK(sliverkit::geometry::squared_distance(x, pt(m, nt.nearest.v, nt.nearest.o)) == b1);
  }
  // Ties (d1 = d2 at a midpoint of a Gabriel edge, three equidistant points at a facet's
  // circumcentre): the edge midpoints and facet circumcentres of the first cells, brute force.
  long ties = 0;
  for (size_t ci = 0; ci < std::min<size_t>(30, m.cells.size()); ++ci) {
    const auto t = m.exact_tetrahedron(m.cells[ci]);
    std::vector<Vec3<Exact>> xs;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) xs.push_back(Vec3<Exact>(Exact(1, 2) * (t[i] + t[j])));
    for (int f = 0; f < 4; ++f) {
      std::vector<Vec3<Exact>> tri;
      for (int i = 0; i < 4; ++i)
        if (i != f) tri.push_back(t[i]);
      if (const auto cc = sliverkit::geometry::circumcircle(tri[0], tri[1], tri[2])) xs.push_back(cc->point);
    }
    for (const auto& x : xs) {
      const NearestTwo nt = nearest_two(x, m, g, SiteRef{0, Offset{0, 0, 0}});
      const auto [b1, b2] = brute_two(x, m);
      INFO("cell " << ci);
      CHECK(nt.d1 == b1);
      CHECK(nt.d2 == b2);
      CHECK(sliverkit::geometry::squared_distance(x, pt(m, nt.second.v, nt.second.o)) == b2);
      ties += b1 == b2;
    }
  }
  CHECK(ties > 0);
  const auto r = measure_claim6_off_sites(m, 4);
  CHECK(r.climb_starts == 4);
  CHECK(r.edge_points == 6 * static_cast<long>(m.cells.size()));
  CHECK(r.facet_points == 4 * static_cast<long>(m.cells.size()));
  CHECK(r.climb_steps > 0);
  // At the midpoint of an edge pq of C, N(x) <= |pq|/2 <= R (a chord): the ratio is >= 1.
  CHECK(r.max_ratio2_edges >= 1);
  // The climb starts from the best pair, and only lowers N(x).
  CHECK(r.max_ratio2_climbed >= r.max_ratio2_edges);
  CHECK(r.max_ratio2_climbed >= r.max_ratio2_facets);
  CHECK(r.max_ratio2 == r.max_ratio2_climbed);
  // The worst pair recomputed by brute force: x in C's closed circumball, R^2 / N(x)^2.
  REQUIRE(r.worst_cell >= 0);
  const auto t = m.exact_tetrahedron(m.cells[r.worst_cell]);
  const auto cs = sliverkit::geometry::circumsphere(t[0], t[1], t[2], t[3]);
  REQUIRE(cs);
  CHECK(sliverkit::geometry::squared_distance(r.worst_x, cs->point) <= cs->weight);
  CHECK(Exact(cs->weight / brute_two(r.worst_x, m).second) == r.max_ratio2);
  const auto k2 = paper_constants(s.options.rho0, s.options.omega0);
  CHECK(0.5 * log10_abs(r.max_ratio2) < k2.log10_cT);
}

TEST_CASE("Claims 10, 11: G grows monotonically, degree matches brute force, below nu0/delta0", "[claims_triangulation][claim10]") {
  const auto& s = tiny_study();
  const auto gg = measure_claims10_11(s);
  REQUIRE(gg.stats.size() == s.weighted.size() + 1);
  for (size_t i = 1; i < gg.stats.size(); ++i) {
    CHECK(gg.stats[i].edges >= gg.stats[i - 1].edges);
    CHECK(gg.stats[i].max_nu2 >= gg.stats[i - 1].max_nu2);
    CHECK(gg.stats[i].max_degree >= gg.stats[i - 1].max_degree);
  }
  // Brute-force degree in Del S: distinct neighbour copies of each vertex.
  std::vector<std::set<std::pair<int, Offset>>> nb(s.delaunay.points.size());
  for (const auto& c : s.delaunay.cells)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        if (i != j) {
          Offset o;
          for (int d = 0; d < 3; ++d) o[d] = c.offset[j][d] - c.offset[i][d];
          nb[c.vertex[i]].insert({c.vertex[j], o});
        }
  long maxdeg = 0;
  for (const auto& x : nb) maxdeg = std::max<long>(maxdeg, static_cast<long>(x.size()));
  CHECK(gg.stats[0].max_degree == maxdeg);
  // nu(p, Del S) >= 1 and the nearest neighbour is the shortest edge at p.
  for (size_t p = 0; p < s.delaunay.points.size(); ++p) CHECK(gg.stats[0].nu[p] >= 1.0);
  const auto k = paper_constants(s.options.rho0, s.options.omega0);
  CHECK(k.log10_log10_nu0 > 1);
  CHECK(0.5 * log10_abs(gg.stats.back().max_nu2) < std::pow(10.0, std::min(300.0, k.log10_log10_nu0)));
  CHECK(std::log10(static_cast<double>(gg.stats.back().max_degree)) <
        std::pow(10.0, std::min(300.0, k.log10_log10_delta0)));
}

TEST_CASE("Claim 6 registry rows: N(x) and N(z) from the points a row carries equal brute force over S",
          "[claims_triangulation][claim6][registry][heavy]") {
  const Context ctx = make_context(Exact(2), Exact(9, 20));
  const ClaimCheck* c = find_claim_check(6);
  REQUIRE(c != nullptr);
  const TriangulationStudy* st = registry_study(ctx.rho0, ctx.omega0);
  REQUIRE(st != nullptr);
  REQUIRE(st->ratio_reached);
  const auto second = [](const Vec3<Exact>& p, const std::vector<WPoint>& pts) {
    std::vector<Exact> d;
    for (const auto& y : pts) d.push_back(sliverkit::geometry::squared_distance(p, y.point));
    std::sort(d.begin(), d.end());
    return d.size() > 1 ? d[1] : Exact(-1);
  };
  const std::uint64_t seed = sliverkit::testing::test_seed("claim6 registry rows", 3);
  Rng rng(seed);
  int off_site = 0;
  for (int k = 0; k < 300; ++k) {
    const Configuration cf = c->sample(rng, ctx);
    REQUIRE(cf.points.size() == 2);
    INFO("seed " << seed << ", sample " << k);
    std::set<std::array<Exact, 3>> seen;  // each point of S once
    for (const auto& y : cf.others) CHECK(seen.insert({y.point.x, y.point.y, y.point.z}).second);
    const auto& x = cf.points[0].point;
    const auto& z = cf.points[1].point;
    CHECK(second(x, cf.others) == brute_two(x, st->delaunay).second);
    CHECK(second(z, cf.others) == brute_two(z, st->delaunay).second);
    off_site += brute_two(x, st->delaunay).first > 0;
  }
  CHECK(off_site > 0);  // both kinds sampled
  CHECK(off_site < 300);
}

TEST_CASE("K's adversarial assignments: admissible, extreme at the corners, pairwise isolated; each family's "
          "saturation is monotone and within the full G",
          "[claims_triangulation][claim10]") {
  const auto& s = tiny_study();
  const auto& m = s.delaunay;
  const size_t n = m.points.size();
  const Exact w2 = s.options.omega0 * s.options.omega0;
  const std::uint64_t seed = sliverkit::testing::test_seed("K adversarial assignments", 9);
  INFO("seed " << seed);
  const auto ex = extreme_admissible_weights(s.nn2, s.options.omega0, seed);
  const auto pw = pairwise_admissible_weights(m, s.nn2, s.options.omega0, seed);
  REQUIRE(ex.size() == n);
  REQUIRE(pw.size() == n);
  long ex_heavy = 0, pw_heavy = 0;
  for (size_t i = 0; i < n; ++i) {
    const Exact cap = w2 * s.nn2[i];
    for (double w : {ex[i], pw[i]}) {
      CHECK(w >= 0);
      CHECK(Exact(w) <= cap);            // the Weight Property, exactly
      CHECK((w == 0 || Exact(w) * 1000 >= cap * 998));  // 0 or the top of the range
    }
    ex_heavy += ex[i] > 0;
    pw_heavy += pw[i] > 0;
  }
  CHECK(ex_heavy > static_cast<long>(n) / 4);  // about half (binomial, n ~ 10^2..10^3)
  CHECK(ex_heavy < 3 * static_cast<long>(n) / 4);
  CHECK(pw_heavy >= 2);
  // Pairwise: no two heavy vertices are Delaunay neighbours, and each has a heavy second neighbour.
  EdgeGraph g(n);
  add_triangulation_edges(g, m);
  for (size_t p = 0; p < n; ++p) {
    if (pw[p] == 0) continue;
    bool second = false;
    for (const auto& e : g[p]) {
      CHECK(pw[e.q] == 0);
      for (const auto& f : g[e.q]) second = second || (f.q != static_cast<int>(p) && pw[f.q] > 0);
    }
    CHECK(second);
  }
  // The saturation tables of the study: one assignment of each family, monotone, within G.
  const auto gg = measure_claims10_11(s);
  REQUIRE(gg.families.size() == 3);
  CHECK(gg.families[0].family == "random");
  CHECK(gg.families[1].family == "extreme");
  CHECK(gg.families[2].family == "pairwise");
  CHECK(gg.base_edges == gg.stats[1].edges);  // Del S + exuded
  long sum_new = 0;
  for (const auto& f : gg.families) {
    REQUIRE(f.edges.size() == 1);
    CHECK(f.edges[0] >= gg.base_edges);
    CHECK(f.edges[0] <= gg.stats.back().edges);
    CHECK(f.only >= 0);
    CHECK(f.only <= f.edges[0] - gg.base_edges);
    sum_new += f.edges[0] - gg.base_edges;
  }
  // The union of the families over the base is at most the sum of what each adds.
  CHECK(gg.stats[gg.stats.size() - 2].edges - gg.base_edges <= sum_new);
  // Seeded: the same seed gives the same assignment.
  CHECK(pairwise_admissible_weights(m, s.nn2, s.options.omega0, seed) == pw);
}

TEST_CASE("ERRATA E8 (c): the union of p's links is connected on the study, and the count detects a split",
          "[claims_triangulation][claim10][errata]") {
  const Offset z{0, 0, 0}, x{1, 0, 0};
  // Two triangles sharing a vertex: one component; a third apart: two; the same vertex at another
  // offset is another point.
  CHECK(link_components({{{{{1, z}, {2, z}, {3, z}}}, {{{3, z}, {4, z}, {5, z}}}}}) == 1);
  CHECK(link_components({{{{{1, z}, {2, z}, {3, z}}}, {{{4, z}, {5, z}, {6, z}}}}}) == 2);
  CHECK(link_components({{{{{1, z}, {2, z}, {3, z}}}, {{{3, x}, {4, z}, {5, z}}}}}) == 2);
  const auto& s = tiny_study();
  const auto comps = link_union_components(s);
  REQUIRE(comps.size() == s.delaunay.points.size());
  for (size_t p = 0; p < comps.size(); ++p) CHECK(comps[p] == 1);
  // One triangulation's link of p is a sphere (connected); joined with the link of another
  // vertex q that shares no neighbour with p, the union splits.
  const auto& m = s.delaunay;
  std::vector<std::vector<LinkTriangle>> link(m.points.size());
  for (const auto& c : m.cells)
    for (int i = 0; i < 4; ++i) {
      LinkTriangle t;
      for (int j = 0, k = 0; j < 4; ++j)
        if (j != i)
          t[k++] = {c.vertex[j], Offset{c.offset[j][0] - c.offset[i][0], c.offset[j][1] - c.offset[i][1],
                                        c.offset[j][2] - c.offset[i][2]}};
      link[c.vertex[i]].push_back(t);
    }
  for (size_t p = 0; p < link.size(); ++p) CHECK(link_components(link[p]) == 1);
  std::vector<LinkTriangle> split = link[0];
  for (auto t : link[0]) {  // a copy of p's link three periods away: no neighbour shared
    for (auto& r : t) r.second[0] += 3;
    split.push_back(t);
  }
  CHECK(link_components(split) == 2);
}

TEST_CASE("Sliver Theorem: min sigma after exudation, pigeonhole from the trajectories", "[claims_triangulation][theorem]") {
  const auto& s = tiny_study();
  const auto r = measure_sliver_theorem(s, {0.01, 0.05, 1.0});
  REQUIRE(r.min_sigma2_exuded > 0);
  const auto k = paper_constants(s.options.rho0, s.options.omega0);
  CHECK(-0.5 * log10_abs(r.min_sigma2_exuded) < std::pow(10.0, std::min(300.0, k.log10_neg_log10_sigma0)));
  for (const auto& p : r.pigeonhole) {
    CHECK(p.max_covered_fraction <= 1.0);
    CHECK(p.mean_covered_fraction <= p.max_covered_fraction);
  }
  // Every cone has sigma < 1 (sigma <= sqrt(2)/12 for any tetrahedron): W(p) fully covered.
  CHECK(r.pigeonhole[2].fully_covered == static_cast<long>(s.trajectories.size()));
  // Brute-force covered fraction for one vertex at threshold 1: the lifetimes tile W(p).
  const auto& tr = s.trajectories[0];
  const auto [count, frac] = covered_by_slivers(tr, s.delaunay, Exact(1));
  CHECK(frac == 1);
  CHECK(count == static_cast<long>(tr.lifetimes.size()));
}

TEST_CASE("registry rows 6-11 and 15 run: 6-8 held_loose, 9 not_exercised, 10-11 bound_only, 15 vacuous",
          "[claims_triangulation][registry][status]") {
  const Context ctx = make_context(Exact(2), Exact(9, 20));
  const std::map<int, Status> expected{{6, Status::held_loose}, {7, Status::held_loose}, {8, Status::held_loose},
                                       {10, Status::bound_only}, {11, Status::bound_only}, {15, Status::vacuous}};
  for (const auto& [n, status] : expected) {
    const ClaimCheck* c = find_claim_check(n);
    REQUIRE(c != nullptr);
    const ClaimRun run = run_claim(*c, {ctx}, 30, 1, false);
    const ClaimStatus st = claim_status(*c, run);
    INFO("Claim " << n << ": " << st.text());
    CHECK(run.samples == 30);
    CHECK(claim_violations(*c, run) == 0);
    CHECK(st.status == status);
  }
  // Claims 10-11 say which way the bound goes.
  CHECK_THAT(claim_status(*find_claim_check(10), run_claim(*find_claim_check(10), {ctx}, 30, 1, false)).text(),
             Catch::StartsWith("bound_only (lower bound: G ⊂ K"));
  // The Sliver Theorem: its conclusion is also met by Del S (all weights 0), which the status names.
  const ClaimCheck* th = find_claim_check(15);
  const ClaimRun trun = run_claim(*th, {ctx}, 30, 1, false);
  CHECK(trun.baseline_samples == 30);
  CHECK(trun.baseline_conclusions.held == 30);
  CHECK_THAT(claim_status(*th, trun).text(), Catch::Contains("also met by " + kTheoremBaseline));
  CHECK_THAT(claim_status(*th, trun).text(), Catch::Contains("min sigma"));
  // Claim 9: no pair of edges ever has an angle near eta0 (~1e-6026 at rho0 = 2): every
  // sample misses the hypothesis, the conclusion is never evaluated, nothing is measured.
  const ClaimCheck* c9 = find_claim_check(9);
  REQUIRE(c9 != nullptr);
  const ClaimRun run = run_claim(*c9, {ctx}, 30, 1, false);
  CHECK(run.samples == 30);
  CHECK(claim_violations(*c9, run) == 0);
  CHECK(run.steps[1].evaluated() == 0);
  CHECK(step_status(*c9, 1, run).status == Status::not_exercised);
  CHECK(claim_status(*c9, run).status == Status::not_exercised);
  CHECK(run.steps[0].held == 30);                 // eta0 <= angle qpu on every sample
  CHECK(run.steps[0].sup_log10_ratio < -5000);   // log10(eta0 / sin(angle)): by 5000 orders of magnitude
}

TEST_CASE("Claim 9 on one pair, exact: hypothesis met (conclusion held / violated), undecided, missed",
          "[claims_triangulation][claim9][status]") {
  const Exact omega0(9, 20);
  const double lo = -833.3, hi = -833.2;  // an enclosure of log10 eta0 (about -833.24 at rho0 = 1)
  mpz_class tiny = 1;
  mpz_class ten = 10;
  mpz_pow_ui(tiny.get_mpz_t(), ten.get_mpz_t(), 900);  // 10^900
  const Exact eps(mpz_class(1), tiny);                   // 10^-900: sin(angle) ~ 1e-900 < eta0
  const Vec3<Exact> a{1, 0, 0};
  const auto same = decide_claim9_pair(a, Vec3<Exact>{1, eps, 0}, omega0, lo, hi);
  CHECK(same.hypothesis == Claim9Pair::Hypothesis::met);
  CHECK(same.conclusion == Verdict::held);
  const auto shorter = decide_claim9_pair(a, Vec3<Exact>{Exact(1, 10), eps, 0}, omega0, lo, hi);  // |pu|/|pq| = 0.1 < c9
  CHECK(shorter.hypothesis == Claim9Pair::Hypothesis::met);
  CHECK(shorter.conclusion == Verdict::violated);
  mpz_class near = 1;
  mpz_pow_ui(near.get_mpz_t(), ten.get_mpz_t(), 835);
  // sin(angle) ~ 5.6e-834 = 10^-833.25, inside the enclosure: whether angle < eta0 is not decided.
  const auto between = decide_claim9_pair(a, Vec3<Exact>{1, Exact(mpz_class(56), near), 0}, omega0, lo, hi);
  CHECK(between.hypothesis == Claim9Pair::Hypothesis::undecided);
  CHECK(between.conclusion == Verdict::undecided);
  CHECK(decide_claim9_pair(a, Vec3<Exact>{1, 1, 0}, omega0, lo, hi).hypothesis == Claim9Pair::Hypothesis::missed);
  CHECK(decide_claim9_pair(a, Vec3<Exact>{-1, eps, 0}, omega0, lo, hi).hypothesis == Claim9Pair::Hypothesis::missed);
}

TEST_CASE("EMPIRICAL.md statuses on a real study: 9 not_exercised with no sentinel, 15 vacuous, 10-11 bound_only",
          "[claims_triangulation][empirical][status][heavy]") {
  const auto& s = tiny_study();
  EmpiricalOptions o;
  o.claim6_samples = 1;
  const StudySummary sum = summarise_study(s, o);
  INFO("Claim 9: " << empirical_status(sum, 9).text() << "; Theorem: " << empirical_status(sum, 15).text());
  CHECK(sum.c9.pairs > 0);
  CHECK(sum.c9.hypothesis_met == 0);
  CHECK(empirical_status(sum, 9).status == Status::not_exercised);
  CHECK(empirical_status(sum, 15).status == Status::vacuous);
  CHECK_THAT(empirical_status(sum, 15).text(), Catch::Contains(kTheoremBaseline));
  CHECK(empirical_status(sum, 10).status == Status::bound_only);
  CHECK(empirical_status(sum, 11).status == Status::bound_only);
  for (int n : {6, 7, 8}) CHECK(empirical_status(sum, n).status == Status::held_loose);
  // A pair that meets the hypothesis and fails the conclusion makes Claim 9 violated.
  StudySummary met = sum;
  met.c9.hypothesis_met = 2;
  met.c9.conclusion_violated = 1;
  met.c9.sup_log10_ratio_met = 0.3;
  CHECK(empirical_status(met, 9).status == Status::violated);
  // The markdown: the Claim 9 row has no ratio and no gap, and no sentinel anywhere.
  EmpiricalOptions small;
  small.configs = {{Exact(2), Exact(9, 20)}};
  small.n = 300;
  small.random_assignments = 1;
  small.claim6_samples = 1;
  small.plots = false;
  small.seed = s.options.seed;
  const std::string md = empirical_report(small).markdown;
  const auto at = md.find("| 9 pairs with angle qpu < eta0 (the hypothesis): 0 of ");
  REQUIRE(at != std::string::npos);
  const std::string row = md.substr(at, md.find('\n', at) - at);
  INFO(row);
  CHECK_THAT(row, Catch::Contains("| - | log10 eta0"));
  CHECK_THAT(row, Catch::Contains("| - | not_exercised (no sample met the hypothesis"));
  CHECK_THAT(md, !Catch::Contains("1.000 / 1.000 / 1.000"));
  CHECK_THAT(md, !Catch::Contains("180.00"));
  CHECK_THAT(md, Catch::Contains("held_tight if measured / paper constant >= 0.999"));
  CHECK_THAT(md, Catch::Contains("| vacuous (also met by " + kTheoremBaseline));
}

namespace {
/// Squared distances from z to every point of S in the 27 copies of S0 around [0,1)^3 (z is
/// within half a period of x in S0 and N(z) < 1/2, so the two nearest are among them), sorted.
std::vector<Exact> all_distances2(const PeriodicMesh& m, const Vec3<Exact>& z) {
  std::vector<Exact> d;
  for (size_t v = 0; v < m.points.size(); ++v)
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int c = -1; c <= 1; ++c)
          d.push_back(sliverkit::geometry::squared_distance(z, pt(m, static_cast<int>(v), Offset{a, b, c})));
  std::sort(d.begin(), d.end());
  return d;
}
}  // namespace

TEST_CASE("Claim 6: random points of Voronoi cells are in Vor(x), N(z) agrees with brute force, seeded",
          "[claims_triangulation][claim6][heavy]") {
  const auto& s = tiny_study();
  const auto& m = s.delaunay;
  const std::uint64_t seed = sliverkit::testing::test_seed("claim6 Voronoi samples", 11);
  sliverkit::claims::EdgeGraph g(m.points.size());
  add_triangulation_edges(g, m);
  // The centres are a function of the seed: the same seed twice gives the same centres.
  std::vector<std::pair<int, Vec3<Exact>>> a, b;
  for_each_claim6_centre(m, 2, seed, [&](int x, const Vec3<Exact>& z, CentreKind k) {
    if (k == CentreKind::sampled) a.push_back({x, z});
  });
  for_each_claim6_centre(m, 2, seed, [&](int x, const Vec3<Exact>& z, CentreKind k) {
    if (k == CentreKind::sampled) b.push_back({x, z});
  });
  REQUIRE(a.size() == 2 * m.points.size());
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].first == b[i].first);
    CHECK(a[i].second.x == b[i].second.x);
  }
  // A different seed moves the samples.
  size_t moved = 0, i = 0;
  for_each_claim6_centre(m, 2, seed + 1, [&](int, const Vec3<Exact>& z, CentreKind k) {
    if (k == CentreKind::sampled && !(z.x == a[i++].second.x)) ++moved;
  });
  CHECK(moved > a.size() / 2);
  // Brute force on the first samples: x is a nearest point of S to z (the sphere centred at z
  // through x is empty) and N(z), the second-smallest distance, is the neighbour formula.
  Exact brute_max = 0;
  for (size_t k = 0; k < std::min<size_t>(40, a.size()); ++k) {
    const auto& [x, z] = a[k];
    const auto d = all_distances2(m, z);
    CHECK(sliverkit::geometry::squared_distance(z, pt(m, x, Offset{0, 0, 0})) == d[0]);
    const Exact nz2 = claim6_nz2(z, m, x, g);
    CHECK(nz2 == d[1]);
    brute_max = std::max(brute_max, Exact(d[1] / s.nn2[x]));
  }
  CHECK(brute_max > Exact(1, 4));
  // measure_claim6's sampled maximum is at least the brute force over those samples, and equals
  // the maximum of the neighbour formula over all samples.
  const auto r = measure_claim6(m, s.nn2, 2, seed);
  Exact all_max = 0;
  for (const auto& [x, z] : a) all_max = std::max(all_max, Exact(claim6_nz2(z, m, x, g) / s.nn2[x]));
  CHECK(r.max_ratio2_sampled == all_max);
  CHECK(r.max_ratio2_sampled >= brute_max);
}

TEST_CASE("Claim 6: the Voronoi vertices and the vertices of Vor(S \\ x) inside Vor(x) bound N(z) over all of Vor(x)",
          "[claims_triangulation][claim6][heavy]") {
  const auto& s = tiny_study();
  const auto& m = s.delaunay;
  sliverkit::claims::EdgeGraph g(m.points.size());
  add_triangulation_edges(g, m);
  const std::uint64_t seed = sliverkit::testing::test_seed("claim6 cavity bound", 11);
  // Per vertex x: the bound (max over its Voronoi vertices and cavity centres) and the maximum at
  // 200 random points of Vor(x) and the midpoints.
  std::vector<Exact> bound(m.points.size(), Exact(-1)), vertices_only(m.points.size(), Exact(-1)),
      others(m.points.size(), Exact(-1));
  long cavity = 0;
  for_each_claim6_centre(m, 200, seed, [&](int x, const Vec3<Exact>& z, CentreKind k) {
    const Exact ratio2 = claim6_nz2(z, m, x, g) / s.nn2[x];
    if (k == CentreKind::cavity) {
      ++cavity;
      // z is in Vor(x) (x a nearest point of S), and N(z) is its sphere's radius, by brute force.
      const auto d = all_distances2(m, z);
      CHECK(sliverkit::geometry::squared_distance(z, pt(m, x, Offset{0, 0, 0})) <= d[0]);
      CHECK(claim6_nz2(z, m, x, g) == d[1]);
    }
    if (k == CentreKind::voronoi_vertex || k == CentreKind::cavity) bound[x] = std::max(bound[x], ratio2);
    if (k == CentreKind::voronoi_vertex) vertices_only[x] = std::max(vertices_only[x], ratio2);
    if (k == CentreKind::sampled || k == CentreKind::midpoint) others[x] = std::max(others[x], ratio2);
  });
  CHECK(cavity > 0);
  long raised = 0, sampled_above_vertices = 0;
  for (size_t x = 0; x < m.points.size(); ++x) {
    INFO("vertex " << x);
    CHECK(others[x] <= bound[x]);  // no point of Vor(x) tried beats the bound
    if (bound[x] > vertices_only[x]) ++raised;
    if (others[x] > vertices_only[x]) ++sampled_above_vertices;
  }
  // The interior maxima matter: random points alone beat the Voronoi vertices somewhere, and the
  // cavity centres raise the maximum there.
  CHECK(sampled_above_vertices > 0);
  CHECK(raised >= sampled_above_vertices);
}

TEST_CASE("the double and interval filters change nothing: Claims 6, 7, 8 and the Sliver Theorem filtered = exact",
          "[claims_triangulation][filters]") {
  const auto& s = tiny_study();
  const std::uint64_t seed = sliverkit::testing::test_seed("claims_triangulation filters", 5);
  const auto f6 = measure_claim6(s.delaunay, s.nn2, 2, seed, true);
  const auto e6 = measure_claim6(s.delaunay, s.nn2, 2, seed, false);
  CHECK(f6.spheres == e6.spheres);
  CHECK(f6.max_ratio2 == e6.max_ratio2);
  CHECK(f6.max_ratio2_circumcentres == e6.max_ratio2_circumcentres);
  CHECK(f6.max_ratio2_midpoints == e6.max_ratio2_midpoints);
  CHECK(f6.max_ratio2_sampled == e6.max_ratio2_sampled);
  CHECK(f6.max_ratio2_cavity == e6.max_ratio2_cavity);
  CHECK(e6.max_ratio2_midpoints > 0);
  for (const auto& t : s.weighted) {
    INFO(t.label);
    const auto f7 = measure_claim7(t.mesh, true), e7 = measure_claim7(t.mesh, false);
    CHECK(f7.items == e7.items);
    CHECK(f7.max_ratio2 == e7.max_ratio2);
    CHECK(f7.worst == e7.worst);
    const auto f8 = measure_claim8(t.mesh, true), e8 = measure_claim8(t.mesh, false);
    CHECK(f8.items == e8.items);
    CHECK(f8.max_ratio2 == e8.max_ratio2);
    CHECK(f8.worst == e8.worst);
  }
  // Thresholds at and around the measured sigmas of real cells, so the filter must defer to
  // exact arithmetic for some lifetimes.
  const auto ft = measure_sliver_theorem(s, {0.01, 0.05, 0.1}, true);
  const auto et = measure_sliver_theorem(s, {0.01, 0.05, 0.1}, false);
  CHECK(ft.min_sigma2_delaunay == et.min_sigma2_delaunay);
  CHECK(ft.min_sigma2_exuded == et.min_sigma2_exuded);
  REQUIRE(ft.pigeonhole.size() == et.pigeonhole.size());
  for (size_t i = 0; i < ft.pigeonhole.size(); ++i) {
    CHECK(ft.pigeonhole[i].max_subintervals == et.pigeonhole[i].max_subintervals);
    CHECK(ft.pigeonhole[i].mean_covered_fraction == et.pigeonhole[i].mean_covered_fraction);
    CHECK(ft.pigeonhole[i].fully_covered == et.pigeonhole[i].fully_covered);
  }
  // A threshold equal to one lifetime's exact sigma: only the exact path decides "< threshold".
  const auto& tr = s.trajectories[0];
  REQUIRE(!tr.lifetimes.empty());
  std::array<Vec3<Exact>, 4> t;
  for (int i = 0; i < 4; ++i) t[i] = pt(s.delaunay, tr.lifetimes[0].cone[i].v, tr.lifetimes[0].cone[i].o);
  const Exact th2 = sigma2(t);
  CHECK(covered_by_slivers(tr, s.delaunay, th2, true) == covered_by_slivers(tr, s.delaunay, th2, false));
}

TEST_CASE("quantile: nearest rank", "[claims_triangulation][report]") {
  const std::vector<double> v = {5, 1, 4, 2, 3};
  CHECK(quantile(v, 0) == 1);
  CHECK(quantile(v, 0.2) == 1);
  CHECK(quantile(v, 0.21) == 2);
  CHECK(quantile(v, 0.5) == 3);
  CHECK(quantile(v, 0.99) == 5);
  CHECK(quantile(v, 1) == 5);
  CHECK(quantile({}, 0.5) == 0);
}
