// SPDX-License-Identifier: MIT
// `sliverkit run`: the kit's main job (issue 5, item 8), the periodic sliver-exudation study
// on an embedded default input.  It generates n uniform points in [0,1)^3 (seeded), refines
// them once to Ratio Property [rho0] (one circumcentre at a time, worst first), writes the
// point set, then exudes the same periodic Delaunay triangulation four times with
// `--check cross` (the double path proposes, the exact path decides, every pumping decision
// compared): criterion sigma (theory paper) and zeta (experimental paper), each with order
// random (seeded) and worst-first.  Each run is the `sliverkit exude` pipeline
// (exude_pipeline.hpp) on the written point file, so it starts from a fresh copy of the
// Delaunay triangulation and ends with the exact validation.  It prints a before/after table
// and writes under --out (default out/): report.md, report.json, the point file, each run's
// weights and full report, and gnuplot figures (sigma and dihedral-angle distributions before
// and after, the experimental paper's Fig. 3 ratio-angle scatter before and after).
// Deterministic except the timings (every timing key of report.json contains "seconds").
//
// The default n = 2000, rho0 = 1 (40,736 vertices, 256,873 tetrahedra after refinement) was
// measured to take about 1.5-2 minutes on the 2-core development machine: refinement ~8 s,
// each run ~22 s (exudation ~8 s with every decision cross-checked, exact validation ~9 s,
// statistics and CGAL's rebuild the rest).  The n = 20000 would take ~20 minutes.
//
// `run --worked-example` keeps the kit's earlier main job: the geometry calculator on a
// built-in weighted sliver.
#include "sliverkit_revision.h"
#include "cli/command.hpp"
#include "cli/exude_pipeline.hpp"
#include "io/gnuplot.hpp"
#include "io/point_file.hpp"
#include "pointsets/generators.hpp"
#include "io/scatter_plot.hpp"
#include "quality/statistics.hpp"
#include "studies/tet_report.hpp"
#include "triangulation/periodic_triangulation.hpp"
#include "triangulation/refine.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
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

namespace fs = std::filesystem;
using nlohmann::json;
using geometry::Exact;
using geometry::WeightedPoint;
using studies::TetInput;
using studies::render_tet_report;

constexpr size_t kDefaultN = 2000;  // see the header comment: about 1.5-2 minutes here
constexpr size_t kQuickN = 100;     // --quick (tests): a few seconds

// ---------------------------------------------------------------- the worked example

TetInput builtin_sliver() {
  const auto wp = [](Exact x, Exact y, Exact z, Exact w) {
    return WeightedPoint<Exact>{{x, y, z}, w};
  };
  TetInput in;
  in.tet = {wp(0, 0, Exact(1, 20), Exact(1, 100)), wp(1, 0, Exact(-1, 20), 0),
            wp(1, 1, Exact(1, 20), Exact(1, 50)), wp(0, 1, Exact(-1, 20), 0)};
  // Neighbours: above and below the sliver, and a ring around it in its plane.
  in.others = {wp(Exact(1, 2), Exact(1, 2), Exact(9, 10), 0), wp(Exact(1, 2), Exact(1, 2), Exact(-9, 10), 0),
               wp(Exact(-9, 10), Exact(1, 2), 0, 0),          wp(Exact(19, 10), Exact(1, 2), 0, 0),
               wp(Exact(1, 2), Exact(-9, 10), 0, 0),          wp(Exact(1, 2), Exact(19, 10), 0, 0)};
  for (auto& u : in.others) u.weight = Exact(1, 40);
  in.omega0 = Exact(9, 20);
  return in;
}

int run_worked_example(const std::string& out_dir) {
  const TetInput in = builtin_sliver();
  validate(in, false);
  const auto report = tet_report(in);
  const std::string text = render_tet_report(report);
  write_file_atomically(out_dir + "/worked-example.json", report.dump(2) + "\n");
  write_file_atomically(out_dir + "/worked-example.txt", text);
  std::cout << "sliverkit run --worked-example: the geometry calculator on the built-in weighted sliver\n\n"
            << text << "\nwritten: " << out_dir << "/worked-example.txt, " << out_dir << "/worked-example.json\n";
  return 0;
}

// ---------------------------------------------------------------- the study

struct RunOptions {
  size_t n = kDefaultN;
  double rho0 = 1.0;
  double omega0 = 0.45;
  std::uint64_t seed = 1;
  std::string out_dir = "out";
  bool quick = false, quiet = false, worked_example = false, n_given = false, out_given = false;
};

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

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

using io::gnuplot_string;
using io::have_gnuplot;

/// Histograms of several value sets (one curve each) as a PNG, log-scaled counts; bins of
/// [lo, hi) computed here so the data are deterministic.
std::string histogram_png(const std::string& title, const std::string& xlabel, const std::vector<std::string>& names,
                          const std::vector<std::vector<double>>& values, double lo, double hi, int bins) {
  std::ostringstream out;
  {
    const double w = (hi - lo) / bins;
    for (const auto& vs : values) {
      std::vector<long> count(static_cast<size_t>(bins), 0);
      for (double v : vs) {
        if (!std::isfinite(v)) continue;
        const int k = std::clamp(static_cast<int>(std::floor((v - lo) / w)), 0, bins - 1);
        ++count[static_cast<size_t>(k)];
      }
      for (int k = 0; k < bins; ++k)
        out << fmt("%.9g", lo + (k + 0.5) * w) << " " << (count[static_cast<size_t>(k)] ? std::to_string(count[static_cast<size_t>(k)]) : "nan") << "\n";
      out << "\n\n";
    }
  }
  std::ostringstream gp;
  {
    static const char* colours[] = {"#000000", "#e41a1c", "#377eb8", "#4daf4a", "#984ea3", "#ff7f00"};
    gp << "set terminal pngcairo size 1000,720 noenhanced\n"
       << "set output \"plot.png\"\n"
       << "set title " << gnuplot_string(title) << "\n"
       << "set xlabel " << gnuplot_string(xlabel) << "\n"
       << "set ylabel \"tetrahedra per bin (log scale)\"\n"
       << "set logscale y\nset xrange [" << lo << ":" << hi << "]\nset key below\n"
       << "plot ";
    for (size_t i = 0; i < names.size(); ++i)
      gp << (i ? ", " : "") << "\"hist.dat\" index " << i << " using 1:2 with histeps lw "
         << (i == 0 ? 3 : 2) << " lc rgb \"" << colours[i % 6] << "\" title " << gnuplot_string(names[i]);
    gp << "\n";
  }
  try {
    return io::gnuplot_png(gp.str(), {{"hist.dat", out.str()}});
  } catch (const io::PlotError& e) {
    throw InputError(e.what());
  }
}

/// The weights file of the exude pipeline (io::format_weights: "sliverkit-weights 1 N", then N
/// hex floats).
std::vector<double> read_weights(const std::string& path) {
  std::ifstream in(path);
  std::string magic;
  int version = 0;
  size_t n = 0;
  if (!(in >> magic >> version >> n) || magic != "sliverkit-weights" || version != 1)
    throw InputError(path + ":1: not a sliverkit weights file");
  std::vector<double> w(n);
  for (size_t i = 0; i < n; ++i) {
    std::string s;
    if (!(in >> s)) throw InputError(path + ": truncated weights file");
    w[i] = std::strtod(s.c_str(), nullptr);
  }
  return w;
}

json bins_json(const quality::Bins& b, const std::array<const char*, 5>& labels) {
  json j = json::object();
  for (size_t k = 0; k < 5; ++k) j[labels[k]] = b.count[k];
  return j;
}

/// The statistics of one triangulation, as the report keeps them.
json stats_json(const quality::Statistics& s) {
  return {{"tetrahedra", s.tetrahedra},
          {"min_sigma", s.sigma.min.value},
          {"min_dihedral_deg", s.zeta_true.min.value},
          {"min_sine_dihedral_deg", s.zeta_folded.min.value},
          {"max_radius_edge", s.radius_edge.max.value},
          {"slivers_zeta_below_5", s.slivers_zeta_true},
          {"slivers_sine_below_5", s.slivers_zeta_folded},
          {"slivers_sigma", s.slivers_sigma},
          {"dihedral_true_bins", bins_json(s.zeta_true_bins, quality::kZetaBinLabels)},
          {"dihedral_folded_bins", bins_json(s.zeta_folded_bins, quality::kZetaBinLabels)},
          {"radius_edge_bins", bins_json(s.radius_edge_bins, quality::kRadiusEdgeBinLabels)}};
}

/// A table: a header row and rows of cells; rendered as aligned text and as markdown.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  std::string text() const {
    std::vector<size_t> w(header.size(), 0);
    const auto widen = [&](const std::vector<std::string>& r) {
      for (size_t i = 0; i < r.size(); ++i) w[i] = std::max(w[i], r[i].size());
    };
    widen(header);
    for (const auto& r : rows) widen(r);
    std::ostringstream os;
    const auto line = [&](const std::vector<std::string>& r) {
      os << " ";
      for (size_t i = 0; i < r.size(); ++i) {
        os << (i ? "  " : " ");
        if (i == 0)
          os << r[i] << std::string(w[i] - r[i].size(), ' ');
        else
          os << std::string(w[i] - r[i].size(), ' ') << r[i];
      }
      os << "\n";
    };
    line(header);
    for (const auto& r : rows) line(r);
    return os.str();
  }
  std::string markdown() const {
    std::ostringstream os;
    const auto line = [&](const std::vector<std::string>& r) {
      os << "|";
      for (const auto& c : r) os << " " << c << " |";
      os << "\n";
    };
    line(header);
    os << "|";
    for (size_t i = 0; i < header.size(); ++i) os << (i ? " ---: |" : " --- |");
    os << "\n";
    for (const auto& r : rows) line(r);
    return os.str();
  }
};

std::string yes_no(bool b) { return b ? "passed" : "FAILED"; }

int run_study(const RunOptions& o) {
  if (!(o.rho0 >= std::sqrt(6.0) / 4)) throw InputError("--rho0 must be at least sqrt(6)/4 ~ 0.6124");
  if (!(o.omega0 > 0 && o.omega0 < 0.5)) throw InputError("--omega0 must lie in (0, 1/2)");
  if (o.n < 4) throw InputError("--n must be at least 4");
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
       fmt("%g", o.rho0));
  auto t0 = std::chrono::steady_clock::now();
  pointsets::GeneratorOptions g;
  g.generator = pointsets::Generator::uniform;
  g.n = o.n;
  g.seed = o.seed;
  triangulation::RefinementOptions ro;
  ro.rho0 = o.rho0;
  const auto ref = triangulation::refine_to_ratio(pointsets::generate_points(g), ro);
  const double seconds_refinement = since(t0);
  const std::string points_path = dir + "/points.pts";
  write_file_atomically(points_path, io::format_points(ref.points, io::PointFormat::pts));
  triangulation::PeriodicMesh del;
  try {
    del = triangulation::periodic_delaunay(ref.points);
  } catch (const triangulation::TriangulationError& e) {
    throw InputError(std::string("the refined point set: ") + e.what() + " (use a larger --n)");
  }
  quality::StatisticsOptions keep;
  keep.keep_cells = true;
  const auto before = quality::compute_statistics(del, keep);
  note(std::to_string(ref.points.size()) + " vertices, " + std::to_string(before.tetrahedra) + " tetrahedra, max r/l " +
       fmt("%.6f", ref.max_ratio) + (ref.reached ? "" : " (Ratio Property NOT reached: " + ref.stop_reason + ")"));

  // 2. Four exudations of the same Delaunay triangulation, each through the exude pipeline.
  json runs = json::array();
  std::vector<quality::Statistics> after;
  for (size_t i = 0; i < kStudies.size(); ++i) {
    const Study& s = kStudies[i];
    note("exudation " + std::to_string(i + 1) + "/" + std::to_string(kStudies.size()) + ": criterion " + s.criterion +
         ", order " + s.order + ", --check cross");
    ExudeCliOptions eo;
    eo.points = points_path;
    eo.seed = o.seed;
    eo.omega0 = o.omega0;
    eo.criterion = s.criterion;
    eo.order = s.order;
    eo.check = "cross";
    eo.weights_out = dir + "/runs/" + s.name() + ".weights";
    eo.json_out = dir + "/runs/" + s.name() + ".json";
    eo.quiet = o.quiet;
    const json r = run_exudation(eo);
    // The final triangulation again, from the final weights (the pipeline proved it equals
    // CGAL's rebuild), for the per-cell distributions and the bins.
    std::vector<int> hidden;
    const auto reg = triangulation::periodic_regular(ref.points, read_weights(eo.weights_out), &hidden);
    after.push_back(quality::compute_statistics(reg, keep));
    const auto& v = r["validation"];
    const bool valid = v["regular_exact"].get<bool>() && v["equals_cgal_rebuild"].get<bool>() &&
                       v["weight_property_exact"].get<bool>() && v["hidden_points"].get<size_t>() == 0;
    json run = {{"name", s.name()},
                {"criterion", s.criterion},
                {"order", s.order},
                {"check", "cross"},
                {"after", stats_json(after.back())},
                {"decisions", r["decisions"]},
                {"mismatches", r["mismatches"]},
                {"decision_counters", r["decision_counters"]},
                {"mismatch_log", r.value("mismatch_log", json::array())},
                {"weights_changed", r["weights_changed"]},
                {"fraction_weights_changed", r["fraction_weights_changed"]},
                {"no_double_inside", r["no_double_inside"]},
                {"validation",
                 {{"passed", valid},
                  {"regular_exact", v["regular_exact"]},
                  {"equals_cgal_rebuild", v["equals_cgal_rebuild"]},
                  {"weight_property_exact", v["weight_property_exact"]},
                  {"hidden_points", v["hidden_points"]},
                  {"facets", v["facets"]},
                  {"cospherical_facets", v["cospherical_facets"]},
                  {"filter_failures", v["filter_failures"]},
                  {"max_weight_usage", v["max_weight_usage"]}}},
                {"pipeline_agrees_with_rebuild",
                 r["after"]["min_sigma"] == after.back().sigma.min.value &&
                     r["after"]["tetrahedra"] == after.back().tetrahedra &&
                     r["after"]["slivers_zeta_below_5"] == after.back().slivers_zeta_true},
                {"files", {{"weights", eo.weights_out}, {"report", eo.json_out}}},
                {"seconds_exudation", r["seconds"]},
                {"seconds_validation", v["seconds"]},
                {"seconds_delaunay", r["seconds_delaunay"]},
                {"seconds_run", r["seconds_total"]}};
    runs.push_back(run);
  }

  // 3. The table.
  Table table;
  table.header = {"", "Delaunay (before)"};
  for (const auto& s : kStudies) table.header.push_back(s.label());
  const auto row = [&](const std::string& name, const std::string& b, auto f) {
    std::vector<std::string> r{name, b};
    for (size_t i = 0; i < kStudies.size(); ++i) r.push_back(f(i));
    table.rows.push_back(r);
  };
  row("tetrahedra", std::to_string(before.tetrahedra), [&](size_t i) { return std::to_string(after[i].tetrahedra); });
  row("min sigma = V/L^3", fmt("%.5f", before.sigma.min.value), [&](size_t i) { return fmt("%.5f", after[i].sigma.min.value); });
  row("min dihedral, true (deg)", fmt("%.3f", before.zeta_true.min.value),
      [&](size_t i) { return fmt("%.3f", after[i].zeta_true.min.value); });
  row("min dihedral, sine/CGAL (deg)", fmt("%.3f", before.zeta_folded.min.value),
      [&](size_t i) { return fmt("%.3f", after[i].zeta_folded.min.value); });
  row("cells zeta < 5 deg (true)", std::to_string(before.slivers_zeta_true),
      [&](size_t i) { return std::to_string(after[i].slivers_zeta_true); });
  row("cells zeta < 5 deg (sine)", std::to_string(before.slivers_zeta_folded),
      [&](size_t i) { return std::to_string(after[i].slivers_zeta_folded); });
  row("cells sigma < 0.01", std::to_string(before.slivers_sigma),
      [&](size_t i) { return std::to_string(after[i].slivers_sigma); });
  row("max r/l", fmt("%.4f", before.radius_edge.max.value), [&](size_t i) { return fmt("%.4f", after[i].radius_edge.max.value); });
  row("weights changed", "-", [&](size_t i) { return std::to_string(runs[i]["weights_changed"].get<size_t>()); });
  row("decisions (cross-checked)", "-", [&](size_t i) { return std::to_string(runs[i]["decisions"].get<size_t>()); });
  row("mismatches (exact used)", "-", [&](size_t i) { return std::to_string(runs[i]["mismatches"].get<size_t>()); });
  row("exact validation", "-", [&](size_t i) { return yes_no(runs[i]["validation"]["passed"].get<bool>()); });
  row("seconds, exudation", "-", [&](size_t i) { return fmt("%.2f", runs[i]["seconds_exudation"].get<double>()); });
  row("seconds, run (all phases)", fmt("%.2f", seconds_refinement) + " (refine)",
      [&](size_t i) { return fmt("%.2f", runs[i]["seconds_run"].get<double>()); });

  Table bins;
  bins.header = {"zeta (true), deg", "Delaunay (before)"};
  for (const auto& s : kStudies) bins.header.push_back(s.label());
  for (size_t k = 0; k < 5; ++k) {
    std::vector<std::string> r{quality::kZetaBinLabels[k], std::to_string(before.zeta_true_bins.count[k])};
    for (const auto& a : after) r.push_back(std::to_string(a.zeta_true_bins.count[k]));
    bins.rows.push_back(r);
  }

  // 4. Figures (skipped, and said so, without gnuplot).
  std::vector<std::pair<std::string, std::string>> figures;  // file name, caption
  std::vector<std::pair<std::string, std::string>> pngs;     // path, bytes
  std::string figure_note;
  if (have_gnuplot()) {
    note("plots");
    std::vector<std::string> names{"Delaunay (before)"};
    std::vector<std::vector<double>> sigma{{}}, zeta{{}};
    for (const auto& c : before.cells)
      if (!c.degenerate) sigma[0].push_back(c.sigma), zeta[0].push_back(c.zeta_true_deg);
    for (size_t i = 0; i < kStudies.size(); ++i) {
      names.push_back("after exudation: " + kStudies[i].label());
      sigma.emplace_back();
      zeta.emplace_back();
      for (const auto& c : after[i].cells)
        if (!c.degenerate) sigma.back().push_back(c.sigma), zeta.back().push_back(c.zeta_true_deg);
    }
    const std::string what = std::to_string(ref.points.size()) + " vertices, rho0 = " + fmt("%g", o.rho0) +
                             ", omega0 = " + fmt("%g", o.omega0);
    // sigma = V/L^3 with L the shortest edge is not bounded by the regular tetrahedron's
    // 1/(6 sqrt 2) ~ 0.118: the range is the data's.
    double sigma_max = 0;
    for (const auto& vs : sigma)
      for (double x : vs) sigma_max = std::max(sigma_max, x);
    sigma_max = std::max(0.05, std::ceil(sigma_max * 20) / 20);
    pngs.push_back({dir + "/sigma-distribution.png",
                    histogram_png("distribution of sigma = V/L^3 before and after exudation (" + what + ")",
                                  "sigma = V/L^3, L the shortest edge (regular tetrahedron: 0.1179)", names, sigma, 0,
                                  sigma_max, static_cast<int>(std::lround(sigma_max * 200)))});
    figures.push_back({"sigma-distribution.png", "Distribution of sigma = V/L^3, before and after each run"});
    pngs.push_back({dir + "/dihedral-distribution.png",
                    histogram_png("distribution of the minimum dihedral angle (true) before and after (" + what + ")",
                                  "minimum dihedral angle zeta of a tetrahedron, degrees (true angle)", names, zeta, 0,
                                  72, 72)});
    figures.push_back({"dihedral-distribution.png", "Distribution of the minimum dihedral angle (true), before and after"});
    try {
      pngs.push_back({dir + "/fig3-before.png",
                      io::ratio_angle_plot_png(before.cells, geometry::DihedralConvention::true_angle,
                                                    "ratio-angle plot, periodic Delaunay triangulation (" + what + ")")});
      pngs.push_back({dir + "/fig3-after.png",
                      io::ratio_angle_plot_png(after[kScatterRun].cells, geometry::DihedralConvention::true_angle,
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
      {"before", stats_json(before)},
      {"runs", runs},
      {"figures", json::array()},
      {"figure_note", figure_note},
      {"seconds_total", seconds_total}};
  for (const auto& f : figures) report["figures"].push_back(f.first);
  bool all_valid = true;
  size_t total_mismatches = 0;
  for (const auto& r : runs) {
    all_valid = all_valid && r["validation"]["passed"].get<bool>();
    total_mismatches += r["mismatches"].get<size_t>();
  }

  std::ostringstream md;
  md << "# sliverkit run: sliver exudation on a periodic point set\n\n"
     << "Command: `" << command.str() << "`  \n"
     << "Revision: `" << SLIVERKIT_GIT_REVISION << "`  \n"
     << "Seeds: point generator " << o.seed << " (uniform in [0,1)^3), random vertex order " << o.seed << "\n\n"
     << "## Input\n\n"
     << o.n << " uniform points, refined to Ratio Property [" << o.rho0
     << "] by inserting circumcentres one at a time, worst first: " << ref.points.size() << " vertices, "
     << before.tetrahedra << " tetrahedra in the periodic Delaunay triangulation of S0 + Z^3, max r/l = "
     << fmt("%.6f", ref.max_ratio) << (ref.reached ? " (certified exactly)" : " (NOT reached: " + ref.stop_reason + ")")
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
  md << "\nTotal time: " << fmt("%.1f", seconds_total) << " s.\n";

  for (const auto& [path, bytes] : pngs) write_file_atomically(path, bytes);
  write_file_atomically(dir + "/report.json", report.dump(2) + "\n");
  write_file_atomically(dir + "/report.md", md.str());

  std::cout << "sliverkit run: sliver exudation on a periodic point set (revision " << SLIVERKIT_GIT_REVISION << ")\n"
            << "  input: " << o.n << " uniform points (seed " << o.seed << ") refined to Ratio Property [" << o.rho0
            << "]: " << ref.points.size() << " vertices, " << before.tetrahedra << " tetrahedra, max r/l "
            << fmt("%.6f", ref.max_ratio) << (ref.reached ? "" : " (NOT reached)") << "\n"
            << "  exudation: omega0 " << o.omega0
            << ", every vertex once, --check cross (double proposes, exact decides, every decision compared)\n\n"
            << table.text() << "\n"
            << "  min dihedral: true = smallest angle (experimental paper); sine/CGAL = min(theta, 180 - theta) "
               "(CGAL's exuder)\n"
            << "  exact validation: regular, equals CGAL's rebuild, Weight Property [omega0] exactly\n\n"
            << "written: " << dir << "/report.md, " << dir << "/report.json";
  for (const auto& f : figures) std::cout << ", " << dir << "/" << f.first;
  std::cout << "\ntotal " << fmt("%.1f", seconds_total) << " s\n";
  if (!all_valid) throw InputError("exact validation failed for at least one run (see " + dir + "/report.md)");
  return 0;
}

CommandRegistrar reg{
    "run",
    "the kit's main job: the periodic sliver-exudation study on an embedded default (writes out/report.md)",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<RunOptions>();
      auto* n = sub.add_option("--n", o->n, "uniform points before refinement")->capture_default_str();
      sub.add_option("--rho0", o->rho0, "refine once to Ratio Property [rho0]")->capture_default_str();
      sub.add_option("--omega0", o->omega0, "Weight Property parameter in (0, 1/2)")->capture_default_str();
      sub.add_option("--seed", o->seed, "seed of the points and of the random order")->capture_default_str();
      auto* out = sub.add_option("--out", o->out_dir, "report directory")->capture_default_str();
      sub.add_flag("--quick", o->quick, "a small study (n = 100 unless --n is given), for tests");
      sub.add_flag("--quiet", o->quiet, "no progress on stderr");
      sub.add_flag("--worked-example", o->worked_example,
                   "instead: the geometry calculator's worked example on a built-in weighted sliver "
                   "(writes DIR/worked-example.{txt,json}; DIR defaults to report)");
      return [o, n, out] {
        if (o->worked_example) return run_worked_example(out->count() ? o->out_dir : std::string("report"));
        if (o->quick && !n->count()) o->n = kQuickN;
        return run_study(*o);
      };
    }};

}  // namespace
}  // namespace sliverkit::cli
