// SPDX-License-Identifier: MIT
// Fuzz target: .pts point files (io::parse_points); the oracle is in fuzz_points.hpp.
#include "fuzz_points.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return sliverkit::fuzz::fuzz_points(sliverkit::io::PointFormat::pts, data, size);
}
