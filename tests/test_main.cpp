// SPDX-License-Identifier: MIT
// Catch2 (v2) main.  Random tests are reproducible: SLIVERKIT_SEED (default fixed) seeds
// our samplers (support/seed.hpp) and, unless RC_PARAMS is set, RapidCheck too
// (RC_PARAMS="seed=<SLIVERKIT_SEED>").  Both print the seed they use.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[]) {
  if (!std::getenv("RC_PARAMS")) {
    const char* s = std::getenv("SLIVERKIT_SEED");
    const std::string params = std::string("seed=") + (s ? s : "20261213");
    setenv("RC_PARAMS", params.c_str(), 1);
  }
  // On stderr: CTest's test discovery parses stdout (--list-test-names-only).
  std::cerr << "[seed] RapidCheck RC_PARAMS=\"" << std::getenv("RC_PARAMS") << "\"\n";
  return Catch::Session().run(argc, argv);
}
