// SPDX-License-Identifier: MIT
// make_datasets: the boundary surfaces of the experimental paper's data sets (issues 9, 10),
// built by the kit itself from CGAL (Skin_surface_3 for the Permutahedron, Debian's
// libcgal-demo data for the substitutes of Wheel, ToothA/ToothB, Head, Hog, analytic shapes
// for the test surfaces), remeshed with CGAL's isotropic remeshing, verified with CGAL's
// Polygon_mesh_processing and written as .off.  experiments/DATASETS.md documents every
// parameter; experiments/datasets.sh is the one command.
//
// Usage:
//   make_datasets build --out DIR [--cgal-data DIR] [--only NAME[,NAME...]] [--small]
//       builds the data sets (all, or the listed ones; --small: only the small ones and the
//       test shapes) into DIR/NAME.off and prints one validity report line per surface;
//       --cgal-data is the directory holding the libcgal-demo meshes (pinion.off, pig.off,
//       head.off, blobby.off), default /usr/share/doc/libcgal-dev/data/meshes.
//   make_datasets check FILE...
//       verifies surfaces (any format CGAL reads: OFF, PLY, STL, OBJ) and prints the report.
//   make_datasets list
//       the data sets, one a line: name, source, target vertices.
//   make_datasets remesh IN OUT TARGET [ITERATIONS RELAXATION_STEPS]
//       isotropic remeshing (as build does: 10 iterations, 3 relaxation steps) of a verified
//       surface IN to about TARGET vertices, written to OUT (verify it with check).
//   make_datasets skin W FILE
//       the raw Permutahedron skin surface (squared radius W, shrink 0.5, subdivided once,
//       canonical order; its triangles are poor); build runs this in a fresh process.
//
// Report line (one per surface, key=value, stdout):
//   file=... vertices=V triangles=T components=1 genus=g volume=... area=...
//   rl_min=... rl_avg=... rl_max=... (triangle circumradius / shortest edge, the paper's B row)
//   min_angle=... (smallest triangle angle, degrees) min_dihedral=... max_dihedral=... (interior
//   dihedral angles at the edges, degrees: < 180 convex, > 180 reflex) sharp_edges=n (edges
//   with an interior dihedral angle below 5 degrees) cospherical=k (pairs of adjacent cells of
//   the surface vertices' Delaunay triangulation whose five vertices are cospherical, or four
//   on a hull facet cocircular: 0 means the Delaunay triangulation is unique) [seconds=...]
// A surface that is not a closed, outward oriented, 2-manifold, self-intersection-free triangle
// mesh without degenerate faces is rejected: one line on stderr naming the defect, exit 2.
// Exit 1: a generated surface failed its own verification (a bug, never expected).
//
// Determinism: no clock or address enters the geometry; the only pseudo-random numbers
// (perturbation of the skin centres, ToothA's jitter) come from std::mt19937_64 with fixed
// seeds, mapped to doubles by bit operations; CGAL's isotropic remeshing is sequential and
// deterministic (checked by datasets.sh --verify-determinism: same bytes twice).  Coordinates
// are written with 17 significant digits (round-trip exact).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <set>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Skin_surface_3.h>
#include <CGAL/Skin_surface_polyhedral_items_3.h>
#include <CGAL/mesh_skin_surface_3.h>
#include <CGAL/subdivide_skin_surface_mesh_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Delaunay_triangulation_3.h>

#include "bounded/remesh_features.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using vertex_descriptor = boost::graph_traits<Mesh>::vertex_descriptor;
using halfedge_descriptor = boost::graph_traits<Mesh>::halfedge_descriptor;
using edge_descriptor = boost::graph_traits<Mesh>::edge_descriptor;
using face_descriptor = boost::graph_traits<Mesh>::face_descriptor;

/// Bad input (exit 2, one line naming the defect).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Uniform double in [0, 1) from the top 53 bits (no implementation-defined distribution).
double unit(std::mt19937_64& g) { return double(g() >> 11) * 0x1.0p-53; }

// ---------------------------------------------------------------------------------------------
// Reading and verification
// ---------------------------------------------------------------------------------------------

std::string fmt(double x, int digits = 6) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, x);
  return b;
}

/// Reads a polygon soup and turns it into a triangle mesh, strictly: every polygon a triangle,
/// the soup a 2-manifold polygon mesh (no repair).  Throws InputError naming the defect.
Mesh read_surface_strict(const std::string& file) {
  {
    std::ifstream probe(file);
    if (!probe) throw InputError(file + ": cannot open the file");
  }
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!CGAL::IO::read_polygon_soup(file, points, polygons) || points.empty())
    throw InputError(file + ": not a readable surface (OFF, PLY, STL or OBJ) or empty");
  for (std::size_t i = 0; i < polygons.size(); ++i)
    if (polygons[i].size() != 3)
      throw InputError(file + ": not a triangle mesh (face " + std::to_string(i) + " has " +
                       std::to_string(polygons[i].size()) + " vertices)");
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw InputError(file + ": not a 2-manifold (a non-manifold edge or vertex, or inconsistently oriented faces)");
  Mesh m;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, m);
  return m;
}

struct Report {
  std::size_t vertices = 0, triangles = 0, components = 0;
  long genus = 0;
  double volume = 0, area = 0;
  double rl_min = 0, rl_avg = 0, rl_max = 0, min_angle = 0;
  double min_dihedral = 0, max_dihedral = 0;  ///< interior dihedral angles at the edges, degrees
  std::size_t sharp_edges = 0;                ///< edges with an interior dihedral angle below 5 degrees
  std::size_t cospherical = 0;
  std::string line(const std::string& file) const {
    std::ostringstream o;
    o << "file=" << file << " vertices=" << vertices << " triangles=" << triangles
      << " components=" << components << " genus=" << genus << " volume=" << fmt(volume)
      << " area=" << fmt(area) << " rl_min=" << fmt(rl_min, 4) << " rl_avg=" << fmt(rl_avg, 4)
      << " rl_max=" << fmt(rl_max, 4) << " min_angle=" << fmt(min_angle, 4)
      << " min_dihedral=" << fmt(min_dihedral, 4) << " max_dihedral=" << fmt(max_dihedral, 4)
      << " sharp_edges=" << sharp_edges << " cospherical=" << cospherical;
    return o.str();
  }
};

/// Triangle quality: circumradius over shortest edge (1/sqrt(3) = 0.577 for the equilateral
/// triangle) and the smallest angle in degrees; doubles (a report, not a decision).
std::pair<double, double> triangle_quality(const Point& a, const Point& b, const Point& c) {
  const double la = std::sqrt(CGAL::to_double(CGAL::squared_distance(b, c)));
  const double lb = std::sqrt(CGAL::to_double(CGAL::squared_distance(c, a)));
  const double lc = std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b)));
  const Vector n = CGAL::cross_product(b - a, c - a);
  const double twice_area = std::sqrt(CGAL::to_double(n.squared_length()));
  const double R = la * lb * lc / (2.0 * twice_area);
  const double l = std::min({la, lb, lc});
  // smallest angle is opposite the shortest edge: sin = l / (2R)
  const double ang = std::asin(std::min(1.0, l / (2.0 * R))) * 180.0 / M_PI;
  return {R / l, ang};
}

/// Number of pairs of adjacent cells in the Delaunay triangulation of the vertices whose five
/// vertices are cospherical (for a cell on the hull: four coplanar, cocircular vertices).
std::size_t cospherical_pairs(const Mesh& m) {
  using DT = CGAL::Delaunay_triangulation_3<K>;
  std::vector<Point> pts(m.points().begin(), m.points().end());
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  DT dt;
  for (const Point& p : pts) dt.insert(p);  // one at a time: the result does not depend on a shuffle
  std::size_t n = 0;
  for (auto f = dt.finite_facets_begin(); f != dt.finite_facets_end(); ++f) {
    DT::Cell_handle c = f->first;
    const int i = f->second;
    DT::Cell_handle nb = c->neighbor(i);
    const int j = nb->index(c);
    // test the finite apex against the other side's sphere (or half-space on the hull)
    CGAL::Bounded_side s;
    if (!dt.is_infinite(nb->vertex(j)))
      s = dt.side_of_sphere(c, nb->vertex(j)->point(), false);
    else
      s = dt.side_of_sphere(nb, c->vertex(i)->point(), false);
    if (s == CGAL::ON_BOUNDARY) ++n;
  }
  return n;
}

/// Verifies a closed, outward oriented, 2-manifold, self-intersection-free triangle mesh
/// without degenerate faces; throws InputError naming the first defect found.
Report verify(Mesh& m, const std::string& name) {  // non-const: a temporary property map
  if (m.number_of_faces() == 0) throw InputError(name + ": no faces");
  if (!CGAL::is_triangle_mesh(m)) throw InputError(name + ": not a triangle mesh");
  if (!CGAL::is_valid_polygon_mesh(m)) throw InputError(name + ": not a valid polygon mesh");
  std::size_t border = 0;
  for (halfedge_descriptor h : halfedges(m))
    if (is_border(h, m)) ++border;
  if (border > 0) throw InputError(name + ": not closed (" + std::to_string(border) + " border edges)");
  std::vector<halfedge_descriptor> nm;
  PMP::non_manifold_vertices(m, std::back_inserter(nm));
  if (!nm.empty())
    throw InputError(name + ": not a 2-manifold (" + std::to_string(nm.size()) + " non-manifold vertices)");
  std::size_t degenerate = 0;
  for (face_descriptor f : faces(m))
    if (PMP::is_degenerate_triangle_face(f, m)) ++degenerate;
  if (degenerate > 0)
    throw InputError(name + ": " + std::to_string(degenerate) + " degenerate (zero-area) faces");
  std::vector<std::pair<face_descriptor, face_descriptor>> si;
  PMP::self_intersections(faces(m), m, std::back_inserter(si));
  if (!si.empty()) {
    const auto& [f, g] = si.front();
    throw InputError(name + ": " + std::to_string(si.size()) +
                     " pairs of self-intersecting faces (e.g. faces " + std::to_string(std::size_t(f)) +
                     " and " + std::to_string(std::size_t(g)) + ")");
  }
  Report r;
  r.volume = CGAL::to_double(PMP::volume(m));
  if (!(r.volume > 0) || !PMP::is_outward_oriented(m))
    throw InputError(name + ": not oriented outward (volume " + fmt(r.volume) + ")");
  r.vertices = m.number_of_vertices();
  r.triangles = m.number_of_faces();
  auto fcc = m.add_property_map<face_descriptor, std::size_t>("f:cc", 0).first;
  r.components = PMP::connected_components(m, fcc);
  m.remove_property_map(fcc);
  // Euler: V - E + F = 2 (c - g) per closed orientable surface
  const long chi = long(m.number_of_vertices()) - long(m.number_of_edges()) + long(m.number_of_faces());
  r.genus = (2 * long(r.components) - chi) / 2;
  r.area = CGAL::to_double(PMP::area(m));
  double sum = 0;
  r.rl_min = 1e300;
  r.min_angle = 180;
  for (face_descriptor f : faces(m)) {
    halfedge_descriptor h = halfedge(f, m);
    const auto [rl, ang] = triangle_quality(m.point(source(h, m)), m.point(target(h, m)),
                                            m.point(target(next(h, m), m)));
    r.rl_min = std::min(r.rl_min, rl);
    r.rl_max = std::max(r.rl_max, rl);
    r.min_angle = std::min(r.min_angle, ang);
    sum += rl;
  }
  r.rl_avg = sum / double(r.triangles);
  // Interior dihedral angle at each edge (issue 16: the crease exception): the angle between
  // the two triangles measured inside the domain; below 180 at a convex edge, above at a
  // reflex one.  phi = the angle between the outward normals; theta = 180 - phi where the far
  // vertex of the second triangle is on the inner side of the first, else 180 + phi.
  r.min_dihedral = 360;
  r.max_dihedral = 0;
  for (auto e : edges(m)) {
    const halfedge_descriptor h = halfedge(e, m), o = opposite(h, m);
    const Point &a = m.point(source(h, m)), &b = m.point(target(h, m));
    const Point &c = m.point(target(next(h, m), m)), &d = m.point(target(next(o, m), m));
    const Vector n1 = CGAL::cross_product(b - a, c - a), n2 = CGAL::cross_product(a - b, d - b);
    const double cr = std::sqrt(CGAL::to_double(CGAL::cross_product(n1, n2).squared_length()));
    const double phi = std::atan2(cr, CGAL::to_double(n1 * n2)) * 180 / M_PI;
    // abc is outward: d on the inner side of its plane iff abcd is negatively oriented
    const bool convex = CGAL::orientation(a, b, c, d) != CGAL::POSITIVE;
    const double theta = convex ? 180 - phi : 180 + phi;
    r.min_dihedral = std::min(r.min_dihedral, theta);
    r.max_dihedral = std::max(r.max_dihedral, theta);
    if (theta < 5) ++r.sharp_edges;
  }
  r.cospherical = cospherical_pairs(m);
  return r;
}

/// Writes the mesh as OFF, vertices in index order, 17 significant digits.
void write_off(const Mesh& m, const std::string& file) {
  const std::string tmp = file + ".tmp";
  {
    std::FILE* out = std::fopen(tmp.c_str(), "w");
    if (!out) throw std::runtime_error(file + ": cannot write");
    std::map<vertex_descriptor, std::size_t> index;  // the mesh is compacted: identity, kept general
    std::fprintf(out, "OFF\n%zu %zu 0\n", std::size_t(m.number_of_vertices()), std::size_t(m.number_of_faces()));
    std::size_t k = 0;
    for (vertex_descriptor v : vertices(m)) {
      const Point& p = m.point(v);
      std::fprintf(out, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
      index[v] = k++;
    }
    for (face_descriptor f : faces(m)) {
      halfedge_descriptor h = halfedge(f, m);
      std::fprintf(out, "3 %zu %zu %zu\n", index[source(h, m)], index[target(h, m)],
                   index[target(next(h, m), m)]);
    }
    if (std::fclose(out) != 0) throw std::runtime_error(file + ": cannot write");
  }
  if (std::rename(tmp.c_str(), file.c_str()) != 0) throw std::runtime_error(file + ": cannot rename");
}

/// The mesh rebuilt in a canonical order: vertices sorted by coordinates, each triangle rotated
/// to start at its smallest index, triangles sorted.  CGAL's skin mesher enumerates in an
/// order that varies from run to run (handles compared by address); the remeshing, which
/// depends on the order, starts from this canonical copy.
Mesh canonical(const Mesh& m) {
  std::vector<vertex_descriptor> vs(vertices(m).begin(), vertices(m).end());
  std::sort(vs.begin(), vs.end(), [&](vertex_descriptor a, vertex_descriptor b) { return m.point(a) < m.point(b); });
  std::map<vertex_descriptor, std::size_t> rank;
  for (std::size_t i = 0; i < vs.size(); ++i) rank[vs[i]] = i;
  std::vector<std::array<std::size_t, 3>> tris;
  for (face_descriptor f : faces(m)) {
    halfedge_descriptor h = halfedge(f, m);
    std::array<std::size_t, 3> t{rank[source(h, m)], rank[target(h, m)], rank[target(next(h, m), m)]};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    tris.push_back(t);
  }
  std::sort(tris.begin(), tris.end());
  Mesh c;
  std::vector<vertex_descriptor> nv;
  for (vertex_descriptor v : vs) nv.push_back(c.add_vertex(m.point(v)));
  for (const auto& t : tris)
    if (c.add_face(nv[t[0]], nv[t[1]], nv[t[2]]) == Mesh::null_face())
      throw std::runtime_error("canonical: the mesh is not a 2-manifold");
  return c;
}

// ---------------------------------------------------------------------------------------------
// Sources
// ---------------------------------------------------------------------------------------------

/// The skin surface of the 24 permutations of (1,2,3,4) (experimental paper, Table 1).
/// Centres: p in R^4 with x1+..+x4 = 10, mapped to 3D by the orthonormal basis
///   u1 = (1,-1,0,0)/sqrt2, u2 = (1,1,-2,0)/sqrt6, u3 = (1,1,1,-3)/sqrt12 of that plane,
///   relative to its centre (2.5,2.5,2.5,2.5); neighbouring centres are sqrt2 apart.
/// Weights (squared radii) w (data sets: 0.4, and 1.44 for permutahedron_shell), shrink factor
/// 0.5 (DATASETS.md: why 0.4).  The 24 centres are cospherical and the
/// subdivision asserts on that degeneracy: each coordinate is moved by 1e-4 * (2u - 1),
/// u uniform in [0,1) from std::mt19937_64(seed 20240509).  Then mesh_skin_surface_3 and
/// one subdivide_skin_surface_mesh_3.
Mesh permutahedron_skin(double weight, double shrink) {
  using Traits = CGAL::Skin_surface_traits_3<K>;
  using Skin = CGAL::Skin_surface_3<Traits>;
  using WP = Skin::Weighted_point;
  using BP = Skin::Bare_point;
  using Poly = CGAL::Polyhedron_3<K, CGAL::Skin_surface_polyhedral_items_3<Skin>>;
  std::array<int, 4> perm{1, 2, 3, 4};
  const double s2 = std::sqrt(2.0), s6 = std::sqrt(6.0), s12 = std::sqrt(12.0);
  std::mt19937_64 rng(20240509);
  std::vector<WP> balls;
  do {
    const double x[4] = {perm[0] - 2.5, perm[1] - 2.5, perm[2] - 2.5, perm[3] - 2.5};
    double c[3] = {(x[0] - x[1]) / s2, (x[0] + x[1] - 2 * x[2]) / s6,
                   (x[0] + x[1] + x[2] - 3 * x[3]) / s12};
    for (double& ci : c) ci += 1e-4 * (2 * unit(rng) - 1);
    balls.emplace_back(BP(c[0], c[1], c[2]), weight);
  } while (std::next_permutation(perm.begin(), perm.end()));
  Skin skin(balls.begin(), balls.end(), shrink);
  Poly p;
  CGAL::mesh_skin_surface_3(skin, p);
  CGAL::subdivide_skin_surface_mesh_3(skin, p);
  Mesh m;
  CGAL::copy_face_graph(p, m);
  return canonical(m);
}

/// Axis-aligned cube [0,1]^3, 12 triangles, outward.
Mesh cube_mesh() {
  Mesh m;
  std::vector<vertex_descriptor> v;
  for (int i = 0; i < 8; ++i) v.push_back(m.add_vertex(Point(i & 1, (i >> 1) & 1, (i >> 2) & 1)));
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    m.add_face(v[f[0]], v[f[1]], v[f[2]]);
    m.add_face(v[f[0]], v[f[2]], v[f[3]]);
  }
  return m;
}

/// Unit sphere as a subdivided icosahedron (level 4: 2562 vertices), vertices on the sphere.
/// Remeshing projects onto these flat facets, so the final vertices are not cospherical.
Mesh sphere_mesh() {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Point> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                          {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::size_t, 3>> f = {
      {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
      {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  auto normalize = [](const Point& a) {
    const double n = std::sqrt(a.x() * a.x() + a.y() * a.y() + a.z() * a.z());
    return Point(a.x() / n, a.y() / n, a.z() / n);
  };
  for (Point& a : p) a = normalize(a);
  for (int level = 0; level < 4; ++level) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      p.push_back(normalize(CGAL::midpoint(p[a], p[b])));
      return mid[key] = p.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> g;
    for (const auto& tr : f) {
      const std::size_t ab = midpoint(tr[0], tr[1]), bc = midpoint(tr[1], tr[2]), ca = midpoint(tr[2], tr[0]);
      g.push_back({tr[0], ab, ca});
      g.push_back({tr[1], bc, ab});
      g.push_back({tr[2], ca, bc});
      g.push_back({ab, bc, ca});
    }
    f = std::move(g);
  }
  Mesh m;
  std::vector<vertex_descriptor> v;
  for (const Point& a : p) v.push_back(m.add_vertex(a));
  for (const auto& tr : f) m.add_face(v[tr[0]], v[tr[1]], v[tr[2]]);
  return m;
}

/// Torus, major radius 1, minor radius 0.4, as a 60 x 24 parametric grid (quads split along
/// one diagonal); remeshing makes the triangulation irregular.
Mesh torus_mesh() {
  const int nu = 60, nv = 24;
  const double R = 1.0, r = 0.4;
  Mesh m;
  std::vector<vertex_descriptor> v;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, w = 2 * M_PI * j / nv;
      v.push_back(m.add_vertex(Point((R + r * std::cos(w)) * std::cos(u),
                                     (R + r * std::cos(w)) * std::sin(u), r * std::sin(w))));
    }
  auto id = [&](int i, int j) { return v[std::size_t(((i % nu) * nv) + (j % nv))]; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      m.add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return m;
}

/// A libcgal-demo mesh, repaired into a closed, outward, 2-manifold triangle mesh: polygon
/// soup repair (duplicate points/polygons), orientation, triangulation of polygons, stitching
/// of duplicated borders, holes filled by a refined flat patch (triangulate_and_refine_hole), the largest
/// connected component kept, outward orientation.  Every step is reported on stderr.
Mesh repaired_input(const std::string& file, std::string& log) {
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  {
    std::ifstream probe(file);
    if (!probe) throw InputError(file + ": cannot open the file (is libcgal-demo installed and its data.tar.gz extracted?)");
  }
  if (!CGAL::IO::read_polygon_soup(file, points, polygons) || points.empty())
    throw InputError(file + ": not a readable surface");
  const std::size_t v0 = points.size(), f0 = polygons.size();
  PMP::repair_polygon_soup(points, polygons);
  const bool oriented = PMP::orient_polygon_soup(points, polygons);
  Mesh m;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, m);
  PMP::triangulate_faces(m);
  const std::size_t stitched = PMP::stitch_borders(m);
  std::vector<halfedge_descriptor> holes;
  PMP::extract_boundary_cycles(m, std::back_inserter(holes));
  std::size_t filled_faces = 0;
  for (halfedge_descriptor h : holes) {
    std::vector<face_descriptor> nf;
    std::vector<vertex_descriptor> nv;
    PMP::triangulate_and_refine_hole(m, h, std::back_inserter(nf), std::back_inserter(nv));
    filled_faces += nf.size();
  }
  const std::size_t removed_cc = PMP::keep_largest_connected_components(m, 1);
  m.collect_garbage();
  if (CGAL::to_double(PMP::volume(m)) < 0) PMP::reverse_face_orientations(m);
  m = canonical(m);
  std::ostringstream o;
  o << file << ": " << v0 << " vertices, " << f0 << " polygons; soup "
    << (oriented ? "oriented" : "oriented with duplicated non-manifold vertices") << "; "
    << stitched << " stitched, " << holes.size() << " holes filled (" << filled_faces
    << " faces), " << removed_cc << " small components removed -> " << m.number_of_vertices()
    << " vertices, " << m.number_of_faces() << " triangles";
  log = o.str();
  return m;
}

// ---------------------------------------------------------------------------------------------
// Remeshing
// ---------------------------------------------------------------------------------------------

struct RemeshParams {
  std::size_t target_vertices = 0;
  double sharp_angle = 0;  ///< > 0: edges whose dihedral deviates more are kept as polylines
  unsigned iterations = 10;
  unsigned relaxation_steps = 3;
};

struct RemeshResult {
  Mesh mesh;
  double edge_length = 0;
  std::size_t sharp_edges = 0, corners = 0;
};

/// One isotropic remeshing of `input` (a copy) at edge length h, sharp edges kept
/// (src/bounded/remesh_features.hpp, the rule `sliverkit mesh --remesh` uses too).
RemeshResult remesh_once(const Mesh& input, double h, const RemeshParams& p) {
  RemeshResult r;
  r.mesh = input;
  r.edge_length = h;
  const auto kept = sliverkit::bounded::remesh_keeping_features(r.mesh, h, p.sharp_angle, p.iterations,
                                                                p.relaxation_steps);
  r.sharp_edges = kept.sharp_edges;
  r.corners = kept.corners;
  return r;
}

/// Isotropic remeshing to about p.target_vertices: a first edge length from the area
/// (2V equilateral triangles of edge h cover A: h = sqrt(2A / (sqrt3 V))), then corrections
/// h *= sqrt(V_measured / V_target), remeshing the input again each time, until the count is
/// within 3% of the target (at most 4 remeshings; the last one is kept).
RemeshResult remesh_to_target(const Mesh& input, const RemeshParams& p, std::string& log) {
  const double area = CGAL::to_double(PMP::area(input));
  double h = std::sqrt(2 * area / (std::sqrt(3.0) * double(p.target_vertices)));
  std::ostringstream o;
  o << "isotropic remeshing (" << p.iterations << " iterations, " << p.relaxation_steps
    << " relaxation steps";
  RemeshResult r;
  for (int round = 0; round < 4; ++round) {
    if (round > 0) h *= std::sqrt(double(r.mesh.number_of_vertices()) / double(p.target_vertices));
    r = remesh_once(input, h, p);
    if (round == 0 && p.sharp_angle > 0)
      o << ", sharp edges > " << fmt(p.sharp_angle) << " deg kept: " << r.sharp_edges << " edges, "
        << r.corners << " corners";
    o << (round == 0 ? "): " : "; ") << "h " << fmt(h) << " -> " << r.mesh.number_of_vertices();
    if (std::abs(double(r.mesh.number_of_vertices()) / double(p.target_vertices) - 1) < 0.03) break;
  }
  o << " vertices (target " << p.target_vertices << ")";
  log = o.str();
  return r;
}

/// Every face keeps the orientation of its normal (no triangle folded over by a vertex move).
bool same_orientation(const Mesh& before, const Mesh& after) {
  for (face_descriptor f : faces(after))
    if (PMP::compute_face_normal(f, before) * PMP::compute_face_normal(f, after) <= 0) return false;
  return true;
}

/// The cube's vertices jittered within the cube's surface: a coordinate within 1e-9 of 0 or 1
/// is snapped to it (the six face planes exactly); corners stay, a vertex on an edge moves
/// along it, a vertex on a face moves in it, by at most 0.15 h (h the remeshing edge length),
/// uniform from std::mt19937_64(seed 0xC0BE).  Removes the remeshed cube's exactly
/// cospherical (dyadic) configurations.
Mesh cube_jittered(const Mesh& good, double h, std::string& log) {
  Mesh m = good;
  std::mt19937_64 rng(0xC0BE);
  for (vertex_descriptor v : vertices(m)) {
    double c[3] = {m.point(v).x(), m.point(v).y(), m.point(v).z()};
    bool fixed[3];
    int nfixed = 0;
    for (double& x : c) {
      const int i = int(&x - c);
      fixed[i] = std::abs(x) < 1e-9 || std::abs(x - 1) < 1e-9;
      if (fixed[i]) x = std::abs(x) < 1e-9 ? 0.0 : 1.0, ++nfixed;
    }
    const double a = 0.15 * h * unit(rng), phi = 2 * M_PI * unit(rng);
    if (nfixed == 2) {
      for (int i = 0; i < 3; ++i)
        if (!fixed[i]) c[i] += (2 * unit(rng) - 1) * 0.15 * h;
    } else if (nfixed == 1) {
      int k = 0;
      for (int i = 0; i < 3; ++i)
        if (!fixed[i]) c[i] += a * (k++ == 0 ? std::cos(phi) : std::sin(phi));
    }
    m.point(v) = Point(c[0], c[1], c[2]);
  }
  if (!same_orientation(good, m)) throw std::runtime_error("cube jitter folded a triangle");
  log = "jittered within the faces and along the edges by <= 0.15 h";
  return m;
}

/// ToothA from ToothB: the same vertex count and connectivity, a poorer triangulation.  Vertex
/// after vertex (in index order, std::mt19937_64(seed)): a move in the tangent plane (vertex
/// normal from PMP) by amplitude * (mean length of the incident edges) * u in the direction at
/// angle 2 pi u', onto the closest point of the surface being remeshed (AABB tree); the move is
/// halved (twice at most, else the vertex stays) while one of its incident triangles would
/// tilt by more than 60 degrees from its ToothB normal, become degenerate or get r/l > 3.5
/// (the paper's ToothA has max r/l 3.40), or while it would put a vertex inside the equator
/// sphere of a triangle nearby (three rings; CGAL's exact side_of_bounded_sphere): ToothA
/// stays a protected boundary like ToothB (the paper's ToothA and ToothB have the same vertex
/// count in their B rows: neither needed splitting).  Without that check, bisection of the
/// unprotected triangles cascaded at a few spots (edges down to 1e-2 of the mean).  If the
/// result is
/// still not a valid surface (a self-intersection), the amplitude is halved (at most 4 times).
Mesh jittered(const Mesh& good, const Mesh& surface, double amplitude, std::uint64_t seed,
              std::string& log) {
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  Tree tree(faces(surface).first, faces(surface).second, surface);
  tree.accelerate_distance_queries();
  auto face_ok = [&](const Mesh& m, face_descriptor f) {
    const Vector a = PMP::compute_face_normal(f, good);
    halfedge_descriptor h = halfedge(f, m);
    const Point &p = m.point(source(h, m)), &q = m.point(target(h, m)), &r = m.point(target(next(h, m), m));
    if (CGAL::collinear(p, q, r)) return false;
    const Vector n = CGAL::cross_product(q - p, r - p);
    return a * n > 0.5 * std::sqrt(n.squared_length())  // a is a unit vector
           && triangle_quality(p, q, r).first <= 3.5;
  };
  for (int attempt = 0; attempt < 5; ++attempt, amplitude /= 2) {
    Mesh m = good;
    std::mt19937_64 rng(seed);
    std::size_t shortened = 0, kept = 0;
    for (vertex_descriptor v : vertices(m)) {
      const Vector n = PMP::compute_vertex_normal(v, m);
      // a tangent basis (t1, t2) of n
      const Vector a = std::abs(n.x()) < 0.6 ? Vector(1, 0, 0) : Vector(0, 1, 0);
      Vector t1 = CGAL::cross_product(n, a);
      t1 = t1 / std::sqrt(t1.squared_length());
      const Vector t2 = CGAL::cross_product(n, t1);
      double mean = 0;
      int deg = 0;
      for (halfedge_descriptor h : CGAL::halfedges_around_target(v, m)) {
        mean += std::sqrt(CGAL::squared_distance(m.point(v), m.point(source(h, m))));
        ++deg;
      }
      mean /= deg;
      // the vertices within three rings of v, and the faces they span
      std::set<vertex_descriptor> ring{v};
      for (int k = 0; k < 3; ++k) {
        std::vector<vertex_descriptor> grow(ring.begin(), ring.end());
        for (vertex_descriptor u : grow)
          for (vertex_descriptor w : CGAL::vertices_around_target(u, m)) ring.insert(w);
      }
      std::set<face_descriptor> near_faces;
      for (vertex_descriptor u : ring)
        for (face_descriptor g : CGAL::faces_around_target(halfedge(u, m), m))
          if (g != Mesh::null_face()) near_faces.insert(g);
      const auto protected_near = [&]() {
        for (face_descriptor g : near_faces) {
          halfedge_descriptor h = halfedge(g, m);
          const vertex_descriptor a = source(h, m), b = target(h, m), c = target(next(h, m), m);
          const bool incident_to_v = a == v || b == v || c == v;
          for (vertex_descriptor u : ring) {
            if (u == a || u == b || u == c || (!incident_to_v && u != v)) continue;
            if (CGAL::side_of_bounded_sphere(m.point(a), m.point(b), m.point(c), m.point(u)) ==
                CGAL::ON_BOUNDED_SIDE)
              return false;
          }
        }
        return true;
      };
      const double r = amplitude * mean * unit(rng), phi = 2 * M_PI * unit(rng);
      const Point p0 = m.point(v);
      bool ok = false;
      for (int tries = 0; tries < 3 && !ok; ++tries) {
        const double f = std::ldexp(1.0, -tries);
        m.point(v) = tree.closest_point(p0 + f * r * (std::cos(phi) * t1 + std::sin(phi) * t2));
        ok = true;
        for (face_descriptor g : CGAL::faces_around_target(halfedge(v, m), m))
          if (g != Mesh::null_face() && !face_ok(m, g)) ok = false;
        if (ok && !protected_near()) ok = false;
        if (ok && tries > 0) ++shortened;
      }
      if (!ok) {
        m.point(v) = p0;
        ++kept;
      }
    }
    if (!same_orientation(good, m)) continue;
    try {
      verify(m, "jittered");
    } catch (const InputError& e) {
      continue;
    }
    log = "tangential jitter amplitude " + fmt(amplitude) + " x local mean edge length (seed " +
          std::to_string(seed) + "), projected onto the surface; " + std::to_string(shortened) +
          " moves shortened, " + std::to_string(kept) + " vertices kept in place";
    return m;
  }
  throw std::runtime_error("jittered: no valid surface after 5 attempts");
}

// ---------------------------------------------------------------------------------------------
// The data sets
// ---------------------------------------------------------------------------------------------

struct Spec {
  std::string name;     ///< output file stem
  std::string source;   ///< skin | cube | sphere | torus | a libcgal-demo file | jitter:<name>
  std::string paper;    ///< which data set of the paper it stands for
  bool small;           ///< built by --small
  RemeshParams remesh;  ///< target 0: no remeshing
  double jitter = 0;    ///< for jitter:<name>
};

std::vector<Spec> specs() {
  auto rp = [](std::size_t n, double sharp = 0, unsigned iterations = 10) {
    RemeshParams p;
    p.target_vertices = n;
    p.sharp_angle = sharp;
    p.iterations = iterations;
    return p;
  };
  return {
      {"cube", "cube", "test shape", true, rp(600, 60)},
      {"sphere", "sphere", "test shape", true, rp(1000)},
      {"torus", "torus", "test shape", true, rp(1500)},
      {"permutahedron_small", "skin:0.4", "Permutahedron (Table 1), small", true, rp(2000)},
      // 15 iterations: with 10, one patch stayed poor (r/l 2.71, smallest angle 10.6 deg) and
      // its equator spheres held neighbouring vertices; bisecting them cascaded (5 offending
      // triangles, thousands of splits).  With 15: r/l at most 0.90, nothing to protect.
      {"permutahedron", "skin:0.4", "Permutahedron (Table 1)", false, rp(14287, 0, 15)},
      {"permutahedron_shell", "skin:1.44", "Permutahedron with the issue's radius^2 1.44 (a shell)", false, rp(14287)},
      {"wheel_small", "pinion.off", "Wheel (Table 2), small", true, rp(2000, 60)},
      {"wheel", "pinion.off", "Wheel (Table 2)", false, rp(11525, 60)},
      {"toothB_small", "blobby.off", "ToothB (Table 3), small", true, rp(2000)},
      {"toothA_small", "jitter:toothB_small", "ToothA (Table 3), small", true, {}, 0.45},
      {"toothB", "blobby.off", "ToothB (Table 3)", false, rp(13453)},
      {"toothA", "jitter:toothB", "ToothA (Table 3)", false, {}, 0.45},
      {"head_small", "head.off", "Head (Table 4), small", true, rp(3000)},
      {"head", "head.off", "Head (Table 4)", false, rp(33970)},
      {"hog_small", "pig.off", "Hog (Table 5), small", true, rp(2000)},
      {"hog", "pig.off", "Hog (Table 5)", false, rp(13474)},
  };
}

struct Built {
  Mesh surface;  ///< the surface that was remeshed (for jitter:)
  Mesh mesh;
};

/// The raw skin surface computed by a fresh process (`make_datasets skin W FILE`) and read back.
/// In one long process the remeshed skin varied with what had been built before it (the same
/// command with another --out gave other bytes); a fresh process followed by remeshing the file
/// is reproducible (checked: same bytes with different earlier allocations).
Mesh skin_in_fresh_process(double weight, const std::string& out) {
  const std::string file = out + "/.skin-" + fmt(weight) + ".off";
  const std::string w = fmt(weight, 17);
  char self[] = "/proc/self/exe";
  std::vector<char*> args = {self, const_cast<char*>("skin"), const_cast<char*>(w.c_str()),
                             const_cast<char*>(file.c_str()), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, self, nullptr, nullptr, args.data(), environ) != 0)
    throw std::runtime_error("cannot start the skin surface process");
  int st = 0;
  if (waitpid(pid, &st, 0) != pid || !WIFEXITED(st) || WEXITSTATUS(st) != 0)
    throw std::runtime_error("the skin surface process failed");
  Mesh m = read_surface_strict(file);
  std::remove(file.c_str());
  return m;
}

struct SkinParams {
  double weight = 1.44, shrink = 0.5;
};

int cmd_build(const std::string& out, const std::string& data, const std::vector<std::string>& only,
              bool small_only) {
  std::map<std::string, Built> done;
  std::map<std::string, Mesh> skin_cache;
  const std::vector<Spec> all = specs();
  // what to build: the selection plus what jitter: needs
  std::vector<std::string> wanted;
  for (const Spec& s : all) {
    if (!only.empty() && std::find(only.begin(), only.end(), s.name) == only.end()) continue;
    if (only.empty() && small_only && !s.small) continue;
    wanted.push_back(s.name);
  }
  for (const std::string& w : only)
    if (std::none_of(all.begin(), all.end(), [&](const Spec& s) { return s.name == w; }))
      throw InputError("unknown data set '" + w + "' (make_datasets list)");
  int status = 0;
  for (const Spec& s : all) {
    const bool needed_by_jitter = std::any_of(all.begin(), all.end(), [&](const Spec& t) {
      return std::find(wanted.begin(), wanted.end(), t.name) != wanted.end() && t.source == "jitter:" + s.name;
    });
    const bool want = std::find(wanted.begin(), wanted.end(), s.name) != wanted.end();
    if (!want && !needed_by_jitter) continue;
    const auto t0 = Clock::now();
    std::string log_in, log_remesh;
    Built b;
    if (s.source.rfind("jitter:", 0) == 0) {
      const Built& base = done.at(s.source.substr(7));
      b.surface = base.surface;
      b.mesh = jittered(base.mesh, base.surface, s.jitter, 0x70074A, log_remesh);
      log_in = "from " + s.source.substr(7);
    } else {
      if (s.source.rfind("skin:", 0) == 0) {
        SkinParams skin;
        skin.weight = std::stod(s.source.substr(5));
        if (!skin_cache.count(s.source)) skin_cache[s.source] = skin_in_fresh_process(skin.weight, out);
        b.surface = skin_cache[s.source];
        const long chi = long(b.surface.number_of_vertices()) - long(b.surface.number_of_edges()) +
                         long(b.surface.number_of_faces());
        log_in = "skin surface of 24 balls (radius^2 " + fmt(skin.weight) + ", shrink " + fmt(skin.shrink) +
                 "), subdivided once: " + std::to_string(b.surface.number_of_vertices()) + " vertices, " +
                 std::to_string(b.surface.number_of_faces()) + " triangles, Euler characteristic " +
                 std::to_string(chi);
        if (CGAL::to_double(PMP::volume(b.surface)) < 0) PMP::reverse_face_orientations(b.surface);
      } else if (s.source == "cube") {
        b.surface = cube_mesh();
      } else if (s.source == "sphere") {
        b.surface = sphere_mesh();
      } else if (s.source == "torus") {
        b.surface = torus_mesh();
      } else {
        b.surface = repaired_input(data + "/" + s.source, log_in);
      }
      if (log_in.empty()) log_in = s.source + ": " + std::to_string(b.surface.number_of_vertices()) + " vertices (analytic)";
      RemeshResult rr = remesh_to_target(b.surface, s.remesh, log_remesh);
      b.mesh = std::move(rr.mesh);
      if (s.source == "cube") {
        std::string lj;
        b.mesh = cube_jittered(b.mesh, rr.edge_length, lj);
        log_remesh += "; " + lj;
      }
    }
    const double secs = seconds_since(t0);
    if (want) {
      std::cerr << s.name << ": " << log_in << "; " << log_remesh << "\n";
      try {
        const Report r = verify(b.mesh, s.name);
        const std::string file = out + "/" + s.name + ".off";
        write_off(b.mesh, file);
        std::cout << r.line(file) << " seconds=" << fmt(secs, 3) << std::endl;
      } catch (const InputError& e) {
        std::cerr << "make_datasets: generated surface failed verification: " << e.what() << "\n";
        status = 1;
      }
    }
    done.emplace(s.name, std::move(b));
  }
  return status;
}

int cmd_check(const std::vector<std::string>& files) {
  for (const std::string& f : files) {
    Mesh m = read_surface_strict(f);
    std::cout << verify(m, f).line(f) << std::endl;
  }
  return 0;
}

void usage() {
  std::cerr << "usage: make_datasets build --out DIR [--cgal-data DIR] [--only NAME,...] [--small]\n"
               "       make_datasets check FILE...\n"
               "       make_datasets remesh IN OUT TARGET [ITERATIONS RELAXATION_STEPS]\n"
               "       make_datasets skin W FILE\n"
               "       make_datasets list\n";
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) {
      usage();
      return 2;
    }
    const std::string cmd = argv[1];
    if (cmd == "list") {
      for (const Spec& s : specs())
        std::cout << s.name << " source=" << s.source << " target_vertices=" << s.remesh.target_vertices
                  << " small=" << (s.small ? "yes" : "no") << " paper=\"" << s.paper << "\"\n";
      return 0;
    }
    if (cmd == "skin") {  // the raw (canonical, unremeshed) skin surface, used by build
      if (argc != 4) throw InputError("skin: W FILE");
      Mesh m = permutahedron_skin(std::stod(argv[2]), 0.5);
      write_off(m, argv[3]);
      return 0;
    }
    if (cmd == "remesh") {  // isotropic remeshing of one verified surface to about TARGET vertices
      if (argc != 5 && argc != 7) throw InputError("remesh: IN OUT TARGET [ITERATIONS RELAXATION_STEPS]");
      Mesh in = read_surface_strict(argv[2]);
      RemeshParams p;
      p.target_vertices = std::size_t(std::atol(argv[4]));
      if (argc == 7) {
        p.iterations = unsigned(std::atol(argv[5]));
        p.relaxation_steps = unsigned(std::atol(argv[6]));
      }
      std::string log;
      Mesh m = remesh_to_target(in, p, log).mesh;
      std::cerr << log << "\n";
      write_off(m, argv[3]);
      return 0;
    }
    if (cmd == "check") {
      if (argc < 3) throw InputError("check: no file given");
      return cmd_check(std::vector<std::string>(argv + 2, argv + argc));
    }
    if (cmd == "build") {
      std::string out, data = "/usr/share/doc/libcgal-dev/data/meshes";
      std::vector<std::string> only;
      bool small = false;
      for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
          if (i + 1 >= argc) throw InputError(a + " needs a value");
          return argv[++i];
        };
        if (a == "--out") out = value();
        else if (a == "--cgal-data") data = value();
        else if (a == "--small") small = true;
        else if (a == "--only") {
          std::stringstream ss(value());
          for (std::string n; std::getline(ss, n, ',');)
            if (!n.empty()) only.push_back(n);
        } else throw InputError("unknown option " + a);
      }
      if (out.empty()) throw InputError("build: --out DIR is required");
      return cmd_build(out, data, only, small);
    }
    throw InputError("unknown command '" + cmd + "' (build, check, list)");
  } catch (const InputError& e) {
    std::cerr << "make_datasets: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "make_datasets: error: " << e.what() << "\n";
    return 1;
  }
}
