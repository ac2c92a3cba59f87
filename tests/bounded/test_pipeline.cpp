// SPDX-License-Identifier: MIT
// The bounded pipeline B -> I -> R -> X (issue: bounded domains): exact validation on a cube,
// a sphere and a torus; the meshes against CGAL triangulations rebuilt from scratch (an
// independent recount; this also checks bounded/delaunay); the boundary limits by brute
// force; determinism; X+.  Protection is in test_protection.cpp, surface checks in
// test_surface.cpp.
#include "bounded/delaunay.hpp"
#include "bounded/pipeline.hpp"
#include "bounded/protection.hpp"
#include "bounded/surface.hpp"
#include "bounded/surfaces.hpp"
#include "support/seed.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

using namespace sliverkit;
using bounded::Surface;
using geometry::Exact;

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

std::set<std::array<int, 4>> cell_set(const triangulation::PeriodicMesh& m) {
  std::set<std::array<int, 4>> s;
  for (const auto& c : m.cells) {
    auto k = c.vertex;
    std::sort(k.begin(), k.end());
    s.insert(k);
  }
  return s;
}

/// Generalized winding number of the closed surface around x (Van Oosterom-Strackee solid
/// angles): 1 inside, 0 outside, for x away from the surface.
double winding_number(const Surface& s, const geometry::Vec3<double>& x) {
  double total = 0;
  for (const auto& t : s.triangles) {
    const auto a = s.points[t[0]] - x, b = s.points[t[1]] - x, c = s.points[t[2]] - x;
    const double la = std::sqrt(squared_norm(a)), lb = std::sqrt(squared_norm(b)), lc = std::sqrt(squared_norm(c));
    const double num = geometry::det3(a, b, c);
    const double den = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb;
    total += 2 * std::atan2(num, den);
  }
  return total / (4 * std::acos(-1.0));
}

/// The cells inside the boundary of CGAL's regular triangulation of the weighted points,
/// rebuilt from scratch; inside = centroid inside by Side_of_triangle_mesh.
std::set<std::array<int, 4>> cgal_inside_cells(const Surface& boundary, const triangulation::PeriodicMesh& m) {
  using RT = CGAL::Regular_triangulation_3<K>;
  RT rt;
  std::map<RT::Vertex_handle, int> index;
  for (size_t i = 0; i < m.points.size(); ++i) {
    const auto& p = m.points[i];
    const auto v = rt.insert(RT::Weighted_point(RT::Bare_point(p.x, p.y, p.z), m.weights[i]));
    index[v] = static_cast<int>(i);
  }
  REQUIRE(rt.number_of_vertices() == m.points.size());
  std::vector<std::array<int, 4>> cells;
  std::vector<geometry::Vec3<double>> centroids;
  for (auto c = rt.finite_cells_begin(); c != rt.finite_cells_end(); ++c) {
    std::array<int, 4> k;
    geometry::Vec3<double> g{0, 0, 0};
    for (int i = 0; i < 4; ++i) {
      k[i] = index.at(c->vertex(i));
      g = g + 0.25 * m.points[k[i]];
    }
    std::sort(k.begin(), k.end());
    cells.push_back(k);
    centroids.push_back(g);
  }
  // CGAL's triangulation also has cells outside the domain so flat (a split point on its edge,
  // 6V ~ 1e-21) that their rounded centroid falls inside: those are left out (ours has no
  // flat cell: it would show up in only_ours).
  const auto side = bounded::side_of_surface(boundary, centroids);
  std::set<std::array<int, 4>> in;
  for (size_t i = 0; i < cells.size(); ++i) {
    const auto& c = cells[i];
    const auto& P = m.points;
    double l2 = 0;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) l2 = std::max(l2, squared_norm(P[c[a]] - P[c[b]]));
    if (std::abs(geometry::det3(P[c[1]] - P[c[0]], P[c[2]] - P[c[0]], P[c[3]] - P[c[0]])) < 1e-9 * l2 * std::sqrt(l2))
      continue;  // flat: its rounded centroid may fall on either side of the surface
    const double w = winding_number(boundary, centroids[i]);
    CHECK((side[i] > 0) == (w > 0.5));     // two oracles agree
    if (side[i] > 0) in.insert(cells[i]);
  }
  return in;
}

bounded::PipelineResult run(const Surface& s, std::uint64_t seed = 1,
                            exudation::Check check = exudation::Check::cross) {
  bounded::PipelineOptions o;
  o.seed = seed;
  o.check = check;
  return bounded::run_pipeline(bounded::check_surface(s), o);
}

void require_valid(const bounded::PipelineResult& r) {
  INFO("I: " << r.valid_I.regular.first_problem << " R: " << r.valid_R.regular.first_problem
             << " X: " << r.valid_X.regular.first_problem);
  CHECK(r.protection.unprotected == 0);
  CHECK(r.initial.label_disagreements == 0);
  CHECK(r.valid_I.ok());
  CHECK(r.valid_R.ok());
  CHECK(r.valid_X.ok());
  CHECK(r.limits.violations == 0);
  CHECK(r.limits.weight_property_violations == 0);
  CHECK(r.exude.counters.exact_invariant_violations == 0);
  CHECK(r.ok());
  // Counts: interior + next to the boundary = all, bins sum to the counts.
  for (const auto* st : {&r.stats_I, &r.stats_R, &r.stats_X}) {
    CHECK(st->interior.tetrahedra + st->boundary.tetrahedra == st->all.tetrahedra);
    long bins = 0;
    for (long c : st->boundary.zeta_true_bins.count) bins += c;
    CHECK(bins == st->boundary.tetrahedra - st->boundary.degenerate);
  }
}

Exact power(const geometry::Vec3<double>& x, const geometry::Sphere<Exact>& s) {
  const geometry::Vec3<Exact> d{Exact(x.x) - s.point.x, Exact(x.y) - s.point.y, Exact(x.z) - s.point.z};
  return Exact(squared_norm(d) - s.weight);
}

}  // namespace

TEST_CASE("bounded: cube and sphere and torus pass every exact check of I R and X", "[bounded]") {
  const auto seed = testing::test_seed("bounded pipeline");
  SECTION("unit cube (12 triangles, all corners cospherical: ties)") { require_valid(run(testing::box(1, 1, 1), seed)); }
  SECTION("jittered icosphere") {
    const auto r = run(testing::icosphere(3, seed), seed);
    require_valid(r);
    CHECK(r.refine.inserted > 0);
    // double proposes, exact decides: disagreements are rare, and every one is logged
    CHECK(r.exude.counters.mismatches() * 100 <= r.exude.counters.total());
    CHECK(r.exude.log.size() == std::min<size_t>(100, r.exude.counters.mismatches()));
    CHECK(r.stats_X.all.zeta_true.min.value > r.stats_R.all.zeta_true.min.value);
  }
  SECTION("jittered torus") {
    const auto r = run(testing::torus(40, 16, seed), seed);
    require_valid(r);
    CHECK(r.I.mesh.cells.size() < r.initial.finite_cells);  // a non-convex domain: cells removed
    CHECK(r.exude.counters.mismatches() * 100 <= r.exude.counters.total());
    CHECK(r.exude.log.size() == std::min<size_t>(100, r.exude.counters.mismatches()));
  }
}

TEST_CASE("bounded: I R and X equal CGAL's triangulations rebuilt from scratch and restricted to the domain",
          "[bounded]") {
  const auto seed = testing::test_seed("bounded vs CGAL");
  for (const Surface& s : {testing::icosphere(3, seed), testing::torus(40, 16, seed)}) {
    const auto r = run(s, seed);
    REQUIRE(r.ok());
    for (const auto* m : {&r.I.mesh, &r.R.mesh, &r.X.mesh}) {
      const auto ours = cell_set(*m), cgal = cgal_inside_cells(r.boundary, *m);
      std::vector<std::array<int, 4>> only_ours, only_cgal;
      std::set_difference(ours.begin(), ours.end(), cgal.begin(), cgal.end(), std::back_inserter(only_ours));
      std::set_difference(cgal.begin(), cgal.end(), ours.begin(), ours.end(), std::back_inserter(only_cgal));
      INFO("ours " << ours.size() << ", CGAL's " << cgal.size() << ", only ours " << only_ours.size()
                   << ", only CGAL's " << only_cgal.size());
      CHECK(only_ours.empty());
      CHECK(only_cgal.empty());
    }
    CHECK(r.X.mesh.cells.size() != r.R.mesh.cells.size());  // exudation changed the mesh
  }
}

TEST_CASE("bounded: boundary limits and the Weight Property hold exactly for every vertex (brute force)",
          "[bounded][heavy]") {
  const auto seed = testing::test_seed("bounded limits");
  const auto r = run(testing::torus(40, 16, seed), seed);
  REQUIRE(r.ok());
  const auto& m = r.X.mesh;
  std::vector<geometry::Sphere<Exact>> spheres;
  for (const auto& t : r.boundary.triangles) spheres.push_back(bounded::equator_sphere(m.points, t));
  const Exact w0 = Exact(0.45) * Exact(0.45);
  size_t pumped = 0, at_limit = 0;
  for (size_t v = 0; v < m.points.size(); ++v) {
    const Exact w(m.weights[v]);
    REQUIRE(sgn(w) >= 0);
    if (sgn(w) == 0) continue;
    ++pumped;
    Exact n2 = -1;
    for (size_t u = 0; u < m.points.size(); ++u) {
      if (u == v) continue;
      const Exact d = power(m.points[v], {{Exact(m.points[u].x), Exact(m.points[u].y), Exact(m.points[u].z)}, Exact(0)});
      if (n2 < 0 || d < n2) n2 = d;
    }
    REQUIRE(w <= w0 * n2);
    Exact closest = -1;
    for (size_t t = 0; t < spheres.size(); ++t) {
      const auto& tr = r.boundary.triangles[t];
      if (tr[0] == static_cast<int>(v) || tr[1] == static_cast<int>(v) || tr[2] == static_cast<int>(v)) continue;
      const Exact p = power(m.points[v], spheres[t]);
      REQUIRE(p >= w);
      if (closest < 0 || p < closest) closest = p;
    }
    at_limit += closest >= 0 && closest < w0 * n2 ? 1 : 0;
  }
  CHECK(pumped > 0);
  INFO("vertices whose limit is a protecting sphere: " << at_limit << ", pipeline says " << r.limits.capped_by_boundary);
  CHECK(r.limits.changed == pumped);
}

TEST_CASE("bounded: same input and seed give the same weights bit for bit and the same cells", "[bounded][heavy]") {
  const auto seed = testing::test_seed("bounded determinism");
  const Surface s = testing::torus(40, 16, seed);
  const auto a = run(s, seed), b = run(s, seed);
  REQUIRE(a.X.mesh.weights.size() == b.X.mesh.weights.size());
  for (size_t i = 0; i < a.X.mesh.weights.size(); ++i)
    REQUIRE(std::memcmp(&a.X.mesh.weights[i], &b.X.mesh.weights[i], sizeof(double)) == 0);
  CHECK(cell_set(a.X.mesh) == cell_set(b.X.mesh));
  CHECK(cell_set(a.R.mesh) == cell_set(b.R.mesh));
  // the exact-only path decides the same weights as cross (exact decides in both)
  const auto e = run(s, seed, exudation::Check::exact);
  CHECK(e.X.mesh.weights == a.X.mesh.weights);
}

TEST_CASE("bounded: shifted protecting spheres pass through their triangle, hold no vertex, and only raise inner-side limits",
          "[bounded][heavy]") {
  const auto seed = testing::test_seed("bounded shifted spheres");
  const auto r = run(testing::torus(40, 16, seed), seed);
  REQUIRE(r.ok());
  const auto& P = r.R.mesh.points;
  bounded::EquatorSpheres eq(P, r.R.boundary), sh(P, r.R.boundary);
  const auto rep = sh.shift_outward();
  INFO("shifted " << rep.shifted << " of " << rep.triangles << ", mean shift " << rep.mean_shift);
  CHECK(rep.triangles == r.R.boundary.size());
  CHECK(rep.shifted > 0);
  size_t raised = 0;
  for (size_t t = 0; t < r.R.boundary.size(); ++t) {
    const auto& tr = r.R.boundary[t];
    const auto& s0 = eq.sphere(static_cast<int>(t));
    const auto& s1 = sh.sphere(static_cast<int>(t));
    for (int k = 0; k < 3; ++k) REQUIRE(sgn(power(P[tr[k]], s1)) == 0);  // through a, b, c
    CHECK(s1.weight <= 2 * s0.weight);                                     // radius at most sqrt 2 R
    const geometry::Vec3<Exact> a{Exact(P[tr[0]].x), Exact(P[tr[0]].y), Exact(P[tr[0]].z)};
    const auto ex = [](const geometry::Vec3<double>& p) { return geometry::Vec3<Exact>{Exact(p.x), Exact(p.y), Exact(p.z)}; };
    const auto n = cross(ex(P[tr[1]]) - a, ex(P[tr[2]]) - a);
    const double reach = 3 * std::sqrt(s1.weight.get_d()) + 1e-12;
    const geometry::Vec3<double> c{s1.point.x.get_d(), s1.point.y.get_d(), s1.point.z.get_d()};
    for (size_t v = 0; v < P.size(); ++v) {
      if (static_cast<int>(v) == tr[0] || static_cast<int>(v) == tr[1] || static_cast<int>(v) == tr[2]) continue;
      if (squared_norm(P[v] - c) > reach * reach) continue;  // far outside both spheres
      const Exact p0 = power(P[v], s0), p1 = power(P[v], s1);
      REQUIRE(sgn(p1) > 0);  // still empty
      const Exact side = dot(n, ex(P[v]) - s0.point);
      if (sgn(side) < 0) {
        REQUIRE(p1 >= p0);  // inner side: the limit only grows
        raised += p1 > p0;
      } else {
        REQUIRE(p1 * 2 >= p0);  // outer side: keeps at least half
      }
    }
  }
  CHECK(raised > 0);
}

TEST_CASE("bounded: X+ (shifted spheres, beyond the paper) validates exactly and keeps its own limits", "[bounded][heavy]") {
  const auto seed = testing::test_seed("bounded X+");
  bounded::PipelineOptions o;
  o.seed = seed;
  o.boundary_aware = true;
  const auto r = bounded::run_pipeline(bounded::check_surface(testing::torus(40, 16, seed)), o);
  REQUIRE(r.X_plus);
  const auto& x = *r.X_plus;
  INFO("X+: " << x.valid.regular.first_problem);
  CHECK(x.valid.ok());
  CHECK(x.limits.violations == 0);
  CHECK(x.limits.weight_property_violations == 0);
  CHECK(r.ok());
  CHECK(x.shift.shifted > 0);
  // The paper's X is the same as without X+ (X+ runs after it, on a copy of R).
  bounded::PipelineOptions p = o;
  p.boundary_aware = false;
  const auto q = bounded::run_pipeline(bounded::check_surface(testing::torus(40, 16, seed)), p);
  CHECK(q.X.mesh.weights == r.X.mesh.weights);
  // Brute force: every positive weight is below the power to every non-incident shifted sphere.
  bounded::EquatorSpheres sh(r.R.mesh.points, r.R.boundary);
  sh.shift_outward();
  const auto& m = x.mesh.mesh;
  size_t pumped = 0;
  for (size_t v = 0; v < m.points.size(); ++v) {
    const Exact w(m.weights[v]);
    if (sgn(w) == 0) continue;
    ++pumped;
    for (size_t t = 0; t < r.R.boundary.size(); ++t) {
      const auto& tr = r.R.boundary[t];
      if (tr[0] == static_cast<int>(v) || tr[1] == static_cast<int>(v) || tr[2] == static_cast<int>(v)) continue;
      REQUIRE(power(m.points[v], sh.sphere(static_cast<int>(t))) >= w);
    }
  }
  CHECK(pumped > 0);
  CHECK(x.mesh.mesh.weights != r.X.mesh.weights);  // the limits changed something
}

TEST_CASE("bounded: a protected 45-degree wedge (ties at its corners) runs through I R X and validates", "[bounded]") {
  require_valid(run(testing::wedge(45)));
}
