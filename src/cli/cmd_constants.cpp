// SPDX-License-Identifier: MIT
// `sliverkit constants`: rigorous enclosures of every constant of Claims 2-14 and of the
// Sliver Theorem for one (rho0, omega0) or a grid; `--list` prints the catalog
// (name, Claim, formula as printed, dependencies).  See paper-constants/README.md.
#include "cli/command.hpp"
#include "constants/claim_constants.hpp"
#include "constants/parameters.hpp"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace {

using namespace sliverkit::constants;
using sliverkit::cli::InputError;
using json = nlohmann::ordered_json;

struct State {
  std::string rho0 = "";
  std::string omega0 = "";
  int digits = 20;
  std::string format = "table";
  std::string output;
  bool list = false;
};

std::string lo_str(const Interval& x, int digits) { return to_decimal(x.lo(), digits, MPFR_RNDD); }
std::string hi_str(const Interval& x, int digits) { return to_decimal(x.hi(), digits, MPFR_RNDU); }

// The midpoint to `digits` significant digits, round-to-nearest (markdown only).
std::string mid_str(const Interval& x, int digits) {
  mpfr_t m;
  mpfr_init2(m, x.prec() + 1);
  mpfr_add(m, x.lo(), x.hi(), MPFR_RNDN);
  mpfr_div_2ui(m, m, 1, MPFR_RNDN);
  mpfr_exp_t e = 0;
  char* s = mpfr_get_str(nullptr, &e, 10, static_cast<size_t>(digits), m, MPFR_RNDN);
  std::string digs(s);
  mpfr_free_str(s);
  mpfr_clear(m);
  bool neg = false;
  if (!digs.empty() && digs[0] == '-') {
    neg = true;
    digs.erase(0, 1);
  }
  std::string out;
  if (e >= 1 && e <= 7) {  // positional notation for moderate magnitudes
    out = digs.substr(0, static_cast<size_t>(e));
    if (static_cast<size_t>(e) < digs.size()) out += "." + digs.substr(static_cast<size_t>(e));
  } else if (e <= 0 && e > -4) {
    out = "0." + std::string(static_cast<size_t>(-e), '0') + digs;
  } else {
    out = digs.substr(0, 1) + "." + digs.substr(1) + "e" + std::to_string(static_cast<long>(e) - 1);
  }
  return (neg ? "-" : "") + out;
}

const char* claim_of(const std::string& name) {
  for (const auto& info : constant_catalog())
    if (name == info.name) return info.claim;
  if (name == "log10_nu0") return "Claim 10";
  if (name == "log10_delta0") return "Claim 11";
  return "Sliver Theorem";
}

const std::vector<std::string>& extra_names() {
  static const std::vector<std::string> names = {"log10_nu0", "log10_delta0", "neg_log10_sigma0"};
  return names;
}

json enclosure_json(const Interval& x, int digits) {
  json j;
  j["lo"] = lo_str(x, digits);
  j["hi"] = hi_str(x, digits);
  if (x.representable_as_double()) j["value"] = x.mid_double();
  return j;
}

json result_json(const ClaimConstants& c) {
  json j;
  j["rho0"] = format_decimal(c.rho0);
  j["omega0"] = format_decimal(c.omega0);
  j["digits"] = c.digits;
  for (const auto& [name, v] : c.values) j[name] = enclosure_json(v, c.digits);
  for (const auto& [name, v] : c.extras) {
    json e;
    e["lo"] = lo_str(v, c.digits);
    e["hi"] = hi_str(v, c.digits);
    j[name] = e;
  }
  return j;
}

std::string render_json(const std::vector<ClaimConstants>& results) {
  json out;
  if (results.size() == 1) {
    out = result_json(results.front());
  } else {
    out = json::array();
    for (const auto& c : results) out.push_back(result_json(c));
  }
  return out.dump(2) + "\n";
}

std::string render_csv(const std::vector<ClaimConstants>& results) {
  std::ostringstream os;
  os << "rho0,omega0,digits";
  for (const auto& info : constant_catalog()) os << "," << info.name << "_lo," << info.name << "_hi";
  for (const auto& n : extra_names()) os << "," << n << "_lo," << n << "_hi";
  os << "\n";
  for (const auto& c : results) {
    os << format_decimal(c.rho0) << "," << format_decimal(c.omega0) << "," << c.digits;
    for (const auto& [name, v] : c.values) os << "," << lo_str(v, c.digits) << "," << hi_str(v, c.digits);
    for (const auto& n : extra_names()) {
      bool found = false;
      for (const auto& [name, v] : c.extras)
        if (name == n) {
          os << "," << lo_str(v, c.digits) << "," << hi_str(v, c.digits);
          found = true;
        }
      if (!found) os << ",,";
    }
    os << "\n";
  }
  return os.str();
}

std::string render_table(const std::vector<ClaimConstants>& results) {
  std::ostringstream os;
  bool first = true;
  for (const auto& c : results) {
    if (!first) os << "\n";
    first = false;
    os << "rho0 = " << format_decimal(c.rho0) << ", omega0 = " << format_decimal(c.omega0)
       << " (exact decimals); enclosures [lo, hi] to " << c.digits << " significant digits\n";
    os << std::left << std::setw(24) << "constant" << std::setw(16) << "claim" << "lo" << std::string(c.digits + 6, ' ')
       << "hi\n";
    auto row = [&](const std::string& name, const Interval& v) {
      const std::string lo = lo_str(v, c.digits);
      os << std::left << std::setw(24) << name << std::setw(16) << claim_of(name) << std::setw(c.digits + 8) << lo
         << " " << hi_str(v, c.digits) << "\n";
    };
    for (const auto& [name, v] : c.values) row(name, v);
    for (const auto& [name, v] : c.extras) row(name, v);
  }
  return os.str();
}

std::string render_markdown(const std::vector<ClaimConstants>& results) {
  static const std::vector<std::pair<std::string, std::string>> cols = {
      {"c2", "c2"}, {"c4", "c4"}, {"C4", "C4"}, {"c5", "c5"}, {"tau", "tau"}, {"M", "M"},
      {"c_exp", "c"}, {"log10_cT", "log10 c_T"}, {"log10_rho1", "log10 rho1"},
      {"log10_eta0", "log10 eta0"}, {"log10_m", "log10 m"},
      {"log10_log10_nu0", "log10 log10 nu0"}, {"log10_log10_delta0", "log10 log10 delta0"},
      {"log10_c14", "log10 c14"}, {"log10_neg_log10_sigma0", "log10(-log10 sigma0)"}};
  std::ostringstream os;
  os << "| rho0 | omega0 |";
  for (const auto& col : cols) os << " " << col.second << " |";
  os << "\n|---|---|";
  for (std::size_t i = 0; i < cols.size(); ++i) os << "---|";
  os << "\n";
  for (const auto& c : results) {
    os << "| " << format_decimal(c.rho0) << " | " << format_decimal(c.omega0) << " |";
    for (const auto& col : cols) os << " " << mid_str(c.get(col.first), 6) << " |";
    os << "\n";
  }
  return os.str();
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += (ch == '"') ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string render_catalog(const std::string& format) {
  std::ostringstream os;
  const auto& cat = constant_catalog();
  if (format == "json") {
    json arr = json::array();
    for (const auto& i : cat)
      arr.push_back({{"name", i.name}, {"symbol", i.symbol}, {"claim", i.claim},
                     {"formula_as_printed", i.printed}, {"formula_evaluated", i.evaluated},
                     {"depends_on", i.depends}, {"notes", i.notes}});
    return arr.dump(2) + "\n";
  }
  if (format == "csv") {
    os << "name,symbol,claim,formula_as_printed,formula_evaluated,depends_on,notes\n";
    for (const auto& i : cat)
      os << csv_field(i.name) << "," << csv_field(i.symbol) << "," << csv_field(i.claim) << ","
         << csv_field(i.printed) << "," << csv_field(i.evaluated) << "," << csv_field(i.depends)
         << "," << csv_field(i.notes) << "\n";
    return os.str();
  }
  // table and markdown: a markdown table reads well in a terminal too.
  os << "| name | symbol | claim | formula as printed | formula evaluated | depends on | notes |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const auto& i : cat)
    os << "| `" << i.name << "` | " << i.symbol << " | " << i.claim << " | " << i.printed << " | "
       << i.evaluated << " | " << i.depends << " | " << i.notes << " |\n";
  return os.str();
}

int run(const State& s) {
  std::string text;
  if (s.list) {
    text = render_catalog(s.format);
  } else {
    if (s.rho0.empty()) throw InputError("--rho0 is required (a value such as 1, or a grid start:stop:step)");
    if (s.omega0.empty()) throw InputError("--omega0 is required (a value in (0, 1/2), or a grid start:stop:step)");
    std::vector<mpq_class> rhos, omegas;
    try {
      rhos = parse_grid(s.rho0, "--rho0");
      omegas = parse_grid(s.omega0, "--omega0");
      if (rhos.size() * omegas.size() > 1000000)
        throw ParameterError("grid has more than 10^6 (rho0, omega0) pairs");
      if (s.digits < 4 || s.digits > 100000)
        throw ParameterError("--digits must lie in [4, 100000], got " + std::to_string(s.digits));
      for (const auto& r : rhos)
        for (const auto& w : omegas) check_parameters(r, w);
    } catch (const ParameterError& e) {
      throw InputError(e.what());
    }
    std::vector<ClaimConstants> results;
    results.reserve(rhos.size() * omegas.size());
    for (const auto& r : rhos)
      for (const auto& w : omegas) {
        try {
          results.push_back(evaluate_claim_constants(r, w, s.digits));
        } catch (const ParameterError& e) {
          throw InputError(e.what());
        }
      }
    if (s.format == "json")
      text = render_json(results);
    else if (s.format == "csv")
      text = render_csv(results);
    else if (s.format == "markdown")
      text = render_markdown(results);
    else
      text = render_table(results);
  }
  if (s.output.empty())
    std::cout << text;
  else
    sliverkit::cli::write_file_atomically(s.output, text);
  return 0;
}

sliverkit::cli::CommandRegistrar reg{
    "constants",
    "rigorous MPFR enclosures of every Claim constant of the Sliver Theorem, as functions of rho0 and omega0",
    [](CLI::App& sub) -> std::function<int()> {
      auto state = std::make_shared<State>();
      sub.add_option("--rho0", state->rho0,
                     "Ratio Property constant: a decimal >= sqrt(6)/4, or a grid start:stop:step (exact decimals)");
      sub.add_option("--omega0", state->omega0,
                     "Weight Property constant: a decimal in (0, 1/2), or a grid start:stop:step");
      sub.add_option("--digits", state->digits, "significant decimal digits of every bound (4..100000)")
          ->capture_default_str();
      sub.add_option("--format", state->format, "table, csv, json or markdown")
          ->check(CLI::IsMember({"table", "csv", "json", "markdown"}))
          ->capture_default_str();
      sub.add_option("--output,-o", state->output, "write to this file (atomically) instead of stdout");
      sub.add_flag("--list", state->list,
                   "print the catalog of constants (name, Claim, formula as printed, dependencies)");
      return [state] { return run(*state); };
    }};

}  // namespace
