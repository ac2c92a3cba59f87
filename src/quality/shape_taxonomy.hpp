// SPDX-License-Identifier: MIT
// The theory paper's shape taxonomy of badly shaped tetrahedra (Section 2, "Badly shaped
// tetrahedra", Figures 1-3; the experimental paper's Fig. 2 shows the same nine classes).
// The paper's language is fuzzy ("we suppose the existence of a small constant eps > 0");
// here eps is a parameter and the definitions below make every word precise.  Angles are in
// radians, lengths relative; one eps serves every descriptor, as in the paper.
//
// Operational definitions (L_max = longest edge of the tetrahedron):
//  - an angle phi is *small* if phi < eps, *large* if phi > pi - eps (Section 2);
//  - an edge is *short* if its length is < eps * L_max (the paper's triangle-relative rule
//    |p - q| < eps * max{|p - r|, |q - r|}, taken relative to the whole tetrahedron);
//  - a face is *badly shaped* (a dagger or a blade, Fig. 1) if one of its three face angles
//    is small;
//  - the tetrahedron is *good* unless a face is badly shaped or one of its six dihedral
//    angles is small or large;
//  - *needle* classes ("four vertices close to a line"): at least three badly shaped faces
//    (the paper: "at least three badly shaped triangles").  The clusters along the line are
//    the connected components of the short-edge graph on the four vertices:
//      3-1 spire, 2-2 splinter, 1-1-1-1 spindle, and with one pair (2-1-1 or 1-2-1):
//      spear if the pair's midpoint projects strictly between the two single vertices on
//      the line of the longest edge (1-2-1), spike otherwise (2-1-1);
//  - *flat* classes (fewer than three badly shaped faces: "vertices close to a plane"):
//      wedge if some edge is short ("two points close to each other"); otherwise spade if
//      a face is badly shaped (a blade: "three points close to a line"); otherwise cap if
//      the vertex opposite the largest face projects into that face (equivalently: the three
//      dihedral angles at the edges of the largest face are acute; "the projection is a
//      triangle with a point inside"), sliver otherwise ("the projection is a
//      quadrilateral": with the largest face as base the four projected points are in convex
//      position whenever the apex projects outside the base).
// eps must lie in (0, 1/3): then the longest edge is never short and no cluster holds all
// four vertices.  The classification is evaluated in double precision: it is fuzzy by
// definition, so a tetrahedron within rounding of a threshold may land on either side.
#pragma once
#include "geometry/tetra_quality.hpp"

#include <array>
#include <string>

namespace sliverkit::quality {

// Per-tetrahedron measures live in geometry/tetra_quality.hpp.
using geometry::DihedralAngle;
using geometry::DihedralConvention;
using geometry::SignedSquare;
using geometry::TetraQuality;
using geometry::tetra_quality;
using geometry::Vec3;
using geometry::Sign;
using geometry::sign_of;
using geometry::Outcome;
using geometry::Status;
using geometry::kEdges;
using geometry::compare_angles;
using geometry::squared_distance;

enum class ShapeClass { good, spire, spear, spindle, spike, splinter, wedge, spade, cap, sliver };

inline constexpr int kShapeClassCount = 10;

/// "good", "spire", ... (the paper's names).
const char* to_string(ShapeClass c);

/// Valid fuzzy thresholds: 0 < eps < 1/3.
bool valid_fuzzy_epsilon(double eps);

/// Class of the non-degenerate tetrahedron v with shape measures q (tetra_quality of v).
ShapeClass classify_shape(const std::array<Vec3<double>, 4>& v, const TetraQuality<double>& q,
                          double eps);

/// Convenience: computes tetra_quality<double> first; throws std::invalid_argument if v is
/// flat in double precision.
ShapeClass classify_shape(const std::array<Vec3<double>, 4>& v, double eps);

}  // namespace sliverkit::quality
