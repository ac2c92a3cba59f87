// SPDX-License-Identifier: MIT
// `sliverkit claims`: mechanical checks of the paper's Claims (issue 6: 1-5, 12-14; later
// families register in src/claims/registry.cpp and appear here without changes).  For each
// claim and each step of its proof: configurations tried, verdicts, the supremum of
// LHS/RHS, a shrunk exact counterexample when violated; with --search the adversarial
// tightness search.  Output is a function of the options only (timing only with --timing).
#include "claims/claim_check.hpp"
#include "claims/empirical_report.hpp"
#include "claims/runner.hpp"
#include "cli/command.hpp"
#include "constants/parameters.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

namespace sliverkit::cli {
namespace {

using namespace sliverkit::claims;

struct ClaimsOptions {
  std::vector<int> claims;
  bool all = false, search = false, json = false, timing = false, list = false;
  long samples = 1000;
  long iterations = 3000;
  std::uint64_t seed = 1;
  std::string rho0 = "0.75,1,2", omega0 = "0.1,0.3,0.45";
  std::string out;
  // --empirical: proofs/EMPIRICAL.md (issue 7)
  bool empirical = false, params_given = false;
  size_t table_n = 10000;
  std::string trend, plots;
  int assignments = 8, claim6_samples = 4;
};

std::vector<Exact> parse_list(const std::string& text, const std::string& what) {
  std::vector<Exact> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      v.push_back(constants::parse_decimal(item, what));
    } catch (const constants::ParameterError& e) {
      throw InputError(e.what());
    }
  }
  if (v.empty()) throw InputError(what + ": empty list");
  return v;
}

nlohmann::json ratio_json(double l) {
  if (std::isfinite(l) && l > -300 && l < 300) return std::pow(10.0, l);
  if (l == -std::numeric_limits<double>::infinity()) return 0.0;
  return nullptr;
}
nlohmann::json log_json(double l) {
  if (std::isfinite(l)) return l;
  return l > 0 ? nlohmann::json("inf") : nlohmann::json("-inf");
}

std::string fmt_params(const Exact& r, const Exact& w) {
  return "rho0=" + constants::format_decimal(r) + " omega0=" + constants::format_decimal(w);
}

/// `--empirical`: the report of Claims 6-11 and the Sliver Theorem on real triangulations,
/// the markdown on stdout (and --out), the PNGs into --plots.
int run_empirical(const ClaimsOptions& o) {
  EmpiricalOptions e;
  if (o.params_given) {
    e.configs.clear();
    for (const Exact& r : parse_list(o.rho0, "--rho0"))
      for (const Exact& w : parse_list(o.omega0, "--omega0")) {
        try {
          constants::check_parameters(r, w);
        } catch (const constants::ParameterError& err) {
          throw InputError(err.what());
        }
        e.configs.push_back({r, w});
      }
  }
  if (o.table_n < 10) throw InputError("--table-n must be at least 10, got " + std::to_string(o.table_n));
  if (o.assignments < 1) throw InputError("--assignments must be positive, got " + std::to_string(o.assignments));
  if (o.claim6_samples < 0) throw InputError("--claim6-samples must be >= 0");
  e.n = o.table_n;
  if (!o.trend.empty())
    for (const Exact& t : parse_list(o.trend, "--trend")) {
      if (t.get_den() != 1 || t < 10) throw InputError("--trend: sizes must be integers >= 10");
      e.trend.push_back(static_cast<size_t>(t.get_d()));
    }
  e.seed = o.seed;
  e.random_assignments = o.assignments;
  e.claim6_samples = o.claim6_samples;
  e.timing = o.timing;
  e.plots = !o.plots.empty();
  namespace fs = std::filesystem;
  if (e.plots) {
    const fs::path base = o.out.empty() ? fs::current_path() : fs::absolute(o.out).parent_path();
    std::string link = fs::absolute(o.plots).lexically_normal().lexically_relative(base.lexically_normal()).string();
    e.plot_link = link.empty() || link == "." ? "" : link + "/";
  }
  const EmpiricalReport rep = empirical_report(e);
  if (e.plots) {
    fs::create_directories(o.plots);
    for (const auto& [name, png] : rep.pngs) write_file_atomically((fs::path(o.plots) / name).string(), png);
  }
  if (!o.out.empty()) write_file_atomically(o.out, rep.markdown);
  std::cout << rep.markdown;
  return 0;
}

int run_claims(const ClaimsOptions& o) {
  if (o.empirical) return run_empirical(o);
  if (o.list) {
    for (const auto& c : claim_checks()) {
      std::cout << "Claim " << c.number << ": " << c.title << "\n";
      for (const auto& s : c.steps)
        std::cout << "  " << (s.role == StepRole::conclusion ? "[conclusion] " : "[step] ") << s.id << ": "
                  << s.statement << "\n";
    }
    return 0;
  }
  if (o.all == !o.claims.empty()) throw InputError("claims: give exactly one of --claim N or --all");
  if (o.samples <= 0) throw InputError("--samples must be positive, got " + std::to_string(o.samples));
  if (o.iterations <= 0) throw InputError("--iterations must be positive, got " + std::to_string(o.iterations));
  std::vector<const ClaimCheck*> selected;
  if (o.all) {
    for (const auto& c : claim_checks()) selected.push_back(&c);
  } else {
    for (int n : o.claims) {
      const ClaimCheck* c = find_claim_check(n);
      if (!c) {
        std::string known;
        for (const auto& k : claim_checks()) known += (known.empty() ? "" : ", ") + std::to_string(k.number);
        throw InputError("--claim: no check registered for claim " + std::to_string(n) + " (known: " + known + ")");
      }
      selected.push_back(c);
    }
  }
  std::vector<Context> grid;
  for (const Exact& r : parse_list(o.rho0, "--rho0"))
    for (const Exact& w : parse_list(o.omega0, "--omega0")) {
      try {
        grid.push_back(make_context(r, w));
      } catch (const constants::ParameterError& e) {
        throw InputError(e.what());
      }
    }

  std::ostringstream text;
  nlohmann::json jclaims = nlohmann::json::array();
  text << "sliverkit claims: seed " << o.seed << ", " << o.samples << " samples per (rho0, omega0), grid "
       << grid.size() << " points (rho0 in {" << o.rho0 << "}, omega0 in {" << o.omega0 << "})\n";
  for (const ClaimCheck* c : selected) {
    const ClaimRun run = run_claim(*c, grid, o.samples, o.seed);
    const std::string status = claim_status(*c, run);
    const double sup = claim_sup_log10_ratio(*c, run);
    const long viol = claim_violations(*c, run);
    text << "\nClaim " << c->number << " (" << c->title << "): " << status << "\n  " << c->statement
         << "\n  samples " << run.samples << " (rejected by hypotheses: " << run.rejected << ")";
    if (o.timing) {
      char b[64];
      std::snprintf(b, sizeof b, ", %.3f s", run.seconds);
      text << b;
    }
    text << "\n";
    char head[200];
    std::snprintf(head, sizeof head, "  %-26s %-10s %8s %8s %8s %8s  %-14s %s\n", "step", "role", "held",
                  "violated", "undecid.", "n/a", "sup LHS/RHS", "status");
    text << head;
    nlohmann::json jsteps = nlohmann::json::array();
    for (size_t s = 0; s < c->steps.size(); ++s) {
      const auto& spec = c->steps[s];
      const auto& t = run.steps[s];
      const std::string st = step_status(spec, t);
      char line[400];
      std::snprintf(line, sizeof line, "  %-26s %-10s %8ld %8ld %8ld %8ld  %-14s %s\n", spec.id.c_str(),
                    spec.role == StepRole::conclusion ? "conclusion" : "step", t.held, t.violated, t.undecided,
                    t.not_applicable, format_ratio(t.sup_log10_ratio).c_str(), st.c_str());
      text << line;
      nlohmann::json js{{"id", spec.id},
                        {"statement", spec.statement},
                        {"kind", spec.kind == StepKind::identity ? "identity" : "inequality"},
                        {"role", spec.role == StepRole::conclusion ? "conclusion" : "step"},
                        {"held", t.held},
                        {"violations", t.violated},
                        {"undecided", t.undecided},
                        {"not_applicable", t.not_applicable},
                        {"sup_ratio", ratio_json(t.sup_log10_ratio)},
                        {"log10_sup_ratio", log_json(t.sup_log10_ratio)},
                        {"status", st}};
      if (!spec.needs.empty()) js["needs"] = spec.needs;
      if (t.worst && std::isfinite(t.sup_log10_ratio))
        js["sup_at"] = {{"rho0", constants::format_decimal(t.sup_rho0)},
                        {"omega0", constants::format_decimal(t.sup_omega0)},
                        {"configuration", to_string(*t.worst)}};
      if (t.counterexample) {
        const std::string cx = to_string(*t.counterexample);
        js["counterexample"] = {{"rho0", constants::format_decimal(t.cx_rho0)},
                                {"omega0", constants::format_decimal(t.cx_omega0)},
                                {"configuration", cx}};
        const std::string shown = cx.size() > 600 ? cx.substr(0, 600) + "... (" + std::to_string(cx.size()) + " chars; see --json)" : cx;
        text << "      counterexample (" << fmt_params(t.cx_rho0, t.cx_omega0) << "): " << shown << "\n";
      }
      if (!spec.needs.empty()) text << "      needs: " << spec.needs << "\n";
      jsteps.push_back(js);
    }
    nlohmann::json jc{{"claim", c->number},
                      {"title", c->title},
                      {"statement", c->statement},
                      {"hypotheses", c->hypotheses},
                      {"samples", run.samples},
                      {"rejected", run.rejected},
                      {"violations", viol},
                      {"sup_ratio", ratio_json(sup)},
                      {"log10_sup_ratio", log_json(sup)},
                      {"status", status},
                      {"steps", jsteps}};
    if (o.timing) jc["seconds"] = run.seconds;
    if (o.search) {
      nlohmann::json jsearch = nlohmann::json::array();
      if (!c->layout.searchable) {
        text << "  search: not applicable (identities only)\n";
      }
      for (size_t s = 0; s < c->steps.size() && c->layout.searchable; ++s) {
        const auto& spec = c->steps[s];
        if (spec.role != StepRole::conclusion || spec.kind != StepKind::inequality) continue;
        if (spec.id == "given_claim7") continue;  // the same ratio as as_printed
        for (const Context& ctx : grid) {
          const SearchResult r = search_bound(*c, ctx, static_cast<int>(s), o.seed, o.iterations);
          char line[300];
          std::snprintf(line, sizeof line, "  search %-14s %-28s sup LHS/RHS %-14s (%s, %ld evaluations)\n",
                        spec.id.c_str(), fmt_params(ctx.rho0, ctx.omega0).c_str(),
                        format_ratio(r.best_log10_ratio).c_str(), to_string(r.verdict).c_str(), r.evaluations);
          text << line;
          nlohmann::json jr{{"bound", spec.id},
                            {"rho0", constants::format_decimal(ctx.rho0)},
                            {"omega0", constants::format_decimal(ctx.omega0)},
                            {"sup_ratio", ratio_json(r.best_log10_ratio)},
                            {"log10_sup_ratio", log_json(r.best_log10_ratio)},
                            {"verdict", to_string(r.verdict)},
                            {"evaluations", r.evaluations}};
          if (r.best) {
            jr["configuration"] = to_string(*r.best);
            text << "      at " << to_string(*r.best) << "\n";
          }
          jsearch.push_back(jr);
        }
      }
      jc["search"] = jsearch;
    }
    jclaims.push_back(jc);
  }
  std::string result;
  if (o.json) {
    nlohmann::json j{{"seed", o.seed}, {"samples_per_point", o.samples}, {"rho0", o.rho0}, {"omega0", o.omega0},
                     {"claims", jclaims}};
    if (o.search) j["iterations"] = o.iterations;
    result = j.dump(2) + "\n";
  } else {
    result = text.str();
  }
  if (!o.out.empty()) write_file_atomically(o.out, result);
  std::cout << result;
  return 0;
}

CommandRegistrar reg{
    "claims", "mechanical checks of the paper's Claims: every proof step, exact, with tightness search",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<ClaimsOptions>();
      sub.add_option("--claim", o->claims, "claim number (repeatable)");
      sub.add_flag("--all", o->all, "every registered claim");
      sub.add_option("--samples", o->samples, "configurations per (rho0, omega0) grid point")->capture_default_str();
      sub.add_option("--seed", o->seed, "seed of the samplers and the search")->capture_default_str();
      sub.add_flag("--search", o->search, "adversarial search for sup LHS/RHS of every bound");
      sub.add_option("--iterations", o->iterations, "search evaluations per bound and grid point")
          ->capture_default_str();
      auto* r = sub.add_option("--rho0", o->rho0, "comma-separated Ratio Property parameters (exact decimals)")
                    ->capture_default_str();
      auto* w = sub.add_option("--omega0", o->omega0, "comma-separated Weight Property parameters in (0, 1/2)")
                    ->capture_default_str();
      sub.add_flag("--json", o->json, "machine-readable output");
      sub.add_flag("--timing", o->timing, "include run times (the output is then not byte-reproducible)");
      sub.add_flag("--list", o->list, "list the registered claims and their steps");
      sub.add_option("--out", o->out, "also write the output to this file (atomically)");
      sub.add_flag("--empirical", o->empirical,
                   "Claims 6-11 and the Sliver Theorem on real triangulations: the report proofs/EMPIRICAL.md "
                   "(rho0 1 and 2, omega0 0.45 unless --rho0/--omega0 are given)");
      sub.add_option("--table-n", o->table_n, "--empirical: |S0| (about) of the full sections")->capture_default_str();
      sub.add_option("--trend", o->trend, "--empirical: comma-separated further |S0| for the trend table");
      sub.add_option("--assignments", o->assignments, "--empirical: random admissible weight assignments")
          ->capture_default_str();
      sub.add_option("--claim6-samples", o->claim6_samples, "--empirical: random points of each Voronoi cell (Claim 6)")
          ->capture_default_str();
      sub.add_option("--plots", o->plots, "--empirical: write the distribution plots (PNG, gnuplot) into this directory");
      return [o, r, w] {
        o->params_given = r->count() > 0 || w->count() > 0;
        return run_claims(*o);
      };
    }};

}  // namespace
}  // namespace sliverkit::cli
