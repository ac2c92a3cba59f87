// SPDX-License-Identifier: MIT
// CGAL's isotropic remeshing with the sharp feature edges kept: the one home of the remeshing
// rule, shared by `sliverkit mesh --remesh` (remesh.cpp) and the data-set builder
// (experiments/make_datasets.cpp, whose published surfaces depend on it byte for byte).
// Includes CGAL's Polygon_mesh_processing: only those two translation units include it.
#pragma once
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <cstddef>
#include <map>

namespace sliverkit::bounded {

struct FeatureCounts {
  std::size_t sharp_edges = 0;  ///< input edges kept as feature polylines
  std::size_t corners = 0;      ///< their vertices of degree != 2 (ends, branchings): not moved
};

/// Remeshes `m` in place with CGAL's isotropic remeshing at edge length h
/// (`number_of_iterations`, `number_of_relaxation_steps`).  With sharp_angle > 0 the edges
/// whose two face normals deviate by more than sharp_angle degrees (CGAL's
/// detect_sharp_edges) are constrained: they may be split or collapsed along their polyline
/// but stay on it, and a vertex where a polyline ends or branches stays where it is.
/// Vertices move tangentially and are projected back onto the input surface (CGAL's rule).
template <class Mesh>
FeatureCounts remesh_keeping_features(Mesh& m, double h, double sharp_angle, unsigned iterations,
                                      unsigned relaxation_steps) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  using edge_descriptor = typename boost::graph_traits<Mesh>::edge_descriptor;
  FeatureCounts r;
  auto ecm = m.template add_property_map<edge_descriptor, bool>("e:sharp", false).first;
  auto vcm = m.template add_property_map<vertex_descriptor, bool>("v:corner", false).first;
  if (sharp_angle > 0) {
    PMP::detect_sharp_edges(m, sharp_angle, ecm);
    std::map<vertex_descriptor, int> degree;
    for (edge_descriptor e : edges(m))
      if (get(ecm, e)) {
        ++r.sharp_edges;
        ++degree[source(halfedge(e, m), m)];
        ++degree[target(halfedge(e, m), m)];
      }
    for (const auto& [v, d] : degree)
      if (d != 2) {  // the end or a branching of a sharp polyline: fixed
        put(vcm, v, true);
        ++r.corners;
      }
  }
  PMP::isotropic_remeshing(faces(m), h, m,
                           CGAL::parameters::number_of_iterations(iterations)
                               .number_of_relaxation_steps(relaxation_steps)
                               .protect_constraints(false)
                               .edge_is_constrained_map(ecm)
                               .vertex_is_constrained_map(vcm));
  m.remove_property_map(ecm);
  m.remove_property_map(vcm);
  m.collect_garbage();
  return r;
}

}  // namespace sliverkit::bounded
