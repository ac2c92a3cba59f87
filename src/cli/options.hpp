// SPDX-License-Identifier: MIT
// Options that several commands declare or check the same way: the point source
// (`--points FILE | --n N --rho0 R --seed S --generator G`, studies/point_source.hpp), the
// pump's and the exudation's parameters (--omega0, --criterion, --order, --check), --quiet, a
// name option's value (criterion, order, check, generator), the format of a `--mesh` output
// file and the `--plot FILE.png` (both checked before any work, so a typo costs nothing), and
// the text output, printed and, with `--out FILE`, also written.
#pragma once
#include "cli/command.hpp"
#include "exudation/criterion.hpp"
#include "io/file_extension.hpp"
#include "io/gnuplot.hpp"
#include "io/mesh_writer.hpp"
#include "studies/point_source.hpp"

#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>

namespace sliverkit::cli {

inline void add_point_source_options(CLI::App& sub, studies::PointSource& s, const std::string& rho0_help,
                                     const std::string& seed_help) {
  sub.add_option("--points", s.file, "point file (.pts or .xyz) in [0,1)^3");
  sub.add_option("--n", s.n, "or: generate N points ...");
  sub.add_option("--rho0", s.rho0, rho0_help)->capture_default_str();
  sub.add_option("--seed", s.seed, seed_help)->capture_default_str();
  sub.add_option("--generator", s.generator, "uniform | jittered | bcc")->capture_default_str();
}

/// `--omega0`, the Weight Property parameter of the pump (pump, exude, run; mesh's stage X
/// with `stage` "X: ").
inline void add_omega0_option(CLI::App& sub, double& omega0, const std::string& stage = "") {
  sub.add_option("--omega0", omega0, stage + "Weight Property parameter in (0, 1/2)")->capture_default_str();
}

/// `--criterion` of the pump (pump, exude; mesh's stage X); the help names the command's
/// default first, then the others ("zeta | sigma | sine" where zeta is the default).
inline void add_criterion_option(CLI::App& sub, std::string& criterion, const std::string& stage = "") {
  std::string help = criterion;
  for (const auto c : {exudation::Criterion::sigma, exudation::Criterion::zeta, exudation::Criterion::sine})
    if (criterion != exudation::to_string(c)) help += std::string(" | ") + exudation::to_string(c);
  sub.add_option("--criterion", criterion, stage + help)->capture_default_str();
}

/// `--order` and `--check` of the exudation (exude; mesh's stage X).
inline void add_order_and_check_options(CLI::App& sub, std::string& order, std::string& check,
                                        const std::string& stage = "") {
  sub.add_option("--order", order, stage + "input | random | worst-first")->capture_default_str();
  sub.add_option("--check", check, stage + "exact | cross | none")->capture_default_str();
}

/// `--quiet`: no progress on stderr.
inline void add_quiet_flag(CLI::App& sub, bool& quiet) { sub.add_flag("--quiet", quiet, "no progress on stderr"); }

/// `--json`: the command's report as JSON on stdout.
inline void add_json_flag(CLI::App& sub, bool& json, const std::string& help = "machine-readable output") {
  sub.add_flag("--json", json, help);
}

/// `--self-check`: validate the result exactly; on by default, it also has `--no-self-check`.
inline void add_self_check_flag(CLI::App& sub, bool& self_check, bool on_by_default, const std::string& help) {
  sub.add_flag(on_by_default ? "--self-check,!--no-self-check" : "--self-check", self_check, help);
}

/// `--mesh PATH` (checked by mesh_format_option below).
inline void add_mesh_option(CLI::App& sub, std::string& path, const std::string& help) {
  sub.add_option("--mesh", path, help);
}

/// `--plot PATH.png` (checked by check_plot_option below).
inline void add_plot_option(CLI::App& sub, std::string& path, const std::string& help) {
  sub.add_option("--plot", path, help);
}

/// The format of `--mesh PATH` (Medit .mesh or VTK .vtu); the default format when PATH is "".
inline io::MeshFormat mesh_format_option(const std::string& path) {
  if (path.empty()) return io::MeshFormat{};
  try {
    return io::mesh_format_from_path(path);
  } catch (const io::FileExtensionError& e) {
    throw InputError(std::string("--mesh: ") + e.what());
  }
}

/// The value of a name option through its parser (exudation::parse_criterion, ...), which
/// throws std::invalid_argument "unknown <what> '<name>' (<names>)": that is bad input.
template <class E>
E named_option(E (*parse)(const std::string&), const std::string& name) {
  try {
    return parse(name);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

/// `--plot PATH` (PATH "" when not given): the PNG's name must end in .png.
inline void check_plot_option(const std::string& path) {
  if (!path.empty() && !io::has_extension(path, ".png"))
    throw InputError("--plot: the file name must end in .png, got '" + path + "'");
}

/// The bytes of the `--plot` PNG drawn by `draw` (gnuplot): its failure is bad input.
inline std::string plot_option_png(const std::function<std::string()>& draw) {
  try {
    return draw();
  } catch (const io::PlotError& e) {
    throw InputError(std::string("--plot: ") + e.what());
  }
}

/// A command's text output: written to `out` (atomically) unless out is "", then printed.
inline int print_output(const std::string& text, const std::string& out) {
  if (!out.empty()) write_file_atomically(out, text);
  std::cout << text;
  return 0;
}

}  // namespace sliverkit::cli
