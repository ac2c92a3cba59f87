// SPDX-License-Identifier: MIT
// Options that several commands declare the same way: the point source
// (`--points FILE | --n N --rho0 R --seed S --generator G`, studies/point_source.hpp) and the
// format of a `--mesh` output file, checked before any work so a typo costs nothing.
#pragma once
#include "cli/command.hpp"
#include "io/mesh_writer.hpp"
#include "studies/point_source.hpp"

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

/// The format of `--mesh PATH` (Medit .mesh or VTK .vtu); the default format when PATH is "".
inline io::MeshFormat mesh_format_option(const std::string& path) {
  if (path.empty()) return io::MeshFormat{};
  try {
    return io::mesh_format_from_path(path);
  } catch (const io::MeshFormatError& e) {
    throw InputError(std::string("--mesh: ") + e.what());
  }
}

}  // namespace sliverkit::cli
