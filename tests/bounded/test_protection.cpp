// SPDX-License-Identifier: MIT
// bounded/protection: splits until every equator sphere is empty and every boundary triangle
// is a face of the Delaunay triangulation (experimental paper, Section 2); ties mended by
// coplanar flips (boxes, sharp wedges); the split cap.
#include "bounded/delaunay.hpp"
#include "bounded/pipeline.hpp"
#include "bounded/protection.hpp"
#include "bounded/surface.hpp"
#include "bounded/surfaces.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <map>
#include <random>

using namespace sliverkit;
using bounded::Surface;

TEST_CASE("bounded: protection splits until every equator sphere is empty and every triangle is a face",
          "[bounded]") {
  const auto seed = testing::test_seed("bounded protection");
  // A coarse torus tube: many equator spheres reach vertices across the tube.
  Surface s = bounded::check_surface(testing::torus(40, 16, seed));
  const size_t before = bounded::unprotected_triangles(s.points, s.triangles).size();
  REQUIRE(before > 0);
  const auto rep = bounded::protect(s, 100000, bounded::delaunay_missing_faces);
  INFO(rep.summary());
  CHECK(rep.initial_unprotected == before);
  CHECK(rep.splits > 0);
  CHECK(rep.unprotected == 0);
  CHECK(bounded::unprotected_triangles(s.points, s.triangles).empty());
  CHECK(bounded::delaunay_missing_faces(s).empty());
  // A 45-degree wedge: ties at its corners, missing faces split.
  Surface w = bounded::check_surface(testing::wedge(45));
  CHECK(bounded::protect(w, 1000, bounded::delaunay_missing_faces).unprotected == 0);
}

namespace {

/// A box of dimensions d whose six faces are k x k grids of squares, each square split by the
/// diagonal `diagonal(face, i, j)` chooses (0: from its first corner, 1: the other), outward
/// oriented.  Every square's four corners are cocircular: the Delaunay triangulation of the
/// vertices breaks each tie its own way, which need not be the surface's diagonal.
template <class Choice>
Surface gridded_box(std::array<double, 3> d, int k, Choice diagonal) {
  Surface s;
  std::map<std::array<int, 3>, int> index;  // grid coordinates (0..k per axis) -> vertex
  const auto vertex = [&](std::array<int, 3> g) {
    auto [it, fresh] = index.emplace(g, static_cast<int>(s.points.size()));
    const auto at = [&](int axis) { return g[axis] == k ? d[axis] : d[axis] * g[axis] / k; };  // faces at exactly 0 and d
    if (fresh) s.points.push_back({at(0), at(1), at(2)});
    return it->second;
  };
  int face = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side, ++face) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // (u, v, axis) right-handed
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) {
          std::array<int, 4> q;
          const int corner[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
          for (int c = 0; c < 4; ++c) {
            std::array<int, 3> g{};
            g[axis] = side * k, g[u] = corner[c][0], g[v] = corner[c][1];
            q[c] = vertex(g);
          }
          if (side == 0) std::swap(q[1], q[3]);  // outward: -axis
          if (diagonal(face, i, j) == 0) {
            s.triangles.push_back({q[0], q[1], q[2]});
            s.triangles.push_back({q[0], q[2], q[3]});
          } else {
            s.triangles.push_back({q[0], q[1], q[3]});
            s.triangles.push_back({q[1], q[2], q[3]});
          }
        }
    }
  return s;
}

/// Every triangle of s lies in a face plane of the box [0, d]: the geometry of the box surface.
bool on_box_faces(const Surface& s, std::array<double, 3> d) {
  const auto coordinate = [&](int v, int axis) { return axis == 0 ? s.points[v].x : axis == 1 ? s.points[v].y : s.points[v].z; };
  for (const auto& t : s.triangles) {
    bool in_a_face = false;
    for (int axis = 0; axis < 3; ++axis)
      for (double c : {0.0, d[axis]})
        in_a_face = in_a_face || (coordinate(t[0], axis) == c && coordinate(t[1], axis) == c && coordinate(t[2], axis) == c);
    if (!in_a_face) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("bounded: ties of coplanar triangles are flipped to the Delaunay triangulation's choice, not split",
          "[bounded]") {
  // Issue 16: CGAL's fandisk-box.off (a box, 12 triangles) hit the split cap: midpoints of
  // cocircular squares make new cocircular squares, each tie a missing face.  Flipping the
  // diagonal of a coplanar pair to the one the Delaunay triangulation chose protects every
  // box with no split and leaves its geometry as it was.
  const std::array<double, 3> d{1.3, 0.7, 1.1};
  size_t flips = 0;
  for (int choice = 0; choice < 64; ++choice) {
    INFO("diagonals " << choice);
    Surface s = bounded::check_surface(gridded_box(d, 1, [&](int face, int, int) { return (choice >> face) & 1; }));
    const auto rep = bounded::protect(s, 1000, bounded::delaunay_missing_faces);
    INFO(rep.summary());
    CHECK(rep.unprotected == 0);
    CHECK(rep.splits == 0);
    CHECK(s.points.size() == 8);
    CHECK(bounded::delaunay_missing_faces(s).empty());
    CHECK(on_box_faces(s, d));
    CHECK_NOTHROW(bounded::check_surface(s));
    flips += rep.flips;
  }
  CHECK(flips > 0);  // some diagonals disagreed with the tie breaking
  // Finer grids, random diagonals: many ties, still no split.
  const auto seed = testing::test_seed("bounded tie flips");
  std::mt19937_64 rng(seed);
  for (int k : {2, 3, 5}) {
    std::vector<int> bits(6 * k * k);
    for (int& b : bits) b = static_cast<int>(rng() & 1);
    Surface s = bounded::check_surface(gridded_box(d, k, [&](int face, int i, int j) { return bits[(face * k + i) * k + j]; }));
    const size_t n = s.points.size();
    const auto rep = bounded::protect(s, 10000, bounded::delaunay_missing_faces);
    INFO("k " << k << ": " << rep.summary());
    CHECK(rep.unprotected == 0);
    CHECK(rep.splits == 0);
    CHECK(s.points.size() == n);
    CHECK(bounded::delaunay_missing_faces(s).empty());
    CHECK(on_box_faces(s, d));
    CHECK_NOTHROW(bounded::check_surface(s));
  }
}

TEST_CASE("bounded: Lawson flips make the input's planar regions Delaunay first, geometry unchanged", "[bounded]") {
  // A gridded box whose face-interior vertices are jittered within their face (seeded) and
  // whose squares take random diagonals: many coplanar pairs are not locally Delaunay.
  const std::array<double, 3> d{1.3, 0.7, 1.1};
  const auto seed = testing::test_seed("bounded planar flips");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  const int k = 4;
  std::vector<int> bits(6 * k * k);
  for (int& b : bits) b = static_cast<int>(rng() & 1);
  Surface s = gridded_box(d, k, [&](int face, int i, int j) { return bits[(face * k + i) * k + j]; });
  for (auto& p : s.points) {
    double* c[3] = {&p.x, &p.y, &p.z};
    int on_faces = 0;
    for (int axis = 0; axis < 3; ++axis) on_faces += (*c[axis] == 0 || *c[axis] == d[axis]) ? 1 : 0;
    if (on_faces != 1) continue;  // box edges and corners stay
    for (int axis = 0; axis < 3; ++axis)
      if (*c[axis] != 0 && *c[axis] != d[axis]) *c[axis] += u(rng) * d[axis] / k;
  }
  s = bounded::check_surface(std::move(s));
  const size_t before = bounded::unprotected_triangles(s.points, s.triangles).size();
  const size_t n = s.points.size();
  const auto rep = bounded::protect(s, 10000, bounded::delaunay_missing_faces);
  INFO(rep.summary());
  CHECK(rep.planar_flips > 0);
  CHECK(rep.initial_unprotected < before);
  CHECK(rep.unprotected == 0);
  CHECK(on_box_faces(s, d));
  CHECK_NOTHROW(bounded::check_surface(s));
  CHECK(bounded::delaunay_missing_faces(s).empty());
  if (rep.splits == 0) CHECK(s.points.size() == n);
}

TEST_CASE("bounded: sharp wedges are protected by tie flips, no split, and mesh", "[bounded]") {
  // Issue 16: the 5-degree wedge used to hit the split cap; its offences were all ties (the
  // cocircular corners of its rectangular sides), and bisection of a tie makes new ties.
  for (double degrees : {5.0, 1.0, 0.2}) {
    INFO(degrees << " degrees");
    Surface s = bounded::check_surface(testing::wedge(degrees));
    const auto rep = bounded::protect(s, 300, bounded::delaunay_missing_faces);
    INFO(rep.summary());
    CHECK(rep.unprotected == 0);
    CHECK(rep.splits == 0);
    CHECK(rep.flips > 0);
    bounded::PipelineOptions o;
    o.max_splits = 300;
    const auto r = bounded::run_pipeline(bounded::check_surface(testing::wedge(degrees)), o);
    CHECK(r.ok());  // I, R and X validated exactly, no limit or Weight Property violation
  }
}

TEST_CASE("bounded: the split cap stops protection and the report says so", "[bounded]") {
  const auto seed = testing::test_seed("bounded protection cap");
  Surface s = bounded::check_surface(testing::torus(40, 16, seed));
  const auto rep = bounded::protect(s, 10, bounded::delaunay_missing_faces);
  CHECK(rep.unprotected > 0);
  CHECK(rep.capped);
  CHECK(rep.splits >= 10);
  CHECK(rep.summary().find("split cap reached") != std::string::npos);
  bounded::PipelineOptions o;
  o.max_splits = 10;
  CHECK_THROWS_AS(bounded::run_pipeline(bounded::check_surface(testing::torus(40, 16, seed)), o), bounded::SurfaceError);
}

TEST_CASE("bounded: BoxGrid returns a superset, with boxes far larger than the grid", "[bounded]") {
  // Issue 16: the equator sphere of a needle triangle can be 10^5 times the model; a query or
  // an insertion then looped over (2R/h)^3 cells.  Large boxes go to a list every query visits.
  const auto seed = testing::test_seed("bounded grid");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  bounded::BoxGrid grid(0.05);
  std::vector<bounded::Box> boxes;
  for (int i = 0; i < 400; ++i) {
    const geometry::Vec3<double> c{u(rng), u(rng), u(rng)};
    // radii from 0 to 10^6: most small, some enormous
    const double r = i % 50 == 0 ? std::pow(10.0, 6 * (u(rng) + 1) / 2) : std::abs(u(rng)) * 0.1;
    boxes.push_back({{c.x - r, c.y - r, c.z - r}, {c.x + r, c.y + r, c.z + r}});
    grid.insert(i, boxes.back());
  }
  const auto meets = [](const bounded::Box& a, const bounded::Box& b) {
    return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y && a.lo.z <= b.hi.z &&
           b.lo.z <= a.hi.z;
  };
  for (int q = 0; q < 300; ++q) {
    const geometry::Vec3<double> c{u(rng), u(rng), u(rng)};
    const double r = q % 30 == 0 ? 1e7 : std::abs(u(rng)) * 0.2;
    const bounded::Box b{{c.x - r, c.y - r, c.z - r}, {c.x + r, c.y + r, c.z + r}};
    std::vector<int> seen(boxes.size(), 0);
    grid.query(b, [&](int id) { ++seen[id]; });
    for (size_t i = 0; i < boxes.size(); ++i) {
      INFO("seed " << seed << " query " << q << " box " << i);
      CHECK(seen[i] <= 1);  // once at most
      if (meets(boxes[i], b)) CHECK(seen[i] == 1);
    }
  }
}

TEST_CASE("bounded: pencil protection: fewer splits than equator spheres, every protecting sphere empty, valid",
          "[bounded][heavy]") {
  // Issue 16: a triangle whose equator sphere holds a vertex may have another empty sphere
  // through it (centre moved along the normal); protection with pencil spheres splits only
  // triangles with none.  Checked by brute force over every vertex, exactly.  (It is no cure
  // for every thin part: a torus tube 0.08 thick under triangles three times longer still
  // cascades with either kind of sphere.)
  const auto seed = testing::test_seed("bounded pencil");
  for (const Surface& input : {bounded::check_surface(testing::torus(40, 16, seed)),
                               bounded::check_surface(testing::wedge(45))}) {
    Surface eq = input, pe = input;
    const auto re = bounded::protect(eq, 100000, bounded::delaunay_missing_faces);
    const auto rp = bounded::protect(pe, 100000, bounded::delaunay_missing_faces, {},
                                     bounded::ProtectingSphere::pencil);
    INFO("seed " << seed << "\n" << re.summary() << "\n" << rp.summary());
    REQUIRE(re.unprotected == 0);
    REQUIRE(rp.unprotected == 0);
    CHECK(rp.splits <= re.splits);
    CHECK(bounded::delaunay_missing_faces(pe).empty());
    // every protecting sphere passes through its triangle and has no vertex inside
    const bounded::EquatorSpheres spheres(pe.points, pe.triangles, bounded::ProtectingSphere::pencil);
    CHECK(spheres.pencil_spheres() == rp.pencil_protected);
    for (size_t t = 0; t < pe.triangles.size(); ++t) {
      const auto& s = spheres.sphere(static_cast<int>(t));
      const auto& tr = pe.triangles[t];
      for (size_t v = 0; v < pe.points.size(); ++v) {
        const auto& p = pe.points[v];
        const geometry::Exact dx = geometry::Exact(p.x) - s.point.x, dy = geometry::Exact(p.y) - s.point.y,
                              dz = geometry::Exact(p.z) - s.point.z;
        const geometry::Exact power = dx * dx + dy * dy + dz * dz - s.weight;
        if (static_cast<int>(v) == tr[0] || static_cast<int>(v) == tr[1] || static_cast<int>(v) == tr[2])
          CHECK(sgn(power) == 0);
        else if (sgn(power) < 0)  // ties (a vertex on an equator sphere) are left to tie breaking
          FAIL("triangle " << t << ": vertex " << v << " inside its protecting sphere");
      }
    }
    // the whole pipeline validates exactly with them
    bounded::PipelineOptions o;
    o.protecting = bounded::ProtectingSphere::pencil;
    const auto r = bounded::run_pipeline(input, o);
    CHECK(r.ok());
    CHECK(r.limits.violations == 0);
  }
  // the coarse torus: some equator spheres hold a vertex, and pencil spheres protect some of them
  Surface torus = bounded::check_surface(testing::torus(40, 16, seed));
  REQUIRE(!bounded::unprotected_triangles(torus.points, torus.triangles).empty());
  const auto rp = bounded::protect(torus, 100000, bounded::delaunay_missing_faces, {}, bounded::ProtectingSphere::pencil);
  CHECK(rp.pencil_protected > 0);
}
