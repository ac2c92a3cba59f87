// SPDX-License-Identifier: MIT
#include "triangulation/validate.hpp"

#include "geometry/integer_scaling.hpp"
#include "geometry/orthosphere.hpp"
#include "geometry/tetra_quality.hpp"

#include <algorithm>
#include <iterator>
#include <map>
#include <unordered_map>

namespace sliverkit::triangulation {
namespace {

using geometry::Interval;
using geometry::IntegerScaling;
using geometry::Sign;
using geometry::sign_of;

/// The mesh's points as exact integers in a common unit 2^E (weights in 2^(2E)).
struct IntegerMesh {
  IntegerScaling scale;
  std::vector<std::array<mpz_class, 3>> X;
  std::vector<mpz_class> W;
  mpz_class unit_offset;  ///< 2^(-E): an offset of 1 in integer units

  explicit IntegerMesh(const PeriodicMesh& m) {
    for (const auto& p : m.points) {
      scale.coordinate(p.x);
      scale.coordinate(p.y);
      scale.coordinate(p.z);
    }
    for (double w : m.weights) scale.weight(w);
    scale.offset();
    X.reserve(m.points.size());
    for (const auto& p : m.points) X.push_back({scale.integer(p.x), scale.integer(p.y), scale.integer(p.z)});
    W.reserve(m.points.size());
    for (size_t i = 0; i < m.points.size(); ++i)
      W.push_back(m.weights.empty() ? mpz_class(0) : scale.integer(m.weights[i], 2));
    unit_offset = scale.integer_offset(1);
  }
  std::array<mpz_class, 3> point(int v, const Offset& o) const {
    return {X[v][0] + o[0] * unit_offset, X[v][1] + o[1] * unit_offset, X[v][2] + o[2] * unit_offset};
  }
};

/// Vectors of the two number types the tests run in: exact integers (mpz_class) and intervals
/// (the filter).  Each operation is written out in one order, on which the filter's rounding
/// depends.
template <class T>
using V3 = std::array<T, 3>;
template <class T>
V3<T> sub3(const V3<T>& a, const V3<T>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <class T>
T det3(const V3<T>& a, const V3<T>& b, const V3<T>& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}
template <class T>
T dot3(const V3<T>& a, const V3<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// Power test of the facet opposite vertex 0..3 of a cell: sign of pi(z^, e^) where z^ is the
/// orthosphere of the cell's weighted points and e^ the opposite weighted point.  By the Schur
/// complement, det[M l; e^T l_e] = det(M) pi with M the rows e_i = x_i - a and
/// l_i = |e_i|^2 - (w_i - w_a): sign(pi) = sign(D4) sign(det M).  D4 and det M, in T, from
/// the five points (a = point(0) first) and the weights minus a's (weight_difference(i)).
template <class T>
struct PowerDeterminants {
  T d4, m123;
};
template <class T, class Point, class WeightDifference>
PowerDeterminants<T> power_determinants(const Point& point, const WeightDifference& weight_difference) {
  const V3<T> a = point(0);
  std::array<V3<T>, 4> e;
  std::array<T, 4> l;
  for (int i = 0; i < 4; ++i) {
    e[i] = sub3(point(i + 1), a);
    l[i] = dot3(e[i], e[i]) - weight_difference(i + 1);
  }
  const T m123 = det3(e[0], e[1], e[2]);
  const T d4 = -l[0] * det3(e[1], e[2], e[3]) + l[1] * det3(e[0], e[2], e[3]) -
               l[2] * det3(e[0], e[1], e[3]) + l[3] * m123;
  return {d4, m123};
}

/// The power test exactly.
int power_sign_exact(const IntegerMesh& im, const std::array<std::pair<int, Offset>, 5>& pts) {
  const auto d = power_determinants<mpz_class>(
      [&](int i) { return im.point(pts[i].first, pts[i].second); },
      [&](int i) { return mpz_class(im.W[pts[i].first] - im.W[pts[0].first]); });
  return sgn(d.d4) * sgn(d.m123);
}

/// The filter's intervals: CGAL::Interval_nt<false>, which needs the rounding mode upward,
/// set once for the whole facet loop (CGAL::Protect_FPU_rounding in validate) instead of at
/// every operation; the same outward-rounded bounds as Interval_nt<true>.
using FilterInterval = CGAL::Interval_nt<false>;

template <class I = Interval>
V3<I> ipoint(const PeriodicMesh& m, int v, const Offset& o) {
  const auto& p = m.points[v];
  return {I(p.x) + o[0], I(p.y) + o[1], I(p.z) + o[2]};
}

/// The same power test in interval arithmetic: a sign, or 2 (= uncertain).  The rounding mode
/// must be upward (CGAL::Protect_FPU_rounding<true>).
int power_sign_filtered(const PeriodicMesh& m, const std::array<std::pair<int, Offset>, 5>& pts) {
  const auto weight = [&](int i) { return m.weights.empty() ? 0.0 : m.weights[pts[i].first]; };
  const auto d = power_determinants<FilterInterval>(
      [&](int i) { return ipoint<FilterInterval>(m, pts[i].first, pts[i].second); },
      [&](int i) { return FilterInterval(weight(i)) - FilterInterval(weight(0)); });
  const Sign s1 = sign_of(d.d4), s2 = sign_of(d.m123);
  if (s1 == Sign::uncertain || s2 == Sign::uncertain) return 2;
  return geometry::to_int(s1) * geometry::to_int(s2);
}

/// Canonical key of a facet: its three (vertex, offset) refs translated so the smallest ref
/// has offset 0, sorted.  Two cells share a facet iff their keys are equal.
struct FacetKey {
  std::array<int, 12> k;
  bool operator==(const FacetKey& o) const { return k == o.k; }
};
struct FacetKeyHash {
  size_t operator()(const FacetKey& f) const {
    size_t h = 1469598103934665603ull;
    for (int x : f.k) h = (h ^ static_cast<size_t>(x + 0x9e3779b9)) * 1099511628211ull;
    return h;
  }
};
using Ref = std::pair<int, Offset>;

FacetKey facet_key(std::array<Ref, 3> refs, Offset* base) {
  std::sort(refs.begin(), refs.end());
  *base = refs[0].second;
  FacetKey key;
  for (int i = 0; i < 3; ++i) {
    key.k[4 * i] = refs[i].first;
    for (int d = 0; d < 3; ++d) key.k[4 * i + 1 + d] = refs[i].second[d] - (*base)[d];
  }
  return key;
}

/// Pairs the facets of the cells by facet matching: calls on_pair(ci, i, cj, j, opp) for every
/// facet shared by cell ci (opposite its vertex i) and cell cj (opposite j), with opp the
/// offset of cj's vertex j in ci's frame.  Returns the number of unmatched facets.
template <class OnPair>
size_t pair_facets(const PeriodicMesh& mesh, OnPair on_pair,
                   std::vector<std::pair<int, int>>* unmatched = nullptr) {
  std::unordered_map<FacetKey, std::pair<int, int>, FacetKeyHash> first_side;
  first_side.reserve(mesh.cells.size() * 2 + 16);
  for (size_t ci = 0; ci < mesh.cells.size(); ++ci) {
    const auto& c = mesh.cells[ci];
    for (int i = 0; i < 4; ++i) {
      std::array<Ref, 3> refs;
      for (int j = 0, n = 0; j < 4; ++j)
        if (j != i) refs[n++] = {c.vertex[j], c.offset[j]};
      Offset base;
      const FacetKey key = facet_key(refs, &base);
      auto it = first_side.find(key);
      if (it == first_side.end()) {
        first_side.emplace(key, std::make_pair(static_cast<int>(ci), i));
        continue;
      }
      const auto [cj, j] = it->second;
      first_side.erase(it);
      const auto& d = mesh.cells[cj];
      // The other cell's frame differs by the offset of the facet's smallest ref.
      std::array<Ref, 3> drefs;
      for (int a = 0, n = 0; a < 4; ++a)
        if (a != j) drefs[n++] = {d.vertex[a], d.offset[a]};
      Offset dbase;
      facet_key(drefs, &dbase);
      const Offset opp{d.offset[j][0] + base[0] - dbase[0], d.offset[j][1] + base[1] - dbase[1],
                       d.offset[j][2] + base[2] - dbase[2]};
      on_pair(static_cast<int>(ci), i, cj, j, opp);
    }
  }
  if (unmatched) {
    for (const auto& [key, side] : first_side) unmatched->push_back(side);
    std::sort(unmatched->begin(), unmatched->end());
  }
  return first_side.size();
}

/// Validates a periodic triangulation (walls == nullptr) or a bounded one whose unmatched
/// facets must be exactly the walls (boundary triangles, outward, all offsets 0).
ValidationReport validate(const PeriodicMesh& mesh, const std::vector<std::array<int, 3>>* walls = nullptr) {
  ValidationReport r;
  r.cells = mesh.cells.size();
  const IntegerMesh im(mesh);
  const auto note = [&](const std::string& what) {
    if (r.first_problem.empty()) r.first_problem = what;
  };
  // Orientation and total volume, exactly: sum of 6V in units 2^(3E) must be 6 * 2^(-3E).
  mpz_class volume6;
  std::vector<char> is_vertex(mesh.points.size(), 0);
  for (size_t ci = 0; ci < mesh.cells.size(); ++ci) {
    const auto& c = mesh.cells[ci];
    const V3<mpz_class> p0 = im.point(c.vertex[0], c.offset[0]);
    const mpz_class det = det3(sub3(im.point(c.vertex[1], c.offset[1]), p0), sub3(im.point(c.vertex[2], c.offset[2]), p0),
                               sub3(im.point(c.vertex[3], c.offset[3]), p0));
    if (sgn(det) <= 0) {
      ++r.non_positive_cells;
      note("cell " + std::to_string(ci) + " is not positively oriented");
    }
    volume6 += det;
    for (int v : c.vertex) is_vertex[v] = 1;
  }
  mpz_class expected = 6 * im.unit_offset * im.unit_offset * im.unit_offset;
  if (walls) {  // 6 times the volume enclosed by the boundary: sum of det(a, b, c)
    expected = 0;
    for (const auto& t : *walls)
      expected += det3(im.point(t[0], {0, 0, 0}), im.point(t[1], {0, 0, 0}), im.point(t[2], {0, 0, 0}));
  }
  r.volume_is_one = volume6 == expected;
  if (!r.volume_is_one)
    note(walls ? "the cells' volumes do not sum to the volume enclosed by the boundary"
               : "the cells' volumes do not sum to the volume of the period");
  for (char v : is_vertex) r.missing_vertices += v ? 0 : 1;

  // Adjacency by facet matching, then the local regularity of each shared facet (the filter's
  // rounding mode upward for the whole loop; restored at the end of the block).
  std::vector<std::pair<int, int>> open_facets;
  size_t unmatched = 0;
  {
  CGAL::Protect_FPU_rounding<true> upward;
  unmatched = pair_facets(mesh, [&](int ci, int i, int cj, int j, const Offset& opp) {
    const auto& c = mesh.cells[ci];
    const auto& d = mesh.cells[cj];
    // Agreement with the snapshot's (CGAL's) adjacency.
    if (c.neighbor[i] != cj || c.opposite_vertex[i] != d.vertex[j] || c.opposite_offset[i] != opp) {
      ++r.adjacency_errors;
      note("cell " + std::to_string(ci) + ": stored neighbour across facet " + std::to_string(i) +
           " disagrees with the facet matching");
    }
    const std::array<Ref, 5> five{Ref{c.vertex[0], c.offset[0]}, Ref{c.vertex[1], c.offset[1]},
                                  Ref{c.vertex[2], c.offset[2]}, Ref{c.vertex[3], c.offset[3]},
                                  Ref{d.vertex[j], opp}};
    int s = power_sign_filtered(mesh, five);
    if (s == 2) {
      ++r.filter_failures;
      s = power_sign_exact(im, five);
    }
    ++r.facets;
    if (s < 0) {
      ++r.non_regular_facets;
      note("facet " + std::to_string(i) + " of cell " + std::to_string(ci) +
           " is not locally regular (the opposite vertex lies inside the orthosphere)");
    } else if (s == 0) {
      ++r.cospherical_facets;
    }
  }, walls ? &open_facets : nullptr);
  }
  if (walls) {
    // Every unmatched facet must be a wall, stored as such, and every wall used exactly once.
    std::map<std::array<int, 3>, int> uses;
    for (const auto& t : *walls) {
      std::array<int, 3> k = t;
      std::sort(k.begin(), k.end());
      uses[k] = 0;
    }
    for (const auto& [ci, i] : open_facets) {
      const auto& c = mesh.cells[ci];
      std::array<int, 3> k;
      bool zero = true;
      for (int j = 0, n = 0; j < 4; ++j)
        if (j != i) k[n++] = c.vertex[j], zero = zero && c.offset[j] == Offset{0, 0, 0};
      std::sort(k.begin(), k.end());
      auto it = uses.find(k);
      if (!zero || it == uses.end() || it->second++ > 0 || c.neighbor[i] != kWall) {
        ++r.adjacency_errors;
        note("facet " + std::to_string(i) + " of cell " + std::to_string(ci) +
             " is unmatched but not a boundary triangle (or a boundary triangle met twice)");
      }
    }
    for (const auto& [k, n] : uses)
      if (n != 1) {
        ++r.adjacency_errors;
        note("a boundary triangle is not a facet of exactly one cell");
      }
  } else if (unmatched > 0) {
    r.adjacency_errors += unmatched;
    note(std::to_string(unmatched) + " facets are not shared by two cells");
  }
  r.ok = r.non_regular_facets == 0 && r.non_positive_cells == 0 && r.adjacency_errors == 0 && r.volume_is_one &&
         !mesh.cells.empty();
  if (mesh.cells.empty()) note("no cells");
  return r;
}

}  // namespace

bool same_cells(const PeriodicMesh& a, const PeriodicMesh& b, size_t* differences) {
  const auto keys = [](const PeriodicMesh& m) {
    std::vector<std::array<int, 16>> out;
    out.reserve(m.cells.size());
    for (const auto& c : m.cells) {
      std::array<Ref, 4> r{Ref{c.vertex[0], c.offset[0]}, Ref{c.vertex[1], c.offset[1]},
                           Ref{c.vertex[2], c.offset[2]}, Ref{c.vertex[3], c.offset[3]}};
      std::sort(r.begin(), r.end());
      const Offset base = r[0].second;
      std::array<int, 16> k;
      for (int i = 0; i < 4; ++i) {
        k[4 * i] = r[i].first;
        for (int d = 0; d < 3; ++d) k[4 * i + 1 + d] = r[i].second[d] - base[d];
      }
      out.push_back(k);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  const auto ka = keys(a), kb = keys(b);
  std::vector<std::array<int, 16>> diff;
  std::set_symmetric_difference(ka.begin(), ka.end(), kb.begin(), kb.end(), std::back_inserter(diff));
  if (differences) *differences = diff.size();
  return diff.empty();
}

size_t rebuild_adjacency(PeriodicMesh& mesh) {
  struct Link {
    int ci, i, cj, j;
    Offset opp;
  };
  std::vector<Link> links;
  const size_t unmatched = pair_facets(mesh, [&](int ci, int i, int cj, int j, const Offset& opp) {
    links.push_back({ci, i, cj, j, opp});
  });
  for (const auto& l : links) {
    auto& c = mesh.cells[l.ci];
    auto& d = mesh.cells[l.cj];
    // the same translation maps cj's frame into ci's: apply its inverse to c's vertex
    const Offset shift{l.opp[0] - d.offset[l.j][0], l.opp[1] - d.offset[l.j][1], l.opp[2] - d.offset[l.j][2]};
    c.neighbor[l.i] = l.cj;
    c.opposite_vertex[l.i] = d.vertex[l.j];
    c.opposite_offset[l.i] = l.opp;
    d.neighbor[l.j] = l.ci;
    d.opposite_vertex[l.j] = c.vertex[l.i];
    d.opposite_offset[l.j] = {c.offset[l.i][0] - shift[0], c.offset[l.i][1] - shift[1], c.offset[l.i][2] - shift[2]};
  }
  return unmatched;
}

ValidationReport is_delaunay_exact(const PeriodicMesh& mesh) {
  for (size_t i = 0; i < mesh.weights.size(); ++i)
    if (mesh.weights[i] != 0) {
      ValidationReport r;
      r.first_problem = "point " + std::to_string(i + 1) + " has a non-zero weight: not a Delaunay triangulation";
      return r;
    }
  ValidationReport r = validate(mesh);
  if (r.missing_vertices > 0) {
    r.ok = false;
    if (r.first_problem.empty())
      r.first_problem = std::to_string(r.missing_vertices) + " points are vertices of no cell";
  }
  return r;
}

ValidationReport is_regular_exact(const PeriodicMesh& mesh) { return validate(mesh); }

ValidationReport is_regular_exact_bounded(const PeriodicMesh& mesh, const std::vector<std::array<int, 3>>& walls) {
  ValidationReport r = validate(mesh, &walls);
  if (r.missing_vertices > 0) {
    if (r.first_problem.empty()) r.first_problem = std::to_string(r.missing_vertices) + " points are vertices of no cell";
    r.ok = false;
  }
  return r;
}

std::vector<Exact> nearest_neighbour_distance2(const PeriodicMesh& delaunay) {
  std::vector<Exact> n2(delaunay.points.size(), Exact(-1));
  for (const auto& c : delaunay.cells)
    for (const auto& e : geometry::kEdges) {
      const Exact d2 = geometry::squared_distance(delaunay.exact_point(c, e[0]), delaunay.exact_point(c, e[1]));
      for (int v : {c.vertex[e[0]], c.vertex[e[1]]})
        if (n2[v] < 0 || d2 < n2[v]) n2[v] = d2;
    }
  return n2;
}

WeightPropertyReport check_weight_property(const PeriodicMesh& delaunay, const std::vector<double>& weights,
                                           double omega0) {
  WeightPropertyReport r;
  const auto n2 = nearest_neighbour_distance2(delaunay);
  const Exact w0(omega0);
  r.max_usage = 0;
  for (size_t i = 0; i < weights.size() && i < n2.size(); ++i) {
    const Exact w(weights[i]);
    const Exact cap = w0 * w0 * n2[i];
    const bool bad = w < 0 || n2[i] <= 0 || w > cap;
    if (n2[i] > 0) r.max_usage = std::max(r.max_usage, Exact(w / cap));
    if (bad) {
      ++r.violations;
      if (r.first_violation < 0) r.first_violation = static_cast<int>(i);
    }
  }
  r.ok = r.violations == 0 && weights.size() == delaunay.points.size();
  return r;
}

RadiusEdgeCertificate certify_radius_edge(const PeriodicMesh& mesh, double rho0) {
  RadiusEdgeCertificate cert;
  const Exact target = Exact(rho0) * Exact(rho0);
  const double target_hi = target.get_d() * (1 + 1e-15), target_lo = target.get_d() * (1 - 1e-15);
  std::vector<std::pair<double, double>> enclosure(mesh.cells.size());
  double max_inf = -1;
  std::vector<int> undecided;
  for (size_t ci = 0; ci < mesh.cells.size(); ++ci) {
    const auto& c = mesh.cells[ci];
    std::array<geometry::Vec3<Interval>, 4> v;
    for (int i = 0; i < 4; ++i) {
      const auto p = ipoint(mesh, c.vertex[i], c.offset[i]);
      v[i] = {p[0], p[1], p[2]};
    }
    auto s = geometry::circumsphere(v[0], v[1], v[2], v[3]);
    double l2_sup = HUGE_VAL, l2_inf = HUGE_VAL;
    for (const auto& e : geometry::kEdges) {
      const Interval d = geometry::squared_distance(v[e[0]], v[e[1]]);
      l2_inf = std::min(l2_inf, d.inf());
      l2_sup = std::min(l2_sup, d.sup());
    }
    if (!s || !(l2_inf > 0)) {
      enclosure[ci] = {0, HUGE_VAL};
      undecided.push_back(static_cast<int>(ci));
      continue;
    }
    const double lo = s->weight.inf() / l2_sup;  // rounding of these two divisions is covered
    const double hi = s->weight.sup() / l2_inf;  // by the 1e-15 margins below
    enclosure[ci] = {lo * (1 - 1e-15), hi * (1 + 1e-15)};
    max_inf = std::max(max_inf, enclosure[ci].first);
    if (enclosure[ci].first > target_hi) cert.violating.push_back(static_cast<int>(ci));
    else if (enclosure[ci].second >= target_lo) undecided.push_back(static_cast<int>(ci));
  }
  // Exact decisions: cells undecided against rho0, and every candidate for the maximum.
  std::vector<char> done(mesh.cells.size(), 0);
  const auto exact_ratio = [&](int ci) {
    ++cert.exact_evaluations;
    auto q = geometry::tetra_quality(mesh.exact_tetrahedron(mesh.cells[ci]));
    return q ? q->radius_edge2 : Exact(-1);  // a flat cell has no circumsphere
  };
  std::vector<int> violating_exact;
  for (int ci : undecided) {
    const Exact q = exact_ratio(ci);
    done[ci] = 1;
    if (q < 0 || q > target) violating_exact.push_back(ci);
    if (q >= 0 && (cert.worst_cell < 0 || q > cert.max_ratio2)) {
      cert.max_ratio2 = q;
      cert.worst_cell = ci;
    }
  }
  for (size_t ci = 0; ci < mesh.cells.size(); ++ci) {
    if (done[ci] || enclosure[ci].second < max_inf) continue;
    const Exact q = exact_ratio(static_cast<int>(ci));
    if (cert.worst_cell < 0 || q > cert.max_ratio2) {
      cert.max_ratio2 = q;
      cert.worst_cell = static_cast<int>(ci);
    }
  }
  cert.violating.insert(cert.violating.end(), violating_exact.begin(), violating_exact.end());
  std::sort(cert.violating.begin(), cert.violating.end());
  return cert;
}

}  // namespace sliverkit::triangulation
