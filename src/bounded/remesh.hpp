// SPDX-License-Identifier: MIT
// `sliverkit mesh --remesh` (issue 16): the user's surface replaced by CGAL's isotropic
// remeshing of it, sharp feature edges kept (remesh_features.hpp), before protection.  This
// is not the surface as given: the report says so and measures how far the remeshed surface
// lies from the input.  No CGAL header here: CGAL stays in remesh.cpp.
#pragma once
#include "bounded/surface.hpp"

#include <cstddef>
#include <string>

namespace sliverkit::bounded {

struct RemeshOptions {
  double edge_length = 0;    ///< target edge length; 0: edge_factor x the input's mean edge length
  double sharp_angle = 60;   ///< degrees between face normals above which an edge is kept (0: none)
  double edge_factor = 1;    ///< with edge_length 0: the target is this times the input's mean edge length
  unsigned iterations = 10;  ///< CGAL's number_of_iterations (as the data sets, experiments/DATASETS.md)
  unsigned relaxation_steps = 3;
};

struct RemeshReport {
  size_t input_vertices = 0, input_triangles = 0;
  size_t vertices = 0, triangles = 0;
  double edge_length = 0;   ///< the target used
  double sharp_angle = 0;
  double edge_factor = 0;   ///< the factor of the mean edge length when no edge length was given (0: it was given)
  unsigned iterations = 0, relaxation_steps = 0;  ///< CGAL's parameters, as used
  size_t sharp_edges = 0;   ///< input edges kept as feature polylines
  size_t corners = 0;       ///< their fixed vertices (ends and branchings of the polylines)
  /// The largest distance from a vertex or a triangle's centroid of either surface to the
  /// other surface (CGAL's AABB tree, doubles): a lower bound on the Hausdorff distance.
  double max_distance = 0;
  double bbox_diagonal = 0;     ///< of the input, for scale
  double volume_change = 0;     ///< (V_remeshed - V_input) / V_input, from the exact six_volume
  double seconds = 0;
  std::string summary() const;  ///< one line
};

/// The isotropic remeshing of a checked surface.  The result is checked again
/// (check_surface: closed, oriented, 2-manifold, no self-intersection); throws SurfaceError
/// naming the problem ("remeshing ...: <check_surface's message>") if it is not, or if an
/// option is out of range (edge length negative or not finite, edge factor not positive, sharp
/// angle outside [0, 180)).
Surface remesh(const Surface& input, const RemeshOptions& options, RemeshReport& report);

}  // namespace sliverkit::bounded
