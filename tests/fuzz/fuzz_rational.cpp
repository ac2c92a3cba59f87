// SPDX-License-Identifier: MIT
// Fuzz target: the exact numbers of `sliverkit tet` (io::parse_rational: "1/3", decimals,
// signs, exponents) and its weighted points "x,y,z[,w]" (studies::parse_weighted_point).
// Oracle: an accepted number prints (mpq get_str) as a fraction that parses back to the same
// value; a decimal (no '/') is also one strtod reads whole, and, when its value is within
// 2^+-1000, strtod's double is the exact value correctly rounded (MPFR, to nearest); a rejected
// one throws io::ParseError (the point: io::InputError) with a one-line message.  Every input
// is bounded (parse_number.hpp): no exponent or digit count makes the exact arithmetic hang.
#include "fuzz_support.hpp"
#include "io/atomic_file.hpp"
#include "io/parse_number.hpp"
#include "studies/tet_report.hpp"

#include <mpfr.h>

#include <cmath>
#include <cstdlib>

using namespace sliverkit;
using namespace sliverkit::fuzz;

namespace {

/// `q` rounded to the nearest double (ties to even), for |q| in [2^-1000, 2^1000] or 0.
bool nearest_double(const mpq_class& q, double& out) {
  if (q == 0) {
    out = 0;
    return true;
  }
  mpfr_t x;
  mpfr_init2(x, 53);
  mpfr_set_q(x, q.get_mpq_t(), MPFR_RNDN);  // exact rounding of q to 53 bits
  const long e = mpfr_get_exp(x);
  const bool in_range = e > -1000 && e < 1000;
  out = mpfr_get_d(x, MPFR_RNDN);            // exact: x has 53 bits and a normal exponent
  mpfr_clear(x);
  return in_range;
}

void check_number(const std::string& text) {
  mpq_class q;
  try {
    q = io::parse_rational(text);
  } catch (const io::ParseError& e) {
    require_one_line(e.what(), "parse_rational");
    return;
  }
  require(q.get_den() > 0, "a non-canonical rational");
  const std::string printed = q.get_str();
  mpq_class again;
  try {
    again = io::parse_rational(printed);
  } catch (const io::ParseError& e) {
    violated("the printed value '" + printed.substr(0, 80) + "' is rejected: " + e.what());
  }
  require(again == q, "round trip through get_str changed the value");
  if (text.find('/') == std::string::npos) {
    char* end = nullptr;
    const double d = std::strtod(text.c_str(), &end);
    require(end == text.c_str() + text.size(), "an accepted decimal that strtod does not read whole");
    double nearest = 0;
    if (nearest_double(q, nearest))
      require(same_bits(d, nearest) || (d == 0 && nearest == 0),
              "strtod and the exact value rounded disagree on '" + text.substr(0, 80) + "'");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = text_of(data, size);
  check_number(text);
  try {
    const auto p = studies::parse_weighted_point(text, "point 1");
    (void)p;
  } catch (const io::InputError& e) {
    require_one_line(e.what(), "parse_weighted_point");
  }
  return 0;
}
