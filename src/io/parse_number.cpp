// SPDX-License-Identifier: MIT
#include "io/parse_number.hpp"

#include <cctype>
#include <cmath>

namespace sliverkit::io {

namespace {

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

mpq_class parse_decimal(const std::string& text, const std::string& whole) {
  // [sign] digits [. digits] [e|E [sign] digits]
  std::string s = text;
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    s = s.substr(1);
  }
  long exponent = 0;
  const auto epos = s.find_first_of("eE");
  if (epos != std::string::npos) {
    std::string e = s.substr(epos + 1);
    s = s.substr(0, epos);
    bool eneg = false;
    if (!e.empty() && (e[0] == '+' || e[0] == '-')) {
      eneg = e[0] == '-';
      e = e.substr(1);
    }
    if (!all_digits(e) || e.size() > 6) throw ParseError("malformed exponent in number '" + whole + "'");
    exponent = std::stol(e) * (eneg ? -1 : 1);
  }
  std::string intpart = s, frac;
  const auto dot = s.find('.');
  if (dot != std::string::npos) {
    intpart = s.substr(0, dot);
    frac = s.substr(dot + 1);
  }
  if ((intpart.empty() && frac.empty()) || (!intpart.empty() && !all_digits(intpart)) ||
      (!frac.empty() && !all_digits(frac)))
    throw ParseError("not a number: '" + whole + "'");
  mpz_class num(intpart + frac == "" ? "0" : intpart + frac, 10);
  exponent -= static_cast<long>(frac.size());
  mpz_class scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(std::labs(exponent)));
  mpq_class q = exponent >= 0 ? mpq_class(num * scale) : mpq_class(num, scale);
  q.canonicalize();
  return negative ? mpq_class(-q) : q;
}

}  // namespace

mpq_class parse_rational(const std::string& text) {
  if (text.empty()) throw ParseError("empty number");
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.find("nan") != std::string::npos) throw ParseError("NaN is not allowed: '" + text + "'");
  if (lower.find("inf") != std::string::npos) throw ParseError("infinity is not allowed: '" + text + "'");
  const auto slash = text.find('/');
  if (slash == std::string::npos) return parse_decimal(text, text);
  const mpq_class num = parse_decimal(text.substr(0, slash), text);
  const std::string den_text = text.substr(slash + 1);
  if (!all_digits(den_text)) throw ParseError("malformed denominator in '" + text + "'");
  const mpz_class den(den_text, 10);
  if (den == 0) throw ParseError("zero denominator in '" + text + "'");
  mpq_class q = num / mpq_class(den);
  q.canonicalize();
  return q;
}

}  // namespace sliverkit::io
