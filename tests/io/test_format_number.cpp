// SPDX-License-Identifier: MIT
// io::format_double: a double in one printf conversion; %.17g and %a round-trip exactly.
#include "io/format_number.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>

using sliverkit::io::format_double;

TEST_CASE("format_double: the conversions reports and plots use", "[io]") {
  CHECK(format_double(0.1) == "0.10000000000000001");
  CHECK(std::strtod(format_double(1.0 / 3.0).c_str(), nullptr) == 1.0 / 3.0);
  CHECK(format_double(0.5, "%a") == "0x1p-1");
  CHECK(format_double(0.1, "%g") == "0.1");
}
