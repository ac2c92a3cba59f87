// SPDX-License-Identifier: MIT
#include "bounded/remesh.hpp"
#include "bounded/remesh_features.hpp"
#include "resources/memory_budget.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace sliverkit::bounded {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using SM = CGAL::Surface_mesh<Point>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<SM>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

/// Vertices and faces in the surface's order (vertex i is SM vertex i).
SM mesh_of(const Surface& s) {
  SM m;
  for (const auto& p : s.points) m.add_vertex(Point(p.x, p.y, p.z));
  for (const auto& t : s.triangles)
    if (m.add_face(SM::Vertex_index(t[0]), SM::Vertex_index(t[1]), SM::Vertex_index(t[2])) == SM::null_face())
      throw SurfaceError("remeshing: the surface is not a 2-manifold (a triangle could not be added)");
  return m;
}

Surface surface_of(const SM& m) {
  Surface s;
  s.points.reserve(m.number_of_vertices());
  for (const auto v : m.vertices()) s.points.push_back({m.point(v).x(), m.point(v).y(), m.point(v).z()});
  for (const auto f : m.faces()) {
    Triangle t{};
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(m.halfedge(f), m)) {
      if (k == 3) throw SurfaceError("remeshing produced a face that is not a triangle");
      t[k++] = static_cast<int>(v.idx());
    }
    if (k != 3) throw SurfaceError("remeshing produced a face that is not a triangle");
    s.triangles.push_back(t);
  }
  return s;
}

double mean_edge_length(const Surface& s) {
  double sum = 0;
  size_t n = 0;
  for (const auto& t : s.triangles)
    for (int i = 0; i < 3; ++i) {
      const int a = t[i], b = t[(i + 1) % 3];
      if (a > b) continue;  // a closed surface has each edge once as (a < b)
      sum += std::sqrt(squared_norm(s.points[b] - s.points[a]));
      ++n;
    }
  return n > 0 ? sum / double(n) : 0;
}

/// The largest distance from a vertex or a face centroid of `from` to the surface of `tree`.
double max_distance_to(const SM& from, const Tree& tree) {
  double d2 = 0;
  for (const auto v : from.vertices()) d2 = std::max(d2, tree.squared_distance(from.point(v)));
  for (const auto f : from.faces()) {
    double c[3] = {0, 0, 0};
    for (const auto v : CGAL::vertices_around_face(from.halfedge(f), from)) {
      c[0] += from.point(v).x() / 3;
      c[1] += from.point(v).y() / 3;
      c[2] += from.point(v).z() / 3;
    }
    d2 = std::max(d2, tree.squared_distance(Point(c[0], c[1], c[2])));
  }
  return std::sqrt(d2);
}

std::string fmt(double x) {
  std::ostringstream os;
  os.precision(4);
  os << x;
  return os.str();
}

}  // namespace

std::string RemeshReport::summary() const {
  std::ostringstream os;
  os << "remeshed (--remesh: CGAL's isotropic remeshing, not the surface as given): " << input_vertices
     << " vertices, " << input_triangles << " triangles -> " << vertices << " vertices, " << triangles
     << " triangles at edge length " << fmt(edge_length)
     << (edge_factor > 0 ? " (" + fmt(edge_factor) + " x the input's mean edge length)" : std::string()) << "; " << sharp_edges << " sharp edges (normals over "
     << fmt(sharp_angle) << " deg apart) kept, " << corners << " corners fixed; distance to the input up to "
     << fmt(max_distance) << " (" << fmt(bbox_diagonal > 0 ? max_distance / bbox_diagonal : 0)
     << " of the bounding box diagonal), volume changed by " << fmt(100 * volume_change) << "%; " << fmt(seconds)
     << " s";
  return os.str();
}

Surface remesh(const Surface& input, const RemeshOptions& o, RemeshReport& r) {
  if (!std::isfinite(o.edge_length) || o.edge_length < 0)
    throw SurfaceError("remeshing: the edge length must be a finite number >= 0 (0: the edge factor times the input's mean edge length)");
  if (!std::isfinite(o.edge_factor) || o.edge_factor <= 0)
    throw SurfaceError("remeshing: the edge factor must be a finite number > 0");
  if (!std::isfinite(o.sharp_angle) || o.sharp_angle < 0 || o.sharp_angle >= 180)
    throw SurfaceError("remeshing: the sharp angle must be in [0, 180) degrees");
  if (o.iterations == 0) throw SurfaceError("remeshing: at least one iteration is needed");
  const auto t0 = std::chrono::steady_clock::now();
  r = RemeshReport{};
  r.input_vertices = input.points.size();
  r.input_triangles = input.triangles.size();
  r.edge_length = o.edge_length > 0 ? o.edge_length : o.edge_factor * mean_edge_length(input);
  r.sharp_angle = o.sharp_angle;
  r.edge_factor = o.edge_length > 0 ? 0 : o.edge_factor;
  r.iterations = o.iterations;
  r.relaxation_steps = o.relaxation_steps;
  // The remeshed surface's size from the input's area (isotropic triangles of edge h cover
  // sqrt(3)/4 h^2 each, with half as many vertices as triangles), checked against the memory
  // budget before CGAL allocates it: a tiny edge length is an error, not an exhausted machine.
  double area = 0;
  for (const auto& t : input.triangles) {
    const auto n = cross(input.points[t[1]] - input.points[t[0]], input.points[t[2]] - input.points[t[0]]);
    area += std::sqrt(squared_norm(n)) / 2;
  }
  const double expected = 2 * area / (std::sqrt(3.0) * r.edge_length * r.edge_length);
  resources::check_memory("the remeshed surface, estimated from its area",
                          static_cast<size_t>(std::min(expected, 1e15)), resources::PeakPerVertex::bounded_mesh);
  const SM before = mesh_of(input);
  SM after = before;
  const FeatureCounts kept =
      remesh_keeping_features(after, r.edge_length, o.sharp_angle, o.iterations, o.relaxation_steps);
  r.sharp_edges = kept.sharp_edges;
  r.corners = kept.corners;
  Surface out = surface_of(after);
  try {
    out = check_surface(std::move(out));
  } catch (const SurfaceError& e) {
    throw SurfaceError("remeshing at edge length " + fmt(r.edge_length) + " gave an invalid surface: " + e.what());
  }
  r.vertices = out.points.size();
  r.triangles = out.triangles.size();
  const Tree to_input(faces(before).first, faces(before).second, before);
  const Tree to_output(faces(after).first, faces(after).second, after);
  r.max_distance = std::max(max_distance_to(after, to_input), max_distance_to(before, to_output));
  const auto box = to_input.bbox();
  r.bbox_diagonal = std::sqrt(std::pow(box.xmax() - box.xmin(), 2) + std::pow(box.ymax() - box.ymin(), 2) +
                              std::pow(box.zmax() - box.zmin(), 2));
  const double v0 = six_volume(input).get_d(), v1 = six_volume(out).get_d();
  r.volume_change = (v1 - v0) / v0;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace sliverkit::bounded
