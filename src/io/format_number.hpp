// SPDX-License-Identifier: MIT
// A double as text in a printf conversion ("%.17g" round-trips, "%a" is exact hex, "%g" is
// short), for reports, messages and plot scripts.
#pragma once
#include <string>

namespace sliverkit::io {

/// `spec` is one printf conversion of a double ("%.17g", "%a", "%g", ...).
std::string format_double(double x, const char* spec = "%.17g");

}  // namespace sliverkit::io
