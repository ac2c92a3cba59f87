// SPDX-License-Identifier: MIT
// The only translation unit with CGAL's Delaunay_triangulation_3 for bounded domains.
#include "bounded/delaunay.hpp"

#include "bounded/protection.hpp"
#include "geometry/number.hpp"
#include "geometry/orthosphere.hpp"
#include "resources/memory_budget.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <chrono>
#include <set>

namespace sliverkit::bounded {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct CellInfo {
  int id = -1;
  bool inside = false;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, K>;
using Cb = CGAL::Triangulation_cell_base_with_info_3<CellInfo, K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using DT = CGAL::Delaunay_triangulation_3<K, Tds>;
using Point = K::Point_3;
using Cell = DT::Cell_handle;

using geometry::Interval;
using geometry::Sign;
using geometry::sign_of;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class FT>
FT orient(const Vec3<FT>& a, const Vec3<FT>& b, const Vec3<FT>& c, const Vec3<FT>& d) {
  return geometry::det3(b - a, c - a, d - a);
}

}  // namespace

struct DomainDelaunay::Impl {
  DT t;
  std::vector<Vec3<double>> points;
  std::vector<DT::Vertex_handle> vertices;
  size_t boundary_vertices = 0;
  std::vector<Triangle> boundary;
  std::set<std::array<int, 3>> boundary_faces;  // sorted vertex triples
  std::unique_ptr<EquatorSpheres> spheres;
  std::vector<char> alive;  // by cell id
  int next_id = 0;
  InitialReport initial;

  std::array<Vec3<double>, 4> tet(Cell c) const {
    std::array<Vec3<double>, 4> v;
    for (int i = 0; i < 4; ++i) v[i] = points[c->vertex(i)->info()];
    return v;
  }

  bool is_boundary_facet(Cell c, int i) const {
    std::array<int, 3> k;
    for (int j = 1, n = 0; j < 4; ++j) {
      const auto v = c->vertex((i + j) & 3);
      if (t.is_infinite(v)) return false;
      k[n++] = v->info();
    }
    std::sort(k.begin(), k.end());
    return boundary_faces.count(k) != 0;
  }

  void label(Cell c, bool inside) {
    c->info().id = next_id++;
    c->info().inside = inside;
    alive.push_back(1);
    memo.push_back({});
  }

  /// What R has decided about a cell: each is a function of the cell's four vertices (and,
  /// for `sink_protected`, of the fixed protecting spheres), so it is decided once per cell,
  /// not again in every round (issue 16: boundaries with many cells whose sinks are protected).
  struct Memo {
    signed char bad = -1;   ///< -1 unknown, 0 / 1
    signed char flow = -2;  ///< -2 unknown, else flow()
    signed char sink_protected = -1;  ///< -1 unknown, 0 / 1: its rounded circumcentre is in a protecting sphere
    double r2 = 0;
  };
  std::vector<Memo> memo;  // by cell id

  bool bad_memo(Cell c, double ratio, double* r2_out, size_t* exact_decisions) {
    Memo& k = memo[c->info().id];
    if (k.bad < 0) k.bad = bad(c, ratio, &k.r2, exact_decisions) ? 1 : 0;
    *r2_out = k.r2;
    return k.bad == 1;
  }
  int flow_memo(Cell c, size_t* exact_decisions) {
    Memo& k = memo[c->info().id];
    if (k.flow == -2) k.flow = static_cast<signed char>(flow(c, exact_decisions));
    return k.flow;
  }

  bool inside(Cell c) const { return !t.is_infinite(c) && c->info().inside; }

  /// (r/l)^2 > ratio^2, decided exactly near the threshold.
  bool bad(Cell c, double ratio, double* r2_out, size_t* exact_decisions) const {
    const auto v = tet(c);
    double l2 = HUGE_VAL;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) l2 = std::min(l2, squared_norm(v[i] - v[j]));
    const auto s = geometry::circumsphere(v[0], v[1], v[2], v[3]);
    const double r2 = s ? s->weight / l2 : HUGE_VAL;
    *r2_out = r2;
    const double t2 = ratio * ratio;
    if (s && std::abs(r2 - t2) > 1e-9 * t2) return r2 > t2;
    ++*exact_decisions;
    std::array<Vec3<Exact>, 4> e;
    for (int i = 0; i < 4; ++i) e[i] = {Exact(v[i].x), Exact(v[i].y), Exact(v[i].z)};
    Exact el2 = squared_norm(e[0] - e[1]);
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) el2 = std::min(el2, Exact(squared_norm(e[i] - e[j])));
    const auto es = geometry::circumsphere(e[0], e[1], e[2], e[3]);
    return es->weight > Exact(ratio) * Exact(ratio) * el2;
  }

  /// The flow at cell c: -1 if c is a sink (contains its circumcentre, closed), else the index
  /// of a facet separating c from its circumcentre (the most negative barycentric coordinate).
  int flow(Cell c, size_t* exact_decisions) const {
    const auto v = tet(c);
    {
      std::array<Vec3<Interval>, 4> iv;
      for (int i = 0; i < 4; ++i) iv[i] = {Interval(v[i].x), Interval(v[i].y), Interval(v[i].z)};
      const auto s = geometry::circumsphere(iv[0], iv[1], iv[2], iv[3]);
      if (s) {
        bool certain = true;
        int best = -1;
        double best_value = 0;
        const Interval whole = orient(iv[0], iv[1], iv[2], iv[3]);
        for (int i = 0; i < 4 && certain; ++i) {
          auto w = iv;
          w[i] = s->point;
          const Interval d = orient(w[0], w[1], w[2], w[3]);
          const Sign sg = sign_of(d);
          if (sg == Sign::uncertain) certain = false;
          else if (sg == Sign::negative) {
            const double lambda = CGAL::to_double(d / whole);
            if (best < 0 || lambda < best_value) best = i, best_value = lambda;
          }
        }
        if (certain) return best;
      }
    }
    ++*exact_decisions;
    std::array<Vec3<Exact>, 4> e;
    for (int i = 0; i < 4; ++i) e[i] = {Exact(v[i].x), Exact(v[i].y), Exact(v[i].z)};
    const auto s = geometry::circumsphere(e[0], e[1], e[2], e[3]);
    const Exact whole = orient(e[0], e[1], e[2], e[3]);
    int best = -1;
    Exact best_value = 0;
    for (int i = 0; i < 4; ++i) {
      auto w = e;
      w[i] = s->point;
      const Exact lambda = Exact(orient(w[0], w[1], w[2], w[3]) / whole);
      if (sgn(lambda) < 0 && (best < 0 || lambda < best_value)) best = i, best_value = lambda;
    }
    return best;
  }

  Vec3<double> rounded_circumcentre(Cell c) const {
    const auto v = tet(c);
    std::array<Vec3<Exact>, 4> e;
    for (int i = 0; i < 4; ++i) e[i] = {Exact(v[i].x), Exact(v[i].y), Exact(v[i].z)};
    const auto s = geometry::circumsphere(e[0], e[1], e[2], e[3]);
    return {geometry::nearest_double(s->point.x), geometry::nearest_double(s->point.y), geometry::nearest_double(s->point.z)};
  }
};

std::vector<int> delaunay_missing_faces(const Surface& boundary) {
  std::vector<std::pair<Point, int>> input;
  for (size_t i = 0; i < boundary.points.size(); ++i)
    input.push_back({Point(boundary.points[i].x, boundary.points[i].y, boundary.points[i].z), static_cast<int>(i)});
  DT t(input.begin(), input.end());
  std::vector<DT::Vertex_handle> vh(boundary.points.size());
  for (auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v) vh[v->info()] = v;
  std::vector<int> missing;
  for (size_t f = 0; f < boundary.triangles.size(); ++f) {
    Cell c;
    int i, j, k;
    const auto& tr = boundary.triangles[f];
    if (!t.is_facet(vh[tr[0]], vh[tr[1]], vh[tr[2]], c, i, j, k)) missing.push_back(static_cast<int>(f));
  }
  return missing;
}

DomainDelaunay::DomainDelaunay(const Surface& boundary, ProtectingSphere kind, const std::vector<Vec3<double>>& interior)
    : impl_(std::make_unique<Impl>()) {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  m.points = boundary.points;
  m.boundary = boundary.triangles;
  m.boundary_vertices = boundary.points.size();
  for (const auto& tr : boundary.triangles) {
    std::array<int, 3> k = tr;
    std::sort(k.begin(), k.end());
    m.boundary_faces.insert(k);
  }
  m.spheres = std::make_unique<EquatorSpheres>(m.points, m.boundary, kind);
  for (const auto& z : interior)
    if (m.spheres->containing(z) >= 0)
      throw SurfaceError("an interior point lies in a protecting sphere (the boundary would not stay protected)");
  m.points.insert(m.points.end(), interior.begin(), interior.end());
  std::vector<std::pair<Point, int>> input;
  input.reserve(m.points.size());
  for (size_t i = 0; i < m.points.size(); ++i)
    input.push_back({Point(m.points[i].x, m.points[i].y, m.points[i].z), static_cast<int>(i)});
  m.t.insert(input.begin(), input.end());
  if (m.t.number_of_vertices() != m.points.size()) 
    throw SurfaceError(interior.empty() ? "duplicate boundary vertices" : "duplicate vertices in the domain");
  if (m.t.dimension() != 3) throw SurfaceError("the boundary vertices are coplanar");
  m.vertices.assign(m.points.size(), DT::Vertex_handle());
  for (auto v = m.t.finite_vertices_begin(); v != m.t.finite_vertices_end(); ++v) m.vertices[v->info()] = v;
  // Conformity: every boundary triangle must be a face of the Delaunay triangulation.
  for (size_t f = 0; f < m.boundary.size(); ++f) {
    Cell c;
    int i, j, k;
    const auto& tr = m.boundary[f];
    if (!m.t.is_facet(m.vertices[tr[0]], m.vertices[tr[1]], m.vertices[tr[2]], c, i, j, k))
      ++m.initial.missing_boundary_faces;
  }
  if (m.initial.missing_boundary_faces > 0)
    throw SurfaceError(std::to_string(m.initial.missing_boundary_faces) +
                       " boundary triangles are not faces of the Delaunay triangulation (the boundary is not protected)");
  // Inside/outside: flood fill from the infinite cells, never crossing a boundary triangle.
  for (auto c = m.t.all_cells_begin(); c != m.t.all_cells_end(); ++c) m.label(c, true);
  std::vector<Cell> stack;
  for (auto c = m.t.all_cells_begin(); c != m.t.all_cells_end(); ++c)
    if (m.t.is_infinite(c)) {
      c->info().inside = false;
      stack.push_back(c);
    }
  while (!stack.empty()) {
    const Cell c = stack.back();
    stack.pop_back();
    for (int i = 0; i < 4; ++i) {
      const Cell n = c->neighbor(i);
      if (!n->info().inside || m.is_boundary_facet(c, i)) continue;
      n->info().inside = false;
      stack.push_back(n);
    }
  }
  // Independent oracle: CGAL's Side_of_triangle_mesh at each finite cell's centroid (for I;
  // with interior points, the pipeline's exact validation of the result checks the domain).
  std::vector<Vec3<double>> centroids;
  std::vector<Cell> finite;
  for (auto c = m.t.finite_cells_begin(); c != m.t.finite_cells_end() && interior.empty(); ++c) {
    const auto v = m.tet(c);
    centroids.push_back({(v[0].x + v[1].x + v[2].x + v[3].x) / 4, (v[0].y + v[1].y + v[2].y + v[3].y) / 4,
                         (v[0].z + v[1].z + v[2].z + v[3].z) / 4});
    finite.push_back(c);
  }
  const auto side = side_of_surface(boundary, centroids);
  for (size_t i = 0; i < finite.size(); ++i) {
    ++m.initial.finite_cells;
    m.initial.inside_cells += finite[i]->info().inside ? 1 : 0;
    if (side[i] == 0 || (side[i] > 0) == finite[i]->info().inside) continue;
    // A cell so flat that its (rounded) centroid may lie on either side of the surface says
    // nothing: |6V| below 1e-9 L^3 (e.g. four points of two nearly coplanar boundary triangles).
    const auto v = m.tet(finite[i]);
    double l2 = 0;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) l2 = std::max(l2, squared_norm(v[a] - v[b]));
    if (std::abs(orient(v[0], v[1], v[2], v[3])) > 1e-9 * l2 * std::sqrt(l2)) ++m.initial.label_disagreements;
  }
  m.initial.seconds = seconds_since(t0);
}

DomainDelaunay::~DomainDelaunay() = default;

const InitialReport& DomainDelaunay::initial_report() const { return impl_->initial; }

RefineReport DomainDelaunay::refine(const RefineOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  RefineReport r;
  size_t scratch = 0;
  for (int round = 0; round < o.max_rounds && !r.capped; ++round) {
    RefineRound rr;
    struct Bad {
      double r2;
      int id;
      Cell c;
    };
    std::vector<Bad> bad;
    for (auto c = m.t.finite_cells_begin(); c != m.t.finite_cells_end(); ++c) {
      if (!c->info().inside) continue;
      double r2;
      if (m.bad_memo(c, o.ratio, &r2, &rr.exact_decisions)) bad.push_back({r2, c->info().id, c});
    }
    std::sort(bad.begin(), bad.end(), [](const Bad& a, const Bad& b) { return a.r2 != b.r2 ? a.r2 > b.r2 : a.id < b.id; });
    rr.bad_at_start = bad.size();
    if (bad.empty()) {
      r.rounds.push_back(rr);
      break;
    }
    for (const Bad& b : bad) {
      if (!m.alive[b.id]) continue;
      Cell c = b.c;
      bool exits = false;
      for (int steps = 0;; ++steps) {
        const int f = m.flow_memo(c, &rr.exact_decisions);
        if (f < 0) break;
        const Cell n = c->neighbor(f);
        if (!m.inside(n) || steps > 100000) {
          exits = true;
          break;
        }
        c = n;
      }
      if (exits) {
        ++rr.skipped_flow_exits;
        continue;
      }
      auto& known = m.memo[c->info().id].sink_protected;
      if (known == 1) {
        ++rr.skipped_protected;
        continue;
      }
      const Vec3<double> z = m.rounded_circumcentre(c);
      if (known < 0) known = m.spheres->containing(z) >= 0 ? 1 : 0;
      if (known == 1) {
        ++rr.skipped_protected;
        continue;
      }
      const Point P(z.x, z.y, z.z);
      DT::Locate_type lt;
      int li, lj;
      const Cell loc = m.t.locate(P, lt, li, lj, c);
      if (lt == DT::VERTEX || !m.inside(loc)) {
        ++rr.skipped_other;
        continue;
      }
      std::vector<DT::Facet> facets;
      std::vector<Cell> conflicts;
      m.t.find_conflicts(P, loc, std::back_inserter(facets), std::back_inserter(conflicts));
      if (std::any_of(conflicts.begin(), conflicts.end(), [&](Cell x) { return !m.inside(x); })) {
        ++rr.skipped_other;
        continue;
      }
      for (Cell x : conflicts) m.alive[x->info().id] = 0;
      const auto v = m.t.insert_in_hole(P, conflicts.begin(), conflicts.end(), facets[0].first, facets[0].second);
      v->info() = static_cast<int>(m.points.size());
      m.points.push_back(z);
      m.vertices.push_back(v);
      std::vector<Cell> created;
      m.t.incident_cells(v, std::back_inserter(created));
      for (Cell x : created) m.label(x, true);
      if (++rr.inserted % 256 == 0)  // the memory budget, as the mesh grows
        resources::check_memory("the sink insertion (R)", m.points.size(), resources::PeakPerVertex::bounded_mesh);
      if (++r.inserted >= o.max_insertions) {
        r.capped = true;
        break;
      }
    }
    r.rounds.push_back(rr);
    if (o.progress)
      o.progress("R round " + std::to_string(round + 1) + ": " + std::to_string(rr.bad_at_start) + " cells above r/l " +
                 std::to_string(o.ratio) + ", " + std::to_string(rr.inserted) + " sinks inserted, " +
                 std::to_string(rr.skipped_protected) + " protected, " + std::to_string(rr.skipped_flow_exits) +
                 " flows leave the domain");
    if (rr.inserted == 0) break;
  }
  for (auto c = m.t.finite_cells_begin(); c != m.t.finite_cells_end(); ++c) {
    double r2;
    if (c->info().inside && m.bad_memo(c, o.ratio, &r2, &scratch)) ++r.bad_left;
  }
  r.seconds = seconds_since(t0);
  return r;
}

std::vector<Vec3<double>> DomainDelaunay::interior_points() const {
  return {impl_->points.begin() + static_cast<std::ptrdiff_t>(impl_->boundary_vertices), impl_->points.end()};
}

BoundedMesh DomainDelaunay::mesh() const {
  const Impl& m = *impl_;
  BoundedMesh out;
  out.boundary_vertices = m.boundary_vertices;
  out.boundary = m.boundary;
  out.mesh.points = m.points;
  out.mesh.weights.assign(m.points.size(), 0.0);
  std::vector<std::pair<std::array<int, 4>, Cell>> cells;
  for (auto c = m.t.finite_cells_begin(); c != m.t.finite_cells_end(); ++c) {
    if (!c->info().inside) continue;
    std::array<int, 4> k;
    for (int i = 0; i < 4; ++i) k[i] = c->vertex(i)->info();
    std::sort(k.begin(), k.end());
    cells.push_back({k, c});
  }
  std::sort(cells.begin(), cells.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<int> index(m.next_id, -1);
  for (size_t n = 0; n < cells.size(); ++n) index[cells[n].second->info().id] = static_cast<int>(n);
  for (const auto& [k, c] : cells) {
    triangulation::PeriodicCell pc;
    for (int i = 0; i < 4; ++i) {
      pc.vertex[i] = c->vertex(i)->info();
      pc.offset[i] = {0, 0, 0};
      const Cell n = c->neighbor(i);
      pc.opposite_offset[i] = {0, 0, 0};
      if (m.inside(n)) {
        pc.neighbor[i] = index[n->info().id];
        pc.opposite_vertex[i] = n->vertex(n->index(c))->info();
      } else {
        pc.neighbor[i] = triangulation::kWall;
        pc.opposite_vertex[i] = -1;
      }
    }
    out.mesh.cells.push_back(pc);
  }
  return out;
}

std::vector<Exact> DomainDelaunay::nearest_neighbour_distance2() const {
  const Impl& m = *impl_;
  std::vector<Exact> nn2(m.points.size());
  std::vector<char> set(m.points.size(), 0);
  for (auto e = m.t.finite_edges_begin(); e != m.t.finite_edges_end(); ++e) {
    const int a = e->first->vertex(e->second)->info(), b = e->first->vertex(e->third)->info();
    const auto& p = m.points[a];
    const auto& q = m.points[b];
    const Exact d = Exact(squared_norm(Vec3<Exact>{Exact(p.x) - Exact(q.x), Exact(p.y) - Exact(q.y), Exact(p.z) - Exact(q.z)}));
    for (int v : {a, b})
      if (!set[v] || d < nn2[v]) nn2[v] = d, set[v] = 1;
  }
  return nn2;
}

}  // namespace sliverkit::bounded
