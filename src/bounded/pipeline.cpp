// SPDX-License-Identifier: MIT
#include "bounded/pipeline.hpp"

#include "constants/parameters.hpp"
#include "exudation/mesh.hpp"
#include "geometry/orthosphere.hpp"
#include "resources/memory_budget.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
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
                               const PipelineOptions& o) {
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
  return x;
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
  r.input = input;
  // B: protection.
  auto t0 = std::chrono::steady_clock::now();
  r.boundary = input;
  const size_t cap = o.max_splits > 0 ? o.max_splits : 10 * input.triangles.size() + 1000;
  if (o.protection == ProtectionRule::refinement) {
    r.protection = protect_by_refinement(r.boundary, cap, delaunay_missing_faces, o.progress);
  } else {
    Surface bisected = r.boundary;
    r.protection = protect(bisected, cap, delaunay_missing_faces, o.progress, o.protecting);
    if (r.protection.unprotected == 0 || o.protection == ProtectionRule::bisection) {
      r.boundary = std::move(bisected);
    } else {
      // automatic: bisection reached its cap; refinement from the input surface instead.
      say(r.protection.summary() + "; protection by refinement instead");
      const size_t tried = r.protection.splits;
      r.protection = protect_by_refinement(r.boundary, cap, delaunay_missing_faces, o.progress);
      r.protection.bisection_tried = tried;
    }
  }
  say(r.protection.summary());
  if (r.protection.unprotected > 0) throw SurfaceError(r.protection.summary());
  r.B = surface_row(r.boundary);
  r.seconds_B = since(t0);
  // I: conforming Delaunay triangulation, outside removed.
  t0 = std::chrono::steady_clock::now();
  DomainDelaunay dd(r.boundary, o.protecting);
  r.initial = dd.initial_report();
  r.I = dd.mesh();
  r.seconds_I = since(t0);
  say("I: " + std::to_string(r.I.mesh.cells.size()) + " tetrahedra inside (" +
      std::to_string(r.initial.finite_cells) + " in the Delaunay triangulation)");
  r.valid_I = validate_stage(r.I);
  r.stats_I = stage_statistics(r.I, o.keep_cells);
  // R: refinement by sink insertion.
  RefineOptions ro;
  ro.ratio = o.ratio;
  ro.max_insertions = o.max_insertions;
  ro.progress = o.progress;
  r.refine = dd.refine(ro);
  r.R = dd.mesh();
  r.seconds_R = r.refine.seconds;
  say("R: " + std::to_string(r.refine.inserted) + " sinks inserted, " + std::to_string(r.R.mesh.cells.size()) +
      " tetrahedra");
  r.valid_R = validate_stage(r.R);
  r.stats_R = stage_statistics(r.R, o.keep_cells);
  // X: sliver exudation with the boundary limits (X keeps R's points and boundary).
  const std::vector<Exact> nn2 = dd.nearest_neighbour_distance2();
  ExudationStage X = exudation_stage(r.R, EquatorSpheres(r.R.mesh.points, r.R.boundary, o.protecting), nn2, o);
  r.X = std::move(X.mesh);
  r.exude = std::move(X.exude);
  r.stats_X = std::move(X.stats);
  r.valid_X = std::move(X.valid);
  r.limits = X.limits;
  r.seconds_X = X.seconds;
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
