// SPDX-License-Identifier: MIT
// Seeds of random tests: SLIVERKIT_SEED overrides the fixed default; the seed in use is
// printed so any failure is reproducible with SLIVERKIT_SEED=<seed>.
#pragma once
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

namespace sliverkit::testing {

inline std::uint64_t test_seed(const char* test_name, std::uint64_t fallback = 20261213) {
  std::uint64_t seed = fallback;
  if (const char* env = std::getenv("SLIVERKIT_SEED")) seed = std::stoull(env);
  std::cerr << "[seed] " << test_name << ": SLIVERKIT_SEED=" << seed << "\n";
  UNSCOPED_INFO("reproduce with SLIVERKIT_SEED=" << seed);
  return seed;
}

}  // namespace sliverkit::testing
