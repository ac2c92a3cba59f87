// SPDX-License-Identifier: MIT
// `sliverkit constants`: rigorous enclosures of every constant of Claims 2-14 and of the
// Sliver Theorem for one (rho0, omega0) or a grid; `--list` prints the catalog
// (name, Claim, formula as printed, dependencies).  See paper-constants/README.md.
#include "cli/command.hpp"
#include "constants/constant_tables.hpp"
#include "constants/parameters.hpp"

#include <iostream>
#include <memory>

namespace {

using namespace sliverkit::constants;
using sliverkit::cli::InputError;

struct State {
  std::string rho0 = "";
  std::string omega0 = "";
  int digits = 20;
  std::string format = "table";
  std::string output;
  bool list = false;
};

TableFormat table_format(const std::string& s) {
  return s == "json" ? TableFormat::json : s == "csv" ? TableFormat::csv
                     : s == "markdown" ? TableFormat::markdown : TableFormat::table;
}

int run(const State& s) {
  std::string text;
  if (s.list) {
    text = render_catalog(table_format(s.format));
  } else {
    if (s.rho0.empty()) throw InputError("--rho0 is required (a value such as 1, or a grid start:stop:step)");
    if (s.omega0.empty()) throw InputError("--omega0 is required (a value in (0, 1/2), or a grid start:stop:step)");
    const auto rhos = parse_grid(s.rho0, "--rho0");
    const auto omegas = parse_grid(s.omega0, "--omega0");
    text = render_constants(evaluate_grid(rhos, omegas, s.digits), table_format(s.format));
  }
  if (s.output.empty())
    std::cout << text;
  else
    sliverkit::cli::write_file_atomically(s.output, text);
  return 0;
}

void declare_options(CLI::App& sub, State& s) {
  sub.add_option("--rho0", s.rho0,
                 "Ratio Property constant: a decimal >= sqrt(6)/4, or a grid start:stop:step (exact decimals)");
  sub.add_option("--omega0", s.omega0,
                 "Weight Property constant: a decimal in (0, 1/2), or a grid start:stop:step");
  sub.add_option("--digits", s.digits, "significant decimal digits of every bound (4..100000)")
      ->capture_default_str();
  sub.add_option("--format", s.format, "table, csv, json or markdown")
      ->check(CLI::IsMember({"table", "csv", "json", "markdown"}))
      ->capture_default_str();
  sub.add_option("--output,-o", s.output, "write to this file (atomically) instead of stdout");
  sub.add_flag("--list", s.list,
               "print the catalog of constants (name, Claim, formula as printed, dependencies)");
}

sliverkit::cli::OptionsCommand<State> reg{
    "constants",
    "rigorous MPFR enclosures of every Claim constant of the Sliver Theorem, as functions of rho0 and omega0",
    declare_options, run};

}  // namespace
