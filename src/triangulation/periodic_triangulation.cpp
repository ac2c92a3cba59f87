// SPDX-License-Identifier: MIT
// CGAL's periodic Delaunay and regular triangulations (the only translation unit with
// CGAL's periodic triangulation headers: they take ~1 minute to compile) and their
// snapshots as PeriodicMesh; also the Ratio Property refinement, which needs CGAL's
// incremental insertion (refine.hpp).
#include "triangulation/periodic_triangulation.hpp"

#include "constants/parameters.hpp"
#include "geometry/orthosphere.hpp"
#include "geometry/tetra_quality.hpp"
#include "triangulation/refine.hpp"
#include "triangulation/validate.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Periodic_3_Delaunay_triangulation_3.h>
#include <CGAL/Periodic_3_Delaunay_triangulation_traits_3.h>
#include <CGAL/Periodic_3_regular_triangulation_3.h>
#include <CGAL/Periodic_3_regular_triangulation_traits_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <unordered_map>

namespace sliverkit::triangulation {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using DGT = CGAL::Periodic_3_Delaunay_triangulation_traits_3<K>;
// Vertices carry their index into S0.
using DVb = CGAL::Triangulation_vertex_base_with_info_3<
    int, DGT, CGAL::Triangulation_vertex_base_3<DGT, CGAL::Periodic_3_triangulation_ds_vertex_base_3<>>>;
using DCb = CGAL::Triangulation_cell_base_3<DGT, CGAL::Periodic_3_triangulation_ds_cell_base_3<>>;
using P3DT3 = CGAL::Periodic_3_Delaunay_triangulation_3<DGT, CGAL::Triangulation_data_structure_3<DVb, DCb>>;
using RGT = CGAL::Periodic_3_regular_triangulation_traits_3<K>;
using P3RT3 = CGAL::Periodic_3_regular_triangulation_3<RGT>;

bool cgal_validity_check = false;

using Key = std::array<double, 3>;

Key key_of(double x, double y, double z) { return {x, y, z}; }

/// Points must be finite, in [0, 1)^3 and pairwise distinct.
void check_input(const std::vector<Vec3<double>>& points) {
  std::vector<Key> keys;
  keys.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    for (double c : {p.x, p.y, p.z})
      if (!(c >= 0.0 && c < 1.0))
        throw TriangulationError("point " + std::to_string(i + 1) + " is not in [0,1)^3");
    keys.push_back(key_of(p.x, p.y, p.z));
  }
  std::vector<size_t> order(points.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return keys[a] < keys[b]; });
  for (size_t i = 1; i < order.size(); ++i)
    if (keys[order[i]] == keys[order[i - 1]])
      throw TriangulationError("points " + std::to_string(std::min(order[i], order[i - 1]) + 1) + " and " +
                               std::to_string(std::max(order[i], order[i - 1]) + 1) + " coincide");
  if (points.size() < 4) throw TriangulationError("a periodic triangulation needs at least 4 points");
}

Offset offset_of(const typename P3DT3::Offset& o) { return {o.x(), o.y(), o.z()}; }

/// Sorts the cells by their vertex copies, so a snapshot does not depend on CGAL's internal
/// (address-dependent) cell order: same points, same snapshot, byte for byte.
void canonical_order(PeriodicMesh& mesh) {
  const size_t n = mesh.cells.size();
  // Within a cell: an even permutation (orientation kept) putting the smallest vertex copy
  // first and the smallest of the other three second.
  for (auto& cell : mesh.cells) {
    const auto ref = [&](int i) {
      return std::array<int, 4>{cell.vertex[i], cell.offset[i][0], cell.offset[i][1], cell.offset[i][2]};
    };
    int m = 0;
    for (int i = 1; i < 4; ++i)
      if (ref(i) < ref(m)) m = i;
    static constexpr int kFront[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
    std::array<int, 4> perm{kFront[m][0], kFront[m][1], kFront[m][2], kFront[m][3]};
    int k = 1;
    for (int i = 2; i < 4; ++i)
      if (ref(perm[i]) < ref(perm[k])) k = i;
    if (k == 2) perm = {perm[0], perm[2], perm[3], perm[1]};
    if (k == 3) perm = {perm[0], perm[3], perm[1], perm[2]};
    const PeriodicCell old = cell;
    for (int i = 0; i < 4; ++i) {
      cell.vertex[i] = old.vertex[perm[i]];
      cell.offset[i] = old.offset[perm[i]];
      cell.neighbor[i] = old.neighbor[perm[i]];
      cell.opposite_vertex[i] = old.opposite_vertex[perm[i]];
      cell.opposite_offset[i] = old.opposite_offset[perm[i]];
    }
  }
  std::vector<std::array<int, 16>> key(n);
  for (size_t c = 0; c < n; ++c) {
    const auto& cell = mesh.cells[c];
    std::array<std::array<int, 4>, 4> r;
    for (int i = 0; i < 4; ++i) r[i] = {cell.vertex[i], cell.offset[i][0], cell.offset[i][1], cell.offset[i][2]};
    std::sort(r.begin(), r.end());
    for (int i = 0; i < 4; ++i)
      for (int d = 0; d < 4; ++d) key[c][4 * i + d] = r[i][d];
  }
  std::vector<int> order(n);
  for (size_t c = 0; c < n; ++c) order[c] = static_cast<int>(c);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  std::vector<int> rank(n);
  for (size_t i = 0; i < n; ++i) rank[order[i]] = static_cast<int>(i);
  std::vector<PeriodicCell> cells(n);
  for (size_t i = 0; i < n; ++i) {
    cells[i] = mesh.cells[order[i]];
    for (int& nb : cells[i].neighbor) nb = rank[nb];
  }
  mesh.cells = std::move(cells);
}

/// Snapshot of a 1-sheeted periodic triangulation; `index_of` maps a vertex to its input index.
template <class T, class IndexOf>
PeriodicMesh snapshot(const T& t, IndexOf index_of, const std::vector<Vec3<double>>& points,
                      const std::vector<double>& weights) {
  PeriodicMesh mesh;
  mesh.points = points;
  mesh.weights = weights;
  std::unordered_map<typename T::Cell_handle, int, CGAL::Handle_hash_function> cell_index;
  int n = 0;
  for (auto c = t.cells_begin(); c != t.cells_end(); ++c) cell_index[c] = n++;
  mesh.cells.resize(n);
  for (auto c = t.cells_begin(); c != t.cells_end(); ++c) {
    PeriodicCell& pc = mesh.cells[cell_index[c]];
    const auto tet = t.periodic_tetrahedron(c);
    for (int i = 0; i < 4; ++i) {
      pc.vertex[i] = index_of(c->vertex(i));
      pc.offset[i] = offset_of(tet[i].second);
    }
    for (int i = 0; i < 4; ++i) {
      const auto nb = c->neighbor(i);
      pc.neighbor[i] = cell_index.at(nb);
      // Translate the neighbour into this cell's frame through a shared vertex.
      const int j = (i + 1) % 4;
      const int k = nb->index(c->vertex(j));
      const auto ntet = t.periodic_tetrahedron(nb);
      const Offset shift{pc.offset[j][0] - ntet[k].second.x(), pc.offset[j][1] - ntet[k].second.y(),
                         pc.offset[j][2] - ntet[k].second.z()};
      const int m = t.mirror_index(c, i);
      pc.opposite_vertex[i] = index_of(nb->vertex(m));
      pc.opposite_offset[i] = {ntet[m].second.x() + shift[0], ntet[m].second.y() + shift[1],
                               ntet[m].second.z() + shift[2]};
    }
  }
  canonical_order(mesh);
  return mesh;
}

template <class T>
void require_one_sheet(T& t) {
  if (!t.is_1_cover() && t.is_triangulation_in_1_sheet()) t.convert_to_1_sheeted_covering();
  if (!t.is_1_cover())
    throw TriangulationError(
        "the point set is too sparse for a 1-sheeted periodic triangulation (CGAL keeps the "
        "27-sheeted covering): add points (e.g. refine to a Ratio Property)");
  if (cgal_validity_check && !t.is_valid())
    throw TriangulationError("CGAL's validity check of the periodic triangulation failed");
}

const CGAL::Iso_cuboid_3<K> kUnitCube(0, 0, 0, 1, 1, 1);

/// CGAL's bulk insertion with dummy points ("large point set") crashes in remove() on small
/// sets (seen with ~45-60 points, CGAL 5.5); below this size plain insertion is used.
bool large_point_set(size_t n) { return n >= 1000; }

}  // namespace

void set_cgal_validity_check(bool check) { cgal_validity_check = check; }

PeriodicMesh periodic_delaunay(const std::vector<Vec3<double>>& points) {
  check_input(points);
  std::vector<P3DT3::Point> pts;
  pts.reserve(points.size());
  std::map<Key, int> index;
  for (size_t i = 0; i < points.size(); ++i) {
    pts.emplace_back(points[i].x, points[i].y, points[i].z);
    index[key_of(points[i].x, points[i].y, points[i].z)] = static_cast<int>(i);
  }
  P3DT3 t(kUnitCube);
  t.insert(pts.begin(), pts.end(), large_point_set(pts.size()));
  require_one_sheet(t);
  if (t.number_of_vertices() != points.size())
    throw TriangulationError("CGAL dropped points (duplicates?)");
  for (auto v = t.vertices_begin(); v != t.vertices_end(); ++v) {
    const auto& p = v->point();
    v->info() = index.at(key_of(p.x(), p.y(), p.z()));
  }
  return snapshot(
      t, [](P3DT3::Vertex_handle v) { return v->info(); }, points, std::vector<double>(points.size(), 0.0));
}

PeriodicMesh periodic_regular(const std::vector<Vec3<double>>& points, const std::vector<double>& weights,
                              std::vector<int>* hidden) {
  check_input(points);
  if (weights.size() != points.size())
    throw TriangulationError("got " + std::to_string(weights.size()) + " weights for " +
                             std::to_string(points.size()) + " points");
  for (size_t i = 0; i < weights.size(); ++i)
    if (!(weights[i] >= 0.0 && weights[i] < 1.0 / 64))
      throw TriangulationError(
          "weight of point " + std::to_string(i + 1) +
          " is outside [0, 1/64): CGAL's periodic regular triangulation needs every weight below "
          "1/64 of the squared domain size to guarantee its 1-sheeted covering criterion "
          "(orthosphere radii below 1/4 of the period)");
  std::vector<P3RT3::Weighted_point> pts;
  std::map<Key, int> index;
  for (size_t i = 0; i < points.size(); ++i) {
    pts.emplace_back(P3RT3::Bare_point(points[i].x, points[i].y, points[i].z), weights[i]);
    index[key_of(points[i].x, points[i].y, points[i].z)] = static_cast<int>(i);
  }
  P3RT3 t(kUnitCube);
  t.insert(pts.begin(), pts.end(), large_point_set(pts.size()));
  require_one_sheet(t);
  std::vector<char> present(points.size(), 0);
  const auto index_of = [&](P3RT3::Vertex_handle v) {
    const auto& p = v->point().point();
    return index.at(key_of(p.x(), p.y(), p.z()));
  };
  for (auto v = t.vertices_begin(); v != t.vertices_end(); ++v) present[index_of(v)] = 1;
  if (hidden) {
    hidden->clear();
    for (size_t i = 0; i < present.size(); ++i)
      if (!present[i]) hidden->push_back(static_cast<int>(i));
  }
  return snapshot(t, index_of, points, weights);
}

// ---------------------------------------------------------------------------------------
// Ratio Property refinement (refine.hpp)
// ---------------------------------------------------------------------------------------

namespace {

/// Wraps a coordinate into [0, 1).
double wrap(double x) {
  double w = x - std::floor(x);
  if (w >= 1.0) w = 0.0;  // x - floor(x) may round up to 1
  if (w < 0.0) w = 0.0;
  return w;
}

/// Spatial hash of the points inserted during one round, on the unit torus.
class TorusGrid {
 public:
  explicit TorusGrid(int cells_per_axis) : k_(std::max(1, cells_per_axis)), buckets_(k_ * k_ * k_) {}
  void add(const Vec3<double>& p) {
    buckets_[bucket(cell(p.x), cell(p.y), cell(p.z))].push_back(p);
    ++size_;
  }
  void clear() {
    if (size_ == 0) return;
    for (auto& b : buckets_) b.clear();
    size_ = 0;
  }
  /// Is some stored point (or a periodic image of it) within squared distance r2 of c
  /// (c may lie outside the unit cube)?  Conservative: r2 is already inflated by the caller.
  bool any_within(const Vec3<double>& c, double r2) const {
    if (size_ == 0) return false;
    const double r = std::sqrt(r2);
    const auto near = [&](const std::vector<Vec3<double>>& b) {
      for (const auto& p : b) {
        // nearest periodic image of p to c
        const double ex = p.x - c.x - std::round(p.x - c.x), ey = p.y - c.y - std::round(p.y - c.y),
                     ez = p.z - c.z - std::round(p.z - c.z);
        if (ex * ex + ey * ey + ez * ez < r2) return true;
      }
      return false;
    };
    const int span = static_cast<int>(std::ceil(r * k_)) + 1;
    if (2 * span + 1 >= k_) {  // the ball covers the torus' width: look at every bucket once
      for (const auto& b : buckets_)
        if (near(b)) return true;
      return false;
    }
    const int cx = static_cast<int>(std::floor(c.x * k_)), cy = static_cast<int>(std::floor(c.y * k_)),
              cz = static_cast<int>(std::floor(c.z * k_));
    for (int dx = -span; dx <= span; ++dx)
      for (int dy = -span; dy <= span; ++dy)
        for (int dz = -span; dz <= span; ++dz)
          if (near(buckets_[bucket(mod(cx + dx), mod(cy + dy), mod(cz + dz))])) return true;
    return false;
  }

 private:
  int mod(int i) const { return ((i % k_) + k_) % k_; }
  int cell(double x) const { return std::min(k_ - 1, std::max(0, static_cast<int>(x * k_))); }
  size_t bucket(int i, int j, int l) const { return (static_cast<size_t>(i) * k_ + j) * k_ + l; }
  int k_;
  std::vector<std::vector<Vec3<double>>> buckets_;
  size_t size_ = 0;
};

struct BadCell {
  double ratio2;               ///< (X/L)^2 in double
  Vec3<double> centre;         ///< circumcentre (unwrapped)
  double radius2;              ///< X^2
};

/// (X/L)^2 of a periodic cell, in double; exact when `exact` (for cells near the threshold).
double ratio2_double(const std::array<Vec3<double>, 4>& v, Vec3<double>* centre, double* radius2) {
  auto s = geometry::circumsphere(v[0], v[1], v[2], v[3]);
  if (!s) return HUGE_VAL;
  double l2 = HUGE_VAL;
  for (const auto& e : geometry::kEdges) l2 = std::min(l2, squared_distance(v[e[0]], v[e[1]]));
  *centre = s->point;
  *radius2 = s->weight;
  return s->weight / l2;
}

}  // namespace

RefinementResult refine_to_ratio(const std::vector<Vec3<double>>& initial, const RefinementOptions& opt) {
  check_input(initial);
  if (!constants::rho0_in_range(opt.rho0))  // exactly, on the double (constants/parameters)
    throw TriangulationError("rho0 must be at least sqrt(6)/4 ~ 0.6124 (the regular tetrahedron's ratio)");
  constexpr const char* kStage = "the refinement to Ratio Property";
  resources::check_memory(kStage, initial.size(), opt.peak_bytes_per_point);
  RefinementResult res;
  res.points = initial;
  P3DT3 t(kUnitCube);
  // Vertex -> index by coordinates (vertex infos are unreliable while CGAL still works in its
  // 27-sheeted covering, where one point has several vertex copies).
  std::map<Key, int> index;
  {
    std::vector<P3DT3::Point> pts;
    for (size_t i = 0; i < initial.size(); ++i) {
      pts.emplace_back(initial[i].x, initial[i].y, initial[i].z);
      index[key_of(initial[i].x, initial[i].y, initial[i].z)] = static_cast<int>(i);
    }
    t.insert(pts.begin(), pts.end(), large_point_set(pts.size()));
  }
  const double target2 = opt.rho0 * opt.rho0;
  const Exact target2_exact = Exact(opt.rho0) * Exact(opt.rho0);
  const size_t cap = opt.max_points > 0 ? opt.max_points : 50 * initial.size() + 1000;
  std::vector<BadCell> bad;
  for (int round = 1;; ++round) {
    // Collect the violating cells: (X/L)^2 > rho0^2, decided exactly near the threshold.
    bad.clear();
    double worst2 = 0;
    size_t cells = 0;
    for (auto c = t.cells_begin(); c != t.cells_end(); ++c) {
      ++cells;
      const auto tet = t.periodic_tetrahedron(c);
      // CGAL may store the same cell under different lattice translates (its internal,
      // address-dependent order decides): translate it canonically, the vertex with the
      // smallest coordinates at offset 0, so the doubles computed below (and the inserted
      // circumcentres) are the same on every run.
      // Ties (in CGAL's 27-sheeted covering a cell may hold two copies of one point) are broken
      // by the offset; and the four vertices are put in a canonical order (CGAL's order within
      // a cell depends on its history), so the double circumcentre is rounded the same way.
      const auto key = [&](int i) {
        const auto& a = tet[i].first;
        const auto& o = tet[i].second;
        return std::make_tuple(a.x(), a.y(), a.z(), o.x(), o.y(), o.z());
      };
      int canon = 0;
      for (int i = 1; i < 4; ++i)
        if (key(i) < key(canon)) canon = i;
      std::array<Vec3<double>, 4> v;
      for (int i = 0; i < 4; ++i) {
        const auto o = tet[i].second - tet[canon].second;
        v[i] = {tet[i].first.x() + o.x(), tet[i].first.y() + o.y(), tet[i].first.z() + o.z()};
      }
      std::sort(v.begin(), v.end(), [](const Vec3<double>& a, const Vec3<double>& b) {
        return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
      });
      Vec3<double> centre;
      double r2;
      const double q2 = ratio2_double(v, &centre, &r2);
      worst2 = std::max(worst2, q2);
      // Double proposes; near the threshold the exact value decides.  (The final
      // triangulation is certified exactly by the caller: certify_radius_edge.)
      bool violates = q2 > target2 * (1 + 1e-9);
      if (!violates && q2 > target2 * (1 - 1e-9)) {
        std::array<Vec3<Exact>, 4> ve;
        for (int i = 0; i < 4; ++i) {
          const auto& p = tet[i].first;
          ve[i] = {Exact(p.x()) + tet[i].second.x(), Exact(p.y()) + tet[i].second.y(),
                   Exact(p.z()) + tet[i].second.z()};
        }
        auto q = geometry::tetra_quality(ve);
        violates = !q || q->radius_edge2 > target2_exact;
        ++res.exact_threshold_decisions;
      }
      if (violates) bad.push_back({q2, centre, r2});
    }
    RoundStats rs{round, t.is_triangulation_in_1_sheet() ? cells : cells / 27, bad.size(), std::sqrt(worst2), 0, 0};
    if (bad.empty() && t.is_triangulation_in_1_sheet()) {
      // Double found no violation: certify exactly, and refine further any cell it missed.
      const PeriodicMesh mesh = snapshot(
          t,
          [&](P3DT3::Vertex_handle v) {
            const auto& p = v->point();
            return index.at(key_of(p.x(), p.y(), p.z()));
          },
          res.points,
          std::vector<double>(res.points.size(), 0.0));
      const RadiusEdgeCertificate cert = certify_radius_edge(mesh, opt.rho0);
      res.exact_threshold_decisions += cert.exact_evaluations;
      res.max_ratio2 = cert.max_ratio2;
      for (int ci : cert.violating) {
        auto v = mesh.tetrahedron(mesh.cells[ci]);
        std::sort(v.begin(), v.end(), [](const Vec3<double>& a, const Vec3<double>& b) {
          return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
        });
        Vec3<double> centre;
        double r2;
        const double q2 = ratio2_double(v, &centre, &r2);
        bad.push_back({q2, centre, r2});
      }
      rs.violating = bad.size();
      if (bad.empty()) {
        res.reached = true;
        res.rounds.push_back(rs);
        break;
      }
    }
    if (res.points.size() >= cap || round > opt.max_rounds) {
      res.rounds.push_back(rs);
      res.stop_reason = res.points.size() >= cap ? "point cap reached" : "round cap reached";
      break;
    }
    // Worst first; ties broken by position for determinism.
    std::sort(bad.begin(), bad.end(), [](const BadCell& a, const BadCell& b) {
      if (a.ratio2 != b.ratio2) return a.ratio2 > b.ratio2;
      return std::tie(a.centre.x, a.centre.y, a.centre.z) < std::tie(b.centre.x, b.centre.y, b.centre.z);
    });
    const double n_now = static_cast<double>(res.points.size());
    TorusGrid grid(static_cast<int>(std::cbrt(n_now / 2)) + 1);
    for (const auto& b : bad) {
      if (res.points.size() >= cap) break;
      // Only while its circumsphere is still empty of this round's insertions (otherwise the
      // cell is gone; it is re-examined next round).  Inflated radius: conservative.
      if (grid.any_within(b.centre, b.radius2 * (1 + 1e-9) + 1e-300)) {
        ++rs.skipped;
        continue;
      }
      const Vec3<double> x{wrap(b.centre.x), wrap(b.centre.y), wrap(b.centre.z)};
      const size_t before = t.number_of_vertices();
      t.insert(P3DT3::Point(x.x, x.y, x.z));
      if (t.number_of_vertices() == before) {  // an existing point: cannot help
        ++rs.skipped;
        continue;
      }
      index[key_of(x.x, x.y, x.z)] = static_cast<int>(res.points.size());
      res.points.push_back(x);
      grid.add(x);
      if (++rs.inserted % 256 == 0) resources::check_memory(kStage, res.points.size(), opt.peak_bytes_per_point);
    }
    res.rounds.push_back(rs);
    if (rs.inserted == 0) {
      res.stop_reason = "no insertable circumcentre";
      break;
    }
  }
  res.max_ratio = res.reached ? std::sqrt(res.max_ratio2.get_d()) : res.rounds.back().max_ratio;
  return res;
}

}  // namespace sliverkit::triangulation
