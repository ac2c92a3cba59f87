// SPDX-License-Identifier: MIT
#include "bounded/pipeline.hpp"

#include "constants/parameters.hpp"
#include "exudation/mesh.hpp"
#include "geometry/orthosphere.hpp"
#include "geometry/tetra_quality.hpp"
#include "resources/memory_budget.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <tuple>
#include <sstream>

namespace sliverkit::bounded {
namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Vec3<Exact> exact(const Vec3<double>& p) { return {Exact(p.x), Exact(p.y), Exact(p.z)}; }

SurfaceRow surface_row(const Surface& s) {
  SurfaceRow r;
  r.vertices = s.points.size();
  r.triangles = s.triangles.size();
  Exact lo, hi;
  double sum = 0;
  bool first = true;
  for (const auto& t : s.triangles) {
    const Vec3<Exact> a = exact(s.points[t[0]]), b = exact(s.points[t[1]]), c = exact(s.points[t[2]]);
    Exact l2 = squared_norm(b - a);
    for (const Exact& e : {Exact(squared_norm(c - b)), Exact(squared_norm(a - c))})
      if (e < l2) l2 = e;
    const Exact q = Exact(geometry::circumcircle(a, b, c)->weight / l2);  // (r/l)^2
    if (first || q < lo) lo = q;
    if (first || q > hi) hi = q;
    first = false;
    sum += std::sqrt(q.get_d());
  }
  r.ratio_min = std::sqrt(lo.get_d());
  r.ratio_max = std::sqrt(hi.get_d());
  r.ratio_avg = s.triangles.empty() ? 0 : sum / static_cast<double>(s.triangles.size());
  return r;
}

StageValidation validate_stage(const BoundedMesh& m) {
  StageValidation v;
  v.regular = triangulation::is_regular_exact_bounded(m.mesh, m.boundary);
  v.conformity = certify_conformity(m.mesh.points, m.mesh.weights, m.boundary);
  return v;
}

std::string fmt(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string thousands(long n) {
  std::string s = std::to_string(n), out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (i > 0 && (s.size() - i) % 3 == 0) out += ',';
    out += s[i];
  }
  return out;
}

std::string duration(double s) { return s < 60 ? fmt(s, 1) + " s" : fmt(s / 60, 1) + " min"; }

/// Where to refine for the slivers X left (PipelineOptions::refine_slivers): for each cell of
/// X with a true minimum dihedral angle below 5 degrees (in doubles: this only chooses where to
/// refine; the statistics count the slivers), the boundary triangle whose protecting sphere
/// holds the cell's circumcentre (rounded) is split; else, for a cell with a boundary facet,
/// its boundary facets; else its circumcentre becomes a new interior point when it lies
/// strictly inside the domain (it is in no protecting sphere).  Triangles sorted, each once.
struct SliverTargets {
  std::vector<int> triangles;
  std::vector<Vec3<double>> interior;
  size_t slivers = 0;  ///< cells of X below 5 degrees
};
/// `spheres`: X's protecting spheres (those of R, whose points X keeps).
SliverTargets sliver_targets(const BoundedMesh& X, const Surface& boundary, const EquatorSpheres& spheres,
                             SliverRefinementReport* bs) {
  const auto& pts = X.mesh.points;
  std::map<std::array<int, 3>, int> face;
  for (size_t f = 0; f < X.boundary.size(); ++f) {
    std::array<int, 3> k = X.boundary[f];
    std::sort(k.begin(), k.end());
    face.emplace(k, static_cast<int>(f));
  }
  std::vector<int> targets;
  std::vector<Vec3<double>> candidates;
  size_t slivers = 0;
  for (const auto& c : X.mesh.cells) {
    std::array<Vec3<double>, 4> v;
    for (int i = 0; i < 4; ++i) v[i] = pts[c.vertex[i]];
    const auto q = geometry::tetra_quality(v);
    if (q && q->min_dihedral_degrees(geometry::DihedralConvention::true_angle) >= quality::kSliverDegrees) continue;
    ++slivers;
    std::array<Vec3<Exact>, 4> e;
    for (int i = 0; i < 4; ++i) e[i] = exact(v[i]);
    const auto cs = geometry::circumsphere(e[0], e[1], e[2], e[3]);
    if (cs) {
      const Vec3<double> z{geometry::nearest_double(cs->point.x), geometry::nearest_double(cs->point.y),
                           geometry::nearest_double(cs->point.z)};
      const int t = spheres.containing(z);
      if (t >= 0) {
        targets.push_back(t);
        ++bs->by_sphere;
        continue;
      }
      bool facet = false;
      for (int i = 0; i < 4; ++i) facet = facet || c.neighbor[i] == triangulation::kWall;
      if (!facet) {
        candidates.push_back(z);
        continue;
      }
    }
    bool any = false;
    for (int i = 0; i < 4; ++i) {
      if (c.neighbor[i] != triangulation::kWall) continue;
      std::array<int, 3> k;
      for (int j = 1, n = 0; j < 4; ++j) k[n++] = c.vertex[(i + j) & 3];
      std::sort(k.begin(), k.end());
      const auto it = face.find(k);
      if (it != face.end()) targets.push_back(it->second), any = true;
    }
    ++(any ? bs->by_facet : bs->untreated);
  }
  std::sort(targets.begin(), targets.end());
  targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
  SliverTargets out{std::move(targets), {}, slivers};
  std::sort(candidates.begin(), candidates.end(), [](const Vec3<double>& a, const Vec3<double>& b) {
    return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
  });
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  std::set<std::array<double, 3>> at;
  for (const auto& p : pts) at.insert({p.x, p.y, p.z});
  const std::vector<int> side = side_of_surface(boundary, candidates);
  for (size_t i = 0; i < candidates.size(); ++i) {
    const auto& z = candidates[i];
    if (side[i] > 0 && !at.count({z.x, z.y, z.z})) out.interior.push_back(z), ++bs->by_interior_point;
    else ++bs->untreated;
  }
  return out;
}

}  // namespace

StageStatistics stage_statistics(const BoundedMesh& m, bool keep_cells) {
  StageStatistics st;
  quality::StatisticsOptions o;
  o.keep_cells = keep_cells;
  st.all = quality::compute_statistics(m.mesh, o);
  triangulation::PeriodicMesh in, bd;
  in.points = bd.points = m.mesh.points;
  in.weights = bd.weights = m.mesh.weights;
  for (const auto& c : m.mesh.cells) (m.next_to_boundary(c) ? bd : in).cells.push_back(c);
  o.keep_cells = false;
  st.interior = quality::compute_statistics(in, o);
  st.boundary = quality::compute_statistics(bd, o);
  return st;
}

std::vector<Exact> boundary_weight_caps(const BoundedMesh& m, const EquatorSpheres& spheres,
                                        const std::vector<Exact>& nn2, double omega0) {
  const Exact w0 = Exact(omega0) * Exact(omega0);
  std::vector<Exact> caps(m.mesh.points.size());
  for (size_t v = 0; v < caps.size(); ++v)
    caps[v] = spheres.min_power(m.mesh.points[v], static_cast<int>(v), Exact(w0 * nn2[v]));
  return caps;
}

ExudationStage exudation_stage(const BoundedMesh& R, const EquatorSpheres& spheres, const std::vector<Exact>& nn2,
                               const PipelineOptions& o, bool evaluate) {
  const auto t0 = std::chrono::steady_clock::now();
  ExudationStage x;
  const std::vector<Exact> caps = boundary_weight_caps(R, spheres, nn2, o.omega0);
  exudation::Mesh mesh(R.mesh);
  exudation::ExudeOptions eo;
  eo.omega0 = o.omega0;
  eo.criterion = o.criterion;
  eo.order = o.order;
  eo.check = o.check;
  eo.seed = o.seed;
  eo.weight_cap = &caps;
  const auto say = [&](const std::string& s) {
    if (o.progress) o.progress(s);
  };
  if (o.progress)
    eo.progress = [&](size_t done, size_t total) {
      if (done % 20000 == 0 || done == total) say("X: " + std::to_string(done) + " / " + std::to_string(total) + " pumped");
    };
  x.exude = exudation::exude(mesh, nn2, eo);
  x.mesh = R;
  x.mesh.mesh = mesh.snapshot();
  x.seconds = since(t0);
  say("X: " + std::to_string(x.exude.changed) + " weights changed, " + std::to_string(x.mesh.mesh.cells.size()) +
      " tetrahedra, " + std::to_string(x.exude.counters.mismatches()) + " mismatches in " +
      std::to_string(x.exude.counters.total()) + " decisions");
  if (evaluate) evaluate_exudation_stage(x, spheres, nn2, o);
  return x;
}

void evaluate_exudation_stage(ExudationStage& x, const EquatorSpheres& spheres, const std::vector<Exact>& nn2,
                              const PipelineOptions& o) {
  const std::vector<Exact> caps = boundary_weight_caps(x.mesh, spheres, nn2, o.omega0);
  x.valid = validate_stage(x.mesh);
  x.stats = stage_statistics(x.mesh, o.keep_cells);
  // The boundary limits and the Weight Property, exactly, for every vertex.
  const Exact w0 = Exact(o.omega0) * Exact(o.omega0);
  auto& lim = x.limits;
  lim.vertices = x.mesh.mesh.points.size();
  for (size_t v = 0; v < lim.vertices; ++v) {
    const Exact w(x.mesh.mesh.weights[v]);
    if (caps[v] < w0 * nn2[v]) ++lim.capped_by_boundary;
    if (sgn(w) < 0 || w > w0 * nn2[v]) ++lim.weight_property_violations;
    if (sgn(w) > 0) {
      ++lim.changed;
      if (spheres.min_power(x.mesh.mesh.points[v], static_cast<int>(v), w) < w) ++lim.violations;
    }
  }
}

PipelineResult run_pipeline(const Surface& input, const PipelineOptions& o) {
  constants::check_omega0(o.omega0, "omega0");  // ParameterError, a std::invalid_argument
  constants::check_rho0(o.ratio, "the ratio threshold");
  const auto say = [&](const std::string& s) {
    if (o.progress) o.progress(s);
  };
  const auto t_all = std::chrono::steady_clock::now();
  resources::check_memory("the input surface", input.points.size(), resources::PeakPerVertex::bounded_mesh);
  PipelineResult r;
  if (o.remesh) {
    RemeshReport rr;
    r.input = remesh(input, *o.remesh, rr);
    r.remesh = rr;
    say(rr.summary());
    resources::check_memory("the remeshed surface", r.input.points.size(), resources::PeakPerVertex::bounded_mesh);
  } else {
    r.input = input;
  }
  // B: protection.
  auto t0 = std::chrono::steady_clock::now();
  r.boundary = r.input;
  const size_t cap = o.max_splits > 0 ? o.max_splits : 10 * r.input.triangles.size() + 1000;
  FacetComplex complex;  // refinement's facets of r.boundary, for the sliver refinement's passes
  if (o.protection == ProtectionRule::refinement) {
    r.protection = protect_by_refinement(r.boundary, cap, delaunay_missing_faces, o.progress, {}, &complex);
  } else {
    Surface bisected = r.boundary;
    r.protection = protect(bisected, cap, delaunay_missing_faces, o.progress, o.protecting);
    if (r.protection.unprotected == 0 || o.protection == ProtectionRule::bisection) {
      r.boundary = std::move(bisected);
    } else {
      // automatic: bisection reached its cap; refinement from the input surface instead.
      say(r.protection.summary() + "; protection by refinement instead");
      const size_t tried = r.protection.splits;
      r.protection = protect_by_refinement(r.boundary, cap, delaunay_missing_faces, o.progress, {}, &complex);
      r.protection.bisection_tried = tried;
    }
  }
  say(r.protection.summary());
  if (r.protection.unprotected > 0) throw ProtectionError(r.protection.summary());
  r.seconds_B = since(t0);
  // R and X; with refine_slivers, where X leaves slivers the boundary is split or interior
  // points are added, and R and X run again, keeping R's sinks outside every new protecting
  // sphere.
  RefineOptions ro;
  ro.ratio = o.ratio;
  ro.progress = o.progress;
  auto& bs = r.sliver_refinement;
  // One run of R and X; the pass with the fewest slivers (the first of them) is the result;
  // kPatience passes in a row without fewer slivers end the refinement.
  constexpr size_t kPatience = 6;
  // A pass whose mesh grew past kGrowth times the first's, and by more than kGrowthFloor vertices
  // (small meshes may grow more: pipe.off's first pass has 160), is not kept.
  constexpr size_t kGrowth = 4, kGrowthFloor = 20000;
  size_t first_vertices = 0;
  struct Pass {
    Surface boundary;
    RefineReport refine;
    BoundedMesh R;
    std::vector<Exact> nn2;
    std::optional<ExudationStage> X;
    size_t slivers = 0;
    size_t triangles_split = 0, vertices_added = 0;  ///< before this pass
    size_t index = 0;
  };
  std::optional<Pass> best;
  size_t stale = 0;  // passes since best
  std::vector<Vec3<double>> kept;
  const size_t boundary_cap = r.boundary.points.size() + cap;
  RefineReport refined;  // all passes so far
  double x_seconds = 0;  // X, all passes
  for (;;) {
    const auto t1 = std::chrono::steady_clock::now();
    Pass p;
    p.boundary = r.boundary;
    p.triangles_split = bs.triangles_split, p.vertices_added = bs.vertices_added;
    DomainDelaunay dd(p.boundary, o.protecting, kept);
    if (bs.passes == 0) r.initial = dd.initial_report(), r.I = dd.mesh();
    p.index = ++bs.passes;
    ro.max_insertions = o.max_insertions - std::min(o.max_insertions, refined.inserted);
    const RefineReport pass = dd.refine(ro);
    refined.rounds.insert(refined.rounds.end(), pass.rounds.begin(), pass.rounds.end());
    refined.inserted += pass.inserted;
    refined.bad_left = pass.bad_left;
    refined.capped = refined.capped || pass.capped;
    p.R = dd.mesh();
    p.nn2 = dd.nearest_neighbour_distance2();
    // (Validated and measured once, for the pass kept.)
    // (Refers to p.R's points: used only before p is moved below.)
    const EquatorSpheres spheres(p.R.mesh.points, p.R.boundary, o.protecting);
    p.X = exudation_stage(p.R, spheres, p.nn2, o, false);
    refined.seconds += since(t1) - p.X->seconds;
    x_seconds += p.X->seconds;
    p.refine = refined;
    if (!o.refine_slivers) {
      best = std::move(p);
      break;
    }
    const SliverTargets found = sliver_targets(p.X->mesh, p.boundary, spheres, &bs);
    p.slivers = found.slivers;
    const Surface boundary = p.boundary;
    std::vector<Vec3<double>> interior = dd.interior_points();
    const size_t slivers = p.slivers;
    if (bs.passes == 1) first_vertices = p.R.mesh.points.size();
    if (p.R.mesh.points.size() > std::max(kGrowth * first_vertices, first_vertices + kGrowthFloor)) {
      bs.stopped = "pass " + std::to_string(bs.passes) + " (" + std::to_string(slivers) + " slivers) grew the mesh to " +
                   std::to_string(p.R.mesh.points.size()) + " vertices, past " + std::to_string(kGrowth) +
                   " times the first pass's " + std::to_string(first_vertices) + " and " +
                   std::to_string(kGrowthFloor) + " more: not kept";
      break;
    }
    if (!best || p.slivers < best->slivers) {
      best = std::move(p);
      stale = 0;
    } else if (++stale >= kPatience) {
      bs.stopped = std::to_string(kPatience) + " passes without fewer slivers than pass " + std::to_string(best->index);
      break;
    }
    const std::vector<int>& targets = found.triangles;
    if (targets.empty() && found.interior.empty()) break;
    if (bs.passes >= o.max_sliver_passes) {
      bs.stopped = "pass cap (" + std::to_string(o.max_sliver_passes) + ") reached";
      break;
    }
    if (refined.capped) {
      bs.stopped = "sink cap reached";
      break;
    }
    if (boundary.points.size() >= boundary_cap) {
      bs.stopped = "boundary vertex cap (" + std::to_string(cap) + " added) reached";
      break;
    }
    const auto t2 = std::chrono::steady_clock::now();
    Surface split = boundary;
    if (!targets.empty()) {
      // Refinement's rules also on a surface bisection protected (bisection's longest-edge
      // splits cascade here: protection.hpp), on the facets protection refined (FacetComplex).
      FacetComplex next = complex;
      const ProtectionReport pr = protect_by_refinement(split, boundary_cap - boundary.points.size(),
                                                        delaunay_missing_faces, {}, targets, &next);
      if (pr.unprotected > 0 || (split.points.size() == boundary.points.size() && found.interior.empty())) {
        bs.stopped = pr.unprotected > 0 ? "the split boundary could not be protected again: " + pr.summary()
                                        : "no split point could be placed";
        refined.seconds += since(t2);
        break;
      }
      complex = std::move(next);
    }
    bs.triangles_split += targets.size();
    bs.vertices_added += split.points.size() - boundary.points.size();
    r.boundary = std::move(split);
    const EquatorSpheres split_spheres(r.boundary.points, r.boundary.triangles, o.protecting);
    kept.clear();
    interior.insert(interior.end(), found.interior.begin(), found.interior.end());
    for (const auto& z : interior) {
      if (split_spheres.containing(z) >= 0) ++bs.sinks_dropped;
      else kept.push_back(z);
    }
    refined.seconds += since(t2);
    say("X pass " + std::to_string(bs.passes) + ": " + std::to_string(slivers) + " slivers; " +
        std::to_string(targets.size()) + " boundary triangles split, " + std::to_string(found.interior.size()) +
        " interior points (" + std::to_string(bs.vertices_added) + " boundary vertices added so far), " +
        std::to_string(kept.size()) + " sinks kept");
  }
  r.boundary = std::move(best->boundary);
  r.refine = std::move(best->refine);
  r.refine.seconds = refined.seconds;  // (the time of every pass, the ones not kept included)
  bs.triangles_split = best->triangles_split, bs.vertices_added = best->vertices_added;
  r.R = std::move(best->R);
  std::vector<Exact> nn2 = std::move(best->nn2);
  std::optional<ExudationStage>& X = best->X;
  bs.slivers_kept = best->slivers;
  bs.kept_pass = best->index;
  r.B = surface_row(r.boundary);
  r.seconds_R = r.refine.seconds;
  // I: the conforming Delaunay triangulation of B's vertices, outside removed (again when the
  // boundary was split).
  if (bs.kept_pass > 1) {
    const DomainDelaunay initial(r.boundary, o.protecting);
    r.initial = initial.initial_report();
    r.I = initial.mesh();
  }
  r.seconds_I = r.initial.seconds;
  say("I: " + std::to_string(r.I.mesh.cells.size()) + " tetrahedra inside (" +
      std::to_string(r.initial.finite_cells) + " in the Delaunay triangulation)");
  r.valid_I = validate_stage(r.I);
  r.stats_I = stage_statistics(r.I, o.keep_cells);
  say("R: " + std::to_string(r.refine.inserted) + " sinks inserted, " + std::to_string(r.R.mesh.cells.size()) +
      " tetrahedra" +
      (bs.passes > 1 ? ", " + std::to_string(bs.vertices_added) + " boundary vertices added in " +
                           std::to_string(bs.passes - 1) + " passes" + (bs.stopped.empty() ? "" : " (" + bs.stopped + ")")
                     : std::string()));
  r.valid_R = validate_stage(r.R);
  r.stats_R = stage_statistics(r.R, o.keep_cells);
  evaluate_exudation_stage(*X, EquatorSpheres(r.R.mesh.points, r.R.boundary, o.protecting), nn2, o);
  r.X = std::move(X->mesh);
  r.exude = std::move(X->exude);
  r.stats_X = std::move(X->stats);
  r.valid_X = std::move(X->valid);
  r.limits = X->limits;
  r.seconds_X = X->seconds;
  r.seconds_R += x_seconds - X->seconds;  // (the runs of X not kept)
  if (o.boundary_aware) {
    // X+ (beyond the paper): the same R, shifted protecting spheres.
    EquatorSpheres shifted(r.R.mesh.points, r.R.boundary, o.protecting);
    const SphereShiftReport shift = shifted.shift_outward();
    say("X+: " + std::to_string(shift.shifted) + " of " + std::to_string(shift.triangles) +
        " protecting spheres shifted outward");
    r.X_plus = exudation_stage(r.R, shifted, nn2, o);
    r.X_plus->shift = shift;
  }
  r.seconds_total = since(t_all);
  return r;
}

std::string table_markdown(const PipelineResult& r) {
  std::ostringstream os;
  os << "| | #vert | #tri | #tet | run time | r/l min | r/l avg | r/l max | ζ min | ζ avg | ζ max |\n"
     << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  os << "| B | " << thousands(r.B.vertices) << " | " << thousands(r.B.triangles) << " | – | " << duration(r.seconds_B)
     << " | " << fmt(r.B.ratio_min, 2) << " | " << fmt(r.B.ratio_avg, 2) << " | " << fmt(r.B.ratio_max, 2)
     << " | – | – | – |\n";
  const auto row = [&](const char* name, const BoundedMesh& m, const StageStatistics& s, double secs) {
    os << "| " << name << " | " << thousands(static_cast<long>(m.mesh.points.size())) << " | – | "
       << thousands(s.all.tetrahedra) << " | " << duration(secs) << " | " << fmt(s.all.radius_edge.min.value, 2) << " | "
       << fmt(s.all.radius_edge.avg, 2) << " | " << fmt(s.all.radius_edge.max.value, 2) << " | "
       << fmt(s.all.zeta_true.min.value, 3) << " | " << fmt(s.all.zeta_true.avg, 2) << " | "
       << fmt(s.all.zeta_true.max.value, 2) << " |\n";
  };
  row("I", r.I, r.stats_I, r.seconds_I);
  row("R", r.R, r.stats_R, r.seconds_R);
  row("X", r.X, r.stats_X, r.seconds_X);
  if (r.X_plus) row("X+", r.X_plus->mesh, r.X_plus->stats, r.X_plus->seconds);
  os << "\n| | r/l 0–1 | 1–2 | 2–3 | 3–10 | ≥10 | ζ 0–5 | 5–10 | 10–20 | 20–40 | 40–71 |\n"
     << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  const auto dist = [&](const std::string& name, const quality::Statistics& s) {
    os << "| " << name;
    for (long c : s.radius_edge_bins.count) os << " | " << thousands(c);
    for (long c : s.zeta_true_bins.count) os << " | " << thousands(c);
    os << " |\n";
  };
  for (const auto& [name, st] : {std::pair<const char*, const StageStatistics*>{"I", &r.stats_I}, {"R", &r.stats_R},
                                 {"X", &r.stats_X}}) {
    dist(std::string(name) + ", int", st->interior);
    dist(std::string(name) + ", bd", st->boundary);
  }
  if (r.X_plus) {
    dist("X+, int", r.X_plus->stats.interior);
    dist("X+, bd", r.X_plus->stats.boundary);
  }
  return os.str();
}

std::string table_csv(const PipelineResult& r) {
  std::ostringstream os;
  os.precision(17);
  os << "stage,part,vertices,triangles,tetrahedra,seconds,rl_min,rl_avg,rl_max,zeta_min,zeta_avg,zeta_max,"
        "rl_0_1,rl_1_2,rl_2_3,rl_3_10,rl_ge_10,zeta_0_5,zeta_5_10,zeta_10_20,zeta_20_40,zeta_40_71\n";
  os << "B,all," << r.B.vertices << "," << r.B.triangles << ",," << r.seconds_B << "," << r.B.ratio_min << ","
     << r.B.ratio_avg << "," << r.B.ratio_max << ",,,,,,,,,,,,,\n";
  const auto line = [&](const char* stage, const char* part, size_t vertices, const quality::Statistics& s, double secs) {
    os << stage << "," << part << "," << vertices << ",," << s.tetrahedra << "," << secs << "," << s.radius_edge.min.value
       << "," << s.radius_edge.avg << "," << s.radius_edge.max.value << "," << s.zeta_true.min.value << ","
       << s.zeta_true.avg << "," << s.zeta_true.max.value;
    for (long c : s.radius_edge_bins.count) os << "," << c;
    for (long c : s.zeta_true_bins.count) os << "," << c;
    os << "\n";
  };
  const struct {
    const char* name;
    const BoundedMesh* m;
    const StageStatistics* s;
    double secs;
  } stages[] = {{"I", &r.I, &r.stats_I, r.seconds_I}, {"R", &r.R, &r.stats_R, r.seconds_R}, {"X", &r.X, &r.stats_X, r.seconds_X}};
  const auto lines = [&](const char* name, const BoundedMesh& m, const StageStatistics& s, double secs) {
    line(name, "all", m.mesh.points.size(), s.all, secs);
    line(name, "int", m.mesh.points.size(), s.interior, secs);
    line(name, "bd", m.mesh.points.size(), s.boundary, secs);
  };
  for (const auto& st : stages) lines(st.name, *st.m, *st.s, st.secs);
  if (r.X_plus) lines("X+", r.X_plus->mesh, r.X_plus->stats, r.X_plus->seconds);
  return os.str();
}

}  // namespace sliverkit::bounded
