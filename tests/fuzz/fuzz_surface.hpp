// SPDX-License-Identifier: MIT
// The surface targets (fuzz_surface_off, _ply, _stl, _obj): bounded::read_surface on an
// arbitrary file with the format's extension.  Oracle: a surface the kit accepts agrees with
// CGAL's own reader (CGAL::IO::read_polygon_soup) on the points, bit for bit and in order,
// and on the triangles, each the same or, when the kit says it reoriented the surface, each
// with two vertices swapped; it passes the kit's checks again unchanged and encloses a
// positive volume.  A rejected one throws bounded::SurfaceError with a one-line message.
#pragma once
#include "bounded/surface.hpp"
#include "fuzz_support.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

namespace sliverkit::fuzz {

inline int fuzz_surface(const char* extension, const uint8_t* data, size_t size) {
  const std::string path = write_input(std::string("fuzz.") + extension, data, size);
  bounded::Surface s;
  try {
    s = bounded::read_surface(path);
  } catch (const bounded::SurfaceError& e) {
    require_one_line(e.what(), "read_surface");
    return 0;
  }
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t>> polys;
  require(CGAL::IO::read_polygon_soup(path, pts, polys, CGAL::parameters::verbose(false)),
          "the kit accepted a file CGAL's reader rejects");
  require(pts.size() == s.points.size(), "the kit and CGAL read different numbers of points");
  for (size_t i = 0; i < pts.size(); ++i)
    require(same_bits(pts[i].x(), s.points[i].x) && same_bits(pts[i].y(), s.points[i].y) &&
                same_bits(pts[i].z(), s.points[i].z),
            "point " + std::to_string(i) + " differs from CGAL's");
  require(polys.size() == s.triangles.size(), "the kit and CGAL read different numbers of faces");
  for (size_t f = 0; f < polys.size(); ++f) {
    const auto& t = s.triangles[f];
    require(polys[f].size() == 3, "the kit accepted a face that is not a triangle");
    const std::array<std::size_t, 3> c{polys[f][0], polys[f][1], polys[f][2]};
    const std::array<std::size_t, 3> k{std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])};
    const std::array<std::size_t, 3> flipped{c[0], c[2], c[1]};
    require(s.reoriented ? k == flipped : k == c, "triangle " + std::to_string(f) + " differs from CGAL's");
  }
  bounded::Surface copy = s;
  copy.reoriented = false;
  const bounded::Surface again = bounded::check_surface(copy);
  require(!again.reoriented && again.triangles == s.triangles, "the accepted surface changes when checked again");
  require(sgn(bounded::six_volume(s)) > 0, "the accepted surface does not enclose a positive volume");
  return 0;
}

}  // namespace sliverkit::fuzz
