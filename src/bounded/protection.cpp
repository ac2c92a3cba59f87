// SPDX-License-Identifier: MIT
#include "bounded/protection.hpp"

#include "geometry/number.hpp"
#include "geometry/orthosphere.hpp"
#include "resources/memory_budget.hpp"

#include <CGAL/mpq_class.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>
#include <limits>

namespace sliverkit::bounded {
namespace {

using geometry::Interval;
using geometry::Sign;
using geometry::sign_of;

Vec3<Exact> exact(const Vec3<double>& p) { return {Exact(p.x), Exact(p.y), Exact(p.z)}; }

/// The filters' arithmetic: CGAL::Interval_nt<false> with the rounding mode set upward once per
/// test (CGAL::Protect_FPU_rounding) rather than at every operation as Interval_nt<true> does;
/// the same outward-rounded bounds.  Only interval arithmetic runs under the guard.
using FastInterval = CGAL::Interval_nt<false>;
FastInterval fast(const Interval& x) { return FastInterval(x.inf(), x.sup()); }

/// Enclosure of |x - c|^2 - r2 - w (c, r2 as intervals).
Interval power_enclosure(const Interval& cx, const Interval& cy, const Interval& cz, const Interval& r2,
                         const Vec3<double>& x, double w = 0) {
  CGAL::Protect_FPU_rounding<true> upward;
  const FastInterval dx = FastInterval(x.x) - fast(cx), dy = FastInterval(x.y) - fast(cy), dz = FastInterval(x.z) - fast(cz);
  const FastInterval p = dx * dx + dy * dy + dz * dz - fast(r2) - FastInterval(w);
  return Interval(p.inf(), p.sup());
}

/// The orthocircle of three weighted points in interval arithmetic (nothing if the interval
/// normal may vanish), as Interval_nt<true> values.
std::optional<Sphere<Interval>> interval_orthocircle(const std::array<Vec3<double>, 3>& p, const std::array<double, 3>& w) {
  CGAL::Protect_FPU_rounding<true> upward;
  const auto wp = [&](int i) {
    return geometry::WeightedPoint<FastInterval>{{FastInterval(p[i].x), FastInterval(p[i].y), FastInterval(p[i].z)},
                                                 FastInterval(w[i])};
  };
  const auto s = geometry::orthocircle(wp(0), wp(1), wp(2));
  if (!s) return std::nullopt;
  const auto iv = [](const FastInterval& x) { return Interval(x.inf(), x.sup()); };
  return Sphere<Interval>{{iv(s->point.x), iv(s->point.y), iv(s->point.z)}, iv(s->weight)};
}

Interval to_iv(const Exact& q) {
  const auto [lo, hi] = CGAL::to_interval(q);
  return Interval(lo, hi);
}

FilteredSphere filtered(const Sphere<Exact>& s);

}  // namespace

struct FilteredSphere {
  Interval cx, cy, cz, r2;
  Vec3<double> centre;
  double radius = 0;  ///< an upper bound of the radius
  const Sphere<Exact>& exact() const {
    if (!exact_) exact_ = geometry::circumcircle(corners_[0], corners_[1], corners_[2]).value();
    return *exact_;
  }
  void set_exact(const Sphere<Exact>& s) { exact_ = s; }
  void set_corners(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c) {
    corners_ = {bounded::exact(a), bounded::exact(b), bounded::exact(c)};
  }

 private:
  mutable std::optional<Sphere<Exact>> exact_;
  std::array<Vec3<Exact>, 3> corners_;  ///< of the triangle whose equator sphere this is (if not set)
};

namespace {

void set_enclosure(FilteredSphere& f) {
  f.centre = {CGAL::to_double(f.cx), CGAL::to_double(f.cy), CGAL::to_double(f.cz)};
  f.radius = std::sqrt(std::max(0.0, f.r2.sup())) * (1 + 1e-12) + 1e-300;
}

/// The sphere s with its enclosure (the exact value known).
FilteredSphere filtered(const Sphere<Exact>& s) {
  FilteredSphere f;
  f.cx = to_iv(s.point.x), f.cy = to_iv(s.point.y), f.cz = to_iv(s.point.z), f.r2 = to_iv(s.weight);
  f.set_exact(s);
  set_enclosure(f);
  return f;
}

/// The equator sphere of triangle t: enclosure by interval arithmetic on the three corners
/// (outward rounding: it contains the exact value); the exact sphere only when a test needs it.
/// A nearly collinear triangle, whose interval normal may vanish, gets its exact sphere at once.
FilteredSphere filtered_equator(const std::vector<Vec3<double>>& points, const Triangle& t) {
  const auto s = interval_orthocircle({points[t[0]], points[t[1]], points[t[2]]}, {0, 0, 0});
  if (!s) return filtered(equator_sphere(points, t));
  FilteredSphere f;
  f.cx = s->point.x, f.cy = s->point.y, f.cz = s->point.z, f.r2 = s->weight;
  f.set_corners(points[t[0]], points[t[1]], points[t[2]]);
  set_enclosure(f);
  return f;
}

/// Sign of |x - c|^2 - R^2 (weight w of x subtracted too), exactly, interval filter first.
Sign power_sign(const FilteredSphere& s, const Vec3<double>& x, double w = 0) {
  const Sign fs = sign_of(power_enclosure(s.cx, s.cy, s.cz, s.r2, x, w));
  if (fs != Sign::uncertain) return fs;
  const Sphere<Exact>& e = s.exact();
  const Vec3<Exact> d = exact(x) - e.point;
  return sign_of(Exact(squared_norm(d) - e.weight - Exact(w)));
}

bool incident(const Triangle& t, int v) { return t[0] == v || t[1] == v || t[2] == v; }

/// p, q, o make a proper (non-collinear) triangle, exactly: a split point must leave two on
/// each side of the split edge.
bool proper_triangle(const Vec3<double>& p, const Vec3<double>& q, const Vec3<double>& o) {
  return squared_norm(cross(exact(q) - exact(p), exact(o) - exact(p))) != 0;
}

double spacing(const std::vector<Vec3<double>>& pts) {
  Vec3<double> lo = pts[0], hi = pts[0];
  for (const auto& p : pts) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double ext = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-300});
  // about 8 points per cell for a surface sample
  return std::max(ext / 512, ext / std::sqrt(static_cast<double>(pts.size()) / 8));
}

/// The points in a grid, each as the box of size 0 at it (index = its index).
BoxGrid point_grid(const std::vector<Vec3<double>>& pts) {
  BoxGrid grid(spacing(pts));
  for (size_t v = 0; v < pts.size(); ++v) grid.insert(static_cast<int>(v), Box{pts[v], pts[v]});
  return grid;
}

Box around(const Vec3<double>& c, double r) { return {{c.x - r, c.y - r, c.z - r}, {c.x + r, c.y + r, c.z + r}}; }

/// The vertex of smallest index strictly inside sphere f of triangle t (not one of t's own),
/// or -1.  Exact.
int smallest_vertex_inside(const std::vector<Vec3<double>>& points, const BoxGrid& grid, const Triangle& t,
                           const FilteredSphere& f) {
  int worst = -1;
  grid.query(around(f.centre, f.radius), [&](int q) {
    if (incident(t, q) || (worst >= 0 && q > worst)) return;
    if (power_sign(f, points[q]) == Sign::negative) worst = q;
  });
  return worst;
}

/// unprotected_triangles on a point grid the caller already has.
std::vector<std::pair<int, int>> unprotected_in(const std::vector<Vec3<double>>& points, const BoxGrid& grid,
                                                const std::vector<Triangle>& triangles) {
  std::vector<std::pair<int, int>> out;
  for (size_t t = 0; t < triangles.size(); ++t) {
    const int worst = smallest_vertex_inside(points, grid, triangles[t], filtered_equator(points, triangles[t]));
    if (worst >= 0) out.push_back({static_cast<int>(t), worst});
  }
  return out;
}

/// The pencil LP in interval arithmetic: an admissible s as a double (every candidate's
/// constraint certainly holds: s strictly inside each root's enclosure), or nothing when some
/// sign is uncertain or the enclosures leave no room (then the exact LP decides).
std::optional<double> pencil_s_filtered(const std::vector<Vec3<double>>& points, const BoxGrid& grid, const Triangle& t,
                                        bool* infeasible) {
  *infeasible = false;
  const auto oc = interval_orthocircle({points[t[0]], points[t[1]], points[t[2]]}, {0, 0, 0});
  if (!oc) return std::nullopt;
  constexpr double k = kPencilReach;
  double lo = 0, hi = 0, reach = 0;
  double lo_in = 0, hi_in = 0;  // lower bound of the true lo, upper bound of the true hi
  bool uncertain = false;
  Vec3<FastInterval> n;  // the normal (b - a) x (c - a), computed under the guard
  {
    CGAL::Protect_FPU_rounding<true> upward;
    const auto iv = [&](int v) {
      const auto& p = points[t[v]];
      return Vec3<FastInterval>{FastInterval(p.x), FastInterval(p.y), FastInterval(p.z)};
    };
    const Vec3<FastInterval> a = iv(0);
    n = cross(iv(1) - a, iv(2) - a);
    const FastInterval n2 = squared_norm(n), r02 = fast(oc->weight);
    if (!(n2.inf() > 0)) return std::nullopt;
    // a lower bound of s_max = k R0 / |n| and an upper bound of the reach R0 (k + sqrt(1 + k^2))
    const FastInterval q = r02 / n2;
    hi = -(-k * CGAL::sqrt(FastInterval(std::max(0.0, q.inf())))).sup();
    lo = -hi;
    hi_in = (k * CGAL::sqrt(FastInterval(std::max(0.0, q.sup())))).sup();
    lo_in = -hi_in;
    reach = (CGAL::sqrt(FastInterval(std::max(0.0, r02.sup()))) * (k + std::sqrt(1 + k * k) * (1 + 1e-15))).sup();
    reach += std::max({oc->point.x.sup() - oc->point.x.inf(), oc->point.y.sup() - oc->point.y.inf(),
                       oc->point.z.sup() - oc->point.z.inf()});
  }
  const Vec3<double> cd{CGAL::to_double(oc->point.x), CGAL::to_double(oc->point.y), CGAL::to_double(oc->point.z)};
  grid.query(around(cd, reach * (1 + 1e-9) + 1e-300), [&](int qv) {
    if (uncertain || *infeasible || incident(t, qv)) return;
    CGAL::Protect_FPU_rounding<true> upward;
    const Vec3<FastInterval> d{FastInterval(points[qv].x) - fast(oc->point.x), FastInterval(points[qv].y) - fast(oc->point.y),
                               FastInterval(points[qv].z) - fast(oc->point.z)};
    const FastInterval p0 = squared_norm(d) - fast(oc->weight);
    const FastInterval slope = 2 * dot(n, d);  // pi(q, s) = p0 - s slope > 0
    if (slope.inf() > 0) {
      const FastInterval root = p0 / slope;
      hi = std::min(hi, root.inf());
      hi_in = std::min(hi_in, root.sup());
    } else if (slope.sup() < 0) {
      const FastInterval root = p0 / slope;
      lo = std::max(lo, root.sup());
      lo_in = std::max(lo_in, root.inf());
    } else if (slope.inf() == 0 && slope.sup() == 0) {
      if (p0.sup() <= 0) *infeasible = true;
      else if (!(p0.inf() > 0)) uncertain = true;
    } else {
      uncertain = true;
    }
    if (lo_in >= hi_in) *infeasible = true;  // certainly no admissible s
  });
  if (uncertain || *infeasible || !(lo < hi)) return std::nullopt;
  if (lo < 0 && 0 < hi) return 0.0;
  const double s = lo / 2 + hi / 2;
  if (!(lo < s && s < hi)) return std::nullopt;
  return s;
}

/// The pencil LP (see ProtectingSphere::pencil) on the candidates the grid proposes: the
/// interval filter first (pencil_s_filtered), exact rationals when it cannot decide.
std::optional<Sphere<Exact>> pencil_sphere_in(const std::vector<Vec3<double>>& points, const BoxGrid& grid,
                                              const Triangle& t) {
  bool infeasible = false;
  const auto sf = pencil_s_filtered(points, grid, t, &infeasible);
  if (infeasible) return std::nullopt;
  if (sf) {
    const Vec3<Exact> a = exact(points[t[0]]), b = exact(points[t[1]]), c = exact(points[t[2]]);
    const auto oc = geometry::circumcircle(a, b, c);
    const Vec3<Exact> n = cross(b - a, c - a);
    const Exact s(*sf);
    return Sphere<Exact>{oc->point + s * n, Exact(oc->weight + s * s * squared_norm(n))};
  }
  const Vec3<Exact> a = exact(points[t[0]]), b = exact(points[t[1]]), c = exact(points[t[2]]);
  const auto oc = geometry::circumcircle(a, b, c);
  if (!oc) return std::nullopt;
  const Vec3<Exact> c0 = oc->point;
  const Exact& r02 = oc->weight;
  const Vec3<Exact> n = cross(b - a, c - a);
  const Exact n2 = squared_norm(n);
  constexpr double k = kPencilReach;
  // s_max: a double just below k sqrt(R0^2 / |n|^2), made exact; s_max^2 |n|^2 <= k^2 R0^2.
  Exact s_max(k * std::sqrt(std::max(0.0, to_iv(Exact(r02 / n2)).inf())) * (1 - 1e-9));
  if (s_max * s_max * n2 > Exact(k * k) * r02) s_max = 0;
  const double r0 = std::sqrt(std::max(0.0, to_iv(r02).sup()));
  const double reach = r0 * (k + std::sqrt(1 + k * k)) * (1 + 1e-9) + 1e-300;
  const Vec3<double> cd{c0.x.get_d(), c0.y.get_d(), c0.z.get_d()};
  Exact lo = -s_max, hi = s_max;  // open interval of admissible s
  grid.query(around(cd, reach), [&](int q) {
    if (infeasible || incident(t, q)) return;
    const Vec3<Exact> d = exact(points[q]) - c0;
    const Exact p0 = Exact(squared_norm(d) - r02);
    const Exact slope = Exact(2 * dot(n, d));  // pi(q, s) = p0 - s slope > 0
    if (sgn(slope) == 0) {
      if (sgn(p0) <= 0) infeasible = true;
      return;
    }
    const Exact root = Exact(p0 / slope);
    if (sgn(slope) > 0) {
      if (root < hi) hi = root;  // s < root
    } else if (root > lo) {
      lo = root;  // s > root
    }
  });
  if (infeasible || !(lo < hi)) return std::nullopt;
  const Exact s = sgn(lo) < 0 && sgn(hi) > 0 ? Exact(0) : Exact((lo + hi) / 2);
  return Sphere<Exact>{c0 + s * n, Exact(r02 + s * s * n2)};
}

}  // namespace

ProtectingSphere parse_protecting_sphere(const std::string& s) {
  if (s == "equator") return ProtectingSphere::equator;
  if (s == "pencil") return ProtectingSphere::pencil;
  throw std::invalid_argument("protecting sphere must be equator or pencil, not '" + s + "'");
}
const char* to_string(ProtectingSphere p) { return p == ProtectingSphere::pencil ? "pencil" : "equator"; }

ProtectionRule parse_protection_rule(const std::string& s) {
  if (s == "bisection") return ProtectionRule::bisection;
  if (s == "refinement") return ProtectionRule::refinement;
  if (s == "auto") return ProtectionRule::automatic;
  throw std::invalid_argument("protection must be auto, bisection or refinement, not '" + s + "'");
}
const char* to_string(ProtectionRule r) {
  return r == ProtectionRule::refinement ? "refinement" : r == ProtectionRule::automatic ? "auto" : "bisection";
}

Sphere<Exact> equator_sphere(const std::vector<Vec3<double>>& points, const Triangle& t) {
  return geometry::circumcircle(exact(points[t[0]]), exact(points[t[1]]), exact(points[t[2]])).value();
}

EquatorSpheres::EquatorSpheres(const std::vector<Vec3<double>>& points, const std::vector<Triangle>& triangles,
                               ProtectingSphere kind)
    : points_(points), triangles_(triangles) {
  spheres_.reserve(triangles.size());
  for (const auto& t : triangles) spheres_.push_back(filtered_equator(points, t));
  if (kind == ProtectingSphere::pencil) {
    const BoxGrid pg = point_grid(points);
    for (size_t t = 0; t < triangles.size(); ++t) {
      if (smallest_vertex_inside(points, pg, triangles[t], spheres_[t]) < 0) continue;
      if (const auto ps = pencil_sphere_in(points, pg, triangles[t])) {
        spheres_[t] = filtered(*ps);
        ++pencil_;
      }
    }
  }
  build_grid();
}

EquatorSpheres::~EquatorSpheres() = default;
EquatorSpheres::EquatorSpheres(EquatorSpheres&&) noexcept = default;

size_t EquatorSpheres::size() const { return spheres_.size(); }
const Sphere<Exact>& EquatorSpheres::sphere(int t) const { return spheres_[t].exact(); }

void EquatorSpheres::build_grid() {
  std::vector<double> diam;
  for (const auto& s : spheres_) diam.push_back(2 * s.radius);
  if (!diam.empty()) {
    std::nth_element(diam.begin(), diam.begin() + diam.size() / 2, diam.end());
    h_ = std::max(diam[diam.size() / 2], 1e-300);
  }
  grid_ = std::make_unique<BoxGrid>(h_);
  for (size_t t = 0; t < spheres_.size(); ++t) grid_->insert(static_cast<int>(t), around(spheres_[t].centre, spheres_[t].radius));
}

SphereShiftReport EquatorSpheres::shift_outward() {
  SphereShiftReport rep;
  rep.triangles = spheres_.size();
  if (spheres_.empty()) return rep;
  const BoxGrid pg = point_grid(points_);
  double shift_sum = 0;
  for (size_t t = 0; t < spheres_.size(); ++t) {
    const Triangle& tr = triangles_[t];
    const Sphere<Exact> s0 = spheres_[t].exact();
    const Vec3<Exact> a = exact(points_[tr[0]]);
    const Vec3<Exact> n = cross(exact(points_[tr[1]]) - a, exact(points_[tr[2]]) - a);
    const Exact n2 = squared_norm(n);
    // s_max: s_max^2 |n|^2 <= R^2 (a double just below sqrt(R^2 / |n|^2), made exact).
    Exact s_max(std::sqrt(std::max(0.0, to_iv(Exact(s0.weight / n2)).inf())) * (1 - 1e-9));
    if (s_max * s_max * n2 > s0.weight) s_max = 0;
    // Vertices inside any sphere with 0 <= s <= s_max are within (1 + sqrt 2) R of c.
    const double reach = (1 + std::sqrt(2.0)) * spheres_[t].radius * (1 + 1e-9) + 1e-300;
    const Vec3<double> cd{s0.point.x.get_d(), s0.point.y.get_d(), s0.point.z.get_d()};
    Exact s_limit = 2 * s_max;  // the smallest s at which an outer-side vertex reaches the sphere
    pg.query(around(cd, reach), [&](int q) {
      if (incident(tr, q)) return;
      const Vec3<Exact> d = exact(points_[q]) - s0.point;
      const Exact side = dot(n, d);
      if (sgn(side) <= 0) return;  // inner side (or in the plane): its power does not shrink
      const Exact pi0 = Exact(squared_norm(d) - s0.weight);
      const Exact s_q = sgn(pi0) > 0 ? Exact(pi0 / (2 * side)) : Exact(0);
      if (s_q < s_limit) s_limit = s_q;
    });
    const Exact s = std::min(s_max, Exact(s_limit / 2));
    if (sgn(s) > 0) {
      spheres_[t] = filtered(Sphere<Exact>{s0.point + s * n, Exact(s0.weight + s * s * n2)});
      ++rep.shifted;
      if (s == s_max) ++rep.at_most;
      shift_sum += std::sqrt(to_iv(Exact(s * s * n2 / s0.weight)).inf());
    }
  }
  rep.mean_shift = shift_sum / static_cast<double>(rep.triangles);
  build_grid();
  return rep;
}

int EquatorSpheres::containing(const Vec3<double>& x, int self) const {
  int found = -1;
  grid_->query(Box{x, x}, [&](int t) {
    if (self >= 0 && incident(triangles_[t], self)) return;
    if (found >= 0 && t > found) return;
    if (power_sign(spheres_[t], x) != Sign::positive) found = t;
  });
  return found;
}

Exact EquatorSpheres::min_power(const Vec3<double>& x, int self, const Exact& bound) const {
  Exact best = bound;
  double best_sup = to_iv(bound).sup();
  const double reach = std::sqrt(std::max(0.0, best_sup)) * (1 + 1e-12) + 1e-300;
  grid_->query(around(x, reach), [&](int t) {
    if (self >= 0 && incident(triangles_[t], self)) return;
    const FilteredSphere& f = spheres_[t];
    if (power_enclosure(f.cx, f.cy, f.cz, f.r2, x).inf() >= best_sup) return;
    const Sphere<Exact>& e = f.exact();
    const Exact power = Exact(squared_norm(exact(x) - e.point) - e.weight);
    if (power < best) {
      best = power;
      best_sup = to_iv(best).sup();
    }
  });
  return best;
}

std::vector<std::pair<int, int>> unprotected_triangles(const std::vector<Vec3<double>>& points,
                                                       const std::vector<Triangle>& triangles) {
  return unprotected_in(points, point_grid(points), triangles);
}


namespace {

/// Flips of protection's tie step, at most this many per triangle over a run (a guard: a flip
/// is kept only if the Delaunay triangulation contains both new triangles, so cycles need the
/// tie breaking to change back and forth as splits are added elsewhere).
constexpr size_t kMaxTieFlipsPerTriangle = 4;

using EdgeFaces = std::map<std::pair<int, int>, std::vector<int>>;

EdgeFaces edge_faces_of(const Surface& s) {
  EdgeFaces edge_faces;
  for (size_t f = 0; f < s.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = s.triangles[f][k], b = s.triangles[f][(k + 1) % 3];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(f));
    }
  return edge_faces;
}

/// False if a, b, c, d are certainly not coplanar: the interval enclosure of
/// ((b - a) x (c - a)) . (d - a) excludes 0 (most edges of a curved surface); true: decide exactly.
bool maybe_coplanar(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c, const Vec3<double>& d) {
  CGAL::Protect_FPU_rounding<true> upward;
  const auto iv = [&](const Vec3<double>& p) { return Vec3<FastInterval>{FastInterval(p.x) - a.x, FastInterval(p.y) - a.y, FastInterval(p.z) - a.z}; };
  const FastInterval o = dot(cross(iv(b), iv(c)), iv(d));
  return o.inf() <= 0 && o.sup() >= 0;
}

/// A flip of the edge ab = (t[k], t[k+1]) of triangle t = (a, b, c) with its neighbour
/// u = (b, a, d): t and u become (c, a, d) and (d, b, c), which cover the same region with the
/// same orientation when the four points are coplanar and acbd is strictly convex.
struct Flip {
  int t, u;
  Triangle first, second;
  int d;  ///< u's apex
};

/// The flip of edge k of triangle t if it keeps the surface's geometry and stays a manifold: a, b,
/// c, d coplanar, the quadrilateral acbd strictly convex (c, d strictly on either side of line ab,
/// a, b strictly on either side of line cd), and cd not an edge of the surface.  All exact.
std::optional<Flip> coplanar_flip(const Surface& s, const EdgeFaces& edge_faces, int t, int k) {
  const Triangle& tr = s.triangles[t];
  const int a = tr[k], b = tr[(k + 1) % 3], c = tr[(k + 2) % 3];
  const auto it = edge_faces.find({std::min(a, b), std::max(a, b)});
  if (it == edge_faces.end() || it->second.size() != 2) return std::nullopt;
  const int u = it->second[0] == t ? it->second[1] : it->second[0];
  int d = -1;
  for (int v : s.triangles[u])
    if (v != a && v != b) d = v;
  if (d < 0 || edge_faces.count({std::min(c, d), std::max(c, d)}) > 0) return std::nullopt;
  if (!maybe_coplanar(s.points[a], s.points[b], s.points[c], s.points[d])) return std::nullopt;
  const Vec3<Exact> A = exact(s.points[a]);
  const Vec3<Exact> n = cross(exact(s.points[b]) - A, exact(s.points[c]) - A);
  if (sign_of(Exact(dot(n, exact(s.points[d]) - A))) != Sign::zero) return std::nullopt;  // not coplanar
  const auto side = [&](int p, int q, int x) {  // x's side of line pq, in the plane of normal n
    const Vec3<Exact> P = exact(s.points[p]);
    return sign_of(Exact(dot(cross(exact(s.points[q]) - P, exact(s.points[x]) - P), n)));
  };
  if (side(a, b, c) != Sign::positive || side(a, b, d) != Sign::negative) return std::nullopt;
  const Sign sa = side(c, d, a), sb = side(c, d, b);
  if (sa == Sign::zero || sb == Sign::zero || sa == sb) return std::nullopt;  // not strictly convex
  return Flip{t, u, Triangle{c, a, d}, Triangle{d, b, c}, d};
}

/// Surface edge flips that match a tie the Delaunay triangulation broke the other way.  For a
/// triangle t that is not a Delaunay face, every coplanar_flip of one of its edges whose two new triangles are Delaunay faces is a candidate; they are taken in
/// order (missing triangles by index, their edges in order), each triangle in at most one flip.
/// Returns the number of flips taken.
size_t tie_flips(Surface& s, const std::vector<int>& missing, const MissingFaces& missing_faces) {
  const EdgeFaces edge_faces = edge_faces_of(s);
  std::vector<Flip> candidates;
  for (int t : missing)
    for (int k = 0; k < 3; ++k)
      if (auto f = coplanar_flip(s, edge_faces, t, k)) candidates.push_back(*f);
  if (candidates.empty()) return 0;
  // One query of the Delaunay triangulation for every candidate's two new triangles.
  Surface trial;
  trial.points = s.points;
  for (const auto& f : candidates) {
    trial.triangles.push_back(f.first);
    trial.triangles.push_back(f.second);
  }
  std::vector<char> absent(trial.triangles.size(), 0);
  for (int t : missing_faces(trial)) absent[t] = 1;
  std::vector<char> used(s.triangles.size(), 0);
  size_t kept = 0;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const Flip& f = candidates[i];
    if (absent[2 * i] || absent[2 * i + 1] || used[f.t] || used[f.u]) continue;
    used[f.t] = used[f.u] = 1;
    s.triangles[f.t] = f.first, s.triangles[f.u] = f.second;
    ++kept;
  }
  return kept;
}


/// Lawson's flips inside the surface's planar regions: an edge between two coplanar triangles
/// whose quadrilateral is strictly convex and not locally Delaunay (the apex of one strictly
/// inside the other's circumcircle, i.e. its equator sphere; exact) is flipped, pass after pass
/// (edges in index order, each triangle at most once a pass) until none is left.  The geometry
/// is unchanged (coplanar_flip), and each maximal planar region ends with a Delaunay
/// triangulation of its vertices constrained by its boundary.  Terminates: each region is a
/// plane triangulation with a fixed vertex set, and a flip of a non-locally-Delaunay edge makes
/// the lifted triangulation strictly lower (Lawson 1977; Cheng, Dey, Shewchuk, Delaunay Mesh
/// Generation, Section 2.3), of which there are finitely many.  Returns the number of flips.
size_t coplanar_delaunay_flips(Surface& s) {
  size_t total = 0;
  for (;;) {
    const EdgeFaces edge_faces = edge_faces_of(s);
    std::vector<char> used(s.triangles.size(), 0);
    size_t flips = 0;
    for (const auto& [e, faces] : edge_faces) {
      if (faces.size() != 2 || used[faces[0]] || used[faces[1]]) continue;
      const int t = faces[0];
      int k = 0;
      while (k < 3 && !(std::min(s.triangles[t][k], s.triangles[t][(k + 1) % 3]) == e.first &&
                        std::max(s.triangles[t][k], s.triangles[t][(k + 1) % 3]) == e.second))
        ++k;
      const auto f = coplanar_flip(s, edge_faces, t, k);
      if (!f) continue;
      if (power_sign(filtered_equator(s.points, s.triangles[t]), s.points[f->d]) != Sign::negative) continue;
      used[f->t] = used[f->u] = 1;
      s.triangles[f->t] = f->first, s.triangles[f->u] = f->second;
      ++flips;
    }
    if (flips == 0) return total;
    total += flips;
  }
}
}  // namespace

std::string ProtectionReport::summary() const {
  std::ostringstream os;
  os << "protection: " << initial_unprotected << " of " << initial_triangles
     << " boundary triangles had a vertex in their equator sphere; ";
  if (bisection_tried > 0) os << "bisection reached its cap after " << bisection_tried << " splits, so ";
  if (rule == ProtectionRule::refinement) {
    os << "refinement of " << facets << " facets: " << splits << " subsegment splits and " << facet_points
       << " facet points in " << rounds << " rounds";
    if (planar_flips + flips > 0) os << "; " << planar_flips + flips << " edges flipped inside facets";
  } else {
    os << splits << " edge splits in " << rounds << " rounds";
    if (planar_flips > 0) os << "; " << planar_flips << " coplanar edges flipped to Delaunay";
    if (flips > 0) os << "; " << flips << " coplanar edges flipped to the Delaunay triangulation's tie breaking";
  }
  if (kind == ProtectingSphere::pencil && pencil_protected > 0)
    os << "; " << pencil_protected << " triangles protected by a pencil sphere (their equator sphere holds a vertex)";
  if (unprotected == 0) {
    os << (kind == ProtectingSphere::pencil ? "; every protecting sphere is empty, every boundary triangle is a Delaunay face"
                                            : "; no equator sphere has a vertex inside, every boundary triangle is a Delaunay face");
  } else if (example_vertex < 0) {
    os << "; " << unprotected << " triangles are not Delaunay faces (ties on their equator spheres, e.g. triangle "
       << example_triangle << ")" << (capped ? ", split cap reached" : "");
  } else {
    os << "; " << unprotected << " triangles still unprotected (e.g. triangle " << example_triangle << " and vertex "
       << example_vertex << ")" << (capped ? (rule == ProtectionRule::refinement ? ", vertex cap reached: sharp input angles can defeat refinement"
                                                         : ", split cap reached: sharp input angles can defeat bisection")
                  : "");
  }
  return os.str();
}

ProtectionReport protect(Surface& s, size_t max_splits, const MissingFaces& missing_faces,
                         const std::function<void(const std::string&)>& progress, ProtectingSphere kind) {
  ProtectionReport r;
  r.kind = kind;
  r.initial_vertices = s.points.size();
  r.initial_triangles = s.triangles.size();
  const auto len2 = [&](int a, int b) {
    const auto d = s.points[a] - s.points[b];
    return squared_norm(d);
  };
  // The input's planar regions made Delaunay by flips first (no vertex added, the geometry
  // unchanged): a CAD part's fan-triangulated faces offend less.  Not repeated after splits,
  // whose halves are coplanar when a midpoint is exact (bisection keeps its own structure).
  r.planar_flips = coplanar_delaunay_flips(s);
  for (;;) {
    const BoxGrid pg = point_grid(s.points);
    auto bad = unprotected_in(s.points, pg, s.triangles);
    r.pencil_protected = 0;
    if (kind == ProtectingSphere::pencil && !bad.empty()) {
      // A triangle with a vertex in its equator sphere is protected by a pencil sphere if it has one.
      std::vector<std::pair<int, int>> still;
      for (const auto& tq : bad) {
        if (pencil_sphere_in(s.points, pg, s.triangles[tq.first])) ++r.pencil_protected;
        else still.push_back(tq);
      }
      bad = std::move(still);
    }
    if (r.rounds == 0) r.initial_unprotected = bad.size();
    r.unprotected = bad.size();
    if (bad.empty() && missing_faces) {
      // Ties (a vertex on an equator sphere) leave the face to the triangulation's tie
      // breaking.  Where a left-out triangle and its neighbour are coplanar, the Delaunay
      // triangulation may have chosen the other diagonal of their quadrilateral: that flip is
      // taken (tie_flips); the triangles left out otherwise are split like offending ones.
      const std::vector<int> missing = missing_faces(s);
      if (!missing.empty() && r.flips < kMaxTieFlipsPerTriangle * s.triangles.size()) {
        const size_t flipped = tie_flips(s, missing, missing_faces);
        if (flipped > 0) {
          r.flips += flipped;
          if (progress)
            progress("protection round " + std::to_string(r.rounds + 1) + ": " + std::to_string(flipped) +
                     " coplanar edges flipped to the Delaunay triangulation's tie breaking");
          ++r.rounds;
          continue;
        }
      }
      for (int t : missing) bad.push_back({t, -1});
      r.missing_faces = bad.size();
      r.unprotected = bad.size();
    }
    if (progress)
      progress("protection round " + std::to_string(r.rounds + 1) + ": " + std::to_string(bad.size()) +
               " triangles offend, " + std::to_string(r.splits) + " splits so far");
    if (bad.empty()) break;
    r.example_triangle = bad[0].first;
    r.example_vertex = bad[0].second;
    if (r.splits >= max_splits || r.capped) {
      r.capped = true;
      break;
    }
    ++r.rounds;
    // Longest edge of each offending triangle; visit by decreasing length.
    struct Candidate {
      double length2;
      int triangle;
      std::pair<int, int> edge;
    };
    std::vector<Candidate> cand;
    for (const auto& [t, q] : bad) {
      const auto& tri = s.triangles[t];
      // The edge the offending vertex encroaches (q inside its diametral sphere: angle aqb
      // obtuse), the longest such; else the longest edge.  As in Ruppert's and Shewchuk's
      // refinement, splitting encroached edges first keeps the splits near the offender (e.g.
      // on a crease of the surface, where longest-edge bisection cascades).
      int best = -1;
      if (q >= 0)
        for (int k = 0; k < 3; ++k) {
          const auto& a = s.points[tri[k]];
          const auto& b = s.points[tri[(k + 1) % 3]];
          if (dot(a - s.points[q], b - s.points[q]) < 0 &&
              (best < 0 || len2(tri[k], tri[(k + 1) % 3]) > len2(tri[best], tri[(best + 1) % 3])))
            best = k;
        }
      if (best < 0) {
        best = 0;
        for (int k = 1; k < 3; ++k)
          if (len2(tri[k], tri[(k + 1) % 3]) > len2(tri[best], tri[(best + 1) % 3])) best = k;
      }
      const int a = tri[best], b = tri[(best + 1) % 3];
      cand.push_back({len2(a, b), t, {std::min(a, b), std::max(a, b)}});
    }
    std::sort(cand.begin(), cand.end(), [](const Candidate& x, const Candidate& y) {
      return x.length2 != y.length2 ? x.length2 > y.length2 : x.triangle < y.triangle;
    });
    EdgeFaces edge_faces = edge_faces_of(s);
    std::vector<char> touched(s.triangles.size(), 0);
    std::map<std::pair<int, int>, int> split_at;  // edge -> new vertex
    for (const auto& c : cand) {
      if (r.splits >= max_splits) break;
      const auto& faces = edge_faces[c.edge];
      if (std::any_of(faces.begin(), faces.end(), [&](int f) { return touched[f] != 0; })) continue;
      const auto& a = s.points[c.edge.first];
      const auto& b = s.points[c.edge.second];
      // The midpoint.  (Ruppert's concentric shells -- a split at the power of two nearest half
      // the length from an input vertex -- were tried: the Wheel's sharp edges then cascaded,
      // thousands of splits, where midpoints protect it with 302.)
      const Vec3<double> m{(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2};
      // The rounded midpoint must make two proper triangles on each side (it fails for an
      // edge a few ulps long): otherwise bisection has reached its end.
      bool ok = !(m == a || m == b);
      for (int f : faces)
        for (int v : s.triangles[f])
          if (ok && v != c.edge.first && v != c.edge.second)
            ok = proper_triangle(a, m, s.points[v]) && proper_triangle(m, b, s.points[v]);
      if (!ok) {
        r.capped = true;
        continue;
      }
      for (int f : faces) touched[f] = 1;
      split_at[c.edge] = static_cast<int>(s.points.size());
      s.points.push_back(m);
      if (++r.splits % 256 == 0)  // the memory budget, as the surface grows
        resources::check_memory("protection", s.points.size(), resources::PeakPerVertex::bounded_mesh);
    }
    std::vector<Triangle> next;
    next.reserve(s.triangles.size() + 2 * split_at.size());
    for (const auto& t : s.triangles) {
      int k = -1, m = -1;
      for (int i = 0; i < 3; ++i) {
        const int a = t[i], b = t[(i + 1) % 3];
        auto it = split_at.find({std::min(a, b), std::max(a, b)});
        if (it != split_at.end()) k = i, m = it->second;
      }
      if (k < 0) {
        next.push_back(t);
        continue;
      }
      const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      next.push_back({a, m, c});
      next.push_back({m, b, c});
    }
    s.triangles = std::move(next);
  }
  if (r.splits > 0 || r.flips > 0 || r.planar_flips > 0) {
    const bool reoriented = s.reoriented;
    s = check_surface(std::move(s));
    s.reoriented = reoriented;
  }
  return r;
}

namespace {

/// Filtered exact sign of ((q - p) x (r - p)) . n: r's side of line pq seen along n.
Sign side_along(const Vec3<double>& p, const Vec3<double>& q, const Vec3<double>& r, const Vec3<double>& n) {
  {
    CGAL::Protect_FPU_rounding<true> upward;
    const auto iv = [](const Vec3<double>& a) { return Vec3<FastInterval>{FastInterval(a.x), FastInterval(a.y), FastInterval(a.z)}; };
    const Vec3<FastInterval> P = iv(p);
    const FastInterval o = dot(cross(iv(q) - P, iv(r) - P), iv(n));
    const Sign fs = sign_of(o);
    if (fs != Sign::uncertain) return fs;
  }
  const Vec3<Exact> P = exact(p);
  return sign_of(Exact(dot(cross(exact(q) - P, exact(r) - P), exact(n))));
}

/// Filtered exact: x strictly inside the diametral sphere of ab ((a - x) . (b - x) < 0).
bool encroaches(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& x) {
  {
    CGAL::Protect_FPU_rounding<true> upward;
    const auto d = [&](const Vec3<double>& p) {
      return Vec3<FastInterval>{FastInterval(p.x) - x.x, FastInterval(p.y) - x.y, FastInterval(p.z) - x.z};
    };
    const Sign fs = sign_of(FastInterval(dot(d(a), d(b))));
    if (fs != Sign::uncertain) return fs == Sign::negative;
  }
  const Vec3<Exact> X = exact(x);
  return sign_of(Exact(dot(exact(a) - X, exact(b) - X))) == Sign::negative;
}

std::uint64_t edge_key(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
  return lo << 32 | hi;
}

/// The surface during protection by refinement: its triangles with their facet (a maximal
/// edge-connected set of exactly coplanar, equally oriented input triangles) and the edge ->
/// triangles map, updated by each operation.  An edge between two facets is a subsegment (a
/// piece of an input edge where the surface bends); subsegments are split, never flipped, so
/// the union of each facet's triangles stays the input facet (up to the rounding of new points).
class FacetMesh {
 public:
  /// The facets of `given` when it is not empty (one per triangle of s), else found from s.
  FacetMesh(Surface& s, const FacetComplex& given) : s_(s) {
    if (!given.empty() && given.facet.size() != s.triangles.size())
      throw std::logic_error("protect_by_refinement: the facet complex does not label the surface's triangles");
    facet_.assign(s.triangles.size(), -1);
    for (size_t t = 0; t < s.triangles.size(); ++t) attach(static_cast<int>(t));
    if (!given.empty()) {
      facet_ = given.facet;
      normal_ = given.normal;
      return;
    }
    // Facets: union of neighbours that are exactly coplanar with the same orientation.
    std::vector<int> parent(s.triangles.size());
    for (size_t t = 0; t < parent.size(); ++t) parent[t] = static_cast<int>(t);
    const auto find = [&](int x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (const auto& [k, tu] : edges_) {
      if (tu[0] < 0 || tu[1] < 0) continue;
      const Triangle& t = s.triangles[tu[0]];
      const int d = apex(tu[1], static_cast<int>(k >> 32), static_cast<int>(k & 0xffffffffu));
      const auto& P = s.points;
      if (!maybe_coplanar(P[t[0]], P[t[1]], P[t[2]], P[d])) continue;
      const Vec3<Exact> A = exact(P[t[0]]);
      const Vec3<Exact> n = cross(exact(P[t[1]]) - A, exact(P[t[2]]) - A);
      if (sign_of(Exact(dot(n, exact(P[d]) - A))) != Sign::zero) continue;
      const Triangle& u = s.triangles[tu[1]];
      const Vec3<Exact> B = exact(P[u[0]]);
      const Vec3<Exact> m = cross(exact(P[u[1]]) - B, exact(P[u[2]]) - B);
      if (sign_of(Exact(dot(n, m))) != Sign::positive) continue;  // folded back: two facets
      parent[find(tu[0])] = find(tu[1]);
    }
    for (size_t t = 0; t < parent.size(); ++t) {
      const int root = find(static_cast<int>(t));
      if (facet_[root] < 0) {
        facet_[root] = static_cast<int>(normal_.size());
        const Triangle& r = s.triangles[root];
        normal_.push_back(cross(s.points[r[1]] - s.points[r[0]], s.points[r[2]] - s.points[r[0]]));
      }
      facet_[t] = facet_[root];
    }
  }
  size_t facets() const { return normal_.size(); }
  int facet(int t) const { return facet_[t]; }
  FacetComplex complex(size_t input_vertices) const { return {facet_, normal_, input_vertices}; }
  const Vec3<double>& normal(int f) const { return normal_[f]; }

  /// The triangle across edge ab from t, or -1.
  int across(int t, int a, int b) const {
    const auto it = edges_.find(edge_key(a, b));
    if (it == edges_.end()) return -1;
    return it->second[0] == t ? it->second[1] : it->second[0];
  }
  bool has_edge(int a, int b) const { return edges_.count(edge_key(a, b)) > 0; }
  /// The triangles on edge ab (-1: none).
  std::array<int, 2> faces(int a, int b) const {
    const auto it = edges_.find(edge_key(a, b));
    return it == edges_.end() ? std::array<int, 2>{-1, -1} : it->second;
  }
  /// An edge between two facets (a subsegment).
  bool is_segment(int a, int b) const {
    const auto it = edges_.find(edge_key(a, b));
    return it != edges_.end() && it->second[0] >= 0 && it->second[1] >= 0 &&
           facet_[it->second[0]] != facet_[it->second[1]];
  }
  int apex(int t, int a, int b) const {
    for (int v : s_.triangles[t])
      if (v != a && v != b) return v;
    return -1;
  }
  /// The subsegments, as (a, b) with a < b, in canonical order.
  std::vector<std::pair<int, int>> segments() const {
    std::vector<std::pair<int, int>> out;
    for (const auto& [k, tu] : edges_)
      if (tu[0] >= 0 && tu[1] >= 0 && facet_[tu[0]] != facet_[tu[1]])
        out.push_back({static_cast<int>(k >> 32), static_cast<int>(k & 0xffffffffu)});
    std::sort(out.begin(), out.end());
    return out;
  }

  /// Splits edge ab at the new vertex m (each incident triangle into two), then restores the
  /// Delaunay property inside the facets around it.
  void split_edge(int a, int b, int m) {
    const auto it = edges_.find(edge_key(a, b));
    const std::array<int, 2> tu = it->second;
    std::vector<std::pair<int, int>> outer;
    for (int t : tu) {
      if (t < 0) continue;
      const Triangle tri = s_.triangles[t];
      int k = 0;
      while (!((tri[k] == a && tri[(k + 1) % 3] == b) || (tri[k] == b && tri[(k + 1) % 3] == a))) ++k;
      const int x = tri[k], y = tri[(k + 1) % 3], c = tri[(k + 2) % 3];
      detach(t);
      s_.triangles[t] = {x, m, c};
      attach(t);
      const int n = add({m, y, c}, facet_[t]);
      (void)n;
      outer.push_back({y, c});
      outer.push_back({c, x});
    }
    for (const auto& [p, q] : outer) legalize(p, q);
  }

  /// Inserts the new vertex m strictly inside triangle t (into three), then Lawson's flips.
  void insert_in(int t, int m) {
    const Triangle tri = s_.triangles[t];
    detach(t);
    s_.triangles[t] = {tri[0], tri[1], m};
    attach(t);
    add({tri[1], tri[2], m}, facet_[t]);
    add({tri[2], tri[0], m}, facet_[t]);
    legalize(tri[0], tri[1]);
    legalize(tri[1], tri[2]);
    legalize(tri[2], tri[0]);
  }

  /// Lawson's flips from edge ab: an edge inside a facet whose quadrilateral is strictly convex
  /// (seen along the facet's normal) and whose one apex is strictly inside the other
  /// triangle's equator sphere is flipped, and the quadrilateral's sides are examined in turn.
  /// Exact decisions; `flips_left` bounds the work (near-coplanar points, whose equator test
  /// is not exactly the planar incircle test, could otherwise cycle).
  void legalize(int a0, int b0) {
    std::vector<std::pair<int, int>> stack{{a0, b0}};
    while (!stack.empty() && flips_left_ > 0) {
      const auto [a, b] = stack.back();
      stack.pop_back();
      const auto it = edges_.find(edge_key(a, b));
      if (it == edges_.end() || it->second[0] < 0 || it->second[1] < 0) continue;
      const int t = it->second[0], u = it->second[1];
      if (facet_[t] != facet_[u]) continue;  // a subsegment: never flipped
      const Vec3<double>& n = normal_[facet_[t]];
      // orient so that t = (p, q, c), u = (q, p, d)
      const Triangle& tr = s_.triangles[t];
      int k = 0;
      while (!((tr[k] == a && tr[(k + 1) % 3] == b) || (tr[k] == b && tr[(k + 1) % 3] == a))) ++k;
      const int p = tr[k], q = tr[(k + 1) % 3], c = tr[(k + 2) % 3];
      const int d = apex(u, a, b);
      if (d < 0 || has_edge(c, d)) continue;
      const auto& P = s_.points;
      if (power_sign(filtered_equator(P, tr), P[d]) != Sign::negative) continue;  // locally Delaunay
      if (side_along(P[p], P[q], P[c], n) != Sign::positive || side_along(P[p], P[q], P[d], n) != Sign::negative) continue;
      const Sign sp = side_along(P[c], P[d], P[p], n), sq = side_along(P[c], P[d], P[q], n);
      if (sp == Sign::zero || sq == Sign::zero || sp == sq) continue;  // not strictly convex
      detach(t);
      detach(u);
      s_.triangles[t] = {c, p, d};
      s_.triangles[u] = {d, q, c};
      attach(t);
      attach(u);
      --flips_left_;
      ++flips_;
      stack.push_back({p, d});
      stack.push_back({d, q});
      stack.push_back({q, c});
      stack.push_back({c, p});
    }
  }
  size_t flips() const { return flips_; }
  void set_flip_budget(size_t n) { flips_left_ = n; }

  /// Where point x lies in facet f, walking from triangle t across the facet's edges (orientation
  /// along the facet's normal, exact): inside a triangle, on an edge, or beyond a subsegment
  /// (the walk would leave the facet there).  Nothing: the walk did not settle.
  struct Location {
    enum Kind { inside, on_edge, beyond } kind;
    int triangle = -1, a = -1, b = -1;
  };
  std::optional<Location> locate(int t, const Vec3<double>& x) const {
    const int f = facet_[t];
    const Vec3<double>& n = normal_[f];
    const size_t limit = 64 + 4 * s_.triangles.size();
    for (size_t step = 0; step < limit; ++step) {
      const Triangle& tr = s_.triangles[t];
      int zero = -1;
      bool moved = false;
      for (int j = 0; j < 3 && !moved; ++j) {
        const int k = static_cast<int>((j + step) % 3);
        const int a = tr[k], b = tr[(k + 1) % 3];
        const Sign o = side_along(s_.points[a], s_.points[b], x, n);
        if (o == Sign::negative) {
          const int u = across(t, a, b);
          if (u < 0 || facet_[u] != f) return Location{Location::beyond, t, a, b};
          t = u;
          moved = true;
        } else if (o == Sign::zero) {
          zero = k;
        }
      }
      if (moved) continue;
      if (zero >= 0) return Location{Location::on_edge, t, tr[zero], tr[(zero + 1) % 3]};
      return Location{Location::inside, t, -1, -1};
    }
    return std::nullopt;
  }

 private:
  Surface& s_;
  std::vector<int> facet_;
  std::vector<Vec3<double>> normal_;
  std::unordered_map<std::uint64_t, std::array<int, 2>> edges_;
  size_t flips_left_ = 0, flips_ = 0;

  int add(const Triangle& tri, int facet) {
    const int t = static_cast<int>(s_.triangles.size());
    s_.triangles.push_back(tri);
    facet_.push_back(facet);
    attach(t);
    return t;
  }
  void attach(int t) {
    const Triangle& tr = s_.triangles[t];
    for (int k = 0; k < 3; ++k) {
      auto [it, fresh] = edges_.try_emplace(edge_key(tr[k], tr[(k + 1) % 3]), std::array<int, 2>{-1, -1});
      (it->second[0] < 0 ? it->second[0] : it->second[1]) = t;
    }
  }
  void detach(int t) {
    const Triangle& tr = s_.triangles[t];
    for (int k = 0; k < 3; ++k) {
      auto it = edges_.find(edge_key(tr[k], tr[(k + 1) % 3]));
      if (it == edges_.end()) continue;
      if (it->second[0] == t) it->second[0] = -1;
      else if (it->second[1] == t) it->second[1] = -1;
      if (it->second[0] < 0) std::swap(it->second[0], it->second[1]);
      if (it->second[0] < 0) edges_.erase(it);
    }
  }
};

/// The double nearest the midpoint of ab, if it makes two proper triangles with every apex
/// across ab (it fails for an edge a few ulps long: refinement has reached its end).
std::optional<Vec3<double>> proper_midpoint(const Surface& s, const FacetMesh& fm, int a, int b, size_t input_vertices) {
  const auto& A = s.points[a];
  const auto& B = s.points[b];
  Vec3<double> m{(A.x + B.x) / 2, (A.y + B.y) / 2, (A.z + B.z) / 2};
  // Concentric shells (Ruppert 1995; Shewchuk): a subsegment with exactly one input vertex is
  // split at the power of two (of the input's unit) nearest half its length from that vertex,
  // so that subsegments meeting at a small input angle are split at equal distances and stop
  // encroaching each other.
  const bool ia = static_cast<size_t>(a) < input_vertices, ib = static_cast<size_t>(b) < input_vertices;
  if (ia != ib) {
    const Vec3<double>& O = ia ? A : B;
    const Vec3<double>& X = ia ? B : A;
    const double len = std::sqrt(squared_norm(X - O));
    const double shell = std::exp2(std::round(std::log2(len / 2)));
    const double f = shell / len;
    if (f > 0.25 && f < 0.75) m = {O.x + (X.x - O.x) * f, O.y + (X.y - O.y) * f, O.z + (X.z - O.z) * f};
  }
  if (m == A || m == B) return std::nullopt;
  for (int t : fm.faces(a, b)) {
    if (t < 0) continue;
    const int c = fm.apex(t, a, b);
    if (!proper_triangle(A, m, s.points[c]) || !proper_triangle(m, B, s.points[c])) return std::nullopt;
  }
  return m;
}

}  // namespace

ProtectionReport protect_by_refinement(Surface& s, size_t max_points, const MissingFaces& missing_faces,
                                       const std::function<void(const std::string&)>& progress,
                                       const std::vector<int>& split_first, FacetComplex* complex) {
  ProtectionReport r;
  r.rule = ProtectionRule::refinement;
  std::vector<std::pair<int, Triangle>> first;  // split_first with its corners before the flips
  for (int t : split_first) first.push_back({t, s.triangles[t]});
  r.initial_vertices = s.points.size();
  r.initial_triangles = s.triangles.size();
  static const FacetComplex none;
  const FacetComplex& given = complex ? *complex : none;
  // The input's vertices (concentric shells): the first call's, on a continued call.
  const size_t input_vertices = given.empty() ? s.points.size() : given.input_vertices;
  FacetMesh fm(s, given);
  r.facets = fm.facets();
  fm.set_flip_budget(std::numeric_limits<size_t>::max());
  // The facets' triangulations made Delaunay first (Lawson: no vertex added).
  for (size_t t = 0; t < s.triangles.size(); ++t) {
    const Triangle tr = s.triangles[t];
    for (int k = 0; k < 3; ++k) fm.legalize(tr[k], tr[(k + 1) % 3]);
  }
  r.planar_flips = fm.flips();
  const auto added = [&] { return r.splits + r.facet_points; };
  // Every vertex's coordinates: a new point equal to an existing vertex is not placed.
  std::set<std::array<double, 3>> at;
  for (const auto& p : s.points) at.insert({p.x, p.y, p.z});
  const auto taken = [&](const Vec3<double>& x) { return at.count({x.x, x.y, x.z}) > 0; };
  const auto new_vertex = [&](const Vec3<double>& x) {
    at.insert({x.x, x.y, x.z});
    s.points.push_back(x);
    if (s.points.size() % 256 == 0)  // the memory budget, as the surface grows
      resources::check_memory("protection", s.points.size(), resources::PeakPerVertex::bounded_mesh);
    return static_cast<int>(s.points.size()) - 1;
  };
  // A split of subsegment ab at its midpoint; false when the midpoint is no proper split.
  const auto split = [&](int a, int b) {
    if (!fm.has_edge(a, b)) return true;  // already split this round
    const auto m = proper_midpoint(s, fm, a, b, input_vertices);
    if (!m || taken(*m)) return false;
    fm.set_flip_budget(16 * s.triangles.size() + 1024);
    fm.split_edge(a, b, new_vertex(*m));
    ++r.splits;
    return true;
  };
  for (;;) {
    const BoxGrid pg = point_grid(s.points);
    std::vector<std::pair<int, int>> bad = unprotected_in(s.points, pg, s.triangles);
    if (r.rounds == 0) {
      r.initial_unprotected = bad.size();
      for (const auto& [t, corners] : first)  // (one a flip changed is left out; listed twice: done once)
        if (s.triangles[t] == corners) bad.push_back({t, -1});
    }
    if (bad.empty() && missing_faces) {
      for (int t : missing_faces(s)) bad.push_back({t, -1});
      r.missing_faces = bad.size();
    }
    r.unprotected = bad.size();
    if (progress)
      progress("protection round " + std::to_string(r.rounds + 1) + ": " + std::to_string(bad.size()) +
               " triangles offend, " + std::to_string(added()) + " vertices added so far");
    if (bad.empty()) break;
    r.example_triangle = bad[0].first, r.example_vertex = bad[0].second;
    if (added() >= max_points || r.capped) {
      r.capped = true;
      break;
    }
    ++r.rounds;
    // An offending triangle gets its circumcentre (the centre of its equator sphere),
    // unless that point lies beyond its facet or encroaches a subsegment: then the subsegment
    // is split instead (Shewchuk, Tetrahedral mesh generation by Delaunay refinement, 1998).
    const auto segs = fm.segments();
    BoxGrid seg_grid(spacing(s.points));
    for (size_t i = 0; i < segs.size(); ++i) {
      const auto& A = s.points[segs[i].first];
      const auto& B = s.points[segs[i].second];
      const Vec3<double> mid{(A.x + B.x) / 2, (A.y + B.y) / 2, (A.z + B.z) / 2};
      seg_grid.insert(static_cast<int>(i), around(mid, std::sqrt(squared_norm(A - B)) / 2 * (1 + 1e-9) + 1e-300));
    }
    struct Target {
      int triangle;
      Triangle corners;
      Vec3<double> centre;
    };
    std::vector<Target> targets;
    for (const auto& [t, q] : bad) {
      (void)q;
      targets.push_back({t, s.triangles[t], filtered_equator(s.points, s.triangles[t]).centre});
    }
    size_t progress_made = 0;
    for (const Target& g : targets) {
      if (added() >= max_points) break;
      if (s.triangles[g.triangle] != g.corners) continue;  // changed this round: next round
      const auto loc = fm.locate(g.triangle, g.centre);
      const Triangle tr = g.corners;
      const auto longest = [&] {
        int k = 0;
        for (int j = 1; j < 3; ++j)
          if (squared_norm(s.points[tr[j]] - s.points[tr[(j + 1) % 3]]) >
              squared_norm(s.points[tr[k]] - s.points[tr[(k + 1) % 3]]))
            k = j;
        return std::pair<int, int>{tr[k], tr[(k + 1) % 3]};
      };
      if (!loc) {
        const auto [a, b] = longest();
        progress_made += split(a, b) ? 1 : 0;
        continue;
      }
      if (loc->kind == FacetMesh::Location::beyond) {
        progress_made += split(loc->a, loc->b) ? 1 : 0;
        continue;
      }
      // Subsegments the circumcentre encroaches (still present) are split instead.
      std::vector<std::pair<int, int>> hit;
      seg_grid.query(Box{g.centre, g.centre}, [&](int i) {
        const auto [a, b] = segs[i];
        if (fm.is_segment(a, b) && encroaches(s.points[a], s.points[b], g.centre)) hit.push_back(segs[i]);
      });
      if (!hit.empty()) {
        std::sort(hit.begin(), hit.end());
        for (const auto& [a, b] : hit) progress_made += split(a, b) ? 1 : 0;
        continue;
      }
      if (taken(g.centre)) continue;
      fm.set_flip_budget(16 * s.triangles.size() + 1024);
      if (loc->kind == FacetMesh::Location::on_edge) {
        if (fm.is_segment(loc->a, loc->b)) {
          progress_made += split(loc->a, loc->b) ? 1 : 0;
          continue;
        }
        fm.split_edge(loc->a, loc->b, new_vertex(g.centre));
      } else {
        fm.insert_in(loc->triangle, new_vertex(g.centre));
      }
      ++r.facet_points;
      ++progress_made;
    }
    if (progress_made == 0) r.capped = true;  // nothing could be placed: refinement has reached its end
  }
  r.flips = fm.flips() - r.planar_flips;
  if (r.unprotected == 0 && (added() > 0 || fm.flips() > 0)) {  // (unprotected: the caller refuses it with the summary)
    const bool reoriented = s.reoriented;
    s = check_surface(std::move(s));  // (keeps the triangles' order: their facets stay theirs)
    s.reoriented = reoriented;
  }
  if (complex && r.unprotected == 0) *complex = fm.complex(input_vertices);
  return r;
}

ConformityReport certify_conformity(const std::vector<Vec3<double>>& points, const std::vector<double>& weights,
                                    const std::vector<Triangle>& triangles) {
  ConformityReport r;
  r.triangles = triangles.size();
  double wmax = 0;
  for (double w : weights) wmax = std::max(wmax, w);
  const BoxGrid grid = point_grid(points);
  const auto wp = [&](int v) { return geometry::WeightedPoint<Exact>{exact(points[v]), Exact(weights[v])}; };
  std::vector<int> undecided;
  std::optional<Sphere<Exact>> oc_cache;  // the exact orthocircle, when the filter's second step made it
  for (size_t ti = 0; ti < triangles.size(); ++ti) {
    const auto& t = triangles[ti];
    oc_cache.reset();
    // Filter: the weighted equator sphere (s = 0) by interval arithmetic on the inputs, with
    // every other vertex certainly outside it: certified, at the equator, strictly.
    if (const auto ioc = interval_orthocircle({points[t[0]], points[t[1]], points[t[2]]},
                                              {weights[t[0]], weights[t[1]], weights[t[2]]})) {
      const auto& c = ioc->point;
      const double rho = std::sqrt(std::max(0.0, ioc->weight.sup()));
      const double slack = std::max({c.x.sup() - c.x.inf(), c.y.sup() - c.y.inf(), c.z.sup() - c.z.inf()});
      const double reach = (rho + std::sqrt(wmax) + slack) * (1 + 1e-9) + 1e-300;
      const Vec3<double> cd{CGAL::to_double(c.x), CGAL::to_double(c.y), CGAL::to_double(c.z)};
      // The vertices the enclosure leaves undecided (beyond kUndecided: the LP below).
      constexpr size_t kUndecided = 32;
      bool certain = true, too_many = false;
      undecided.clear();
      grid.query(around(cd, reach), [&](int q) {
        if (too_many || incident(t, q)) return;
        if (!(power_enclosure(c.x, c.y, c.z, ioc->weight, points[q], weights[q]).inf() > 0)) {
          certain = false;
          if (undecided.size() == kUndecided) too_many = true;
          else undecided.push_back(q);
        }
      });
      if (certain) {
        ++r.certified;
        ++r.at_equator;
        continue;
      }
      if (!too_many) {
        // s = 0 decided exactly on the undecided vertices alone (every other vertex is
        // certainly outside the s = 0 sphere, so its LP root has the sign of its slope and can
        // neither exclude s = 0 nor close the interval there): when every undecided vertex has
        // power >= 0, s = 0 is admissible, exactly as the LP below finds it, and the triangle is
        // tied iff a vertex lies on every sphere of the pencil (power 0, slope 0) or vertices
        // on the s = 0 sphere bound s from both sides (lo = hi = 0).
        if (const auto o = geometry::orthocircle(wp(t[0]), wp(t[1]), wp(t[2]))) oc_cache = *o;
        if (oc_cache) {
          const Vec3<Exact> c0 = oc_cache->point;
          const Vec3<Exact> n = cross(wp(t[1]).point - wp(t[0]).point, wp(t[2]).point - wp(t[0]).point);
          bool admissible = true, tie = false, below = false, above = false;
          for (int q : undecided) {
            const Vec3<Exact> d = exact(points[q]) - c0;
            const int p0 = sgn(Exact(squared_norm(d) - oc_cache->weight - Exact(weights[q])));
            if (p0 < 0) {
              admissible = false;
              break;
            }
            if (p0 > 0) continue;
            const int slope = sgn(Exact(dot(n, d)));
            if (slope == 0) tie = true;
            else (slope > 0 ? above : below) = true;
          }
          if (admissible) {
            ++r.certified;
            ++r.at_equator;
            r.tied += tie || (above && below) ? 1 : 0;
            continue;
          }
        }
      }
    }
    std::optional<Sphere<Exact>> oc = oc_cache;
    if (!oc) {
      if (const auto o = geometry::orthocircle(wp(t[0]), wp(t[1]), wp(t[2]))) oc = *o;
    }
    bool certified = false, at_equator = false, strict = false;
    if (oc) {
      const Vec3<Exact> c0 = oc->point;
      const Exact r02 = oc->weight;
      const Vec3<Exact> n = cross(wp(t[1]).point - wp(t[0]).point, wp(t[2]).point - wp(t[0]).point);
      const Exact n2 = squared_norm(n);
      const Exact rho2 = r02 > 0 ? r02 : Exact(0);
      const double rho = std::sqrt(to_iv(rho2).sup());
      const double reach =
          (rho * (kPencilReach + std::sqrt(1 + kPencilReach * kPencilReach)) + std::sqrt(wmax)) * (1 + 1e-9) + 1e-300;
      std::optional<Exact> lo, hi;  // closed bounds on s: pi(q, s) >= 0 for every q
      bool infeasible = false, tie = false;
      const Vec3<double> cd{c0.x.get_d(), c0.y.get_d(), c0.z.get_d()};
      // (s = 0 with every vertex certainly outside was tried by the interval filter above; the
      // LP below finds s0 = 0 for it too, counted the same way.)
      grid.query(around(cd, reach), [&](int q) {
        if (infeasible || incident(t, q)) return;
        const Vec3<Exact> d = exact(points[q]) - c0;
        const Exact p0 = Exact(squared_norm(d) - r02 - Exact(weights[q]));
        const Exact slope = Exact(2 * dot(n, d));
        if (sgn(slope) == 0) {
          if (sgn(p0) < 0) infeasible = true;
          if (sgn(p0) == 0) tie = true;  // on every sphere of the pencil
          return;
        }
        const Exact root = Exact(p0 / slope);  // pi(q, s) > 0 iff s < root (slope > 0) or s > root
        if (sgn(slope) > 0) {
          if (!hi || root < *hi) hi = root;
        } else {
          if (!lo || root > *lo) lo = root;
        }
      });
      if (!infeasible && (!lo || !hi || *lo <= *hi)) {
        // the admissible s closest to 0, within s^2 |n|^2 <= k^2 R0^2 (k = kPencilReach)
        const Exact s2max = Exact(Exact(kPencilReach * kPencilReach) * rho2 / n2);
        Exact s0 = 0;
        if (lo && sgn(*lo) > 0) s0 = *lo;
        if (hi && sgn(*hi) < 0) s0 = *hi;
        if (Exact(s0 * s0) <= s2max) {
          certified = true;
          at_equator = sgn(s0) == 0;
          // strict: an open interval of admissible s (every other vertex strictly outside)
          strict = !tie && (!lo || !hi || *lo < *hi) && (sgn(s0) == 0 ? true : Exact(s0 * s0) < s2max);
        }
      }
    }
    if (certified) {
      ++r.certified;
      r.at_equator += at_equator ? 1 : 0;
      r.tied += strict ? 0 : 1;
    } else if (r.first_failure < 0) {
      r.first_failure = static_cast<int>(ti);
    }
  }
  return r;
}

}  // namespace sliverkit::bounded
