// SPDX-License-Identifier: MIT
// Peer benchmark (issue 5, "Measure: versus CGAL"): CGAL 5.5's periodic sliver exuder
// (exude_periodic_3_mesh_3, i.e. Mesh_3::Slivers_exuder with the min-dihedral criterion)
// run on exactly the point set sliverkit exudes.
//
// Usage: bench_cgal_exude --points FILE [--json] [--validate]
//   FILE: a point file read by sliverkit::io::read_points (.pts hex floats or .xyz), points
//   in [0,1)^3; the period is the unit cube.
//
// How an arbitrary point set enters CGAL's periodic exuder (DESIGN.md, "Peer and anchor
// figures"): the points are inserted with weight 0 into Periodic_3_mesh_triangulation_3
// (a periodic regular triangulation, domain = unit cube), which must end up in its 1-sheeted
// covering; every cell is added to the complex with subdomain index 1 (every vertex gets
// dimension 3, subdomain 1, as a mesh generator would leave interior vertices); then
// exude_periodic_3_mesh_3(c3t3, sliver_bound = 0, time_limit = 0).  sliver_bound = 0 makes
// the exuder use the criterion's maximum (90 deg): every cell is queued, worst first, and it
// runs until it cannot improve.  Periodic_3_mesh_triangulation_3's Concurrency_tag is
// CGAL::Sequential_tag (checked below): the exuder runs single-threaded.
//
// Angles: the minimum dihedral angle in CGAL's convention, min over the six edges of
// min(theta, 180 - theta) in degrees (the "sine" convention: the angle whose sine is the
// smallest), computed by sliverkit's quality code, tetra_quality<double> on the cell's four
// points with their periodic offsets applied (CGAL's tetrahedron(c)), folded convention.
// CGAL's own Mesh_3::minimum_dihedral_angle (the exuder's criterion) is computed too and
// reported as the *_cgal keys, as a cross-check of the convention.
//
// Timing: `seconds` is the exude_periodic_3_mesh_3 call alone (wall clock, steady_clock,
// including the exuder's queue initialisation); `seconds_total` is the whole run (reading,
// triangulating, measuring before and after, exuding).
// `seconds_cpu` is the exudation's CPU time (getrusage), to read the wall clock on a shared
// machine; `seconds_triangulation` the insertion of the points.
#include "io/point_file.hpp"
#include "geometry/tetra_quality.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_3/min_dihedral_angle.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Periodic_3_mesh_triangulation_3.h>
#include <CGAL/optimize_periodic_3_mesh_3.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/algorithm.h>
#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include <sys/resource.h>

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using MeshDomain = CGAL::Labeled_mesh_domain_3<K>;
using Tr = CGAL::Periodic_3_mesh_triangulation_3<MeshDomain>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;

static_assert(std::is_same<Tr::Concurrency_tag, CGAL::Sequential_tag>::value,
              "CGAL's periodic mesh triangulation must be sequential (single-threaded exuder)");

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// CPU time of this process (user + system), seconds: the wall clock is what the benchmark
/// reports, this says how much of it the process actually ran on a shared machine.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// Quality figures of the cells in the complex.
struct Figures {
  std::size_t cells = 0;
  double min_sine_deg = 90;       ///< sliverkit tetra_quality<double>, folded convention
  double min_sine_deg_cgal = 90;  ///< CGAL's Mesh_3::minimum_dihedral_angle
  std::size_t below5 = 0;         ///< cells with folded min dihedral < 5 deg (sliverkit)
  std::size_t flat = 0;           ///< cells sliverkit's quality code reports as flat
};

Figures measure(const C3t3& c3t3) {
  using sliverkit::geometry::Vec3;
  using sliverkit::geometry::DihedralConvention;
  const Tr& tr = c3t3.triangulation();
  Figures f;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    ++f.cells;
    const Tr::Tetrahedron t = tr.tetrahedron(c);  // periodic offsets applied
    const std::array<Vec3<double>, 4> v{{{t[0].x(), t[0].y(), t[0].z()},
                                         {t[1].x(), t[1].y(), t[1].z()},
                                         {t[2].x(), t[2].y(), t[2].z()},
                                         {t[3].x(), t[3].y(), t[3].z()}}};
    const auto q = sliverkit::geometry::tetra_quality<double>(v);
    const double deg = q ? q->min_dihedral_degrees(DihedralConvention::folded) : 0.0;
    if (!q) ++f.flat;
    f.min_sine_deg = std::min(f.min_sine_deg, deg);
    if (deg < 5.0) ++f.below5;
    f.min_sine_deg_cgal =
        std::min(f.min_sine_deg_cgal, CGAL::to_double(CGAL::Mesh_3::minimum_dihedral_angle(t, K())));
  }
  return f;
}

/// Inserts the weighted points one at a time, the way Periodic_3_regular_triangulation_3's
/// range insert does (a seeded shuffle, one by one until the triangulation is 1-sheeted, then
/// the rest in spatial-sort order with the previous vertex as hint).  That range insert cannot
/// be used here: the wrapper's single-point insert overloads hide it, and calling the base
/// class's version instantiates its dummy-point removal, which does not compile with the mesh
/// traits of CGAL 5.5.  The points are in [0,1)^3, so canonicalize_point is the identity.
void insert_points(Tr& tr, std::vector<Tr::Weighted_point> points) {
  CGAL::Random rng(20240501);
  CGAL::cpp98::random_shuffle(points.begin(), points.end(), rng);
  auto it = points.begin();
  while (it != points.end() && !tr.is_1_cover()) tr.insert(*it++);
  using Construct_point_3 = Tr::Geom_traits::Construct_point_3;
  using Ret = decltype(std::declval<const Construct_point_3>()(std::declval<const Tr::Weighted_point&>()));
  using Pmap = boost::function_property_map<Construct_point_3, Tr::Weighted_point, Ret>;
  using SortTraits = CGAL::Spatial_sort_traits_adapter_3<Tr::Geom_traits, Pmap>;
  CGAL::spatial_sort(it, points.end(),
                     SortTraits(boost::make_function_property_map<Tr::Weighted_point, Ret, Construct_point_3>(
                                    tr.geom_traits().construct_point_3_object()),
                                tr.geom_traits()));
  Tr::Vertex_handle hint;
  for (; it != points.end(); ++it) hint = tr.insert(*it, hint);
}

const char* to_string(CGAL::Mesh_optimization_return_code rc) {
  switch (rc) {
    case CGAL::BOUND_REACHED: return "BOUND_REACHED";
    case CGAL::TIME_LIMIT_REACHED: return "TIME_LIMIT_REACHED";
    case CGAL::CANT_IMPROVE_ANYMORE: return "CANT_IMPROVE_ANYMORE";
    default: return "OTHER";
  }
}

int usage(const char* argv0) {
  std::fprintf(stderr, "usage: %s --points FILE [--json] [--validate]\n", argv0);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string points_path;
  bool json = false, validate = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--points") && i + 1 < argc) points_path = argv[++i];
    else if (!std::strcmp(argv[i], "--json")) json = true;
    else if (!std::strcmp(argv[i], "--validate")) validate = true;
    else return usage(argv[0]);
  }
  if (points_path.empty()) return usage(argv[0]);

  try {
    const auto t_total = Clock::now();
    const auto pts = sliverkit::io::read_points(points_path);

    // ---- the periodic mesh triangulation of the points, all weights 0 ----
    C3t3 c3t3;
    Tr& tr = c3t3.triangulation();
    tr.set_domain(Tr::Iso_cuboid(0, 0, 0, 1, 1, 1));
    std::vector<Tr::Weighted_point> wp;
    wp.reserve(pts.size());
    for (const auto& p : pts) wp.emplace_back(Tr::Bare_point(p.x, p.y, p.z), 0.0);
    const auto t_build = Clock::now();
    insert_points(tr, wp);
    if (!tr.is_1_cover() && tr.is_triangulation_in_1_sheet()) tr.convert_to_1_sheeted_covering();
    if (!tr.is_1_cover()) {
      std::fprintf(stderr,
                   "bench_cgal_exude: %s: the point set is too sparse for CGAL's 1-sheeted "
                   "periodic covering (required by Periodic_3_mesh_3); refine it first\n",
                   points_path.c_str());
      return 1;
    }
    const double build_seconds = seconds_since(t_build);
    if (tr.number_of_vertices() != pts.size()) {
      std::fprintf(stderr, "bench_cgal_exude: %zu points but %zu vertices (duplicates?)\n",
                   pts.size(), static_cast<std::size_t>(tr.number_of_vertices()));
      return 1;
    }
    for (auto c = tr.cells_begin(); c != tr.cells_end(); ++c) c3t3.add_to_complex(c, 1);
    for (auto v = tr.vertices_begin(); v != tr.vertices_end(); ++v) {
      c3t3.set_dimension(v, 3);
      c3t3.set_index(v, Tr::Vertex::Index(C3t3::Subdomain_index(1)));
    }

    const Figures before = measure(c3t3);
    // N(p)^2 (nearest other point, from the edges of the weight-0, i.e. Delaunay, triangulation)
    // to report how much of the Weight Property [0.45] CGAL's final weights use (CGAL caps a
    // weight by the nearest vertex of the current star and may choose a midpoint beyond it).
    std::map<Tr::Vertex_handle, double> nn2;
    for (auto c = tr.cells_begin(); c != tr.cells_end(); ++c) {
      const Tr::Tetrahedron t = tr.tetrahedron(c);
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
          const double d2 = CGAL::to_double(CGAL::squared_distance(t[i], t[j]));
          for (const int k : {i, j}) {
            auto it = nn2.emplace(c->vertex(k), d2).first;
            it->second = std::min(it->second, d2);
          }
        }
    }

    // ---- the exudation alone ----
    const double cpu_exude = cpu_seconds();
    const auto t_exude = Clock::now();
    const auto rc = CGAL::exude_periodic_3_mesh_3(c3t3, CGAL::parameters::sliver_bound = 0,
                                                  CGAL::parameters::time_limit = 0);
    const double exude_seconds = seconds_since(t_exude);
    const double exude_cpu_seconds = cpu_seconds() - cpu_exude;

    const Figures after = measure(c3t3);
    double max_usage = 0;
    std::size_t over = 0;
    for (const auto& [v, d2] : nn2) {
      const double usage = CGAL::to_double(tr.point(v).weight()) / (0.45 * 0.45 * d2);
      max_usage = std::max(max_usage, usage);
      over += usage > 1;
    }
    bool valid = true;
    if (validate) valid = tr.is_valid();
    const double total_seconds = seconds_since(t_total);
    const std::size_t vertices = tr.number_of_vertices();

    if (json) {
      std::printf(
          "{\"tool\": \"cgal\", \"cgal_version\": \"%s\", \"points\": \"%s\", "
          "\"input_points\": %zu, \"vertices\": %zu, \"cells_before\": %zu, "
          "\"cells_after\": %zu, \"min_sine_dihedral_before_deg\": %.17g, "
          "\"min_sine_dihedral_after_deg\": %.17g, \"min_sine_dihedral_before_deg_cgal\": %.17g, "
          "\"min_sine_dihedral_after_deg_cgal\": %.17g, \"below5_before\": %zu, "
          "\"below5_after\": %zu, \"flat_before\": %zu, \"flat_after\": %zu, "
          "\"return_code\": \"%s\", \"seconds_triangulation\": %.6f, \"seconds\": %.6f, "
          "\"seconds_cpu\": %.6f, \"seconds_total\": %.6f, \"max_weight_usage_omega045\": %.6f, "
          "\"weights_above_omega045\": %zu%s}\n",
          CGAL_VERSION_STR, points_path.c_str(), pts.size(), vertices, before.cells,
          after.cells, before.min_sine_deg, after.min_sine_deg, before.min_sine_deg_cgal,
          after.min_sine_deg_cgal, before.below5, after.below5, before.flat, after.flat,
          to_string(rc), build_seconds, exude_seconds, exude_cpu_seconds, total_seconds, max_usage, over,
          validate ? (valid ? ", \"valid\": true" : ", \"valid\": false") : "");
    } else {
      std::printf("CGAL %s exude_periodic_3_mesh_3 (sliver_bound 0, no time limit, sequential)\n",
                  CGAL_VERSION_STR);
      std::printf("  points file           %s (%zu points)\n", points_path.c_str(), pts.size());
      std::printf("  vertices              %zu\n", vertices);
      std::printf("  cells                 %zu -> %zu\n", before.cells, after.cells);
      std::printf("  min sine dihedral     %.4f -> %.4f deg (CGAL's own: %.4f -> %.4f)\n",
                  before.min_sine_deg, after.min_sine_deg, before.min_sine_deg_cgal,
                  after.min_sine_deg_cgal);
      std::printf("  cells < 5 deg         %zu -> %zu\n", before.below5, after.below5);
      std::printf("  return code           %s\n", to_string(rc));
      std::printf("  weight usage          max P^2/(0.45^2 N(p)^2) = %.4f, %zu vertices above 1\n", max_usage, over);
      std::printf("  triangulation         %.3f s\n", build_seconds);
      std::printf("  exudation             %.3f s (CPU %.3f s)\n", exude_seconds, exude_cpu_seconds);
      std::printf("  total                 %.3f s\n", total_seconds);
      if (validate) std::printf("  CGAL is_valid()       %s\n", valid ? "yes" : "NO");
    }
    return valid ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_cgal_exude: %s\n", e.what());
    return 1;
  }
}
