// SPDX-License-Identifier: MIT
// A portable seeded generator (SplitMix64) for the claim samplers and the tightness search:
// unlike std::uniform_real_distribution its output is fixed by the algorithm, so
// `sliverkit claims --seed S` prints the same bytes on every platform.
#pragma once
#include <cmath>
#include <cstdint>

namespace sliverkit::claims {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed ^ 0x9E3779B97F4A7C15ull) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1), 53 random bits (a dyadic rational, exact as mpq).
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform01(); }
  /// Uniform integer in [a, b].
  int uniform_int(int a, int b) {
    return a + static_cast<int>(next() % static_cast<std::uint64_t>(b - a + 1));
  }
  bool coin(double p = 0.5) { return uniform01() < p; }
  /// Standard normal (Box-Muller).
  double normal() {
    const double u1 = 1.0 - uniform01(), u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  std::uint64_t state_;
};

}  // namespace sliverkit::claims
