// SPDX-License-Identifier: MIT
#include "claims/claims_report.hpp"

#include "claims/closed_forms.hpp"
#include "claims/runner.hpp"
#include "claims/status.hpp"
#include "constants/parameters.hpp"
#include "geometry/enum_names.hpp"

#include <algorithm>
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

/// A ratio only where something was measured (not_exercised: none, no sentinel).
nlohmann::json measured_ratio_json(const Tally& t) { return t.evaluated() > 0 ? ratio_json(t.sup_log10_ratio) : nullptr; }
nlohmann::json measured_log_json(const Tally& t) { return t.evaluated() > 0 ? log_json(t.sup_log10_ratio) : nullptr; }

/// The status of the search's best configuration: a tally of that one sample.
ClaimStatus search_status(const ClaimCheck& c, const SearchResult& r) {
  Tally t;
  switch (r.verdict) {
    case Verdict::held: ++t.held; break;
    case Verdict::violated: ++t.violated; break;
    case Verdict::undecided: ++t.undecided; break;
    case Verdict::not_applicable: ++t.not_applicable; break;
  }
  if (r.verdict != Verdict::not_applicable) t.sup_log10_ratio = r.best_log10_ratio;
  return decide_status(t, false, c.approximation);
}

const char* side_name(Approximation::Side s) {
  using Side = Approximation::Side;
  static constexpr std::array<geometry::EnumName<Side>, 3> kNames{
      {{Side::exact, "exact"}, {Side::lower_bound, "lower_bound"}, {Side::upper_bound, "upper_bound"}}};
  return geometry::name_of(kNames, s);
}

/// One step's tally and status as JSON (the `steps` rows of `claims --json`, and `--errata`).
nlohmann::json step_json(const StepSpec& spec, const StepTally& t, const ClaimStatus& st) {
  nlohmann::json js{{"id", spec.id},
                    {"statement", spec.statement},
                    {"kind", spec.kind == StepKind::identity ? "identity" : "inequality"},
                    {"role", to_string(spec.role)},
                    {"held", t.held},
                    {"violations", t.violated},
                    {"undecided", t.undecided},
                    {"not_applicable", t.not_applicable},
                    {"sup_ratio", measured_ratio_json(t)},
                    {"log10_sup_ratio", measured_log_json(t)},
                    {"status", to_string(st.status)},
                    {"status_detail", st.detail}};
  if (!spec.needs.empty()) js["needs"] = spec.needs;
  if (!spec.erratum.empty()) js["erratum"] = spec.erratum;
  if (t.worst && std::isfinite(t.sup_log10_ratio))
    js["sup_at"] = {{"rho0", constants::format_decimal(t.sup_rho0)},
                    {"omega0", constants::format_decimal(t.sup_omega0)},
                    {"configuration", to_string(*t.worst)}};
  if (t.counterexample)
    js["counterexample"] = {{"rho0", constants::format_decimal(t.cx_rho0)},
                            {"omega0", constants::format_decimal(t.cx_omega0)},
                            {"configuration", to_string(*t.counterexample)}};
  return js;
}

/// A counterexample for the text report: at most 600 characters (the whole one is in --json).
std::string shown_configuration(const Configuration& c) {
  const std::string cx = to_string(c);
  return cx.size() > 600 ? cx.substr(0, 600) + "... (" + std::to_string(cx.size()) + " chars; see --json)" : cx;
}

/// `claims --errata`: per repair step of each check, its verdicts and status, the claim's
/// conclusions beside it (a repair serves the conclusion it closes the proof of).
ClaimsReport errata_report(const ClaimsReportOptions& o) {
  std::ostringstream text;
  nlohmann::json jrows = nlohmann::json::array();
  text << "sliverkit claims --errata: the repairs of paper-constants/ERRATA.md as checked steps; seed " << o.seed
       << ", " << o.samples << " samples per (rho0, omega0), grid rho0 in {" << o.rho0_text << "}, omega0 in {"
       << o.omega0_text << "}\n";
  for (const ClaimCheck* c : o.checks) {
    if (!has_repairs(*c)) continue;
    const ClaimRun run = run_claim(*c, o.grid, o.samples, o.seed);
    const ClaimStatus status = claim_status(*c, run);
    text << "\nClaim " << c->number << " (" << c->title << "): " << status.text() << "; samples " << run.samples
         << " (rejected by hypotheses: " << run.rejected << ")\n";
    for (size_t s = 0; s < c->steps.size(); ++s) {
      const StepSpec& spec = c->steps[s];
      if (spec.role != StepRole::repair) continue;
      const StepTally& t = run.steps[s];
      const ClaimStatus st = step_status(*c, s, run);
      text << "  " << spec.erratum << " " << spec.id << ": " << spec.statement << "\n    " << st.text() << "; held "
           << t.held << ", violated " << t.violated << ", undecided " << t.undecided << ", n/a " << t.not_applicable;
      if (t.evaluated() > 0) text << "; sup LHS/RHS " << format_ratio(t.sup_log10_ratio);
      if (t.worst && std::isfinite(t.sup_log10_ratio)) text << " at " << fmt_params(t.sup_rho0, t.sup_omega0);
      text << "\n";
      if (t.counterexample)
        text << "    counterexample (" << fmt_params(t.cx_rho0, t.cx_omega0)
             << "): " << shown_configuration(*t.counterexample) << "\n";
      nlohmann::json row = step_json(spec, t, st);
      row["claim"] = c->number;
      row["claim_status"] = to_string(status.status);
      row["claim_status_detail"] = status.detail;
      row["samples"] = run.samples;
      row["rejected"] = run.rejected;
      jrows.push_back(row);
    }
  }
  nlohmann::json j{{"seed", o.seed},         {"samples_per_point", o.samples}, {"rho0", o.rho0_text},
                   {"omega0", o.omega0_text}, {"tight_ratio", kTightRatio},    {"repairs", jrows}};
  return {text.str(), j};
}

}  // namespace

bool has_repairs(const ClaimCheck& check) {
  return std::any_of(check.steps.begin(), check.steps.end(),
                     [](const StepSpec& s) { return s.role == StepRole::repair; });
}

std::string render_claim_list() {
  std::ostringstream os;
  for (const auto& c : claim_checks()) {
    os << "Claim " << c.number << ": " << c.title << "\n";
    for (const auto& s : c.steps)
      os << "  [" << role_label(s) << "] " << s.id << ": " << s.statement
         << "\n";
  }
  return os.str();
}

ClaimsReport claims_report(const ClaimsReportOptions& o) {
  if (o.errata) return errata_report(o);
  std::ostringstream text;
  nlohmann::json jclaims = nlohmann::json::array();
  text << "sliverkit claims: seed " << o.seed << ", " << o.samples << " samples per (rho0, omega0), grid "
       << o.grid.size() << " points (rho0 in {" << o.rho0_text << "}, omega0 in {" << o.omega0_text << "})\n"
       << "statuses: held_tight if sup LHS/RHS >= " << kTightRatio << ", held_loose below; identity_verified: LHS = RHS "
          "on every sample; not_exercised: no sample met the hypothesis; vacuous: also met by a baseline without the "
          "claim's mechanism; bound_only: measured on an under- or over-approximation\n";
  for (const ClaimCheck* c : o.checks) {
    const ClaimRun run = run_claim(*c, o.grid, o.samples, o.seed);
    const ClaimStatus status = claim_status(*c, run);
    Tally conclusions;  // over the conclusions: measured at all, and their supremum
    for (size_t s = 0; s < c->steps.size(); ++s)
      if (c->steps[s].role == StepRole::conclusion) {
        conclusions.held += run.steps[s].evaluated();
        conclusions.sup_log10_ratio = std::max(conclusions.sup_log10_ratio, run.steps[s].sup_log10_ratio);
      }
    const long viol = claim_violations(*c, run);
    text << "\nClaim " << c->number << " (" << c->title << "): " << status.text() << "\n  " << c->statement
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
      const ClaimStatus st = step_status(*c, s, run);
      char line[400];
      std::snprintf(line, sizeof line, "  %-26s %-10s %8ld %8ld %8ld %8ld  %-14s %s\n", spec.id.c_str(),
                    role_label(spec).c_str(), t.held, t.violated, t.undecided,
                    t.not_applicable, t.evaluated() > 0 ? format_ratio(t.sup_log10_ratio).c_str() : "-",
                    to_string(st.status).c_str());
      text << line;
      // Issue 15: no maximum over the (rho0, omega0) grid without its argument.
      if (t.worst && std::isfinite(t.sup_log10_ratio))
        text << "      sup at " << fmt_params(t.sup_rho0, t.sup_omega0) << "\n";
      nlohmann::json js = step_json(spec, t, st);
      if (t.counterexample)
        text << "      counterexample (" << fmt_params(t.cx_rho0, t.cx_omega0)
             << "): " << shown_configuration(*t.counterexample) << "\n";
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
                      {"sup_ratio", measured_ratio_json(conclusions)},
                      {"log10_sup_ratio", measured_log_json(conclusions)},
                      {"status", to_string(status.status)},
                      {"status_detail", status.detail},
                      {"steps", jsteps}};
    if (c->approximation.side != Approximation::Side::exact)
      jc["approximation"] = {{"side", side_name(c->approximation.side)}, {"what", c->approximation.what}};
    if (c->baseline) {
      const Tally& b = run.baseline_conclusions;
      const std::string extreme = baseline_extremes(*c, run);
      jc["baseline"] = {{"name", c->baseline->name},   {"samples", run.baseline_samples},
                        {"rejected", run.baseline_rejected}, {"held", b.held},
                        {"violations", b.violated},     {"undecided", b.undecided},
                        {"not_applicable", b.not_applicable}, {"log10_sup_ratio", measured_log_json(b)},
                        {"extreme", extreme}};
      text << "  baseline " << c->baseline->name << ": " << run.baseline_samples << " samples, conclusions held on "
           << b.held << ", violated on " << b.violated << ", undecided on " << b.undecided
           << (extreme.empty() ? "" : "; " + extreme) << "\n";
    }
    if (o.timing) jc["seconds"] = run.seconds;
    if (o.search) {
      nlohmann::json jsearch = nlohmann::json::array();
      if (!c->layout.searchable) {
        text << "  search: not applicable (identities only)\n";
      }
      for (size_t s = 0; s < c->steps.size() && c->layout.searchable; ++s) {
        const auto& spec = c->steps[s];
        if (spec.kind != StepKind::inequality) continue;
        if (spec.id == "given_claim7") continue;  // the same ratio as as_printed
        // Conclusions, and the steps whose supremum is known in closed form (closed_forms.hpp).
        const bool has_form = std::any_of(o.grid.begin(), o.grid.end(), [&](const Context& ctx) {
          return closed_form(c->number, spec.id, ctx.rho0, ctx.omega0).has_value();
        });
        if (spec.role != StepRole::conclusion && !has_form) continue;
        for (const Context& ctx : o.grid) {
          const SearchResult r = search_bound(*c, ctx, static_cast<int>(s), o.seed, o.iterations);
          const ClaimStatus rs = search_status(*c, r);
          const auto form = closed_form(c->number, spec.id, ctx.rho0, ctx.omega0);
          char line[300];
          std::snprintf(line, sizeof line, "  search %-16s %-28s sup LHS/RHS %-14s (%s, %ld evaluations, %ld climbs)\n",
                        spec.id.c_str(), fmt_params(ctx.rho0, ctx.omega0).c_str(),
                        format_ratio(r.best_log10_ratio).c_str(), to_string(rs.status).c_str(), r.evaluations,
                        r.restarts);
          text << line;
          text << "      " << closed_form_text(form);
          nlohmann::json jr{{"bound", spec.id},
                            {"role", spec.role == StepRole::conclusion ? "conclusion" : "step"},
                            {"rho0", constants::format_decimal(ctx.rho0)},
                            {"omega0", constants::format_decimal(ctx.omega0)},
                            {"sup_ratio", ratio_json(r.best_log10_ratio)},
                            {"log10_sup_ratio", log_json(r.best_log10_ratio)},
                            {"status", to_string(rs.status)},
                            {"evaluations", r.evaluations},
                            {"climbs", r.restarts},
                            {"starts", to_string(SearchStarts::mixed)}};
          if (form) {
            const double gap = std::isfinite(r.best_log10_ratio) ? std::pow(10.0, r.best_log10_ratio) / form->value - 1
                                                                 : std::numeric_limits<double>::quiet_NaN();
            char g[64];
            std::snprintf(g, sizeof g, "; search/closed form - 1 = %.2e", gap);
            if (std::isfinite(gap)) text << g;
            jr["closed_form"] = {{"value", form->value},
                                 {"formula", form->formula},
                                 {"attained", form->attained},
                                 {"maximality", form->proved ? "proved" : "numerical"}};
            jr["relative_gap"] = std::isfinite(gap) ? nlohmann::json(gap) : nlohmann::json(nullptr);
          } else {
            jr["closed_form"] = "none known";
          }
          text << "\n";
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
  nlohmann::json j{{"seed", o.seed},         {"samples_per_point", o.samples}, {"rho0", o.rho0_text},
                   {"omega0", o.omega0_text}, {"tight_ratio", kTightRatio},    {"claims", jclaims}};
  if (o.search) j["iterations"] = o.iterations;
  return {text.str(), j};
}

}  // namespace sliverkit::claims
