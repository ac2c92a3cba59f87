// SPDX-License-Identifier: MIT
// `sliverkit tet`: the researcher's calculator for one weighted tetrahedron.
#include "cli/command.hpp"
#include "cli/options.hpp"
#include "io/parse_number.hpp"
#include "studies/tet_report.hpp"

#include <iostream>
#include <memory>

namespace sliverkit::cli {
namespace {

using namespace studies;

struct TetOptions {
  std::vector<std::string> points, others;
  std::string omega0 = "0.45";
  bool json = false, allow_any_weight = false, as_double = false;
  std::string out;
};

int run_tet(const TetOptions& o) {
  if (o.points.size() != 4)
    throw InputError("tet needs exactly 4 weighted points, got " + std::to_string(o.points.size()));
  TetInput in;
  for (int i = 0; i < 4; ++i) in.tet[i] = parse_weighted_point(o.points[i], "point " + std::to_string(i + 1));
  for (size_t i = 0; i < o.others.size(); ++i)
    in.others.push_back(parse_weighted_point(o.others[i], "--other " + std::to_string(i + 1)));
  try {
    in.omega0 = io::parse_rational(o.omega0);
  } catch (const io::ParseError& e) {
    throw InputError(std::string("--omega0: ") + e.what());
  }
  if (o.as_double) in = rounded_to_doubles(in);
  validate(in, o.allow_any_weight);
  const auto report = tet_report(in);
  const std::string text = o.json ? report.dump(2) + "\n" : render_tet_report(report);
  return print_output(text, o.out);
}

void declare_options(CLI::App& sub, TetOptions& o) {
  sub.add_option("points", o.points,
                 "four weighted points x,y,z[,w] (w = P^2, default 0); numbers are exact "
                 "fractions (1/3) or decimals (0.1 = 1/10)")
      ->expected(-1);
  sub.add_option("--other", o.others,
                 "another weighted point x,y,z[,w] for orthosphere emptiness, W_qrs and N(p)");
  sub.add_option("--omega0", o.omega0, "Weight Property parameter, in (0, 1/2)")->capture_default_str();
  add_json_flag(sub, o.json);
  sub.add_flag("--as-double", o.as_double,
               "round every input number to the nearest double first");
  sub.add_flag("--allow-any-weight", o.allow_any_weight,
               "accept negative weights and weights above omega0^2 N(p)^2");
  sub.add_option("--out", o.out, "also write the report to this file (atomically)");
}

OptionsCommand<TetOptions> reg{"tet", "calculator: every exact quantity of one weighted tetrahedron, for each apex",
                               declare_options, run_tet};

}  // namespace
}  // namespace sliverkit::cli
