// SPDX-License-Identifier: MIT
// Parsing numbers typed by a researcher: exact fractions ("1/3", "-7/8"), decimals
// ("0.1", "-2.5e-3": read as the exact decimal, i.e. 1/10, not the nearest double) and
// integers.  NaN, Inf, empty strings, trailing garbage and zero denominators are errors.
#pragma once
#include <gmpxx.h>

#include <stdexcept>
#include <string>

namespace sliverkit::io {

struct ParseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The exact rational written in `text`; throws ParseError naming the problem.
mpq_class parse_rational(const std::string& text);

}  // namespace sliverkit::io
