// SPDX-License-Identifier: MIT
#include "quality/shape_taxonomy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sliverkit::quality {

namespace {

using S = ShapeClass;
constexpr std::array<geometry::EnumName<S>, kShapeClassCount> kShapeClassNames{{
    {S::good, "good"},         {S::spire, "spire"}, {S::spear, "spear"}, {S::spindle, "spindle"}, {S::spike, "spike"},
    {S::splinter, "splinter"}, {S::wedge, "wedge"}, {S::spade, "spade"}, {S::cap, "cap"},         {S::sliver, "sliver"}}};

}  // namespace

const char* to_string(ShapeClass c) { return geometry::name_of(kShapeClassNames, c); }

bool valid_fuzzy_epsilon(double eps) { return eps > 0 && eps < 1.0 / 3.0; }

namespace {

/// Angle at a in the triangle abc, in radians (atan2 form: accurate for tiny angles).
double face_angle(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c) {
  const Vec3<double> u = b - a, w = c - a;
  return std::atan2(std::sqrt(squared_norm(cross(u, w))), dot(u, w));
}

int find(std::array<int, 4>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

ShapeClass classify_shape(const std::array<Vec3<double>, 4>& v, const TetraQuality<double>& q,
                          double eps) {
  // Edge lengths (kEdges order) and the longest edge.
  std::array<double, 6> len{};
  int longest = 0;
  for (int e = 0; e < 6; ++e) {
    len[e] = std::sqrt(squared_distance(v[kEdges[e][0]], v[kEdges[e][1]]));
    if (len[e] > len[longest]) longest = e;
  }
  const double lmax = len[longest];
  // Faces: face f is opposite vertex f.
  int bad_faces = 0;
  for (int f = 0; f < 4; ++f) {
    std::array<int, 3> t{};
    for (int i = 0, k = 0; i < 4; ++i)
      if (i != f) t[k++] = i;
    const double a0 = face_angle(v[t[0]], v[t[1]], v[t[2]]);
    const double a1 = face_angle(v[t[1]], v[t[2]], v[t[0]]);
    const double a2 = face_angle(v[t[2]], v[t[0]], v[t[1]]);
    if (std::min({a0, a1, a2}) < eps) ++bad_faces;
  }
  double dmin = M_PI, dmax = 0;
  for (const auto& d : q.dihedral) {
    const double r = d.degrees() * M_PI / 180.0;
    dmin = std::min(dmin, r);
    dmax = std::max(dmax, r);
  }
  if (bad_faces == 0 && dmin >= eps && dmax <= M_PI - eps) return ShapeClass::good;

  std::array<int, 4> parent{0, 1, 2, 3};
  int short_edges = 0;
  for (int e = 0; e < 6; ++e)
    if (len[e] < eps * lmax) {
      ++short_edges;
      parent[find(parent, kEdges[e][0])] = find(parent, kEdges[e][1]);
    }
  std::array<int, 4> size{};
  for (int i = 0; i < 4; ++i) ++size[find(parent, i)];
  std::array<int, 4> sorted = size;
  std::sort(sorted.begin(), sorted.end(), std::greater<int>());

  if (bad_faces >= 3) {  // four vertices close to a line
    if (sorted[0] >= 3) return ShapeClass::spire;  // 3-1 (4 cannot occur for eps < 1/3)
    if (sorted[0] == 2 && sorted[1] == 2) return ShapeClass::splinter;  // 2-2
    if (sorted[0] == 1) return ShapeClass::spindle;                     // 1-1-1-1
    // One pair: 1-2-1 (spear) or 2-1-1 (spike), by the order along the longest edge.
    const Vec3<double>& a = v[kEdges[longest][0]];
    const Vec3<double> dir = v[kEdges[longest][1]] - a;
    std::array<double, 4> t{};
    for (int i = 0; i < 4; ++i) t[i] = dot(v[i] - a, dir);
    double pair_sum = 0, lo = HUGE_VAL, hi = -HUGE_VAL;
    for (int i = 0; i < 4; ++i) {
      if (size[find(parent, i)] == 2) {
        pair_sum += t[i];
      } else {
        lo = std::min(lo, t[i]);
        hi = std::max(hi, t[i]);
      }
    }
    const double mid = pair_sum / 2;
    return (lo < mid && mid < hi) ? ShapeClass::spear : ShapeClass::spike;
  }
  // Vertices close to a plane.
  if (short_edges > 0) return ShapeClass::wedge;
  if (bad_faces > 0) return ShapeClass::spade;
  // Largest face (face f opposite vertex f; area^2 ~ |n|^2).
  int big = 0;
  double big_area = -1;
  for (int f = 0; f < 4; ++f) {
    std::array<int, 3> t{};
    for (int i = 0, k = 0; i < 4; ++i)
      if (i != f) t[k++] = i;
    const double a2 = squared_norm(cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]));
    if (a2 > big_area) {
      big_area = a2;
      big = f;
    }
  }
  // The edges of face `big` are the edges not incident to vertex `big`.
  bool apex_inside = true;
  for (int e = 0; e < 6; ++e)
    if (kEdges[e][0] != big && kEdges[e][1] != big && q.dihedral[e].cos_sign != geometry::Sign::positive)
      apex_inside = false;
  return apex_inside ? ShapeClass::cap : ShapeClass::sliver;
}

ShapeClass classify_shape(const std::array<Vec3<double>, 4>& v, double eps) {
  const auto q = tetra_quality<double>(v);
  if (!q) throw std::invalid_argument("classify_shape: the tetrahedron is flat (no class)");
  return classify_shape(v, *q, eps);
}

}  // namespace sliverkit::quality
