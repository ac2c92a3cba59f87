// SPDX-License-Identifier: MIT
// Parsing numbers typed by a researcher: exact fractions ("1/3", "-7/8"), decimals
// ("0.1", "-2.5e-3": read as the exact decimal, i.e. 1/10, not the nearest double) and
// integers.  NaN, Inf, empty strings, trailing garbage and zero denominators are errors.
// Bounds (so that no input makes the exact arithmetic downstream hang or exhaust memory:
// `sliverkit tet 1e999999,0,0 ...` took 22 s before them): a decimal exponent lies in
// [-kMaxExponent, kMaxExponent], and the number's numerator and denominator in lowest terms
// have at most kMaxDigits decimal digits each; beyond them the number is rejected with an
// error saying so.  The bound is on the value, so a number's printed fraction (mpq get_str)
// is always accepted again; every double's exact value (at most 1074 decimal places) is within.
#pragma once
#include <gmpxx.h>

#include <stdexcept>
#include <string>

namespace sliverkit::io {

/// A number that cannot be read; what() is one line naming the problem and quoting the text
/// (shortened, control characters shown as '?').
struct ParseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr long kMaxExponent = 10000;
inline constexpr unsigned long kMaxDigits = 20000;

/// `text` as an error message shows it: at most 40 characters (then "..."), control
/// characters shown as '?', so the message stays one line whatever the input.
std::string printable_text(const std::string& text);
/// printable_text in single quotes (the one home of quoting user input in messages).
std::string quoted_text(const std::string& text);

/// The exact rational written in `text`; throws ParseError naming the problem.
mpq_class parse_rational(const std::string& text);

}  // namespace sliverkit::io
