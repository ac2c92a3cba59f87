// SPDX-License-Identifier: MIT
// The two parameters of every Claim constant: rho0 (Ratio Property [rho0], Section 2)
// and omega0 (Weight Property [omega0], Section 4).  They are read as *exact decimals*:
// "0.45" means 45/100, not the nearest double; every constant is enclosed for that
// exact rational.
#pragma once
#include <gmpxx.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace sliverkit::constants {

/// A malformed number or grid, or a parameter outside the range the formulas need.
/// The message is one line and names the violated constraint.
struct ParameterError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Strict decimal syntax: [+-]digits[.digits][e[+-]digits] (also ".5", "5.").
/// Rejects nan, inf, hex, empty strings, trailing junk, exponents beyond +-1000.
/// `what` names the option in the error message.
mpq_class parse_decimal(const std::string& text, const std::string& what);

/// "v" (one value) or "a:b:s" (a, a+s, ..., up to and including b; exact decimal
/// arithmetic, so 0.05:0.45:0.05 has exactly 9 values).  At most `max_count` values.
std::vector<mpq_class> parse_grid(const std::string& text, const std::string& what,
                                  std::size_t max_count = 100000);

/// The shortest exact decimal text of q if q is a terminating decimal ("0.15", "2",
/// "-1.5e-7" style is never used: plain positional notation); otherwise "num/den".
std::string format_decimal(const mpq_class& q);

/// The range every formula of Claims 2-14 needs, checked exactly on the rationals:
///   omega0 in the open interval (0, 1/2)   (Weight Property [omega0]; 1 - 4 omega0^2 > 0
///                                           in c4, c8, nu0, sigma0);
///   rho0 >= sqrt(6)/4                       (the kit's global rule: the radius-edge ratio
///                                           of the regular tetrahedron is the least
///                                           possible; it also gives the rho0 >= 1/2 that
///                                           arcsin(1/(2 rho0)) of Claim 6 needs).
/// Throws ParameterError naming the constraint.
void check_parameters(const mpq_class& rho0, const mpq_class& omega0);

/// The same two ranges for the parameters of a run, which stay the doubles the user typed
/// (the exactness contract: the truth is the exact value of that double), decided exactly
/// on that value.  The message is "<what> must lie in (0, 1/2)" and "<what> must be at
/// least sqrt(6)/4 ~ 0.6124": the one home of both checks for every command and engine.
void check_omega0(double omega0, const std::string& what = "omega0");
void check_rho0(double rho0, const std::string& what = "rho0");
/// True when rho0 >= sqrt(6)/4 exactly (NaN: false).
bool rho0_in_range(double rho0);
/// True when 0 < omega0 < 1/2 (exact; also for an omega0 typed as a fraction, `tet --omega0 1/3`).
bool omega0_in_range(const mpq_class& omega0);

}  // namespace sliverkit::constants
