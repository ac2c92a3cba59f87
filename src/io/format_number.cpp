// SPDX-License-Identifier: MIT
#include "io/format_number.hpp"

#include <cstdio>

namespace sliverkit::io {

std::string format_double(double x, const char* spec) {
  char buf[64];
  std::snprintf(buf, sizeof buf, spec, x);
  return buf;
}

}  // namespace sliverkit::io
