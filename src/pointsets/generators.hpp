// SPDX-License-Identifier: MIT
// Seeded generators of S0 in [0,1)^3 (the period of S = S0 + Z^3, Section 5 of the theory
// paper).  Random numbers come from std::mt19937_64 turned into doubles by hand
// ((x >> 11) 2^-53), so the same seed gives the same points on every platform.
#pragma once
#include "geometry/vec3.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace sliverkit::pointsets {

enum class Generator {
  uniform,   ///< n independent uniform points
  jittered,  ///< the k^3 lattice (k = round(cbrt n)), each point moved by up to `jitter` cells
  bcc,       ///< body-centred cubic lattice (2 k^3 points, k = round(cbrt(n/2))), perturbed
};

Generator parse_generator(const std::string& name);  ///< throws std::invalid_argument
const char* to_string(Generator g);

struct GeneratorOptions {
  Generator generator = Generator::uniform;
  size_t n = 1000;
  std::uint64_t seed = 1;
  double jitter = 0.25;  ///< lattice generators: displacement as a fraction of the spacing
};

/// Distinct points in [0,1)^3 (the lattice generators may give slightly more or fewer than
/// n points: k^3 or 2k^3).
std::vector<geometry::Vec3<double>> generate_points(const GeneratorOptions& options);

}  // namespace sliverkit::pointsets
