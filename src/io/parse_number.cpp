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

std::string shown(const std::string& text) { return quoted_text(text); }

/// Rejects a value whose numerator or denominator (in lowest terms) has more than kMaxDigits digits.
const mpq_class& bounded(const mpq_class& q, const std::string& whole) {
  static const mpz_class limit = [] {
    mpz_class l;
    mpz_ui_pow_ui(l.get_mpz_t(), 10, kMaxDigits);
    return l;
  }();
  if (abs(q.get_num()) >= limit || q.get_den() >= limit)
    throw ParseError("number too large or too precise: " + shown(whole) + " (its numerator and denominator in lowest terms " +
                     "may have at most " + std::to_string(kMaxDigits) + " digits)");
  return q;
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
    if (!all_digits(e)) throw ParseError("malformed exponent in number " + shown(whole));
    const size_t nonzero = e.find_first_not_of('0');
    const std::string significant = nonzero == std::string::npos ? "0" : e.substr(nonzero);
    if (significant.size() > 6 || std::stol(significant) > kMaxExponent)
      throw ParseError("exponent out of range in number " + shown(whole) + " (at most " +
                       std::to_string(kMaxExponent) + " in absolute value)");
    exponent = std::stol(significant) * (eneg ? -1 : 1);
  }
  std::string intpart = s, frac;
  const auto dot = s.find('.');
  if (dot != std::string::npos) {
    intpart = s.substr(0, dot);
    frac = s.substr(dot + 1);
  }
  if ((intpart.empty() && frac.empty()) || (!intpart.empty() && !all_digits(intpart)) ||
      (!frac.empty() && !all_digits(frac)))
    throw ParseError("not a number: " + shown(whole));
  mpz_class num(intpart + frac == "" ? "0" : intpart + frac, 10);
  exponent -= static_cast<long>(frac.size());
  mpz_class scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(std::labs(exponent)));
  mpq_class q = exponent >= 0 ? mpq_class(num * scale) : mpq_class(num, scale);
  q.canonicalize();
  return negative ? mpq_class(-q) : q;
}

}  // namespace

std::string printable_text(const std::string& text) {
  std::string s;
  for (char c : text.substr(0, 40)) s += (static_cast<unsigned char>(c) < 32 || c == 127) ? '?' : c;
  return text.size() > 40 ? s + "..." : s;
}

std::string quoted_text(const std::string& text) { return "'" + printable_text(text) + "'"; }

mpq_class parse_rational(const std::string& text) {
  if (text.empty()) throw ParseError("empty number");
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.find("nan") != std::string::npos) throw ParseError("NaN is not allowed: " + shown(text));
  if (lower.find("inf") != std::string::npos) throw ParseError("infinity is not allowed: " + shown(text));
  const auto slash = text.find('/');
  if (slash == std::string::npos) return bounded(parse_decimal(text, text), text);
  const mpq_class num = parse_decimal(text.substr(0, slash), text);
  const std::string den_text = text.substr(slash + 1);
  if (!all_digits(den_text)) throw ParseError("malformed denominator in " + shown(text));
  const mpz_class den(den_text, 10);
  if (den == 0) throw ParseError("zero denominator in " + shown(text));
  mpq_class q = num / mpq_class(den);
  q.canonicalize();
  return bounded(q, text);
}

}  // namespace sliverkit::io
