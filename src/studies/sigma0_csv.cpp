// SPDX-License-Identifier: MIT
#include "studies/sigma0_csv.hpp"

#include "io/atomic_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace sliverkit::studies::sigma0 {

const std::vector<std::string> kColumns = {
    "rho0_target", "rho0_achieved", "refinement_reached", "omega0", "n", "generator", "vertices", "seed",
    "order", "criterion", "status", "min_sigma_before", "min_sigma_after", "min_zeta_before_deg",
    "min_zeta_after_deg", "min_sine_zeta_before_deg", "min_sine_zeta_after_deg", "slivers_zeta5_before",
    "slivers_zeta5_after", "slivers_sigma001_before", "slivers_sigma001_after", "p1_sigma_before", "p1_sigma_after", "tetrahedra_before",
    "tetrahedra_after", "weights_changed", "fraction_weights_changed", "decisions", "mismatches",
    "seconds_refinement", "seconds_exudation", "seconds_run"};

std::string csv_line(const Row& r) {
  std::string s;
  for (size_t i = 0; i < kColumns.size(); ++i) {
    const auto it = r.find(kColumns[i]);
    s += (i ? "," : "") + (it == r.end() ? std::string() : it->second);
  }
  return s + "\n";
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string sanitize(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '\r') c = ';';
  return s;
}

std::string format_csv(const Csv& c) {
  std::string s = "# git_revision " + c.git_revision + "\n# command " + c.command + "\n";
  if (!c.code_revision.empty()) s += "# code_revision " + c.code_revision + "\n";
  for (size_t i = 0; i < kColumns.size(); ++i) s += (i ? "," : "") + kColumns[i];
  s += "\n";
  for (const auto& r : c.rows) s += csv_line(r);
  return s;
}

Csv parse_csv(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  Csv c;
  std::string line;
  std::vector<std::string> header;
  size_t lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    // Comment lines come before the header (format_csv writes them there); after it every
    // line is a row, so a row whose first cell starts with '#' reads back as the row it is
    // (fuzz_sigma0_csv: such a row, written by format_csv, was read back as a comment).
    if (line[0] == '#' && header.empty()) {
      if (line.rfind("# git_revision ", 0) == 0) c.git_revision = line.substr(15);
      if (line.rfind("# command ", 0) == 0) c.command = line.substr(10);
      if (line.rfind("# code_revision ", 0) == 0) c.code_revision = line.substr(16);
      continue;
    }
    const auto cells = split(line, ',');
    if (header.empty()) {
      header = cells;
      for (const auto& k : {"rho0_target", "omega0", "n", "generator", "seed", "order", "criterion", "status",
                            "vertices", "min_sigma_after"})
        if (std::find(header.begin(), header.end(), k) == header.end())
          throw io::InputError(name + ":" + std::to_string(lineno) + ": the header lacks the column " + k);
      continue;
    }
    if (cells.size() != header.size())
      throw io::InputError(name + ":" + std::to_string(lineno) + ": " + std::to_string(cells.size()) +
                           " fields, the header has " + std::to_string(header.size()));
    Row r;
    for (size_t i = 0; i < header.size(); ++i) r[header[i]] = cells[i];
    c.rows.push_back(std::move(r));
  }
  if (header.empty()) throw io::InputError(name + ": no header line");
  return c;
}

Csv read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw io::InputError(path + ": cannot open (is it a sigma0 output directory?)");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_csv(text.str(), path);
}

double num(const Row& r, const std::string& key) {
  const auto it = r.find(key);
  if (it == r.end() || it->second.empty()) return std::nan("");
  return parse_double(it->second, "sigma0.csv column " + key);
}

Row key_row(const Plan& plan, const RunSpec& s) {
  return {{"rho0_target", s.rho0}, {"omega0", s.omega0},          {"n", std::to_string(s.n)},
          {"generator", plan.o.generator}, {"seed", std::to_string(s.seed)}, {"order", s.order},
          {"criterion", s.criterion}};
}

bool killed_from_outside(const std::string& status) {
  for (const char* s : {"signal 1 ", "signal 2 ", "signal 9 ", "signal 15 "})
    if (status.find(std::string("crashed with ") + s) != std::string::npos) return true;
  return false;
}

std::map<size_t, Row> resumable_rows(const Csv& old, const Plan& plan, const std::string& path,
                                     const std::string& code_revision) {
  if (old.command != plan.command)
    throw io::InputError("--resume: " + path + " was written by another sweep: '" + old.command + "'");
  if (old.code_revision != code_revision)
    throw io::InputError("--resume: " + path + " was written by code revision '" + old.code_revision +
                         "', this binary is code revision '" + code_revision +
                         "' (rows of two versions of the code do not make one report): run without --resume");
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < plan.runs.size(); ++i) {
    const Row k = key_row(plan, plan.runs[i]);
    index[run_key(k.at("rho0_target"), k.at("n"), k.at("generator"), k.at("seed"), k.at("omega0"), k.at("order"),
                  k.at("criterion"))] = i;
  }
  std::map<size_t, Row> rows;
  for (const auto& r : old.rows) {
    const auto it = index.find(run_key(r.at("rho0_target"), r.at("n"), r.at("generator"), r.at("seed"),
                                       r.at("omega0"), r.at("order"), r.at("criterion")));
    if (it == index.end())
      throw io::InputError("--resume: " + path + " has a row that is not a run of this sweep (rho0 " +
                           r.at("rho0_target") + ", omega0 " + r.at("omega0") + ", n " + r.at("n") + ", seed " +
                           r.at("seed") + ")");
    if (!killed_from_outside(r.at("status"))) rows.emplace(it->second, r);
  }
  return rows;
}

}  // namespace sliverkit::studies::sigma0
