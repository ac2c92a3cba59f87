// SPDX-License-Identifier: MIT
// Fuzz target: weights files (io::parse_weights).  Oracle: an accepted file holds finite
// doubles, and format_weights of them reads back bit for bit and writes the same bytes again;
// a rejected one throws io::PointFileError "<name>:<line>: <problem>", one line.
#include "fuzz_support.hpp"
#include "io/point_file.hpp"

#include <cmath>

using namespace sliverkit;
using namespace sliverkit::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<double> w;
  try {
    w = io::parse_weights(text_of(data, size), "fuzz.weights");
  } catch (const io::PointFileError& e) {
    require_one_line(e.what(), "parse_weights");
    require(names_file_and_line(e.what(), "fuzz.weights"), std::string("the message does not name the line: ") + e.what());
    return 0;
  }
  for (double x : w) require(std::isfinite(x), "a non-finite weight was accepted");
  const std::string text = io::format_weights(w);
  std::vector<double> again;
  try {
    again = io::parse_weights(text, "again.weights");
  } catch (const io::PointFileError& e) {
    violated(std::string("the written weights are rejected: ") + e.what());
  }
  require(again.size() == w.size(), "round trip: the weight count changed");
  for (size_t i = 0; i < w.size(); ++i) require(same_bits(w[i], again[i]), "round trip: weight " + std::to_string(i) + " changed");
  require(io::format_weights(again) == text, "round trip: the second write differs from the first");
  return 0;
}
