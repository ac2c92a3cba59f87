// SPDX-License-Identifier: MIT
#include "studies/main_study.hpp"

#include "sliverkit_revision.h"
#include "constants/parameters.hpp"
#include "io/atomic_file.hpp"
#include "io/format_number.hpp"
#include "io/gnuplot.hpp"
#include "io/histogram.hpp"
#include "io/point_file.hpp"
#include "io/scatter_plot.hpp"
#include "pointsets/generators.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace sliverkit::studies {
namespace {

using io::InputError;
using io::Table;
using io::write_file_atomically;
using nlohmann::json;

struct Study {
  std::string criterion, order;
  std::string name() const { return criterion + "-" + order; }
  std::string label() const { return criterion + ", " + order; }
};

const std::vector<Study> kStudies = {
    {"sigma", "random"}, {"sigma", "worst-first"}, {"zeta", "random"}, {"zeta", "worst-first"}};
constexpr size_t kScatterRun = 2;  // zeta, random: the experimental paper's criterion for its Fig. 3

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// io::histogram_png, a gnuplot failure reported as bad input (the user's machine).
std::string histogram(const std::string& title, const std::string& xlabel, const std::vector<std::string>& names,
                      const std::vector<std::vector<double>>& values, double lo, double hi, int bins) {
  try {
    return io::histogram_png(title, xlabel, names, values, lo, hi, bins);
  } catch (const io::PlotError& e) {
    throw InputError(e.what());
  }
}

std::string yes_no(bool b) { return b ? "passed" : "FAILED"; }

}  // namespace

bool MainStudy::all_valid() const {
  for (const auto& r : runs)
    if (!r.run.validation.passed()) return false;
  return true;
}

MainStudy run_main_study(const MainStudyOptions& o) {
  constants::check_rho0(o.rho0, "--rho0");
  constants::check_omega0(o.omega0, "--omega0");
  if (o.n < 4) throw InputError("--n must be at least 4");
  MainStudy study;
  study.options = o;
  const auto t_total = std::chrono::steady_clock::now();
  const std::string dir = o.out_dir;
  const auto note = [&](const std::string& s) {
    if (!o.quiet) std::cerr << "run: " << s << std::endl;
  };
  std::ostringstream command;
  command << "sliverkit run --n " << o.n << " --rho0 " << o.rho0 << " --omega0 " << o.omega0 << " --seed " << o.seed
          << " --out " << dir;

  // 1. The point set: generated, refined once to Ratio Property [rho0], written bit-exactly.
  note("generating " + std::to_string(o.n) + " uniform points (seed " + std::to_string(o.seed) + "), refining to rho0 = " +
       io::format_double(o.rho0, "%g"));
  auto t0 = std::chrono::steady_clock::now();
  pointsets::GeneratorOptions g;
  g.generator = pointsets::Generator::uniform;
  g.n = o.n;
  g.seed = o.seed;
  triangulation::RefinementOptions ro;
  ro.rho0 = o.rho0;
  const auto ref = triangulation::refine_to_ratio(pointsets::generate_points(g), ro);
  const double seconds_refinement = since(t0);
  study.seconds_refinement = seconds_refinement;
  const std::string points_path = dir + "/points.pts";
  write_file_atomically(points_path, io::format_points(ref.points, io::PointFormat::pts));

  // 2. Four exudations of the same Delaunay triangulation, each run_periodic in memory; the
  // first also keeps the Delaunay triangulation's per-cell measures (the "before" column).
  json runs = json::array();
  for (size_t i = 0; i < kStudies.size(); ++i) {
    const Study& s = kStudies[i];
    note("exudation " + std::to_string(i + 1) + "/" + std::to_string(kStudies.size()) + ": criterion " + s.criterion +
         ", order " + s.order + ", --check cross");
    PeriodicRunOptions po;
    po.exude.seed = o.seed;
    po.exude.omega0 = o.omega0;
    po.exude.criterion = exudation::parse_criterion(s.criterion);
    po.exude.order = exudation::parse_order(s.order);
    po.exude.check = exudation::Check::cross;
    if (!o.quiet) po.exude.progress = exude_progress_on_stderr();
    po.keep_cells_before = i == 0;
    // Statistics of the maintained triangulation (which the validation proves equal to CGAL's
    // rebuild), cells kept, for the distributions and the bins: the same statistics, in the
    // same cell order, as `sliverkit exude` reports for the same run (address_independence.sh).
    po.keep_cells_after = true;
    MainStudyRun m;
    m.criterion = s.criterion;
    m.order = s.order;
    try {
      m.run = run_periodic(ref.points, po);
    } catch (const InputError& e) {
      throw InputError(std::string("the refined point set: ") + e.what() + " (use a larger --n)");
    }
    if (i == 0) {
      study.before = m.run.before;
      note(std::to_string(ref.points.size()) + " vertices, " + std::to_string(study.before.tetrahedra) +
           " tetrahedra, max r/l " + io::format_double(ref.max_ratio, "%.6f") +
           (ref.reached ? "" : " (Ratio Property NOT reached: " + ref.stop_reason + ")"));
    }
    const std::string weights_path = dir + "/runs/" + s.name() + ".weights";
    const std::string report_path = dir + "/runs/" + s.name() + ".json";
    const json r = exude_report(m.run, json{{"input", points_path}});
    write_file_atomically(weights_path, io::format_weights(m.run.exude.weights));
    write_file_atomically(report_path, r.dump(2) + "\n");
    if (!m.run.validation.ok())
      throw InputError("exact validation of the exuded triangulation failed: " + m.run.validation.regular.first_problem);
    const auto& v = r["validation"];
    json run = {{"name", s.name()},
                {"criterion", s.criterion},
                {"order", s.order},
                {"check", "cross"},
                {"after", quality::to_json(m.run.after)},
                {"decisions", r["decisions"]},
                {"mismatches", r["mismatches"]},
                {"decision_counters", r["decision_counters"]},
                {"mismatch_log", r.value("mismatch_log", json::array())},
                {"weights_changed", r["weights_changed"]},
                {"fraction_weights_changed", r["fraction_weights_changed"]},
                {"no_double_inside", r["no_double_inside"]},
                {"validation",
                 {{"passed", m.run.validation.passed()},
                  {"regular_exact", v["regular_exact"]},
                  {"equals_cgal_rebuild", v["equals_cgal_rebuild"]},
                  {"weight_property_exact", v["weight_property_exact"]},
                  {"hidden_points", v["hidden_points"]},
                  {"facets", v["facets"]},
                  {"cospherical_facets", v["cospherical_facets"]},
                  {"filter_failures", v["filter_failures"]},
                  {"max_weight_usage", v["max_weight_usage"]}}},
                // The statistics are taken once, on CGAL's rebuild; they agree with the
                // maintained triangulation's because the validation proved the cells equal.
                {"pipeline_agrees_with_rebuild", m.run.validation.equals_cgal_rebuild},
                {"files", {{"weights", weights_path}, {"report", report_path}}},
                {"seconds_exudation", r["seconds"]},
                {"seconds_validation", v["seconds"]},
                {"seconds_delaunay", r["seconds_delaunay"]},
                {"seconds_run", r["seconds_total"]}};
    runs.push_back(run);
    m.report = run;
    m.run.result = {};  // the exuded mesh is validated and measured: free it (peak memory)
    study.runs.push_back(std::move(m));
  }
  const quality::Statistics& before = study.before;
  // Each run's statistics, where the runs keep them (not copied: their per-cell lists are large).
  const auto after = [&](size_t i) -> const quality::Statistics& { return study.runs[i].run.after; };

  // 3. The table.
  Table table;
  table.header = {"", "Delaunay (before)"};
  for (const auto& s : kStudies) table.header.push_back(s.label());
  const auto row = [&](const std::string& name, const std::string& b, auto f) {
    std::vector<std::string> r{name, b};
    for (size_t i = 0; i < kStudies.size(); ++i) r.push_back(f(i));
    table.rows.push_back(r);
  };
  row("tetrahedra", std::to_string(before.tetrahedra), [&](size_t i) { return std::to_string(after(i).tetrahedra); });
  row("min sigma = V/L^3", io::format_double(before.sigma.min.value, "%.5f"), [&](size_t i) { return io::format_double(after(i).sigma.min.value, "%.5f"); });
  row("min dihedral, true (deg)", io::format_double(before.zeta_true.min.value, "%.3f"),
      [&](size_t i) { return io::format_double(after(i).zeta_true.min.value, "%.3f"); });
  row("min dihedral, sine/CGAL (deg)", io::format_double(before.zeta_folded.min.value, "%.3f"),
      [&](size_t i) { return io::format_double(after(i).zeta_folded.min.value, "%.3f"); });
  row("cells zeta < 5 deg (true)", std::to_string(before.slivers_zeta_true),
      [&](size_t i) { return std::to_string(after(i).slivers_zeta_true); });
  row("cells zeta < 5 deg (sine)", std::to_string(before.slivers_zeta_folded),
      [&](size_t i) { return std::to_string(after(i).slivers_zeta_folded); });
  row("cells sigma < 0.01", std::to_string(before.slivers_sigma),
      [&](size_t i) { return std::to_string(after(i).slivers_sigma); });
  row("max r/l", io::format_double(before.radius_edge.max.value, "%.4f"), [&](size_t i) { return io::format_double(after(i).radius_edge.max.value, "%.4f"); });
  row("weights changed", "-", [&](size_t i) { return std::to_string(runs[i]["weights_changed"].get<size_t>()); });
  row("decisions (cross-checked)", "-", [&](size_t i) { return std::to_string(runs[i]["decisions"].get<size_t>()); });
  row("mismatches (exact used)", "-", [&](size_t i) { return std::to_string(runs[i]["mismatches"].get<size_t>()); });
  row("exact validation", "-", [&](size_t i) { return yes_no(runs[i]["validation"]["passed"].get<bool>()); });
  row("seconds, exudation", "-", [&](size_t i) { return io::format_double(runs[i]["seconds_exudation"].get<double>(), "%.2f"); });
  row("seconds, run (all phases)", io::format_double(seconds_refinement, "%.2f") + " (refine)",
      [&](size_t i) { return io::format_double(runs[i]["seconds_run"].get<double>(), "%.2f"); });

  Table bins;
  bins.header = {"zeta (true), deg", "Delaunay (before)"};
  for (const auto& s : kStudies) bins.header.push_back(s.label());
  for (size_t k = 0; k < 5; ++k) {
    std::vector<std::string> r{quality::kZetaBinLabels[k], std::to_string(before.zeta_true_bins.count[k])};
    for (const auto& run : study.runs) r.push_back(std::to_string(run.run.after.zeta_true_bins.count[k]));
    bins.rows.push_back(r);
  }

  // 4. Figures (skipped, and said so, without gnuplot).
  std::vector<std::pair<std::string, std::string>> figures;  // file name, caption
  std::vector<std::pair<std::string, std::string>> pngs;     // path, bytes
  std::string figure_note;
  if (io::have_gnuplot()) {
    note("plots");
    std::vector<std::string> names{"Delaunay (before)"};
    std::vector<std::vector<double>> sigma{{}}, zeta{{}};
    for (const auto& c : before.cells)
      if (!c.degenerate) sigma[0].push_back(c.sigma), zeta[0].push_back(c.zeta_true_deg);
    for (size_t i = 0; i < kStudies.size(); ++i) {
      names.push_back("after exudation: " + kStudies[i].label());
      sigma.emplace_back();
      zeta.emplace_back();
      for (const auto& c : after(i).cells)
        if (!c.degenerate) sigma.back().push_back(c.sigma), zeta.back().push_back(c.zeta_true_deg);
    }
    const std::string what = std::to_string(ref.points.size()) + " vertices, rho0 = " + io::format_double(o.rho0, "%g") +
                             ", omega0 = " + io::format_double(o.omega0, "%g");
    // sigma = V/L^3 with L the shortest edge is not bounded by the regular tetrahedron's
    // 1/(6 sqrt 2) ~ 0.118: the range is the data's.
    double sigma_max = 0;
    for (const auto& vs : sigma)
      for (double x : vs) sigma_max = std::max(sigma_max, x);
    sigma_max = std::max(0.05, std::ceil(sigma_max * 20) / 20);
    pngs.push_back({dir + "/sigma-distribution.png",
                    histogram("distribution of sigma = V/L^3 before and after exudation (" + what + ")",
                                  "sigma = V/L^3, L the shortest edge (regular tetrahedron: 0.1179)", names, sigma, 0,
                                  sigma_max, static_cast<int>(std::lround(sigma_max * 200)))});
    figures.push_back({"sigma-distribution.png", "Distribution of sigma = V/L^3, before and after each run"});
    pngs.push_back({dir + "/dihedral-distribution.png",
                    histogram("distribution of the minimum dihedral angle (true) before and after (" + what + ")",
                                  "minimum dihedral angle zeta of a tetrahedron, degrees (true angle)", names, zeta, 0,
                                  72, 72)});
    figures.push_back({"dihedral-distribution.png", "Distribution of the minimum dihedral angle (true), before and after"});
    try {
      pngs.push_back({dir + "/fig3-before.png",
                      io::ratio_angle_plot_png(before.cells, geometry::DihedralConvention::true_angle,
                                                    "ratio-angle plot, periodic Delaunay triangulation (" + what + ")")});
      pngs.push_back({dir + "/fig3-after.png",
                      io::ratio_angle_plot_png(after(kScatterRun).cells, geometry::DihedralConvention::true_angle,
                                                    "ratio-angle plot after exudation, " + kStudies[kScatterRun].label() +
                                                        " (" + what + ")")});
    } catch (const io::PlotError& e) {
      throw InputError(e.what());
    }
    figures.push_back({"fig3-before.png", "Ratio-angle plot (experimental paper, Fig. 3) of the Delaunay triangulation"});
    figures.push_back({"fig3-after.png", "Ratio-angle plot after exudation (" + kStudies[kScatterRun].label() + ")"});
  } else {
    figure_note = "gnuplot is not on PATH: figures skipped (Debian: apt-get install gnuplot-nox).";
    note(figure_note);
  }

  // 5. The reports.
  const double seconds_total = since(t_total);
  json report = {
      {"command", command.str()},
      {"git_revision", SLIVERKIT_GIT_REVISION},
      {"seeds", {{"points", o.seed}, {"random_order", o.seed}}},
      {"input",
       {{"generator", "uniform"},
        {"n", o.n},
        {"rho0", o.rho0},
        {"vertices", ref.points.size()},
        {"refinement",
         {{"reached", ref.reached},
          {"max_radius_edge", ref.max_ratio},
          {"max_radius_edge2_exact", ref.reached ? ref.max_ratio2.get_str() : std::string()},
          {"stop_reason", ref.stop_reason},
          {"rounds", ref.rounds.size()},
          {"seconds", seconds_refinement}}},
        {"points_file", points_path}}},
      {"omega0", o.omega0},
      {"check", "cross"},
      {"before", quality::to_json(before)},
      {"runs", runs},
      {"figures", json::array()},
      {"figure_note", figure_note},
      {"seconds_total", seconds_total}};
  for (const auto& f : figures) report["figures"].push_back(f.first);
  size_t total_mismatches = 0;
  for (const auto& r : runs) total_mismatches += r["mismatches"].get<size_t>();

  std::ostringstream md;
  md << "# sliverkit run: sliver exudation on a periodic point set\n\n"
     << "Command: `" << command.str() << "`  \n"
     << "Revision: `" << SLIVERKIT_GIT_REVISION << "`  \n"
     << "Seeds: point generator " << o.seed << " (uniform in [0,1)^3), random vertex order " << o.seed << "\n\n"
     << "## Input\n\n"
     << o.n << " uniform points, refined to Ratio Property [" << o.rho0
     << "] by inserting circumcentres one at a time, worst first: " << ref.points.size() << " vertices, "
     << before.tetrahedra << " tetrahedra in the periodic Delaunay triangulation of S0 + Z^3, max r/l = "
     << io::format_double(ref.max_ratio, "%.6f") << (ref.reached ? " (certified exactly)" : " (NOT reached: " + ref.stop_reason + ")")
     << ". Point file: `points.pts` (hex floats, bit-exact).\n\n"
     << "## Exudation\n\n"
     << "Every vertex pumped once (the papers' single pass), omega0 = " << o.omega0
     << ", weight interval W(p) = [0, omega0^2 N(p)^2]. `--check cross`: the double path proposes, the exact path "
        "(GMP rationals) decides, and every pumping decision (pop order, non-decreasing keys, skyline argmax, chosen "
        "weight inside its interval, weight limit) is compared; a mismatch is counted and the exact answer used. "
        "Each run starts from the same Delaunay triangulation and ends with an exact validation: the final "
        "triangulation is locally regular with positive cells filling the torus, equals CGAL's periodic regular "
        "triangulation rebuilt from the final weights, hides no vertex, and the Weight Property [omega0] holds "
        "exactly.\n\n"
     << table.markdown() << "\n"
     << "Minimum dihedral angle: *true* is the experimental paper's zeta (the smallest angle); *sine/CGAL* is "
        "min over edges of min(theta, 180 - theta), the convention of CGAL's exuder. Extremes and the counts "
        "are decided exactly. Seconds are wall-clock on this machine (the only non-deterministic content); "
        "\"seconds, run\" includes the Delaunay triangulation, the statistics and the exact validation.\n\n"
     << "## Distribution of the minimum dihedral angle (true), bins of the experimental paper\n\n"
     << bins.markdown() << "\n";
  if (total_mismatches > 0) {
    md << "## Mismatches (double proposal vs exact decision; the exact answer was used)\n\n";
    for (const auto& r : runs)
      for (const auto& m : r["mismatch_log"])
        md << "- " << r["name"].get<std::string>() << ", vertex " << m["vertex"].get<int>() << ", "
           << m["kind"].get<std::string>() << "\n";
    md << "\nThe configurations (exact rationals) are in `report.json` (`runs[].mismatch_log`).\n\n";
  }
  md << "## Figures\n\n";
  if (!figure_note.empty()) md << figure_note << "\n\n";
  for (const auto& f : figures) md << "![" << f.second << "](" << f.first << ")\n\n" << f.second << ".\n\n";
  md << "## Files\n\n"
     << "- `report.json`: everything above, machine-readable (every timing key contains \"seconds\")\n"
     << "- `points.pts`: the refined point set\n";
  for (const auto& s : kStudies)
    md << "- `runs/" << s.name() << ".weights`, `runs/" << s.name() << ".json`: final weights (bit-exact) and "
       << "the full `sliverkit exude` report of run " << s.label() << "\n";
  md << "\nTotal time: " << io::format_double(seconds_total, "%.1f") << " s.\n";

  for (const auto& [path, bytes] : pngs) write_file_atomically(path, bytes);
  write_file_atomically(dir + "/report.json", report.dump(2) + "\n");
  write_file_atomically(dir + "/report.md", md.str());

  study.command = command.str();
  study.refinement = ref;
  study.table = table;
  for (const auto& f : figures) study.figures.push_back(f.first);
  study.figure_note = figure_note;
  study.seconds_total = seconds_total;
  return study;
}

}  // namespace sliverkit::studies
