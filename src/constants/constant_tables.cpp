// SPDX-License-Identifier: MIT
#include "constants/constant_tables.hpp"

#include "constants/parameters.hpp"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <sstream>

namespace sliverkit::constants {
namespace {

using json = nlohmann::ordered_json;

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

}  // namespace

std::string render_catalog(TableFormat format) {
  std::ostringstream os;
  const auto& cat = constant_catalog();
  if (format == TableFormat::json) {
    json arr = json::array();
    for (const auto& i : cat)
      arr.push_back({{"name", i.name}, {"symbol", i.symbol}, {"claim", i.claim},
                     {"formula_as_printed", i.printed}, {"formula_evaluated", i.evaluated},
                     {"depends_on", i.depends}, {"notes", i.notes}});
    return arr.dump(2) + "\n";
  }
  if (format == TableFormat::csv) {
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

std::vector<ClaimConstants> evaluate_grid(const std::vector<mpq_class>& rhos, const std::vector<mpq_class>& omegas,
                                          int digits) {
  if (rhos.size() * omegas.size() > 1000000) throw ParameterError("grid has more than 10^6 (rho0, omega0) pairs");
  if (digits < 4 || digits > 100000)
    throw ParameterError("--digits must lie in [4, 100000], got " + std::to_string(digits));
  for (const auto& r : rhos)
    for (const auto& w : omegas) check_parameters(r, w);
  std::vector<ClaimConstants> results;
  results.reserve(rhos.size() * omegas.size());
  for (const auto& r : rhos)
    for (const auto& w : omegas) results.push_back(evaluate_claim_constants(r, w, digits));
  return results;
}

std::string render_constants(const std::vector<ClaimConstants>& results, TableFormat format) {
  switch (format) {
    case TableFormat::json: return render_json(results);
    case TableFormat::csv: return render_csv(results);
    case TableFormat::markdown: return render_markdown(results);
    case TableFormat::table: break;
  }
  return render_table(results);
}

}  // namespace sliverkit::constants
