// SPDX-License-Identifier: MIT
// Exact decimal parameters and grids; see parameters.hpp.
#include "constants/parameters.hpp"

#include <cmath>

#include <cctype>

namespace sliverkit::constants {

namespace {

mpz_class pow10(unsigned long e) {
  mpz_class r;
  mpz_ui_pow_ui(r.get_mpz_t(), 10, e);
  return r;
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (std::isprint(static_cast<unsigned char>(c)) ? c : '?');
  return out + "'";
}

}  // namespace

mpq_class parse_decimal(const std::string& text, const std::string& what) {
  const auto fail = [&](const std::string& why) -> mpq_class {
    throw ParameterError(what + ": " + why + ": " + quoted(text) +
                         " (expected a finite decimal number such as 0.45 or 1e-2)");
  };
  std::size_t i = 0;
  const std::size_t n = text.size();
  bool negative = false;
  if (i < n && (text[i] == '+' || text[i] == '-')) negative = (text[i++] == '-');
  std::string int_digits, frac_digits;
  while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) int_digits += text[i++];
  if (i < n && text[i] == '.') {
    ++i;
    while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) frac_digits += text[i++];
  }
  if (int_digits.empty() && frac_digits.empty()) return fail("not a number");
  long exponent = 0;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < n && (text[i] == '+' || text[i] == '-')) eneg = (text[i++] == '-');
    std::string edigits;
    while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) edigits += text[i++];
    if (edigits.empty()) return fail("malformed exponent");
    if (edigits.size() > 4) return fail("exponent out of range");
    exponent = std::stol(edigits);
    if (exponent > 1000) return fail("exponent out of range");
    if (eneg) exponent = -exponent;
  }
  if (i != n) return fail("not a number");
  mpz_class mant(int_digits + frac_digits, 10);  // base 10: "045" is not octal
  exponent -= static_cast<long>(frac_digits.size());
  mpq_class q;
  if (exponent >= 0) {
    q = mpq_class(mant * pow10(static_cast<unsigned long>(exponent)));
  } else {
    q = mpq_class(mant, pow10(static_cast<unsigned long>(-exponent)));
    q.canonicalize();  // DESIGN.md pitfall: mpq_class(num, den) is not canonical
  }
  if (negative) q = -q;
  return q;
}

std::vector<mpq_class> parse_grid(const std::string& text, const std::string& what,
                                  std::size_t max_count) {
  const auto first = text.find(':');
  if (first == std::string::npos) return {parse_decimal(text, what)};
  const auto second = text.find(':', first + 1);
  if (second == std::string::npos || text.find(':', second + 1) != std::string::npos)
    throw ParameterError(what + ": malformed grid " + quoted(text) +
                         " (expected a single value or start:stop:step, e.g. 1:3:0.5)");
  const mpq_class a = parse_decimal(text.substr(0, first), what + " grid start");
  const mpq_class b = parse_decimal(text.substr(first + 1, second - first - 1), what + " grid stop");
  const mpq_class s = parse_decimal(text.substr(second + 1), what + " grid step");
  if (s <= 0)
    throw ParameterError(what + ": grid step must be positive in " + quoted(text));
  if (b < a)
    throw ParameterError(what + ": grid stop must not be below grid start in " + quoted(text));
  mpq_class count_q = (b - a) / s;
  mpz_class count = count_q.get_num() / count_q.get_den();  // floor, count_q >= 0
  if (count + 1 > mpz_class(static_cast<unsigned long>(max_count)))
    throw ParameterError(what + ": grid " + quoted(text) + " has more than " +
                         std::to_string(max_count) + " values");
  std::vector<mpq_class> out;
  const unsigned long k_max = count.get_ui();
  out.reserve(k_max + 1);
  for (unsigned long k = 0; k <= k_max; ++k) {
    mpq_class v = a + s * mpq_class(static_cast<long>(k));
    v.canonicalize();
    out.push_back(v);
  }
  return out;
}

std::string format_decimal(const mpq_class& q_in) {
  mpq_class q = q_in;
  q.canonicalize();
  // A terminating decimal has a denominator of the form 2^a 5^b.
  mpz_class den = q.get_den();
  unsigned long twos = 0, fives = 0;
  while (mpz_divisible_ui_p(den.get_mpz_t(), 2)) { den /= 2; ++twos; }
  while (mpz_divisible_ui_p(den.get_mpz_t(), 5)) { den /= 5; ++fives; }
  if (den != 1) return q.get_num().get_str() + "/" + q.get_den().get_str();
  const unsigned long scale = std::max(twos, fives);
  mpz_class scaled = q.get_num() * pow10(scale) / q.get_den();  // exact
  const bool negative = scaled < 0;
  if (negative) scaled = -scaled;
  std::string digits = scaled.get_str();
  if (scale > 0) {
    if (digits.size() <= scale) digits = std::string(scale - digits.size() + 1, '0') + digits;
    digits.insert(digits.size() - scale, ".");
  }
  return (negative ? "-" : "") + digits;
}

void check_parameters(const mpq_class& rho0, const mpq_class& omega0) {
  if (!omega0_in_range(omega0))
    throw ParameterError("omega0 must lie in the open interval (0, 1/2) (Weight Property "
                         "[omega0], Section 4; c4 = sqrt(1 - 4 omega0^2) needs omega0 < 1/2), got " +
                         format_decimal(omega0));
  // rho0 >= sqrt(6)/4  <=>  rho0 >= 0 and rho0^2 >= 6/16 = 3/8 (exact).
  if (!(rho0 > 0 && rho0 * rho0 >= mpq_class(3, 8)))
    throw ParameterError("rho0 must be at least sqrt(6)/4 ~ 0.6124 (no tetrahedron has a "
                         "smaller radius-edge ratio, Section 2; Claim 6's arcsin(1/(2 rho0)) "
                         "needs rho0 >= 1/2), got " + format_decimal(rho0));
}

bool rho0_in_range(double rho0) {
  if (!(rho0 > 0) || !std::isfinite(rho0)) return false;
  const mpq_class r(rho0);  // the exact value of the double
  return r * r >= mpq_class(3, 8);
}

bool omega0_in_range(const mpq_class& omega0) { return omega0 > 0 && omega0 < mpq_class(1, 2); }

void check_omega0(double omega0, const std::string& what) {
  if (!(std::isfinite(omega0) && omega0_in_range(mpq_class(omega0))))
    throw ParameterError(what + " must lie in (0, 1/2)");
}

void check_rho0(double rho0, const std::string& what) {
  if (!rho0_in_range(rho0)) throw ParameterError(what + " must be at least sqrt(6)/4 ~ 0.6124");
}

}  // namespace sliverkit::constants
