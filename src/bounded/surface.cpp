// SPDX-License-Identifier: MIT
// The only translation unit with CGAL's surface readers and Polygon_mesh_processing.
#include "bounded/surface.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

namespace sliverkit::bounded {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using SM = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

std::string xyz(const Vec3<double>& p) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return os.str();
}

SM to_surface_mesh(const Surface& s) {
  std::vector<Point> pts;
  pts.reserve(s.points.size());
  for (const auto& p : s.points) pts.emplace_back(p.x, p.y, p.z);
  std::vector<std::vector<std::size_t>> polys;
  polys.reserve(s.triangles.size());
  for (const auto& t : s.triangles) polys.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  SM sm;
  PMP::polygon_soup_to_polygon_mesh(pts, polys, sm);
  return sm;
}

int find(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

/// The combinatorial checks: indices, degenerate faces, closedness, edge manifoldness,
/// orientation consistency, vertex manifoldness.  Throws SurfaceError.
void check_combinatorics(const Surface& s) {
  const int n = static_cast<int>(s.points.size());
  if (s.triangles.empty()) throw SurfaceError("the surface has no triangles");
  for (int i = 0; i < n; ++i) {
    const auto& p = s.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw SurfaceError("point " + std::to_string(i) + " has a non-finite coordinate");
  }
  {  // duplicate points
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    const auto key = [&](int i) { return std::make_tuple(s.points[i].x, s.points[i].y, s.points[i].z); };
    std::sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
    for (int i = 1; i < n; ++i)
      if (key(order[i]) == key(order[i - 1]))
        throw SurfaceError("points " + std::to_string(std::min(order[i], order[i - 1])) + " and " +
                           std::to_string(std::max(order[i], order[i - 1])) + " coincide at " + xyz(s.points[order[i]]));
  }
  std::vector<char> used(n, 0);
  for (size_t f = 0; f < s.triangles.size(); ++f) {
    const auto& t = s.triangles[f];
    for (int v : t) {
      if (v < 0 || v >= n) throw SurfaceError("triangle " + std::to_string(f) + " has a vertex index out of range");
      used[v] = 1;
    }
    const auto& a = s.points[t[0]];
    const auto& b = s.points[t[1]];
    const auto& c = s.points[t[2]];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
        CGAL::collinear(Point(a.x, a.y, a.z), Point(b.x, b.y, b.z), Point(c.x, c.y, c.z)))
      throw SurfaceError("triangle " + std::to_string(f) + " is degenerate (its vertices are collinear)");
  }
  for (int i = 0; i < n; ++i)
    if (!used[i]) throw SurfaceError("point " + std::to_string(i) + " is not a vertex of any triangle");
  // Each undirected edge must be used by exactly two triangles, in opposite directions.
  std::map<std::pair<int, int>, std::vector<std::pair<int, bool>>> edges;  // (min,max) -> (face, forward)
  for (size_t f = 0; f < s.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = s.triangles[f][k], b = s.triangles[f][(k + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back({static_cast<int>(f), a < b});
    }
  size_t border = 0;
  std::pair<int, int> border_example{-1, -1};
  for (const auto& [e, uses] : edges) {
    if (uses.size() == 1) {
      if (border++ == 0) border_example = e;
    } else if (uses.size() > 2) {
      throw SurfaceError("edge (" + std::to_string(e.first) + ", " + std::to_string(e.second) + ") is non-manifold: " +
                         std::to_string(uses.size()) + " triangles share it");
    } else if (uses[0].second == uses[1].second) {
      throw SurfaceError("triangles " + std::to_string(uses[0].first) + " and " + std::to_string(uses[1].first) +
                         " are inconsistently oriented across edge (" + std::to_string(e.first) + ", " +
                         std::to_string(e.second) + ")");
    }
  }
  if (border > 0)
    throw SurfaceError("the surface is not closed: " + std::to_string(border) + " border edges, e.g. (" +
                       std::to_string(border_example.first) + ", " + std::to_string(border_example.second) + ")");
  // Vertex manifoldness: the triangles around each vertex form one fan (connected through the
  // edges at that vertex).
  std::vector<std::vector<int>> around(n);
  for (size_t f = 0; f < s.triangles.size(); ++f)
    for (int v : s.triangles[f]) around[v].push_back(static_cast<int>(f));
  for (int v = 0; v < n; ++v) {
    const auto& fs = around[v];
    std::vector<int> parent(fs.size());
    std::iota(parent.begin(), parent.end(), 0);
    std::map<int, int> first_with;  // other vertex of an edge at v -> local face
    for (size_t i = 0; i < fs.size(); ++i)
      for (int w : s.triangles[fs[i]]) {
        if (w == v) continue;
        auto [it, fresh] = first_with.emplace(w, static_cast<int>(i));
        if (!fresh) parent[find(parent, static_cast<int>(i))] = find(parent, it->second);
      }
    int fans = 0;
    for (size_t i = 0; i < fs.size(); ++i) fans += find(parent, static_cast<int>(i)) == static_cast<int>(i);
    if (fans != 1)
      throw SurfaceError("vertex " + std::to_string(v) + " is non-manifold: " + std::to_string(fans) +
                         " fans of triangles meet there");
  }
}

}  // namespace

Surface check_surface(Surface s) {
  check_combinatorics(s);
  SM sm = to_surface_mesh(s);
  if (num_faces(sm) != s.triangles.size()) throw SurfaceError("the triangles do not form a polygon mesh");
  std::vector<std::pair<SM::Face_index, SM::Face_index>> pairs;
  PMP::self_intersections(sm, std::back_inserter(pairs));
  if (!pairs.empty()) {
    const int f = static_cast<int>(std::min(pairs[0].first, pairs[0].second));
    const int g = static_cast<int>(std::max(pairs[0].first, pairs[0].second));
    throw SurfaceError("the surface intersects itself: " + std::to_string(pairs.size()) +
                       " pairs of triangles, e.g. triangles " + std::to_string(f) + " and " + std::to_string(g));
  }
  bool flipped = false;
  if (!PMP::does_bound_a_volume(sm)) {
    for (auto& t : s.triangles) std::swap(t[1], t[2]);
    if (!PMP::does_bound_a_volume(to_surface_mesh(s)))
      throw SurfaceError("the surface does not bound a volume (its components are not consistently oriented)");
    flipped = true;
  }
  if (sgn(six_volume(s)) < 0) {  // all faces inward: flip to outward
    for (auto& t : s.triangles) std::swap(t[1], t[2]);
    flipped = !flipped;
  }
  if (flipped) s.reoriented = true;
  return s;
}

Surface read_surface(const std::string& path) {
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t>> polys;
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != "off" && ext != "ply" && ext != "stl" && ext != "obj")
    throw SurfaceError("unsupported surface format '" + path + "' (use .off, .ply, .stl or .obj)");
  {
    std::ifstream probe(path);
    if (!probe) throw SurfaceError("cannot open surface file '" + path + "'");
  }
  bool ok = false;
  try {
    ok = CGAL::IO::read_polygon_soup(path, pts, polys, CGAL::parameters::verbose(false));
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok) throw SurfaceError("cannot read surface file '" + path + "' (malformed " + ext + ")");
  Surface s;
  s.points.reserve(pts.size());
  for (const auto& p : pts) s.points.push_back({p.x(), p.y(), p.z()});
  for (size_t f = 0; f < polys.size(); ++f) {
    if (polys[f].size() != 3)
      throw SurfaceError("face " + std::to_string(f) + " has " + std::to_string(polys[f].size()) +
                         " vertices (triangle meshes only)");
    Triangle t;
    for (int k = 0; k < 3; ++k) {
      if (polys[f][k] >= pts.size()) throw SurfaceError("face " + std::to_string(f) + " has a vertex index out of range");
      t[k] = static_cast<int>(polys[f][k]);
    }
    s.triangles.push_back(t);
  }
  return check_surface(std::move(s));
}

Exact six_volume(const Surface& s) {
  Exact v = 0;
  for (const auto& t : s.triangles) {
    const Vec3<Exact> a{Exact(s.points[t[0]].x), Exact(s.points[t[0]].y), Exact(s.points[t[0]].z)};
    const Vec3<Exact> b{Exact(s.points[t[1]].x), Exact(s.points[t[1]].y), Exact(s.points[t[1]].z)};
    const Vec3<Exact> c{Exact(s.points[t[2]].x), Exact(s.points[t[2]].y), Exact(s.points[t[2]].z)};
    v += geometry::det3(a, b, c);
  }
  return v;
}

std::vector<int> side_of_surface(const Surface& s, const std::vector<Vec3<double>>& queries) {
  const SM sm = to_surface_mesh(s);
  const CGAL::Side_of_triangle_mesh<SM, K> side(sm);
  std::vector<int> out;
  out.reserve(queries.size());
  for (const auto& q : queries) {
    const CGAL::Bounded_side b = side(Point(q.x, q.y, q.z));
    out.push_back(b == CGAL::ON_BOUNDED_SIDE ? 1 : b == CGAL::ON_BOUNDARY ? 0 : -1);
  }
  return out;
}

std::string format_off(const Surface& s) {
  std::ostringstream os;
  os.precision(17);
  os << "OFF\n" << s.points.size() << " " << s.triangles.size() << " 0\n";
  for (const auto& p : s.points) os << p.x << " " << p.y << " " << p.z << "\n";
  for (const auto& t : s.triangles) os << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return os.str();
}

}  // namespace sliverkit::bounded
