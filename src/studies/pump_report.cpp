// SPDX-License-Identifier: MIT
#include "studies/pump_report.hpp"

#include "exudation/mesh.hpp"
#include "io/atomic_file.hpp"
#include "io/format_number.hpp"
#include "triangulation/periodic_triangulation.hpp"
#include "triangulation/validate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace sliverkit::studies {
namespace {

using exudation::Criterion;
using geometry::Exact;
using io::InputError;

// The criterion's names and the quality its score orders: one home, exudation/criterion.hpp.
using exudation::display_quality;
using exudation::quality_name;
using exudation::score_name;

std::string g17(double x) { return io::format_double(x, "%.17g"); }
std::string hexf(double x) { return io::format_double(x, "%a"); }

}  // namespace

nlohmann::json pump_report(const PumpStudy& o) {
  const Criterion criterion = o.criterion;
  nlohmann::json r;
  const std::vector<geometry::Vec3<double>> pts = load_points(o.points, r);
  if (o.vertex >= static_cast<long>(pts.size()))
    throw InputError("--vertex " + std::to_string(o.vertex) + " is out of range: the point set has " +
                     std::to_string(pts.size()) + " vertices (0.." + std::to_string(pts.size() - 1) + ")");
  triangulation::PeriodicMesh del;
  try {
    del = triangulation::periodic_delaunay(pts);
  } catch (const triangulation::TriangulationError& e) {
    throw InputError(e.what());
  }
  const int p = static_cast<int>(o.vertex);
  const auto nn2 = triangulation::nearest_neighbour_distance2(del);
  const Exact t_max = Exact(o.omega0) * Exact(o.omega0) * nn2[p];
  const exudation::Mesh mesh(del);
  const auto e = exudation::pump_vertex<Exact>(mesh, p, t_max, criterion, true);
  const auto d = exudation::pump_vertex<double>(mesh, p, geometry::nearest_double(t_max), criterion);

  // The chosen weight, as `exude` applies it: 0 on the first interval, else a double strictly
  // inside the highest one (verified exactly by weight_inside).
  double weight = 0;
  bool weight_found = true;
  if (e.best > 0) {
    const auto w = exudation::weight_inside(e.skyline[e.best].lo, e.skyline[e.best].hi);
    weight_found = w.has_value();
    if (w) weight = *w;
  }
  const bool inside = e.best == 0 ? (Exact(weight) >= e.skyline[0].lo && Exact(weight) < e.skyline[0].hi)
                                  : (Exact(weight) > e.skyline[e.best].lo && Exact(weight) < e.skyline[e.best].hi);

  const auto& x = pts[p];
  r["vertex"] = o.vertex;
  r["vertices"] = pts.size();
  r["point"] = {x.x, x.y, x.z};
  r["criterion"] = exudation::to_string(criterion);
  r["score"] = score_name(criterion);
  r["quality"] = quality_name(criterion);
  r["omega0"] = o.omega0;
  r["nn2"] = nn2[p].get_str();
  r["nn2_decimal"] = nn2[p].get_d();
  r["t_max"] = t_max.get_str();
  r["t_max_decimal"] = t_max.get_d();
  r["star_cells"] = e.star_cells;
  r["invariant_violations"] = e.invariant_violations;
  r["flat_cone_cells"] = e.flat_cone_cells;
  r["steps"] = nlohmann::json::array();
  for (const auto& s : e.steps)
    r["steps"].push_back({{"cell", s.cell}, {"key", s.key.get_str()}, {"key_decimal", s.key.get_d()}});
  r["skyline"] = nlohmann::json::array();
  for (const auto& iv : e.skyline)
    r["skyline"].push_back({{"lo", iv.lo.get_str()},
                            {"hi", iv.hi.get_str()},
                            {"lo_decimal", iv.lo.get_d()},
                            {"hi_decimal", iv.hi.get_d()},
                            {"height", iv.height.get_str()},
                            {"height_decimal", iv.height.get_d()},
                            {"quality", display_quality(iv.height, criterion)},
                            {"steps", iv.steps}});
  r["best"] = e.best;
  r["weight"] = weight;
  r["weight_hex"] = hexf(weight);
  r["weight_found"] = weight_found;
  r["weight_inside_exact"] = inside;
  r["weight_within_limit_exact"] = Exact(weight) <= t_max;
  r["cone_lifetimes"] = e.lifetimes.size();
  // The double sweep's proposal, compared (the decisions `--check cross` counts).
  bool same_pops = d.steps.size() == e.steps.size();
  for (size_t i = 0; same_pops && i < d.steps.size(); ++i) same_pops = d.steps[i].cell == e.steps[i].cell;
  r["double_path"] = {{"pops", d.steps.size()},
                      {"intervals", d.skyline.size()},
                      {"best", d.best},
                      {"same_pops", same_pops},
                      {"same_best", d.best == e.best}};
  return r;
}

std::string render_pump_report(const nlohmann::json& r) {
  std::ostringstream os;
  char line[512];
  os << "pump: vertex " << r["vertex"].get<long>() << " of " << r["vertices"].get<size_t>() << " at ("
     << g17(r["point"][0].get<double>()) << ", " << g17(r["point"][1].get<double>()) << ", "
     << g17(r["point"][2].get<double>()) << "), criterion " << r["criterion"].get<std::string>() << " (score "
     << r["score"].get<std::string>() << "), omega0 " << r["omega0"].get<double>() << "\n";
  os << "  N(p)^2 = " << r["nn2"].get<std::string>() << " ~ " << g17(r["nn2_decimal"].get<double>()) << "\n";
  os << "  W(p) = [0, omega0^2 N(p)^2] = [0, " << r["t_max"].get<std::string>() << "] ~ [0, "
     << g17(r["t_max_decimal"].get<double>()) << "]\n";
  os << "  star at weight 0: " << r["star_cells"].get<size_t>() << " cells; " << r["steps"].size()
     << " cells absorbed below the limit (exact sweep; popped keys non-decreasing: "
     << (r["invariant_violations"].get<size_t>() == 0 ? "yes" : "NO") << ")\n\n";
  os << "skyline (" << r["skyline"].size() << " intervals; height = min over the star of "
     << r["quality"].get<std::string>() << "):\n";
  std::snprintf(line, sizeof line, "  %4s  %-25s %-25s %14s  %s\n", "i", "t_i", "t_{i+1}", "height", "absorbed at t_i");
  os << line;
  const auto& sky = r["skyline"];
  const auto& steps = r["steps"];
  for (size_t i = 0; i < sky.size(); ++i) {
    const auto& iv = sky[i];
    std::string absorbed = "-";
    const int k = iv["steps"].get<int>();
    if (i > 0) {
      // cells popped between the previous interval and this one (ties are popped together)
      const int k0 = sky[i - 1]["steps"].get<int>();
      absorbed.clear();
      for (int s = k0; s < k; ++s) absorbed += (s > k0 ? ", " : "") + std::string("cell ") + std::to_string(steps[s]["cell"].get<int>());
    }
    const bool last = i + 1 == sky.size();
    std::snprintf(line, sizeof line, "  %4zu  [%-24.17g %-24.17g%s %14.9g  %s%s\n", i, iv["lo_decimal"].get<double>(),
                  iv["hi_decimal"].get<double>(), last ? "]" : ")", iv["quality"].get<double>(), absorbed.c_str(),
                  static_cast<size_t>(r["best"].get<int>()) == i ? "   <- chosen" : "");
    os << line;
    os << "        exact: [" << iv["lo"].get<std::string>() << ", " << iv["hi"].get<std::string>() << (last ? "]" : ")")
       << ", height " << r["score"].get<std::string>() << " = " << iv["height"].get<std::string>() << "\n";
  }
  os << "\nchosen: interval " << r["best"].get<int>() << " (a highest one, the smallest weight on ties), weight P^2 = "
     << g17(r["weight"].get<double>()) << " = " << r["weight_hex"].get<std::string>()
     << (r["weight_found"].get<bool>() ? "" : " (no double inside the interval: weight kept at 0)") << "\n";
  os << "  exactly inside its interval: " << (r["weight_inside_exact"].get<bool>() ? "yes" : "NO")
     << "; within omega0^2 N(p)^2: " << (r["weight_within_limit_exact"].get<bool>() ? "yes" : "NO") << "\n";
  const auto& dp = r["double_path"];
  os << "  double sweep: " << dp["pops"].get<size_t>() << " pops, chosen interval " << dp["best"].get<int>()
     << "; same pops as exact: " << (dp["same_pops"].get<bool>() ? "yes" : "NO")
     << ", same choice: " << (dp["same_best"].get<bool>() ? "yes" : "NO") << "\n";
  return os.str();
}

io::SkylinePlot skyline_plot(const nlohmann::json& r) {
  io::SkylinePlot p;
  const auto& sky = r["skyline"];
  for (const auto& iv : sky) {
    p.lo.push_back(iv["lo_decimal"].get<double>());
    p.quality.push_back(iv["quality"].get<double>());
  }
  p.hi = sky.back()["hi_decimal"].get<double>();
  p.t_max = r["t_max_decimal"].get<double>();
  p.weight = r["weight"].get<double>();
  p.weight_quality = sky[r["best"].get<size_t>()]["quality"].get<double>();
  p.title = "skyline of vertex " + std::to_string(r["vertex"].get<long>()) + " (" + std::to_string(sky.size()) +
            " intervals, criterion " + r["criterion"].get<std::string>() + "; theory paper, Fig. 12)";
  p.quality_name = r["quality"].get<std::string>();
  return p;
}

}  // namespace sliverkit::studies
