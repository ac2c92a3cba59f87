// SPDX-License-Identifier: MIT
// Exact numbers typed by a researcher (io/parse_number.hpp): fractions, decimals read exactly,
// one-line errors, and the bounds that keep a huge exponent from hanging the exact arithmetic.
#include "io/parse_number.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace sliverkit::io;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_rational(text);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("exact numbers: fractions and decimals are read exactly", "[io]") {
  CHECK(parse_rational("1/3") == mpq_class(1, 3));
  CHECK(parse_rational("-7/8") == mpq_class(-7, 8));
  CHECK(parse_rational("0.1") == mpq_class(1, 10));
  CHECK(parse_rational("-2.5e-3") == mpq_class(-1, 400));
  CHECK(parse_rational("+.5") == mpq_class(1, 2));
  CHECK(parse_rational("5.") == 5);
  CHECK(parse_rational("1.5/3") == mpq_class(1, 2));
  CHECK(parse_rational("1e0000007") == 10000000);  // leading zeros of an exponent are fine
  mpz_class big;
  mpz_ui_pow_ui(big.get_mpz_t(), 10, 10000);
  CHECK(parse_rational("1e10000") == mpq_class(big));
  CHECK(parse_rational("1e-10000") == mpq_class(1, big));
}

TEST_CASE("exact numbers: malformed and out-of-range input is a one-line error", "[io]") {
  CHECK(error_of("") == "empty number");
  CHECK(error_of("abc") == "not a number: 'abc'");
  CHECK(error_of("nan") == "NaN is not allowed: 'nan'");
  CHECK(error_of("-inf") == "infinity is not allowed: '-inf'");
  CHECK(error_of("1/0") == "zero denominator in '1/0'");
  CHECK(error_of("1/-2") == "malformed denominator in '1/-2'");
  CHECK(error_of("1e") == "malformed exponent in number '1e'");
  CHECK(error_of("1e10001") == "exponent out of range in number '1e10001' (at most 10000 in absolute value)");
  CHECK(error_of("1e-999999999") ==
        "exponent out of range in number '1e-999999999' (at most 10000 in absolute value)");
  // The bound is on the value (numerator and denominator in lowest terms, at most 20000
  // digits each), so a printed value always reads back.
  CHECK(error_of(std::string(20001, '7')).rfind("number too large or too precise: '7777", 0) == 0);
  CHECK(error_of("1/" + std::string(20001, '3')).rfind("number too large or too precise: '1/333", 0) == 0);
  CHECK(parse_rational("1" + std::string(20000, '0') + "/1" + std::string(20001, '0')) == mpq_class(1, 10));
  CHECK(parse_rational("9" + std::string(9999, '0') + "e10000").get_str().size() == 20000);
  CHECK(error_of("1" + std::string(10000, '0') + "e10000").rfind("number too large or too precise", 0) == 0);
  CHECK(parse_rational(parse_rational("3e10000").get_str()) == parse_rational("3e10000"));
  // Control characters and long text are shown shortened, so the message stays one line.
  CHECK(error_of("1\n2") == "not a number: '1?2'");
  CHECK(error_of(std::string(50, 'x')) == "not a number: '" + std::string(40, 'x') + "...'");
}
