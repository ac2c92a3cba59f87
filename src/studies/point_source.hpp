// SPDX-License-Identifier: MIT
// The point set a command works on: read from a .pts/.xyz file, or generated (seeded) and
// refined to Ratio Property [rho0].  One home for the `--points FILE | --n N --rho0 R
// --seed S --generator G` options of exude, pump and the studies.
#pragma once
#include "geometry/vec3.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace sliverkit::studies {

struct PointSource {
  std::string file;  ///< read this file if set ...
  size_t n = 0;      ///< ... else generate n points
  double rho0 = 1.0;  ///< refined to Ratio Property [rho0] (0: no refinement)
  std::uint64_t seed = 1;
  std::string generator = "uniform";
};

/// The points; `record` receives where they came from ("input", or "refinement" with the
/// achieved max r/l and seconds).  Bad options or files throw io::InputError.
std::vector<geometry::Vec3<double>> load_points(const PointSource& source, nlohmann::json& record);

}  // namespace sliverkit::studies
