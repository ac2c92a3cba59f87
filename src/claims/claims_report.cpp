// SPDX-License-Identifier: MIT
#include "claims/claims_report.hpp"

#include "claims/runner.hpp"
#include "constants/parameters.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace sliverkit::claims {
namespace {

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

}  // namespace

std::string render_claim_list() {
  std::ostringstream os;
  for (const auto& c : claim_checks()) {
    os << "Claim " << c.number << ": " << c.title << "\n";
    for (const auto& s : c.steps)
      os << "  " << (s.role == StepRole::conclusion ? "[conclusion] " : "[step] ") << s.id << ": " << s.statement
         << "\n";
  }
  return os.str();
}

ClaimsReport claims_report(const ClaimsReportOptions& o) {
  std::ostringstream text;
  nlohmann::json jclaims = nlohmann::json::array();
  text << "sliverkit claims: seed " << o.seed << ", " << o.samples << " samples per (rho0, omega0), grid "
       << o.grid.size() << " points (rho0 in {" << o.rho0_text << "}, omega0 in {" << o.omega0_text << "})\n";
  for (const ClaimCheck* c : o.checks) {
    const ClaimRun run = run_claim(*c, o.grid, o.samples, o.seed);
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
        for (const Context& ctx : o.grid) {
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
  nlohmann::json j{{"seed", o.seed}, {"samples_per_point", o.samples}, {"rho0", o.rho0_text},
                   {"omega0", o.omega0_text}, {"claims", jclaims}};
  if (o.search) j["iterations"] = o.iterations;
  return {text.str(), j};
}

}  // namespace sliverkit::claims
