// SPDX-License-Identifier: MIT
// An independent evaluation of every constant in plain double, written from the paper's
// printed formulas (not from the library's rewritten forms).  Where a constant overflows
// double it is evaluated in log form through asymptotic identities that are exact to far
// below double precision at the paper's magnitudes:
//   rho1 - sqrt(rho1^2 - u) = u / (2 rho1) (1 + O(u/rho1^2)),   u/rho1^2 < 10^-100;
//   atan(x) = x (1 + O(x^2)),  1 - cos(y) = y^2/2 (1 + O(y^2)),   x, y < 10^-50;
//   log10(m (A + B) - B) = log10 m + log10(A + B) + O(1/m),          m > 10^100;
//   log10 delta0 = 3 (log10 2 + 2 L) + O(nu0^-2), and so on.
// The precondition (checked by the caller): log10 rho1 > 50.
#pragma once
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace sliverkit::testing {

inline std::map<std::string, double> double_reference(double r, double w) {
  std::map<std::string, double> d;
  const double pi = std::acos(-1.0);
  d["c2"] = std::sqrt(1 - 2 * w * w);
  d["C2"] = 1;
  d["c3"] = 1 / (4 * r * r * r);
  d["C3"] = pi;
  d["c4"] = std::sqrt(1 - 4 * w * w);
  d["C4"] = 1 + 2 * r * w * w;
  const double C = 2, c = 1 / r;  // Claim 5: Y ~ L with constants c = 1/rho0, C = 2
  d["c5"] = d["c3"] / (3 * C * C * C);
  d["C5"] = d["C3"] / (3 * c * c * c);
  const double tau = std::asin(1 / (2 * r)) / 2;
  d["tau"] = tau;
  const double M = std::max(2 * r / std::sin(tau), 4 * r * r);
  d["M"] = M;
  const double cexp = 2 / (1 - std::cos(tau / 4));  // as printed; ~3 digits lost, fine
  d["c_exp"] = cexp;
  d["log10_cT"] = std::log10(64 * r * r) + cexp * std::log10(M);
  const double lr1 = std::log10(1 + w) + d["log10_cT"];
  d["log10_rho1"] = lr1;
  d["log10_c8"] = std::log10(std::sqrt(1 - 4 * w * w) / 2) - lr1;
  d["log10_C8"] = -d["log10_c8"];
  // eta0 = 1/2 atan((rho1 - sqrt(rho1^2 + w^2 - 1/4)) / sqrt(w^2 + 1/4))
  //      = (1/4 - w^2) / (4 rho1 sqrt(w^2 + 1/4)) to double precision.
  const double le = std::log10((0.25 - w * w) / (4 * std::sqrt(w * w + 0.25))) - lr1;
  d["log10_eta0"] = le;
  d["c9"] = (1 - w) / 2;
  d["C9"] = 1 / d["c9"];
  // m = 2 / (1 - cos(eta0/4)) = 2 / (eta0^2/32) = 64 / eta0^2.
  const double lm = std::log10(64.0) - 2 * le;
  d["log10_m"] = lm;
  const double A = std::log10(2 / (1 - w));
  const double B = std::log10(2 / std::sqrt(1 - 4 * w * w)) + lr1;
  const double lL = lm + std::log10(A + B);  // log10 log10 nu0
  d["log10_log10_nu0"] = lL;
  d["log10_log10_delta0"] = std::log10(6.0) + lL;  // log10(3 * 2 L)
  d["log10_c12"] = lr1;                            // sqrt(rho1^2 - u) = rho1 (1 - ...)
  d["log10_c14"] = std::log10(8 / d["c5"]) + lr1;
  d["log10_neg_log10_sigma0"] = std::log10(20.0) + lL;  // 2L + 9 * 2L
  return d;
}

}  // namespace sliverkit::testing
