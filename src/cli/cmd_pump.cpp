// SPDX-License-Identifier: MIT
// `sliverkit pump --vertex I`: one vertex's prestar sweep (theory paper, Section 7, "Searching
// the skyline"; experimental paper, PUMP) on the periodic Delaunay triangulation of a point
// set, decided exactly (pump_vertex<Exact>): every absorbed cell with its critical weight,
// the skyline [t_i, t_{i+1}) with its height (the minimum quality over p's star), and the
// chosen weight: a double strictly inside a highest interval (ties: the smallest weight),
// verified exactly, as `sliverkit exude` would apply it.  The double sweep runs beside it and
// its proposal is compared.  --plot draws the skyline as the theory paper's Fig. 12.
#include "cli/command.hpp"
#include "studies/point_source.hpp"
#include "io/gnuplot.hpp"
#include "exudation/mesh.hpp"
#include "exudation/pump.hpp"
#include "io/parse_number.hpp"
#include "io/point_file.hpp"
#include "pointsets/generators.hpp"
#include "triangulation/periodic_triangulation.hpp"
#include "triangulation/refine.hpp"
#include "triangulation/validate.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace sliverkit::cli {
namespace {

using exudation::Criterion;
using exudation::display_quality;
using exudation::quality_name;
using exudation::score_name;
using geometry::Exact;
namespace fs = std::filesystem;

struct PumpOptions {
  long vertex = -1;
  std::string points;
  size_t n = 0;
  double rho0 = 1.0;
  std::uint64_t seed = 1;
  std::string generator = "uniform";
  double omega0 = 0.45;
  std::string criterion = "sigma";
  std::string plot;
  bool json = false;
};

std::string g17(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string hexf(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

using io::gnuplot_string;

/// The skyline as a step plot (the theory paper's Fig. 12): weight P^2 on x, the star's
/// minimum quality on y, the chosen weight marked.  Returns the PNG bytes.
std::string skyline_png(const nlohmann::json& r, Criterion c) {
  const auto& sky = r["skyline"];
  double ymax = 0;
  std::ostringstream out;
  {
    for (const auto& iv : sky) {
      out << g17(iv["lo_decimal"].get<double>()) << " " << g17(iv["quality"].get<double>()) << "\n";
      ymax = std::max(ymax, iv["quality"].get<double>());
    }
    out << g17(sky.back()["hi_decimal"].get<double>()) << " " << g17(sky.back()["quality"].get<double>()) << "\n";
    out << "\n\n" << g17(r["weight"].get<double>()) << " " << g17(sky[r["best"].get<size_t>()]["quality"].get<double>())
        << "\n";
  }
  std::ostringstream gp;
  {
    const double tmax = r["t_max_decimal"].get<double>();
    gp << "set terminal pngcairo size 1000,650 noenhanced\n"
       << "set output \"plot.png\"\n"
       << "set title " << gnuplot_string("skyline of vertex " + std::to_string(r["vertex"].get<long>()) + " (" +
                                         std::to_string(sky.size()) + " intervals, criterion " +
                                         r["criterion"].get<std::string>() + "; theory paper, Fig. 12)")
       << "\n"
       << "set xlabel " << gnuplot_string("weight P^2 in W(p) = [0, omega0^2 N(p)^2] = [0, " + g17(tmax) + "]") << "\n"
       << "set ylabel " << gnuplot_string(std::string("minimum over the star: ") + quality_name(c)) << "\n"
       << "set xrange [0:" << g17(tmax) << "]\n"
       << "set yrange [0:" << g17(ymax > 0 ? ymax * 1.15 : 1) << "]\n"
       << "set key bottom right\n"
       << "set arrow from " << g17(r["weight"].get<double>()) << ", graph 0 to " << g17(r["weight"].get<double>())
       << ", graph 1 nohead dt 2 lc rgb \"#e41a1c\"\n"
       << "plot \"skyline.dat\""
       << " index 0 using 1:2 with steps lw 2 lc rgb \"#377eb8\" title \"skyline (min quality of the star)\", "
       << "\"skyline.dat\""
       << " index 1 using 1:2 with points pt 7 ps 1.6 lc rgb \"#e41a1c\" title "
       << gnuplot_string("chosen weight " + g17(r["weight"].get<double>())) << "\n";
  }
  try {
    return io::gnuplot_png(gp.str(), {{"skyline.dat", out.str()}});
  } catch (const io::PlotError& e) {
    throw InputError(std::string("--plot: ") + e.what());
  }
}

nlohmann::json pump_report(const PumpOptions& o) {
  Criterion criterion;
  try {
    criterion = exudation::parse_criterion(o.criterion);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  if (!(o.omega0 > 0 && o.omega0 < 0.5)) throw InputError("--omega0 must lie in (0, 1/2)");
  if (o.vertex < 0) throw InputError("--vertex I is required (a vertex index, 0-based)");
  if (!o.points.empty() && o.n != 0) throw InputError("give either --points FILE or --n N, not both");
  if (!o.plot.empty() && (o.plot.size() < 5 || o.plot.compare(o.plot.size() - 4, 4, ".png") != 0))
    throw InputError("--plot: the file name must end in .png, got '" + o.plot + "'");
  nlohmann::json r;
  const std::vector<geometry::Vec3<double>> pts =
      studies::load_points(studies::PointSource{o.points, static_cast<size_t>(o.n), o.rho0, o.seed, o.generator}, r);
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
  r["criterion"] = o.criterion;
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

std::string render(const nlohmann::json& r) {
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

CommandRegistrar reg{
    "pump", "one vertex's prestar sweep, decided exactly: the skyline, the absorbed cells, the chosen weight (Fig. 12)",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<PumpOptions>();
      sub.add_option("--vertex", o->vertex, "index of the vertex to pump (0-based)")->required();
      sub.add_option("--points", o->points, "point file (.pts or .xyz) in [0,1)^3");
      sub.add_option("--n", o->n, "or: generate N points ...");
      sub.add_option("--rho0", o->rho0, "... refined to Ratio Property [rho0] (0: no refinement)")->capture_default_str();
      sub.add_option("--seed", o->seed, "seed of the generator")->capture_default_str();
      sub.add_option("--generator", o->generator, "uniform | jittered | bcc")->capture_default_str();
      sub.add_option("--omega0", o->omega0, "Weight Property parameter in (0, 1/2)")->capture_default_str();
      sub.add_option("--criterion", o->criterion, "sigma | zeta | sine")->capture_default_str();
      sub.add_option("--plot", o->plot, "draw the skyline as a step plot (PNG, gnuplot)");
      sub.add_flag("--json", o->json, "print the trajectory as JSON");
      return [o] {
        const auto r = pump_report(*o);
        std::string png;
        if (!o->plot.empty()) png = skyline_png(r, exudation::parse_criterion(o->criterion));
        const std::string text = o->json ? r.dump(2) + "\n" : render(r);
        if (!o->plot.empty()) write_file_atomically(o->plot, png);
        std::cout << text;
        return 0;
      };
    }};

}  // namespace
}  // namespace sliverkit::cli
