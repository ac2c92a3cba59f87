// SPDX-License-Identifier: MIT
// `sliverkit sigma0`: the empirical sigma0 study the theory paper asks for (Section 8,
// "Experiments": "how big a constant sigma0 we can expect in practical cases and how sigma0
// depends on rho0 and on omega0", and "whether some orderings perform better than others";
// issue 8).  A sweep over rho0 (the target of the ratio refinement; the achieved max r/l is
// recorded), omega0, n, generator, vertex order and criterion, K seeds per cell.  Each
// (rho0, n, generator, seed) point set is generated and refined once per worker that has
// runs on it, written bit-exactly to a temporary .pts (TMPDIR), and each (omega0, order,
// criterion) run on it is the `sliverkit exude` pipeline (exude_pipeline.hpp: --check cross,
// exact validation) in a forked child, so a crash is a failed row, not a lost sweep.
//
// Scale-out: the runs are shared out statically, the t-th run to do to MPI rank t mod K
// (`mpirun -np K sliverkit sigma0 ...`, sigma0_mpi.hpp; one rank without a launcher) and
// within a rank the u-th to local worker process u mod J (--jobs J, default the cores);
// rank 0 gathers the rows and writes them in the canonical run order, so the CSV does not
// depend on K or J (the test suite checks it: tests/sigma0/test_sigma0_mpi.sh).
//
// The empirical sigma0 of a run is the minimum sigma = V/L^3 over the exuded triangulation.
// Outputs under --out, all written atomically: sigma0.csv (one row per run, rewritten at
// most every 2 s as rows arrive, so an interrupted sweep leaves its finished rows and
// --resume runs only the others; a failed run is a row with status "failed:<reason>", never
// dropped), then from the CSV alone: summary.json, report.md (tables) and gnuplot PNGs.
// `sliverkit sigma0 --report-only DIR` regenerates the last three from DIR/sigma0.csv.
// Deterministic except the three seconds_* columns (the last three of every row) and
// nothing else.
#include "sliverkit_revision.h"
#include "cli/command.hpp"
#include "cli/exude_pipeline.hpp"
#include "studies/sigma0_mpi.hpp"
#include "constants/claim_constants.hpp"
#include "constants/parameters.hpp"
#include "exudation/exude.hpp"
#include "exudation/pump.hpp"
#include "io/gnuplot.hpp"
#include "io/point_file.hpp"
#include "pointsets/generators.hpp"
#include "quality/sample_statistics.hpp"
#include "triangulation/refine.hpp"

#include <poll.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <mpfr.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace sliverkit::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kBootstrapResamples = 10000;
constexpr std::uint64_t kBootstrapSeed = 20240808;  // fixed: the report is a function of the CSV
constexpr double kLevel = 0.95;

struct Sigma0Options {
  std::string rho0 = "1,1.5,2", omega0 = "0.1,0.2,0.3,0.45", n = "300", generator = "uniform";
  std::string order = "random,worst-first", criterion = "sigma", check = "cross";
  size_t seeds = 5;
  std::uint64_t seed_base = 1;
  std::string out = "sigma0-out", report_only;
  size_t jobs = 0;  ///< local worker processes per rank; 0: the cores this process may use
  bool pair_n_rho0 = false, quiet = false, resume = false;
};

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
std::string g17(double v) { return fmt("%.17g", v); }
std::string g10(double v) { return fmt("%.10g", v); }
/// Shape values (min sigma, min dihedral, max r/l) to 12 significant digits: the pipeline evaluates
/// them in double on a snapshot whose periodic offsets depend on CGAL's address order, so
/// the last 2-3 of 17 digits vary between identical runs (the extremes themselves are
/// decided exactly); 12 digits are reproducible.
std::string g12(double v) { return fmt("%.12g", v); }

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

double parse_double(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw InputError(what + ": not a number: '" + text + "'");
  return v;
}

std::vector<std::string> parse_list(const std::string& text, const std::string& what) {
  auto items = split(text, ',');
  for (const auto& s : items)
    if (s.empty()) throw InputError(what + ": empty item in the list '" + text + "'");
  return items;
}

// ---------------------------------------------------------------- the CSV

/// The CSV columns, in order.  The last three (timings) are the only non-deterministic ones.
const std::vector<std::string> kColumns = {
    "rho0_target", "rho0_achieved", "refinement_reached", "omega0", "n", "generator", "vertices", "seed",
    "order", "criterion", "status", "min_sigma_before", "min_sigma_after", "min_zeta_before_deg",
    "min_zeta_after_deg", "min_sine_zeta_before_deg", "min_sine_zeta_after_deg", "slivers_zeta5_before",
    "slivers_zeta5_after", "slivers_sigma001_before", "slivers_sigma001_after", "tetrahedra_before",
    "tetrahedra_after", "weights_changed", "fraction_weights_changed", "decisions", "mismatches",
    "seconds_refinement", "seconds_exudation", "seconds_run"};

using Row = std::map<std::string, std::string>;

std::string csv_line(const Row& r) {
  std::string s;
  for (size_t i = 0; i < kColumns.size(); ++i) {
    const auto it = r.find(kColumns[i]);
    s += (i ? "," : "") + (it == r.end() ? std::string() : it->second);
  }
  return s + "\n";
}

std::string sanitize(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '\r') c = ';';
  return s;
}

struct Csv {
  std::string git_revision, command;
  std::vector<Row> rows;
};

std::string format_csv(const Csv& c) {
  std::string s = "# git_revision " + c.git_revision + "\n# command " + c.command + "\n";
  for (size_t i = 0; i < kColumns.size(); ++i) s += (i ? "," : "") + kColumns[i];
  s += "\n";
  for (const auto& r : c.rows) s += csv_line(r);
  return s;
}

Csv read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open (is it a sigma0 output directory?)");
  Csv c;
  std::string line;
  std::vector<std::string> header;
  size_t lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (line.rfind("# git_revision ", 0) == 0) c.git_revision = line.substr(15);
      if (line.rfind("# command ", 0) == 0) c.command = line.substr(10);
      continue;
    }
    const auto cells = split(line, ',');
    if (header.empty()) {
      header = cells;
      for (const auto& k : {"rho0_target", "omega0", "n", "generator", "seed", "order", "criterion", "status",
                            "vertices", "min_sigma_after"})
        if (std::find(header.begin(), header.end(), k) == header.end())
          throw InputError(path + ":" + std::to_string(lineno) + ": the header lacks the column " + k);
      continue;
    }
    if (cells.size() != header.size())
      throw InputError(path + ":" + std::to_string(lineno) + ": " + std::to_string(cells.size()) + " fields, the header has " +
                       std::to_string(header.size()));
    Row r;
    for (size_t i = 0; i < header.size(); ++i) r[header[i]] = cells[i];
    c.rows.push_back(std::move(r));
  }
  if (header.empty()) throw InputError(path + ": no header line");
  return c;
}

double num(const Row& r, const std::string& key) {
  const auto it = r.find(key);
  if (it == r.end() || it->second.empty()) return std::nan("");
  return parse_double(it->second, "sigma0.csv column " + key);
}

// ---------------------------------------------------------------- plots

/// The kit's gnuplot runner (io/gnuplot.hpp), its PlotError as the CLI's one-line InputError.
std::string gnuplot_png(const std::string& script, const std::vector<std::pair<std::string, std::string>>& files) {
  try {
    return io::gnuplot_png(script, files);
  } catch (const io::PlotError& e) {
    throw InputError(e.what());
  }
}

std::string gp_string(const std::string& s) { return io::gnuplot_string(s); }
bool have_gnuplot() { return io::have_gnuplot(); }

// ---------------------------------------------------------------- statistics from the CSV

struct CellKey {
  std::string rho0, omega0, n, generator, order, criterion;
  /// Numeric columns by value (so n = 25 sorts before n = 100), the others by text.
  auto tie() const {
    return std::make_tuple(std::strtod(rho0.c_str(), nullptr), std::strtod(omega0.c_str(), nullptr),
                           std::strtod(n.c_str(), nullptr), generator, order, criterion);
  }
  bool operator<(const CellKey& o) const { return tie() < o.tie(); }
};

bool numeric_less(const std::string& a, const std::string& b) {
  return parse_double(a, "value") < parse_double(b, "value");
}

/// Distinct values of a column, numeric columns sorted by value, others by first appearance.
std::vector<std::string> distinct(const std::vector<Row>& rows, const std::string& key, bool numeric) {
  std::vector<std::string> v;
  for (const auto& r : rows)
    if (std::find(v.begin(), v.end(), r.at(key)) == v.end()) v.push_back(r.at(key));
  if (numeric) std::stable_sort(v.begin(), v.end(), numeric_less);
  return v;
}

/// The theoretical sigma0 of the Sliver Theorem at (rho0, omega0): log10(-log10 sigma0).
json theory(const std::string& rho0, const std::string& omega0) {
  try {
    const auto c = constants::evaluate_claim_constants(constants::parse_decimal(rho0, "rho0"),
                                                       constants::parse_decimal(omega0, "omega0"), 6);
    const auto& iv = c.get("log10_neg_log10_sigma0");
    return {{"rho0", rho0},
            {"omega0", omega0},
            {"log10_neg_log10_sigma0_lo", mpfr_get_d(iv.lo(), MPFR_RNDD)},
            {"log10_neg_log10_sigma0_hi", mpfr_get_d(iv.hi(), MPFR_RNDU)}};
  } catch (const std::exception& e) {
    return {{"rho0", rho0}, {"omega0", omega0}, {"error", e.what()}};
  }
}

std::string pfmt(double p) { return p < 1e-4 ? fmt("%.2e", p) : fmt("%.4f", p); }

struct Report {
  json summary;
  std::string markdown;
  std::vector<std::pair<std::string, std::string>> pngs;  // file name, bytes
};

Report make_report(const Csv& csv) {
  Report rep;
  std::vector<Row> ok, failed;
  for (const auto& r : csv.rows) (r.at("status") == "ok" ? ok : failed).push_back(r);
  json S = {{"git_revision", csv.git_revision},
            {"command", csv.command},
            {"runs", csv.rows.size()},
            {"runs_failed", failed.size()},
            {"bootstrap", {{"level", kLevel}, {"resamples", kBootstrapResamples}, {"seed", kBootstrapSeed},
                           {"method", "percentile bootstrap of the median over seeds"}}}};
  S["failures"] = json::array();
  for (const auto& r : failed)
    S["failures"].push_back({{"rho0", r.at("rho0_target")}, {"omega0", r.at("omega0")}, {"n", r.at("n")},
                             {"seed", r.at("seed")}, {"order", r.at("order")}, {"criterion", r.at("criterion")},
                             {"status", r.at("status")}});
  const auto rho0s = distinct(ok, "rho0_target", true), omegas = distinct(ok, "omega0", true),
             ns = distinct(ok, "n", true), gens = distinct(ok, "generator", false),
             orders = distinct(ok, "order", false), crits = distinct(ok, "criterion", false);

  // 1. Per cell: the median and a 95% bootstrap interval of the empirical sigma0 over seeds.
  std::map<CellKey, std::vector<const Row*>> cells;
  for (const auto& r : ok)
    cells[{r.at("rho0_target"), r.at("omega0"), r.at("n"), r.at("generator"), r.at("order"), r.at("criterion")}]
        .push_back(&r);
  std::ostringstream md;
  md << "# Empirical sigma0: sweep report\n\n"
     << "Generated by `sliverkit sigma0 --report-only DIR` from `sigma0.csv` alone.  \n"
     << "Sweep command: `" << csv.command << "`  \n"
     << "Revision: `" << csv.git_revision << "`  \n"
     << "Runs: " << csv.rows.size() << " (" << failed.size() << " failed)\n\n"
     << "sigma0 (empirical) = min sigma = V/L^3 (L the shortest edge) over the exuded periodic triangulation of one "
        "run. Per cell: median over seeds and a " << int(kLevel * 100) << "% percentile-bootstrap interval of the median ("
     << kBootstrapResamples << " resamples, seed " << kBootstrapSeed
     << "). rho0 (achieved) is the largest max r/l over the seeds. zeta is the true minimum dihedral angle.\n\n"
     << "## Cells\n\n"
     << "| rho0 target | rho0 achieved | omega0 | n | vertices (median) | order | criterion | seeds | sigma0 before (median) | "
        "**sigma0 after (median)** | 95% interval | min..max | zeta after, deg (median) | slivers zeta<5 before -> after (sum) | "
        "sigma<0.01 before -> after (sum) | weights changed (median) | mismatches |\n"
     << "| --- | ---: | ---: | ---: | ---: | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  S["cells"] = json::array();
  std::map<CellKey, json> cell_json;
  for (const auto& [k, rs] : cells) {
    std::vector<double> after, before, zeta, verts, frac, secs;
    double achieved = 0, sz_b = 0, sz_a = 0, ss_b = 0, ss_a = 0, mism = 0;
    for (const Row* r : rs) {
      after.push_back(num(*r, "min_sigma_after"));
      before.push_back(num(*r, "min_sigma_before"));
      zeta.push_back(num(*r, "min_zeta_after_deg"));
      verts.push_back(num(*r, "vertices"));
      frac.push_back(num(*r, "fraction_weights_changed"));
      secs.push_back(num(*r, "seconds_run"));
      achieved = std::max(achieved, num(*r, "rho0_achieved"));
      sz_b += num(*r, "slivers_zeta5_before"), sz_a += num(*r, "slivers_zeta5_after");
      ss_b += num(*r, "slivers_sigma001_before"), ss_a += num(*r, "slivers_sigma001_after");
      mism += num(*r, "mismatches");
    }
    const auto ci = quality::bootstrap_median_interval(after, kLevel, kBootstrapResamples, kBootstrapSeed);
    const double med = quality::median(after);
    const double lo = *std::min_element(after.begin(), after.end()), hi = *std::max_element(after.begin(), after.end());
    json j = {{"rho0_target", k.rho0}, {"rho0_achieved_max", achieved}, {"omega0", k.omega0}, {"n", k.n},
              {"generator", k.generator}, {"order", k.order}, {"criterion", k.criterion}, {"seeds", rs.size()},
              {"median_vertices", quality::median(verts)}, {"median_sigma0_before", quality::median(before)},
              {"median_sigma0", med}, {"ci95_lo", ci.lo}, {"ci95_hi", ci.hi}, {"min_sigma0", lo}, {"max_sigma0", hi},
              {"median_zeta_after_deg", quality::median(zeta)}, {"slivers_zeta5_before", sz_b},
              {"slivers_zeta5_after", sz_a}, {"slivers_sigma001_before", ss_b}, {"slivers_sigma001_after", ss_a},
              {"median_fraction_weights_changed", quality::median(frac)}, {"mismatches", mism},
              {"median_seconds_run", quality::median(secs)}};
    cell_json[k] = j;
    S["cells"].push_back(j);
    md << "| " << k.rho0 << " | " << fmt("%.4f", achieved) << " | " << k.omega0 << " | " << k.n << " | "
       << fmt("%.0f", quality::median(verts)) << " | " << k.order << " | " << k.criterion << " | " << rs.size() << " | "
       << fmt("%.5f", quality::median(before)) << " | **" << fmt("%.5f", med) << "** | [" << fmt("%.5f", ci.lo) << ", "
       << fmt("%.5f", ci.hi) << "] | " << fmt("%.5f", lo) << ".." << fmt("%.5f", hi) << " | "
       << fmt("%.2f", quality::median(zeta)) << " | " << fmt("%.0f", sz_b) << " -> " << fmt("%.0f", sz_a) << " | "
       << fmt("%.0f", ss_b) << " -> " << fmt("%.0f", ss_a) << " | " << fmt("%.3f", quality::median(frac)) << " | "
       << fmt("%.0f", mism) << " |\n";
  }
  md << "\n";

  // 2. Orderings, paired by seed: d = sigma0(order) - sigma0(baseline), baseline "random"
  //    if present, else the first order; per cell and pooled per criterion.
  S["orderings"] = json::array();
  if (orders.size() >= 2) {
    const std::string base =
        std::find(orders.begin(), orders.end(), "random") != orders.end() ? std::string("random") : orders.front();
    md << "## Orderings, paired by seed\n\n"
       << "d = sigma0(order) - sigma0(" << base
       << ") on the same point set (same rho0, n, generator, seed, omega0, criterion). Wilcoxon signed-rank test, "
          "two-sided, zeros dropped, exact p when at most 50 nonzero pairs (else normal approximation). Effect size: "
          "the median paired difference. With 5 seeds the smallest possible exact p of one cell is 2/32 = 0.0625: "
          "the pooled rows are the test.\n\n"
       << "| order vs " << base << " | criterion | scope | pairs | better / worse | median d | median d / median sigma0("
       << base << ") | W+ | W- | p (two-sided) |\n"
       << "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    std::map<std::string, const Row*> by_pair;  // everything but the order -> row
    const auto pair_key = [](const Row& r) {
      return r.at("rho0_target") + "|" + r.at("omega0") + "|" + r.at("n") + "|" + r.at("generator") + "|" +
             r.at("seed") + "|" + r.at("criterion");
    };
    for (const auto& r : ok)
      if (r.at("order") == base) by_pair[pair_key(r)] = &r;
    for (const auto& o : orders) {
      if (o == base) continue;
      for (const auto& crit : crits) {
        struct Scope {
          std::string name;
          std::vector<double> d, b;
        };
        std::map<std::string, Scope> scopes;  // "pooled", "rho0=..", cells
        std::vector<std::string> scope_order;
        const auto add = [&](const std::string& name, double d, double b) {
          if (!scopes.count(name)) scope_order.push_back(name), scopes[name].name = name;
          scopes[name].d.push_back(d);
          scopes[name].b.push_back(b);
        };
        std::vector<const Row*> mine;
        for (const auto& r : ok)
          if (r.at("order") == o && r.at("criterion") == crit) mine.push_back(&r);
        std::stable_sort(mine.begin(), mine.end(), [](const Row* a, const Row* b) {
          const auto ka = std::make_tuple(parse_double(a->at("rho0_target"), ""), parse_double(a->at("omega0"), ""),
                                          parse_double(a->at("n"), ""));
          const auto kb = std::make_tuple(parse_double(b->at("rho0_target"), ""), parse_double(b->at("omega0"), ""),
                                          parse_double(b->at("n"), ""));
          return ka < kb;
        });
        for (const Row* r : mine) {
          const auto it = by_pair.find(pair_key(*r));
          if (it == by_pair.end()) continue;
          const double a = num(*r, "min_sigma_after"), b = num(*it->second, "min_sigma_after");
          add("pooled", a - b, b);
          add("rho0 = " + r->at("rho0_target"), a - b, b);
          add("rho0 = " + r->at("rho0_target") + ", omega0 = " + r->at("omega0") + ", n = " + r->at("n") +
                  (gens.size() > 1 ? ", " + r->at("generator") : ""),
              a - b, b);
        }
        for (const auto& name : scope_order) {
          const auto& sc = scopes[name];
          const auto w = quality::wilcoxon_signed_rank(sc.d);
          const double rel = w.median_difference / quality::median(sc.b);
          S["orderings"].push_back({{"order", o}, {"baseline", base}, {"criterion", crit}, {"scope", name},
                                    {"pairs", w.pairs}, {"better", w.positive}, {"worse", w.negative},
                                    {"median_difference", w.median_difference}, {"relative_median_difference", rel},
                                    {"w_plus", w.w_plus}, {"w_minus", w.w_minus}, {"p_two_sided", w.p_two_sided},
                                    {"exact", w.exact}});
          const bool bold = name == "pooled" || (name.rfind("rho0 = ", 0) == 0 && name.find(',') == std::string::npos);
          md << "| " << o << " | " << crit << " | " << (bold ? "**" + name + "**" : name) << " | " << w.pairs << " | "
             << w.positive << " / " << w.negative << " | " << fmt("%+.5f", w.median_difference) << " | "
             << fmt("%+.1f%%", 100 * rel) << " | " << w.w_plus << " | " << w.w_minus << " | "
             << (bold ? "**" + pfmt(w.p_two_sided) + "**" : pfmt(w.p_two_sided)) << (w.exact ? "" : " (normal)")
             << " |\n";
        }
      }
    }
    md << "\n";
  }

  // 3. The trend with n: does the empirical sigma0 stay put as n grows (the theorem's
  //    sigma0 does not depend on n)?  Kendall's tau of sigma0 against log10(vertices).
  S["trends"] = json::array();
  if (ns.size() >= 2) {
    md << "## Trend with n\n\n"
       << "Per (rho0, omega0, order, criterion): Kendall's tau-b of the run's sigma0 against log10(vertices) over all "
          "runs (every seed of every n), its two-sided p (normal approximation), and the Theil-Sen slope (change of "
          "sigma0 per tenfold vertices). Medians per n in the cell table.\n\n"
       << "| rho0 | omega0 | order | criterion | runs | vertices (medians per n) | sigma0 (medians per n) | tau | p | "
          "slope per decade |\n| --- | ---: | --- | --- | ---: | --- | --- | ---: | ---: | ---: |\n";
    std::map<std::tuple<std::string, std::string, std::string, std::string, std::string>, std::vector<const Row*>> g;
    for (const auto& r : ok)
      g[{r.at("rho0_target"), r.at("omega0"), r.at("generator"), r.at("order"), r.at("criterion")}].push_back(&r);
    for (const auto& [k, rs] : g) {
      std::set<std::string> nset;
      for (const Row* r : rs) nset.insert(r->at("n"));
      if (nset.size() < 2) continue;
      std::vector<double> x, y;
      for (const Row* r : rs) x.push_back(std::log10(num(*r, "vertices"))), y.push_back(num(*r, "min_sigma_after"));
      const auto t = quality::kendall_trend(x, y);
      std::string vs, ss;
      std::vector<std::string> nsorted(nset.begin(), nset.end());
      std::sort(nsorted.begin(), nsorted.end(), numeric_less);
      for (const auto& nn : nsorted) {
        const auto& c = cell_json.at({std::get<0>(k), std::get<1>(k), nn, std::get<2>(k), std::get<3>(k), std::get<4>(k)});
        vs += (vs.empty() ? "" : ", ") + fmt("%.0f", c["median_vertices"].get<double>());
        ss += (ss.empty() ? "" : ", ") + fmt("%.4f", c["median_sigma0"].get<double>());
      }
      S["trends"].push_back({{"rho0", std::get<0>(k)}, {"omega0", std::get<1>(k)}, {"generator", std::get<2>(k)},
                             {"order", std::get<3>(k)}, {"criterion", std::get<4>(k)}, {"runs", rs.size()},
                             {"kendall_tau", t.tau}, {"p_two_sided", t.p_two_sided},
                             {"theil_sen_slope_per_decade", t.theil_sen_slope}});
      md << "| " << std::get<0>(k) << " | " << std::get<1>(k) << " | " << std::get<3>(k) << " | " << std::get<4>(k)
         << " | " << rs.size() << " | " << vs << " | " << ss << " | " << fmt("%+.3f", t.tau) << " | "
         << pfmt(t.p_two_sided) << " | " << fmt("%+.5f", t.theil_sen_slope) << " |\n";
    }
    md << "\n";
  }

  // 4. The gap to the Sliver Theorem's sigma0 (paper-constants), in orders of magnitude:
  //    the theorem gives sigma0 = 10^(-10^L); the empirical sigma0 is 10^(-e) with e ~ 1.3,
  //    so the gap is 10^L - e orders of magnitude, i.e. 10^L to the digits shown.
  S["theory"] = json::array();
  md << "## Gap to the theoretical sigma0 (Sliver Theorem, paper-constants)\n\n"
     << "The theorem's sigma0 = 10^(-10^L) with L = log10(-log10 sigma0) enclosed rigorously (MPFR) at the target "
        "rho0 (the Ratio Property [rho0 target] holds: achieved <= target). The empirical sigma0 = 10^(-e); the gap is "
        "10^L - e orders of magnitude, which is 10^L to every digit shown.\n\n"
     << "| rho0 | omega0 | L = log10(-log10 sigma0_theory) | smallest empirical sigma0 (all orders) | e = -log10 | gap "
        "(orders of magnitude) |\n| ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const auto& rho : rho0s)
    for (const auto& om : omegas) {
      double smallest = INFINITY;
      for (const auto& r : ok)
        if (r.at("rho0_target") == rho && r.at("omega0") == om) smallest = std::min(smallest, num(r, "min_sigma_after"));
      json t = theory(rho, om);
      t["smallest_empirical_sigma0"] = smallest;
      if (t.contains("error")) {
        md << "| " << rho << " | " << om << " | (" << t["error"].get<std::string>() << ") | " << fmt("%.5f", smallest)
           << " | | |\n";
      } else {
        const double L = 0.5 * (t["log10_neg_log10_sigma0_lo"].get<double>() + t["log10_neg_log10_sigma0_hi"].get<double>());
        md << "| " << rho << " | " << om << " | [" << fmt("%.6g", t["log10_neg_log10_sigma0_lo"].get<double>()) << ", "
           << fmt("%.6g", t["log10_neg_log10_sigma0_hi"].get<double>()) << "] | " << fmt("%.5f", smallest) << " | "
           << fmt("%.3f", -std::log10(smallest)) << " | 10^" << fmt("%.4f", L) << " |\n";
      }
      S["theory"].push_back(t);
    }
  md << "\n";

  // 5. Figures.
  md << "## Figures\n\n";
  if (!have_gnuplot()) {
    md << "gnuplot is not on PATH: figures skipped (Debian: apt-get install gnuplot-nox).\n";
  } else if (!ok.empty()) {
    static const char* colours[] = {"#e41a1c", "#377eb8", "#4daf4a", "#984ea3", "#ff7f00", "#a65628", "#000000"};
    // sigma0 vs omega0, one curve per (rho0, n, order, criterion), with the intervals.
    {
      std::string data, plot;
      int index = 0;
      for (size_t ri = 0; ri < rho0s.size(); ++ri)
        for (const auto& nn : ns)
          for (size_t oi = 0; oi < orders.size(); ++oi)
            for (const auto& crit : crits)
              for (const auto& gen : gens) {
                std::string block;
                for (const auto& om : omegas) {
                  const auto it = cell_json.find({rho0s[ri], om, nn, gen, orders[oi], crit});
                  if (it == cell_json.end()) continue;
                  const auto& c = it->second;
                  block += om + " " + g17(c["median_sigma0"].get<double>()) + " " + g17(c["ci95_lo"].get<double>()) +
                           " " + g17(c["ci95_hi"].get<double>()) + "\n";
                }
                if (block.empty()) continue;
                data += block + "\n\n";
                std::string title = "rho0 " + rho0s[ri] + (ns.size() > 1 ? ", n " + nn : "") + ", " + orders[oi] +
                                    (crits.size() > 1 ? ", " + crit : "") + (gens.size() > 1 ? ", " + gen : "");
                plot += std::string(plot.empty() ? "plot " : ", ") + "\"data.dat\" index " + std::to_string(index) +
                        " using ($1+" + fmt("%.4f", (static_cast<double>(oi) - 0.5) * 0.004) +
                        "):2:3:4 with yerrorlines lw 2 pt " + std::to_string(oi == 0 ? 7 : 5) + " dt " +
                        std::to_string(oi + 1) + " lc rgb \"" + colours[ri % 7] + "\" title " + gp_string(title);
                ++index;
              }
      const std::string script = "set terminal pngcairo size 1000,700 noenhanced\nset output \"plot.png\"\n"
                                 "set title \"empirical sigma0 (min sigma after exudation): median over seeds, 95% "
                                 "bootstrap interval\"\nset xlabel \"omega0 (Weight Property)\"\n"
                                 "set ylabel \"sigma0 = min V/L^3 after exudation\"\nset key outside right\n"
                                 "set grid\n" + plot + "\n";
      rep.pngs.push_back({"sigma0-vs-omega0.png", gnuplot_png(script, {{"data.dat", data}})});
      md << "![sigma0 vs omega0](sigma0-vs-omega0.png)\n\nsigma0-vs-omega0.png: the empirical sigma0 against omega0, "
            "one curve per rho0 and order (points shifted slightly in omega0 to separate the orders), error bars the "
            "95% bootstrap intervals of the median.\n\n";
    }
    // The ordering comparison: sigma0 of the other order against the baseline, paired by seed.
    if (orders.size() >= 2) {
      const std::string base =
          std::find(orders.begin(), orders.end(), "random") != orders.end() ? std::string("random") : orders.front();
      std::map<std::string, double> basev;
      const auto pk = [](const Row& r) {
        return r.at("rho0_target") + "|" + r.at("omega0") + "|" + r.at("n") + "|" + r.at("generator") + "|" +
               r.at("seed") + "|" + r.at("criterion");
      };
      for (const auto& r : ok)
        if (r.at("order") == base) basev[pk(r)] = num(r, "min_sigma_after");
      std::string data, plot;
      int index = 0;
      double lo = INFINITY, hi = 0;
      for (const auto& o : orders) {
        if (o == base) continue;
        for (size_t ri = 0; ri < rho0s.size(); ++ri) {
          std::string block;
          for (const auto& r : ok) {
            if (r.at("order") != o || r.at("rho0_target") != rho0s[ri]) continue;
            const auto it = basev.find(pk(r));
            if (it == basev.end()) continue;
            const double y = num(r, "min_sigma_after");
            lo = std::min({lo, it->second, y}), hi = std::max({hi, it->second, y});
            block += g17(it->second) + " " + g17(y) + "\n";
          }
          if (block.empty()) continue;
          data += block + "\n\n";
          plot += std::string(plot.empty() ? "plot " : ", ") + "\"data.dat\" index " + std::to_string(index) +
                  " using 1:2 with points pt 7 ps 1.3 lc rgb \"" + colours[ri % 7] + "\" title " +
                  gp_string(o + ", rho0 " + rho0s[ri]);
          ++index;
        }
      }
      if (index > 0) {
        const double pad = 0.05 * (hi - lo + 1e-3);
        const std::string range = "[" + g10(lo - pad) + ":" + g10(hi + pad) + "]";
        const std::string script =
            "set terminal pngcairo size 800,800 noenhanced\nset output \"plot.png\"\n"
            "set title \"vertex orderings, paired by seed (one point per point set and omega0)\"\n"
            "set xlabel " + gp_string("sigma0 with order " + base) + "\nset ylabel \"sigma0 with the other order\"\n"
            "set xrange " + range + "\nset yrange " + range + "\nset size square\nset key top left\nset grid\n" +
            plot + ", x with lines lc rgb \"#888888\" dt 2 title \"equal\"\n";
        rep.pngs.push_back({"ordering.png", gnuplot_png(script, {{"data.dat", data}})});
        md << "![orderings](ordering.png)\n\nordering.png: each point is one (point set, omega0) pair; above the "
              "diagonal the other order gave the larger sigma0.\n\n";
      }
    }
    // The trend with n.
    if (ns.size() >= 2) {
      std::string data, plot;
      int index = 0;
      for (size_t ri = 0; ri < rho0s.size(); ++ri)
        for (const auto& om : omegas)
          for (size_t oi = 0; oi < orders.size(); ++oi) {
            std::string block;
            for (const auto& r : ok)
              if (r.at("rho0_target") == rho0s[ri] && r.at("omega0") == om && r.at("order") == orders[oi])
                block += r.at("vertices") + " " + r.at("min_sigma_after") + "\n";
            if (block.empty()) continue;
            data += block + "\n\n";
            plot += std::string(plot.empty() ? "plot " : ", ") + "\"data.dat\" index " + std::to_string(index) +
                    " using 1:2 with points pt " + std::to_string(oi == 0 ? 7 : 5) + " lc rgb \"" +
                    colours[(ri * omegas.size() + (&om - &omegas[0])) % 7] + "\" title " +
                    gp_string("rho0 " + rho0s[ri] + ", omega0 " + om + ", " + orders[oi]);
            ++index;
          }
      const std::string script = "set terminal pngcairo size 1000,700 noenhanced\nset output \"plot.png\"\n"
                                 "set title \"empirical sigma0 against the number of vertices (every run)\"\n"
                                 "set logscale x\nset xlabel \"vertices (after refinement)\"\n"
                                 "set ylabel \"sigma0 = min V/L^3 after exudation\"\nset key outside right\nset grid\n" +
                                 plot + "\n";
      rep.pngs.push_back({"sigma0-vs-n.png", gnuplot_png(script, {{"data.dat", data}})});
      md << "![sigma0 vs n](sigma0-vs-n.png)\n\nsigma0-vs-n.png: every run's sigma0 against its number of vertices.\n\n";
    }
  }
  if (!failed.empty()) {
    md << "## Failed runs\n\n";
    for (const auto& r : failed)
      md << "- rho0 " << r.at("rho0_target") << ", omega0 " << r.at("omega0") << ", n " << r.at("n") << ", seed "
         << r.at("seed") << ", " << r.at("order") << ", " << r.at("criterion") << ": " << r.at("status") << "\n";
    md << "\n";
  }
  S["figures"] = json::array();
  for (const auto& p : rep.pngs) S["figures"].push_back(p.first);
  rep.summary = S;
  rep.markdown = md.str();
  return rep;
}

void write_report(const std::string& dir, const Csv& csv) {
  const Report rep = make_report(csv);
  for (const auto& [name, bytes] : rep.pngs) write_file_atomically(dir + "/" + name, bytes);
  write_file_atomically(dir + "/summary.json", rep.summary.dump(2) + "\n");
  write_file_atomically(dir + "/report.md", rep.markdown);
}

// ---------------------------------------------------------------- the sweep

/// run_exudation in a forked child, its JSON report sent back through a pipe, so a crash of
/// one run (a signal) is recorded as a failed run instead of ending the sweep.
json run_isolated(const ExudeCliOptions& eo) {
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error("pipe() failed");
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork() failed");
  if (pid == 0) {
    close(fd[0]);
    std::string out;
    int code = 0;
    try {
      out = run_exudation(eo).dump();
    } catch (const std::exception& e) {
      out = sanitize(e.what());
      code = 3;
    }
    for (size_t off = 0; off < out.size();) {
      const ssize_t w = write(fd[1], out.data() + off, out.size() - off);
      if (w <= 0) break;
      off += static_cast<size_t>(w);
    }
    close(fd[1]);
    _exit(code);
  }
  close(fd[1]);
  std::string text;
  char buf[65536];
  for (ssize_t r; (r = read(fd[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<size_t>(r));
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFSIGNALED(status))
    throw std::runtime_error("crashed with signal " + std::to_string(WTERMSIG(status)) + " in the exude pipeline");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error(text.empty() ? "the run failed" : text);
  return json::parse(text);
}


// One run of the sweep.  The runs are in the canonical order (point sets: rho0 (x n, or zipped
// with --pair-n-rho0) x seeds; within a point set omega0 x order x criterion), and a run's
// index is its row's place in sigma0.csv, however the runs were shared out.
struct RunSpec {
  size_t pset;  ///< the point set (rho0, n, generator, seed) it exudes
  std::string rho0;
  size_t n;
  std::uint64_t seed;
  std::string omega0, order, criterion;
};

std::string run_key(const std::string& rho0, const std::string& n, const std::string& generator,
                    const std::string& seed, const std::string& omega0, const std::string& order,
                    const std::string& criterion) {
  return rho0 + "|" + n + "|" + generator + "|" + seed + "|" + omega0 + "|" + order + "|" + criterion;
}

struct Plan {
  Sigma0Options o;
  std::string command;  ///< what the sweep computes (not --jobs, --resume: they change no row)
  std::vector<RunSpec> runs;
};

/// Validates the options (every rank, before MPI starts) and lists the runs.
Plan make_plan(const Sigma0Options& o) {
  const auto rho0s = parse_list(o.rho0, "--rho0"), omegas = parse_list(o.omega0, "--omega0"),
             ns = parse_list(o.n, "--n"), orders = parse_list(o.order, "--order"),
             crits = parse_list(o.criterion, "--criterion");
  for (const auto& r : rho0s)
    if (!(parse_double(r, "--rho0") >= std::sqrt(6.0) / 4)) throw InputError("--rho0 must be at least sqrt(6)/4 ~ 0.6124: " + r);
  for (const auto& w : omegas) {
    const double v = parse_double(w, "--omega0");
    if (!(v > 0 && v < 0.5)) throw InputError("--omega0 must lie in (0, 1/2): " + w);
  }
  std::vector<size_t> nvals;
  for (const auto& s : ns) {
    if (s.find_first_not_of("0123456789") != std::string::npos) throw InputError("--n: not a positive integer: '" + s + "'");
    const size_t v = std::stoul(s);
    if (v < 4) throw InputError("--n must be at least 4: " + s);
    nvals.push_back(v);
  }
  try {
    for (const auto& x : orders) exudation::parse_order(x);
    for (const auto& x : crits) exudation::parse_criterion(x);
    exudation::parse_check(o.check);
    pointsets::parse_generator(o.generator);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  if (o.seeds < 1 || o.seeds > 1000) throw InputError("--seeds must lie in [1, 1000]");
  if (o.jobs > 1024) throw InputError("--jobs must lie in [0, 1024] (0: the cores this process may use)");
  if (o.pair_n_rho0 && nvals.size() != rho0s.size())
    throw InputError("--pair-n-rho0: --n needs as many values as --rho0 (" + std::to_string(rho0s.size()) + ")");

  Plan p;
  p.o = o;
  p.command = "sliverkit sigma0 --rho0 " + o.rho0 + " --omega0 " + o.omega0 + " --n " + o.n + " --generator " +
              o.generator + " --order " + o.order + " --criterion " + o.criterion + " --seeds " +
              std::to_string(o.seeds) + " --seed-base " + std::to_string(o.seed_base) + " --check " + o.check +
              (o.pair_n_rho0 ? " --pair-n-rho0" : "") + " --out " + o.out;
  std::vector<std::pair<std::string, size_t>> groups;  // (rho0, n)
  for (size_t i = 0; i < rho0s.size(); ++i)
    if (o.pair_n_rho0)
      groups.push_back({rho0s[i], nvals[i]});
    else
      for (size_t n : nvals) groups.push_back({rho0s[i], n});
  size_t pset = 0;
  for (const auto& [rho0, n] : groups)
    for (size_t k = 0; k < o.seeds; ++k, ++pset)
      for (const auto& om : omegas)
        for (const auto& ord : orders)
          for (const auto& crit : crits) p.runs.push_back({pset, rho0, n, o.seed_base + k, om, ord, crit});
  return p;
}

/// The key columns of a run's row (all a failed row is sure to have).
Row key_row(const Plan& plan, const RunSpec& s) {
  return {{"rho0_target", s.rho0}, {"omega0", s.omega0},          {"n", std::to_string(s.n)},
          {"generator", plan.o.generator}, {"seed", std::to_string(s.seed)}, {"order", s.order},
          {"criterion", s.criterion}};
}

void write_all(int fd, const std::string& s) {
  for (size_t off = 0; off < s.size();) {
    const ssize_t w = write(fd, s.data() + off, s.size() - off);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) throw std::runtime_error("write to the sweep's supervisor failed");
    off += static_cast<size_t>(w);
  }
}

/// The rows of `mine` (indices into plan.runs, ascending), computed in this (worker) process:
/// each point set refined once, into a .pts under `tmpdir`, and each run the exude pipeline in
/// a forked child (run_isolated).  Each finished row goes to `fd` as the line
/// "index<TAB>csv line".  Timings: seconds_refinement is the point set's refinement (in this
/// worker), seconds_exudation the pipeline's exudation alone, seconds_run the run (fork,
/// triangulation, exudation, validation, statistics) without the refinement.
void work(const Plan& plan, const std::vector<size_t>& mine, int fd, const std::string& tmpdir) {
  const auto& o = plan.o;
  size_t current = static_cast<size_t>(-1);
  triangulation::RefinementResult ref;
  std::string refine_error, pts;
  double seconds_refinement = 0;
  std::error_code ec;
  for (const size_t idx : mine) {
    const RunSpec& s = plan.runs[idx];
    if (s.pset != current) {  // one point set per (rho0, n, generator, seed), reused by its runs
      current = s.pset;
      refine_error.clear();
      if (!pts.empty()) fs::remove(pts, ec);
      pts.clear();
      const auto t0 = std::chrono::steady_clock::now();
      try {
        pointsets::GeneratorOptions g;
        g.generator = pointsets::parse_generator(o.generator);
        g.n = s.n;
        g.seed = s.seed;
        triangulation::RefinementOptions ro;
        ro.rho0 = parse_double(s.rho0, "--rho0");
        ref = triangulation::refine_to_ratio(pointsets::generate_points(g), ro);
        pts = tmpdir + "/points-" + std::to_string(s.pset) + ".pts";
        write_file_atomically(pts, io::format_points(ref.points, io::PointFormat::pts));
      } catch (const std::exception& e) {
        refine_error = e.what();
      }
      seconds_refinement = since(t0);
    }
    Row r = key_row(plan, s);
    r["seconds_refinement"] = fmt("%.3f", seconds_refinement);
    const auto t1 = std::chrono::steady_clock::now();
    if (!refine_error.empty()) {
      r["status"] = sanitize("failed:refinement: " + refine_error);
    } else {
      r["rho0_achieved"] = g12(ref.max_ratio);
      r["refinement_reached"] = ref.reached ? "1" : "0";
      r["vertices"] = std::to_string(ref.points.size());
      if (!ref.reached) {
        r["status"] = sanitize("failed:refinement: " + ref.stop_reason);
      } else {
        ExudeCliOptions eo;
        eo.points = pts;
        eo.seed = s.seed;
        eo.omega0 = parse_double(s.omega0, "--omega0");
        eo.criterion = s.criterion;
        eo.order = s.order;
        eo.check = o.check;
        eo.quiet = true;
        try {
          const json j = run_isolated(eo);
          const auto& b = j["before"];
          const auto& a = j["after"];
          r["status"] = "ok";
          r["min_sigma_before"] = g12(j["min_sigma_before"].get<double>());
          r["min_sigma_after"] = g12(j["min_sigma_after"].get<double>());
          r["min_zeta_before_deg"] = g12(j["min_dihedral_before_deg"].get<double>());
          r["min_zeta_after_deg"] = g12(j["min_dihedral_after_deg"].get<double>());
          r["min_sine_zeta_before_deg"] = g12(j["min_sine_dihedral_before_deg"].get<double>());
          r["min_sine_zeta_after_deg"] = g12(j["min_sine_dihedral_after_deg"].get<double>());
          r["slivers_zeta5_before"] = std::to_string(b["slivers_zeta_below_5"].get<size_t>());
          r["slivers_zeta5_after"] = std::to_string(a["slivers_zeta_below_5"].get<size_t>());
          r["slivers_sigma001_before"] = std::to_string(b["slivers_sigma"].get<size_t>());
          r["slivers_sigma001_after"] = std::to_string(a["slivers_sigma"].get<size_t>());
          r["tetrahedra_before"] = std::to_string(b["tetrahedra"].get<size_t>());
          r["tetrahedra_after"] = std::to_string(a["tetrahedra"].get<size_t>());
          r["weights_changed"] = std::to_string(j["weights_changed"].get<size_t>());
          r["fraction_weights_changed"] = g17(j["fraction_weights_changed"].get<double>());
          r["decisions"] = std::to_string(j["decisions"].get<size_t>());
          r["mismatches"] = std::to_string(j["mismatches"].get<size_t>());
          r["seconds_exudation"] = fmt("%.3f", j["seconds"].get<double>());
        } catch (const std::exception& e) {  // recorded, never dropped
          r["status"] = sanitize(std::string("failed:") + e.what());
        }
      }
    }
    r["seconds_run"] = fmt("%.3f", since(t1));
    write_all(fd, std::to_string(idx) + "\t" + csv_line(r));
  }
  if (!pts.empty()) fs::remove(pts, ec);
}

/// One local worker: a forked process running work() on its share, its rows coming back
/// through a pipe.
struct Worker {
  pid_t pid = -1;
  int fd = -1;
  std::string buffer, tmpdir;
  std::vector<size_t> runs;
  std::set<size_t> received;
};

Worker spawn_worker(const Plan& plan, std::vector<size_t> runs) {
  Worker w;
  w.runs = std::move(runs);
  std::string t = (fs::temp_directory_path() / "sliverkit-sigma0-XXXXXX").string();
  if (!mkdtemp(t.data())) throw std::runtime_error("cannot create a temporary directory like " + t);
  w.tmpdir = t;
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error("pipe() failed");
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork() failed");
  if (pid == 0) {
    close(fd[0]);
    int code = 0;
    try {
      work(plan, w.runs, fd[1], w.tmpdir);
    } catch (const std::exception& e) {
      std::cerr << "sliverkit sigma0: worker: " << e.what() << std::endl;
      code = 4;
    }
    close(fd[1]);
    _exit(code);
  }
  close(fd[1]);
  w.fd = fd[0];
  w.pid = pid;
  return w;
}

/// --jobs 0: the cores this process may run on; divided among the ranks of this node unless
/// the launcher bound each rank to its own cores (Open MPI's mpirun binds to cores at -np 2).
size_t default_jobs(const studies::sigma0_mpi::Session& mpi) {
  cpu_set_t set;
  CPU_ZERO(&set);
  long usable = sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : 0;
  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  if (usable <= 0) usable = online > 0 ? online : 1;
  if (online > 0 && usable < online) return static_cast<size_t>(usable);  // bound: use what we were given
  return static_cast<size_t>(std::max<long>(1, usable / std::max(1, mpi.local_size())));
}

/// A status that says the run was killed from outside (an interrupted sweep): --resume redoes it.
bool killed_from_outside(const std::string& status) {
  for (const char* s : {"signal 1 ", "signal 2 ", "signal 9 ", "signal 15 "})
    if (status.find(std::string("crashed with ") + s) != std::string::npos) return true;
  return false;
}

int sweep(const Plan& plan, const studies::sigma0_mpi::Session& mpi) {
  const auto& o = plan.o;
  const bool root = mpi.rank() == 0;
  const auto t_all = std::chrono::steady_clock::now();
  const std::string csv_path = o.out + "/sigma0.csv";
  Csv csv;
  csv.git_revision = SLIVERKIT_GIT_REVISION;
  csv.command = plan.command;
  std::map<size_t, Row> rows;  // rank 0: every row so far, by run index
  std::string resumed_text;    // the run indices rank 0 resumed from the CSV, to every rank
  if (root) {
    std::error_code ec;
    fs::create_directories(o.out, ec);
    if (ec) throw InputError("--out " + o.out + ": " + ec.message());
    if (o.resume && fs::exists(csv_path)) {
      const Csv old = read_csv(csv_path);
      if (old.command != plan.command)
        throw InputError("--resume: " + csv_path + " was written by another sweep: '" + old.command + "'");
      std::map<std::string, size_t> index;
      for (size_t i = 0; i < plan.runs.size(); ++i) {
        const Row k = key_row(plan, plan.runs[i]);
        index[run_key(k.at("rho0_target"), k.at("n"), k.at("generator"), k.at("seed"), k.at("omega0"), k.at("order"),
                      k.at("criterion"))] = i;
      }
      for (const auto& r : old.rows) {
        const auto it = index.find(run_key(r.at("rho0_target"), r.at("n"), r.at("generator"), r.at("seed"),
                                           r.at("omega0"), r.at("order"), r.at("criterion")));
        if (it == index.end())
          throw InputError("--resume: " + csv_path + " has a row that is not a run of this sweep (rho0 " +
                           r.at("rho0_target") + ", omega0 " + r.at("omega0") + ", n " + r.at("n") + ", seed " +
                           r.at("seed") + ")");
        if (!killed_from_outside(r.at("status"))) rows.emplace(it->second, r);
      }
    }
    for (const auto& [i, r] : rows) resumed_text += std::to_string(i) + ",";
    csv.rows.clear();
    for (const auto& [i, r] : rows) csv.rows.push_back(r);
    write_file_atomically(csv_path, format_csv(csv));
  }
  mpi.broadcast(resumed_text);
  std::set<size_t> resumed;
  for (const auto& s : split(resumed_text, ','))
    if (!s.empty()) resumed.insert(std::stoul(s));
  std::vector<size_t> todo;
  for (size_t i = 0; i < plan.runs.size(); ++i)
    if (!resumed.count(i)) todo.push_back(i);

  // Static sharding, two levels: the t-th run to do goes to rank t mod K, and the u-th run of
  // a rank to its local worker u mod J.  Each worker refines the point sets of its runs.
  const size_t nranks = static_cast<size_t>(mpi.size()), rank = static_cast<size_t>(mpi.rank());
  std::vector<std::vector<size_t>> of_rank(nranks);
  for (size_t t = 0; t < todo.size(); ++t) of_rank[t % nranks].push_back(todo[t]);
  const std::vector<size_t>& mine = of_rank[rank];
  const size_t jobs = std::max<size_t>(1, std::min(o.jobs ? o.jobs : default_jobs(mpi), mine.size()));
  std::vector<Worker> workers;
  for (size_t j = 0; j < jobs && j < mine.size(); ++j) {
    std::vector<size_t> share;
    for (size_t u = j; u < mine.size(); u += jobs) share.push_back(mine[u]);
    workers.push_back(spawn_worker(plan, std::move(share)));
  }

  const size_t total = plan.runs.size();
  auto last_write = std::chrono::steady_clock::now();
  const auto store = [&](const std::string& line) {  // rank 0: one finished run
    const size_t tab = line.find('\t');
    if (tab == std::string::npos) throw std::runtime_error("sigma0: malformed row line from a worker");
    const size_t idx = std::stoul(line.substr(0, tab));
    std::string text = line.substr(tab + 1);
    if (!text.empty() && text.back() == '\n') text.pop_back();
    const auto cells = split(text, ',');
    if (idx >= total || cells.size() != kColumns.size() || rows.count(idx))
      throw std::runtime_error("sigma0: bad or duplicate row " + std::to_string(idx) + " from a worker");
    Row r;
    for (size_t c = 0; c < kColumns.size(); ++c) r[kColumns[c]] = cells[c];
    rows.emplace(idx, r);
    if (!o.quiet)
      std::cerr << "sigma0: " << rows.size() << "/" << total << " rho0 " << r["rho0_target"] << " n " << r["n"] << " ("
                << r["vertices"] << " vertices) seed " << r["seed"] << " omega0 " << r["omega0"] << " " << r["order"]
                << " " << r["criterion"] << ": " << (r["status"] == "ok" ? "sigma0 " + r["min_sigma_after"] : r["status"])
                << " [" << fmt("%.0f", since(t_all)) << " s]" << std::endl;
    if (since(last_write) >= 2.0) {  // the finished rows survive an interruption (--resume)
      csv.rows.clear();
      for (const auto& [i, row] : rows) csv.rows.push_back(row);
      write_file_atomically(csv_path, format_csv(csv));
      last_write = std::chrono::steady_clock::now();
    }
  };
  const auto deliver = [&](const std::string& line) { root ? store(line) : mpi.send_to_root(line); };

  // Rank 0 runs until it has every row and every other rank's end marker (an empty line,
  // sent synchronously after that rank's last row; MPI keeps the order of one sender's lines).
  size_t open = workers.size(), ranks_done = 1;
  while (open > 0 || (root && (rows.size() < total || ranks_done < nranks))) {
    std::vector<pollfd> pfds;
    std::vector<Worker*> polled;
    for (auto& w : workers)
      if (w.fd >= 0) pfds.push_back({w.fd, POLLIN, 0}), polled.push_back(&w);
    const int timeout_ms = nranks > 1 || pfds.empty() ? 20 : -1;
    const int ready = poll(pfds.data(), pfds.size(), timeout_ms);
    if (ready < 0 && errno != EINTR) throw std::runtime_error("poll() failed");
    for (size_t i = 0; ready > 0 && i < pfds.size(); ++i) {
      if (!(pfds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Worker& w = *polled[i];
      char buf[65536];
      const ssize_t got = read(w.fd, buf, sizeof buf);
      if (got < 0 && errno == EINTR) continue;
      if (got > 0) {
        w.buffer.append(buf, static_cast<size_t>(got));
        for (size_t nl; (nl = w.buffer.find('\n')) != std::string::npos;) {
          const std::string line = w.buffer.substr(0, nl + 1);
          w.buffer.erase(0, nl + 1);
          w.received.insert(std::stoul(line.substr(0, line.find('\t'))));
          deliver(line);
        }
        continue;
      }
      // The worker is done (or died): every run of its share not received is a failed row.
      close(w.fd);
      w.fd = -1;
      --open;
      int status = 0;
      waitpid(w.pid, &status, 0);
      std::error_code ec;
      fs::remove_all(w.tmpdir, ec);
      const std::string why = WIFSIGNALED(status) ? "crashed with signal " + std::to_string(WTERMSIG(status))
                                                  : "exited with code " + std::to_string(WEXITSTATUS(status));
      for (const size_t idx : w.runs)
        if (!w.received.count(idx)) {
          Row r = key_row(plan, plan.runs[idx]);
          r["status"] = sanitize("failed:the worker process " + why + " (refinement or bookkeeping) before this run");
          deliver(std::to_string(idx) + "\t" + csv_line(r));
        }
    }
    if (root) {
      std::string line;
      while (mpi.try_receive(line)) line.empty() ? void(++ranks_done) : store(line);
    }
  }
  mpi.done_to_root();
  if (root) {
    csv.rows.clear();
    for (const auto& [i, r] : rows) csv.rows.push_back(r);
    write_file_atomically(csv_path, format_csv(csv));
    write_report(o.out, csv);
    size_t failures = 0;
    for (const auto& r : csv.rows) failures += r.at("status") != "ok";
    std::cout << "sliverkit sigma0: " << csv.rows.size() << " runs (" << failures << " failed, " << resumed.size()
              << " resumed) in " << fmt("%.1f", since(t_all)) << " s on " << nranks << " rank" << (nranks > 1 ? "s" : "")
              << " x " << jobs << " job" << (jobs > 1 ? "s" : "") << "; written " << csv_path << ", " << o.out
              << "/summary.json, " << o.out << "/report.md and the figures\n";
  }
  return 0;
}

int run_sweep(const Sigma0Options& o) {
  const Plan plan = make_plan(o);  // bad input: exit 2 on every rank, before MPI starts
  studies::sigma0_mpi::Session mpi;
  if (mpi.size() == 1) return sweep(plan, mpi);
  try {
    return sweep(plan, mpi);
  } catch (const std::exception& e) {  // one rank's error must not leave the others waiting
    std::cerr << "sliverkit: error: rank " << mpi.rank() << ": " << e.what() << std::endl;
    mpi.abort(2);
    throw;
  }
}

CommandRegistrar reg{
    "sigma0",
    "the empirical sigma0 study (theory paper, Section 8): a sweep over rho0, omega0, n, order, criterion, seeds",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<Sigma0Options>();
      sub.add_option("--rho0", o->rho0, "comma list of refinement targets (Ratio Property [rho0])")->capture_default_str();
      sub.add_option("--omega0", o->omega0, "comma list of Weight Property parameters in (0, 1/2)")->capture_default_str();
      sub.add_option("--n", o->n, "comma list of initial point counts (before refinement)")->capture_default_str();
      sub.add_option("--generator", o->generator, "uniform | jittered | bcc")->capture_default_str();
      sub.add_option("--order", o->order, "comma list of vertex orders: input, random, worst-first")->capture_default_str();
      sub.add_option("--criterion", o->criterion, "comma list of criteria: sigma, zeta")->capture_default_str();
      sub.add_option("--seeds", o->seeds, "K seeds per cell: seed-base .. seed-base+K-1")->capture_default_str();
      sub.add_option("--seed-base", o->seed_base, "first seed")->capture_default_str();
      sub.add_option("--check", o->check, "exact | cross | none (the pipeline's decision check)")->capture_default_str();
      sub.add_flag("--pair-n-rho0", o->pair_n_rho0,
                   "zip --n with --rho0 (the i-th n goes with the i-th rho0, for comparable vertex counts) instead of "
                   "the cross product");
      sub.add_option("--out", o->out, "output directory (sigma0.csv, summary.json, report.md, PNGs)")->capture_default_str();
      sub.add_option("--report-only", o->report_only,
                     "regenerate summary.json, report.md and the figures of DIR from DIR/sigma0.csv; no runs");
      sub.add_flag("--quiet", o->quiet, "no progress on stderr");
      sub.add_option("--jobs", o->jobs,
                     "local worker processes (per MPI rank); 0: the cores this process may run on, shared by the "
                     "ranks of a node unless the launcher bound them")
          ->capture_default_str();
      sub.add_flag("--resume", o->resume,
                   "keep the finished rows of an existing OUT/sigma0.csv of the same sweep and run only the others");
      return [o] {
        if (!o->report_only.empty()) {
          write_report(o->report_only, read_csv(o->report_only + "/sigma0.csv"));
          std::cout << "sliverkit sigma0: report regenerated from " << o->report_only << "/sigma0.csv\n";
          return 0;
        }
        return run_sweep(*o);
      };
    }};

}  // namespace
}  // namespace sliverkit::cli
