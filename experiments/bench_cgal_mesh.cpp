// SPDX-License-Identifier: MIT
// Peer benchmark (issue 9, "Measure"): CGAL 5.5's Mesh_3 on a closed surface, the counterpart
// of `sliverkit mesh`: make_mesh_3 on the polyhedral domain (Delaunay refinement of the
// surface and the volume) and then exude_mesh_3 (CGAL's sliver exuder), timed apart, with the
// minimum dihedral angle of the cells in the complex before and after exudation.
//
// Usage: bench_cgal_mesh SURFACE [--target-vertices N | --size S] [--ratio 2]
//                        [--facet-angle 25] [--facet-distance D] [--perturb]
//                        [--time-limit 0] [--sliver-bound 0] [--seed 0]
//        bench_cgal_mesh SURFACE --from-mesh MESH [--time-limit 0] [--sliver-bound 0]
//   --from-mesh (issue 16, deliverable 3): no make_mesh_3; exude_mesh_3 runs on MESH, a
//            tetrahedral mesh `sliverkit mesh` wrote (its R.mesh, Medit: Vertices and
//            Tetrahedra), with SURFACE its boundary.off, so that both exuders start from
//            identical input.  The triangulation is CGAL's regular triangulation of MESH's
//            points (weights 0, i.e. their Delaunay triangulation, which is MESH itself: R is
//            a conforming Delaunay mesh); every tetrahedron of MESH must be a cell of it
//            (checked: `cells_not_found`, ties broken otherwise; must be 0) and is put in the
//            complex (subdomain 1); the facets between complex and other cells are the
//            boundary (surface patch of the domain); their vertices get dimension 2, the others
//            dimension 3 (CGAL's exuder pumps only those, sliverkit's X pumps both).
//   SURFACE  a closed, 2-manifold, self-intersection-free triangle surface (OFF, PLY, STL,
//            OBJ), e.g. build/datasets/*.off from experiments/datasets.sh.
//   Criteria (Mesh_criteria_3, uniform size S): facet_angle 25 deg, facet_size S, facet_distance
//            D (default: not set), cell_radius_edge_ratio 2 (CGAL's radius-edge ratio is the
//            paper's r/l; 2 is the smallest bound with a termination guarantee), cell_size S.
//   Size S:  --size S directly; --target-vertices N: S chosen so the final mesh has about N
//            vertices: two calibration runs of make_mesh_3 at S0 and 1.3 S0 (S0 from the
//            volume: 0.38 V / S0^3 = N/8), the exponent a of #vertices ~ S^-a from them, then
//            S = S0 (n0 / N)^(1/a) (one final run; reported with the calibration runs);
//            default: S = the mean edge length of the surface (the input's boundary spacing).
//   make_mesh_3 runs with no_perturb() and no_exude() (so "before" is CGAL's pure Delaunay
//            refinement, the analogue of R), unless --perturb (CGAL's sliver perturber, before
//            the exuder, as make_mesh_3's defaults would).  Then exude_mesh_3(c3t3, time_limit,
//            sliver_bound) with CGAL's defaults time_limit = 0 (no limit) and sliver_bound = 0
//            (the exuder takes every cell below the criterion's maximum, 90 deg: it runs until
//            it can improve nothing).  The domain's random generator (initial surface points)
//            is CGAL::Random(seed), seed 0 (CGAL's own default): the run is deterministic.
//            Concurrency_tag is Sequential_tag (checked): both steps run on one core.
//
// Output (stdout, one JSON object): surface counts; the criteria; the size selection runs;
// vertices (of the triangulation), cells (in the complex); seconds_make_mesh_3, seconds_exude
// (wall clock, steady_clock, of that call alone) and their CPU times (getrusage); before/after:
// the minimum dihedral angle over the cells in the complex, true angle (the experimental paper's
// zeta: min over the six edges of the interior angle) and folded (min(theta, 180 - theta),
// CGAL's exuder criterion), the number of cells with true zeta < 5 deg, and the same split
// into cells next to the boundary (a vertex on the surface: c3t3.in_dimension(v) < 3) and
// interior ones, as in the paper's tables.  Angles by sliverkit's tetra_quality<double>.
// Bad input (missing file, not a closed 2-manifold triangle surface, self-intersecting): one
// line on stderr naming the defect, exit 2.
#include "geometry/tetra_quality.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polyhedral_mesh_domain_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/exude_mesh_3.h>
#include <CGAL/make_mesh_3.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <sys/resource.h>

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
namespace params = CGAL::parameters;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Surface = CGAL::Surface_mesh<Point>;
using Domain = CGAL::Polyhedral_mesh_domain_3<Surface, K>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;
/// --features ANGLE: Mesh_3's sharp-feature protection (edges whose dihedral angle deviates
/// from flat by more than ANGLE, detected by detect_features, meshed first as polylines with
/// protecting balls; criteria edge_size = the size).
using FeatureDomain = CGAL::Polyhedral_mesh_domain_with_features_3<K, Surface>;
using FeatureTr = CGAL::Mesh_triangulation_3<FeatureDomain, CGAL::Default, CGAL::Sequential_tag>::type;
using FeatureC3t3 =
    CGAL::Mesh_complex_3_in_triangulation_3<FeatureTr, FeatureDomain::Corner_index, FeatureDomain::Curve_index>;
using sliverkit::geometry::DihedralConvention;
using json = nlohmann::ordered_json;  // keys in the order written

static_assert(std::is_same<Tr::Concurrency_tag, CGAL::Sequential_tag>::value &&
                  std::is_same<FeatureTr::Concurrency_tag, CGAL::Sequential_tag>::value,
              "the Mesh_3 triangulation must be sequential (single-threaded)");

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// The surface, strictly: triangles only, a 2-manifold, closed, no self-intersection.
Surface read_surface(const std::string& file) {
  if (!std::ifstream(file)) throw InputError(file + ": cannot open the file");
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!CGAL::IO::read_polygon_soup(file, points, polygons) || points.empty())
    throw InputError(file + ": not a readable surface (OFF, PLY, STL or OBJ) or empty");
  for (std::size_t i = 0; i < polygons.size(); ++i)
    if (polygons[i].size() != 3)
      throw InputError(file + ": not a triangle mesh (face " + std::to_string(i) + " has " +
                       std::to_string(polygons[i].size()) + " vertices)");
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw InputError(file + ": not a 2-manifold (a non-manifold edge or vertex, or inconsistently oriented faces)");
  Surface m;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, m);
  std::size_t border = 0;
  for (auto h : halfedges(m))
    if (is_border(h, m)) ++border;
  if (border > 0) throw InputError(file + ": not closed (" + std::to_string(border) + " border edges)");
  std::vector<std::pair<Surface::Face_index, Surface::Face_index>> si;
  PMP::self_intersections(faces(m), m, std::back_inserter(si));
  if (!si.empty())
    throw InputError(file + ": " + std::to_string(si.size()) + " pairs of self-intersecting faces (e.g. faces " +
                     std::to_string(std::size_t(si.front().first)) + " and " +
                     std::to_string(std::size_t(si.front().second)) + ")");
  return m;
}

struct Options {
  std::string surface;
  std::optional<double> size, facet_distance;
  std::optional<std::size_t> target_vertices;
  double ratio = 2, facet_angle = 25, time_limit = 0, sliver_bound = 0;
  bool perturb = false;
  int seed = 0;
  std::string from_mesh;
  std::optional<double> features;  ///< --features ANGLE
};

template <class C>
CGAL::Mesh_criteria_3<typename C::Triangulation> criteria(const Options& o, double size) {
  using Criteria = CGAL::Mesh_criteria_3<typename C::Triangulation>;
  if (o.features) {
    if (o.facet_distance)
      return Criteria(params::edge_size = size, params::facet_angle = o.facet_angle, params::facet_size = size,
                      params::facet_distance = *o.facet_distance, params::cell_radius_edge_ratio = o.ratio,
                      params::cell_size = size);
    return Criteria(params::edge_size = size, params::facet_angle = o.facet_angle, params::facet_size = size,
                    params::cell_radius_edge_ratio = o.ratio, params::cell_size = size);
  }
  if (o.facet_distance)
    return Criteria(params::facet_angle = o.facet_angle, params::facet_size = size,
                    params::facet_distance = *o.facet_distance,
                    params::cell_radius_edge_ratio = o.ratio, params::cell_size = size);
  return Criteria(params::facet_angle = o.facet_angle, params::facet_size = size,
                  params::cell_radius_edge_ratio = o.ratio, params::cell_size = size);
}

template <class C, class D>
C make_mesh(const D& domain, const Options& o, double size) {
  if (o.perturb) return CGAL::make_mesh_3<C>(domain, criteria<C>(o, size), params::no_exude());
  return CGAL::make_mesh_3<C>(domain, criteria<C>(o, size), params::no_perturb(), params::no_exude());
}

/// Minimum dihedral angles of the cells in the complex, all / next to the boundary / interior.
template <class C>
json quality(const C& c3t3) {
  struct Part {
    std::size_t cells = 0, below5 = 0;
    double min_true = 180, min_folded = 90;
    json to_json() const {
      return {{"cells", cells}, {"min_dihedral", cells ? json(min_true) : json(nullptr)},
              {"min_dihedral_folded", cells ? json(min_folded) : json(nullptr)},
              {"cells_below_5", below5}};
    }
  } all, bd, in;
  std::size_t flat = 0;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    std::array<sliverkit::geometry::Vec3<double>, 4> v;
    bool boundary = false;
    for (int i = 0; i < 4; ++i) {
      const auto& tr = c3t3.triangulation();
      const auto p = tr.geom_traits().construct_point_3_object()(tr.point(c, i));
      v[i] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
      if (c3t3.in_dimension(c->vertex(i)) < 3) boundary = true;
    }
    const auto q = sliverkit::geometry::tetra_quality<double>(v);
    const double t = q ? q->min_dihedral_degrees(DihedralConvention::true_angle) : 0.0;
    const double f = q ? q->min_dihedral_degrees(DihedralConvention::folded) : 0.0;
    if (!q) ++flat;
    for (Part* p : {&all, boundary ? &bd : &in}) {
      ++p->cells;
      p->min_true = std::min(p->min_true, t);
      p->min_folded = std::min(p->min_folded, f);
      if (t < 5) ++p->below5;
    }
  }
  json j = all.to_json();
  j["next_to_boundary"] = bd.to_json();
  j["interior"] = in.to_json();
  j["flat_cells"] = flat;
  return j;
}

template <class C>
std::size_t vertices_in_complex(const C& c3t3) {
  std::set<typename C::Triangulation::Vertex_handle> vs;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    for (int i = 0; i < 4; ++i) vs.insert(c->vertex(i));
  return vs.size();
}

/// MESH (Medit, as `sliverkit mesh` writes it) as a complex in CGAL's triangulation; returns
/// the number of MESH's tetrahedra that are not cells of the triangulation.
std::size_t complex_from_mesh(const std::string& file, const Domain& domain, C3t3& c3t3) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open the file");
  std::vector<Tr::Vertex_handle> vh;
  std::vector<std::array<std::size_t, 4>> tets;
  Tr& tr = c3t3.triangulation();
  std::string word;
  const auto count = [&](const char* what) {
    long n = -1;
    if (!(in >> n) || n < 0) throw InputError(file + ": bad count after " + what);
    return std::size_t(n);
  };
  while (in >> word) {
    if (word == "Vertices") {
      const std::size_t n = count("Vertices");
      vh.reserve(n);
      Tr::Vertex_handle hint;
      for (std::size_t i = 0; i < n; ++i) {
        double x, y, z;
        long ref;
        if (!(in >> x >> y >> z >> ref)) throw InputError(file + ": bad vertex " + std::to_string(i));
        const Tr::Weighted_point p(Tr::Bare_point(x, y, z), 0);
        hint = hint == Tr::Vertex_handle() ? tr.insert(p) : tr.insert(p, hint->cell());
        vh.push_back(hint);
      }
    } else if (word == "Tetrahedra") {
      const std::size_t n = count("Tetrahedra");
      tets.resize(n);
      for (auto& t : tets) {
        long ref;
        for (auto& v : t) {
          if (!(in >> v) || v < 1 || v > vh.size()) throw InputError(file + ": bad tetrahedron");
          --v;
        }
        in >> ref;
      }
    } else if (word == "End") {
      break;
    }
  }
  if (vh.empty() || tets.empty()) throw InputError(file + ": no Vertices or no Tetrahedra");
  std::set<Tr::Vertex_handle> distinct(vh.begin(), vh.end());
  if (distinct.size() != vh.size()) throw InputError(file + ": coincident vertices");
  const auto sub = domain.index_from_subdomain_index(1);
  std::size_t missing = 0;
  for (const auto& t : tets) {
    Tr::Cell_handle c;
    int i, j, k, l;
    if (!tr.tds().is_cell(vh[t[0]], vh[t[1]], vh[t[2]], vh[t[3]], c, i, j, k, l)) {
      ++missing;
      continue;
    }
    c3t3.add_to_complex(c, 1);
  }
  for (auto v : tr.finite_vertex_handles()) {
    c3t3.set_dimension(v, 3);
    c3t3.set_index(v, sub);
  }
  const Domain::Surface_patch_index patch(0, 1);
  for (auto c : tr.all_cell_handles()) {
    if (!c3t3.is_in_complex(c)) continue;
    for (int i = 0; i < 4; ++i) {
      if (c3t3.is_in_complex(c->neighbor(i))) continue;
      c3t3.add_to_complex(c, i, patch);
      for (int j = 1; j < 4; ++j) {
        const auto v = c->vertex((i + j) & 3);
        c3t3.set_dimension(v, 2);
        c3t3.set_index(v, domain.index_from_surface_patch_index(patch));
      }
    }
  }
  return missing;
}

const char* to_string(CGAL::Mesh_optimization_return_code r) {
  switch (r) {
    case CGAL::BOUND_REACHED: return "BOUND_REACHED";
    case CGAL::TIME_LIMIT_REACHED: return "TIME_LIMIT_REACHED";
    case CGAL::CANT_IMPROVE_ANYMORE: return "CANT_IMPROVE_ANYMORE";
    case CGAL::CONVERGENCE_REACHED: return "CONVERGENCE_REACHED";
    case CGAL::MAX_ITERATION_NUMBER_REACHED: return "MAX_ITERATION_NUMBER_REACHED";
    case CGAL::ALL_VERTICES_FROZEN: return "ALL_VERTICES_FROZEN";
    default: return "OTHER";
  }
}

double parse_double(const std::string& opt, const std::string& s) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || !std::isfinite(x)) throw InputError(opt + ": not a number: '" + s + "'");
  return x;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError(a + " needs a value");
      return argv[++i];
    };
    if (a == "--target-vertices") {
      const double n = parse_double(a, value());
      if (!(n >= 10)) throw InputError("--target-vertices must be at least 10");
      o.target_vertices = std::size_t(n);
    } else if (a == "--size") o.size = parse_double(a, value());
    else if (a == "--ratio") o.ratio = parse_double(a, value());
    else if (a == "--facet-angle") o.facet_angle = parse_double(a, value());
    else if (a == "--facet-distance") o.facet_distance = parse_double(a, value());
    else if (a == "--time-limit") o.time_limit = parse_double(a, value());
    else if (a == "--sliver-bound") o.sliver_bound = parse_double(a, value());
    else if (a == "--seed") o.seed = int(parse_double(a, value()));
    else if (a == "--perturb") o.perturb = true;
    else if (a == "--from-mesh") o.from_mesh = value();
    else if (a == "--features") {
      o.features = parse_double(a, value());
      if (!(*o.features > 0 && *o.features < 180)) throw InputError("--features: an angle in (0, 180) degrees");
    }
    else if (!a.empty() && a[0] == '-') throw InputError("unknown option " + a);
    else if (o.surface.empty()) o.surface = a;
    else throw InputError("more than one SURFACE given");
  }
  if (o.surface.empty()) throw InputError("usage: bench_cgal_mesh SURFACE [--target-vertices N | --size S] ...");
  if (o.size && o.target_vertices) throw InputError("--size and --target-vertices exclude each other");
  if (!o.from_mesh.empty() && (o.size || o.target_vertices || o.perturb || o.features))
    throw InputError("--from-mesh excludes --size, --target-vertices, --perturb and --features");
  if (o.size && !(*o.size > 0)) throw InputError("--size must be positive");
  if (!(o.ratio > 0)) throw InputError("--ratio must be positive");
  return o;
}

/// make_mesh_3 (sized as Options say) then exude_mesh_3 on `domain`, timed apart.
template <class C, class D>
json mesh_and_exude(const D& domain, CGAL::Random& rng, const Options& o, const Surface& surface, double volume,
                    double mean_edge, Clock::time_point t_all) {
  json runs = json::array();
  double size = mean_edge;
  std::string how = "mean surface edge length";
  if (o.size) {
    size = *o.size;
    how = "--size";
  } else if (o.target_vertices) {
    const double N = double(*o.target_vertices);
    const double s0 = std::cbrt(0.38 * 8 * volume / N), s1 = 1.3 * s0;
    rng = CGAL::Random(o.seed);
    const double n0 = double(make_mesh<C>(domain, o, s0).triangulation().number_of_vertices());
    rng = CGAL::Random(o.seed);
    const double n1 = double(make_mesh<C>(domain, o, s1).triangulation().number_of_vertices());
    const double a = std::log(n0 / n1) / std::log(1.3);
    size = a > 0.5 ? s0 * std::pow(n0 / N, 1 / a) : s0 * std::cbrt(n0 / N);
    runs.push_back({{"size", s0}, {"vertices", n0}});
    runs.push_back({{"size", s1}, {"vertices", n1}});
    how = "--target-vertices " + std::to_string(*o.target_vertices) + " (exponent " + std::to_string(a) + ")";
  }

  rng = CGAL::Random(o.seed);
  const auto t0 = Clock::now();
  const double c0 = cpu_seconds();
  C c3t3 = make_mesh<C>(domain, o, size);
  const double secs_mesh = seconds_since(t0), cpu_mesh = cpu_seconds() - c0;
  const json before = quality(c3t3);
  const std::size_t vertices_before = c3t3.triangulation().number_of_vertices();

  const auto t1 = Clock::now();
  const double c1 = cpu_seconds();
  const auto rc = CGAL::exude_mesh_3(c3t3, params::time_limit = o.time_limit,
                                     params::sliver_bound = o.sliver_bound);
  const double secs_exude = seconds_since(t1), cpu_exude = cpu_seconds() - c1;
  const json after = quality(c3t3);

  json crit = {{"edge_size", o.features ? json(size) : json(nullptr)}, {"facet_angle", o.facet_angle}, {"facet_size", size},
               {"facet_distance", o.facet_distance ? json(*o.facet_distance) : json(nullptr)},
               {"cell_radius_edge_ratio", o.ratio}, {"cell_size", size}};
  return json{
      {"tool", "CGAL " CGAL_VERSION_STR " Mesh_3 make_mesh_3 + exude_mesh_3"},
      {"surface", o.surface},
      {"surface_vertices", surface.number_of_vertices()},
      {"surface_triangles", surface.number_of_faces()},
      {"surface_volume", volume},
      {"criteria", crit},
      {"size_from", how},
      {"calibration_runs", runs},
      {"perturb", o.perturb},
      {"features", o.features ? json(*o.features) : json(nullptr)},
      {"seed", o.seed},
      {"exude", {{"time_limit", o.time_limit}, {"sliver_bound", o.sliver_bound}, {"return_code", to_string(rc)}}},
      {"vertices", c3t3.triangulation().number_of_vertices()},
      {"vertices_before_exude", vertices_before},
      {"vertices_in_complex", vertices_in_complex(c3t3)},
      {"cells", c3t3.number_of_cells_in_complex()},
      {"cells_before_exude", before["cells"]},
      {"seconds_make_mesh_3", secs_mesh},
      {"seconds_exude", secs_exude},
      {"seconds_cpu_make_mesh_3", cpu_mesh},
      {"seconds_cpu_exude", cpu_exude},
      {"seconds_total", seconds_since(t_all)},
      {"before", before},
      {"after", after},
  };
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    const auto t_all = Clock::now();
    Surface surface = read_surface(o.surface);
    const double volume = CGAL::to_double(PMP::volume(surface));
    if (!(volume > 0)) throw InputError(o.surface + ": not oriented outward (volume " + std::to_string(volume) + ")");
    double mean_edge = 0;
    for (auto e : edges(surface)) mean_edge += CGAL::to_double(PMP::edge_length(e, surface));
    mean_edge /= double(surface.number_of_edges());

    CGAL::Random rng(o.seed);
    Domain domain(surface, &rng);

    if (!o.from_mesh.empty()) {
      C3t3 c3t3;
      const std::size_t missing = complex_from_mesh(o.from_mesh, domain, c3t3);
      const json before = quality(c3t3);
      const auto t1 = Clock::now();
      const double c1 = cpu_seconds();
      const auto rc = CGAL::exude_mesh_3(c3t3, params::time_limit = o.time_limit,
                                         params::sliver_bound = o.sliver_bound);
      const double secs_exude = seconds_since(t1), cpu_exude = cpu_seconds() - c1;
      json out = {
          {"tool", "CGAL " CGAL_VERSION_STR " exude_mesh_3 on a given mesh"},
          {"surface", o.surface},
          {"from_mesh", o.from_mesh},
          {"cells_not_found", missing},
          {"exude", {{"time_limit", o.time_limit}, {"sliver_bound", o.sliver_bound}, {"return_code", to_string(rc)}}},
          {"vertices", c3t3.triangulation().number_of_vertices()},
          {"cells", c3t3.number_of_cells_in_complex()},
          {"seconds_exude", secs_exude},
          {"seconds_cpu_exude", cpu_exude},
          {"seconds_total", seconds_since(t_all)},
          {"before", before},
          {"after", quality(c3t3)},
      };
      std::cout << out.dump(2) << std::endl;
      return 0;
    }

    json out = o.features ? [&] {
      FeatureDomain fdomain(surface, &rng);
      fdomain.detect_features(*o.features);
      return mesh_and_exude<FeatureC3t3>(fdomain, rng, o, surface, volume, mean_edge, t_all);
    }()
                          : mesh_and_exude<C3t3>(domain, rng, o, surface, volume, mean_edge, t_all);
    std::cout << out.dump(2) << std::endl;
    return 0;
  } catch (const InputError& e) {
    std::cerr << "bench_cgal_mesh: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bench_cgal_mesh: error: " << e.what() << "\n";
    return 1;
  }
}
