// SPDX-License-Identifier: MIT
// Fuzz target: .off surfaces (bounded::read_surface); the oracle is in fuzz_surface.hpp.
#include "fuzz_surface.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return sliverkit::fuzz::fuzz_surface("off", data, size);
}
