// SPDX-License-Identifier: MIT
// The boundary triangulation B of a bounded domain (experimental paper, Section 2: "a
// specified two-dimensional triangulation of the domain boundary"): a closed, oriented,
// 2-manifold triangle mesh without self-intersections, read from OFF, PLY, STL or OBJ
// through CGAL's readers and checked with CGAL's Polygon_mesh_processing.  No CGAL header
// here: CGAL stays in surface.cpp.
#pragma once
#include "geometry/vec3.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace sliverkit::bounded {

using geometry::Exact;
using geometry::Vec3;
using Triangle = std::array<int, 3>;

/// A surface that is not acceptable as a domain boundary; the message is one line naming the
/// defect (for self-intersections: how many pairs and one example).
struct SurfaceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A checked surface whose boundary protection did not succeed (bounded/pipeline.hpp,
/// run_pipeline); the message is the protection report's summary.
struct ProtectionError : SurfaceError {
  using SurfaceError::SurfaceError;
};

struct Surface {
  std::vector<Vec3<double>> points;
  std::vector<Triangle> triangles;  ///< oriented outward (counter-clockwise seen from outside)
  bool reoriented = false;          ///< the input's faces were all inward and were flipped
};

/// Reads and checks a surface (format by extension: .off .ply .stl .obj).  Throws
/// SurfaceError: unreadable file, a non-finite coordinate, duplicate points, a face that is
/// not a triangle, a degenerate (collinear) triangle, a border (not closed), a non-manifold
/// edge or vertex, inconsistent orientation, self-intersections, or not bounding a volume.
/// .ply, .stl and .obj are read by CGAL's readers; .off by the kit's own (CGAL's OFF reader
/// fails on hostile input: tests/fuzz/README.md), plain ASCII OFF: 'OFF', the counts 'V F E'
/// (on the same line or the next), V lines of three decimal coordinates (COFF: followed by a
/// colour of 3 or 4 numbers, ignored), F lines '3 i j k' (0-based indices; trailing colour
/// numbers ignored), '#' comments to the end of a line, blank lines anywhere; binary OFF and
/// the other variants (NOFF, 4OFF, ...) are rejected.  Its errors name the line: "<path>:<line>: <problem>".
Surface read_surface(const std::string& path);

/// Where a surface's points and triangles were read (the kit's OFF reader knows each one's
/// line): the shape checks' errors then name the line, "<path>:<line>: <problem>", as the
/// reader's own errors do.
struct SourceLines {
  std::string path;
  std::vector<long> point_lines, triangle_lines;  ///< 1-based line of each point / triangle
};

/// The same checks on a surface in memory (e.g. after protection splits).  Returns the
/// surface, flipped to the outward orientation if all its faces were inward.  With `lines`,
/// an error naming a point or a triangle names its line too.
Surface check_surface(Surface s, const SourceLines* lines = nullptr);

/// 6 times the enclosed volume, exactly: sum over the oriented triangles of det(a, b, c).
Exact six_volume(const Surface& s);

/// Exact inside test through CGAL's Side_of_triangle_mesh (exact predicates): for each query
/// point +1 inside, 0 on the boundary, -1 outside.  An oracle independent of the
/// triangulation's own inside/outside labelling.
std::vector<int> side_of_surface(const Surface& s, const std::vector<Vec3<double>>& queries);

/// Writes the surface as OFF (for the mesh command's outputs and tests).
std::string format_off(const Surface& s);

}  // namespace sliverkit::bounded
