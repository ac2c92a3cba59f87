// SPDX-License-Identifier: MIT
// Every constant of Claims 2-14 and of the Sliver Theorem ("Sliver Exudation", Cheng,
// Dey, Edelsbrunner, Facello, Teng; Sections 4-6) as a rigorous enclosure, a function of
// the exact rationals rho0 and omega0.
//
// Doubly-exponential constants are carried in log form.  At rho0 = 1 already
// c_T ~ 10^831, eta0 ~ 10^-832, m ~ 10^1665 and nu0 = 10^(10^1668): the pipeline never
// forms c_T, rho1, eta0 or m themselves but only their log10, so no exponent range is
// ever exceeded (direct_route() forms them, for the cross-check tests only).
// The formulas actually evaluated (and where they differ in form from the printed ones,
// why) are listed in constant_catalog() and in paper-constants/README.md.
#pragma once
#include "constants/interval.hpp"

#include <gmpxx.h>

#include <string>
#include <utility>
#include <vector>

namespace sliverkit::constants {

/// One row of the machine-readable table of constants (paper-constants/constants.csv).
struct ConstantInfo {
  const char* name;       // output key, e.g. "log10_eta0"
  const char* symbol;     // the paper's constant, e.g. "eta0"
  const char* claim;      // "Claim 9"
  const char* printed;    // formula as printed in the paper (after transcription fixes)
  const char* evaluated;  // the algebraically equal form the kit evaluates
  const char* depends;    // constants / parameters it is built from
  const char* notes;      // errata pointer or remarks ("" if none)
};

/// All reported constants, in output order.
const std::vector<ConstantInfo>& constant_catalog();

struct ClaimConstants {
  mpq_class rho0;
  mpq_class omega0;
  int digits = 0;
  mpfr_prec_t prec = 0;
  /// (name, enclosure) in constant_catalog() order.
  std::vector<std::pair<std::string, Interval>> values;
  /// log10 nu0, log10 delta0, -log10 sigma0 themselves, when they fit MPFR's default
  /// exponent range (they do unless log10 log10 nu0 > 10^6); empty otherwise.
  std::vector<std::pair<std::string, Interval>> extras;

  /// The enclosure named `name` (from values or extras); throws std::out_of_range.
  const Interval& get(const std::string& name) const;
};

/// Working precision in bits for `digits` significant decimal digits of output:
/// enough that every reported enclosure has relative width below 10^-(digits-3).
mpfr_prec_t working_precision(int digits);

/// Evaluates every constant.  Checks the parameter range first (check_parameters) and
/// digits in [4, 100000]; throws ParameterError otherwise.
ClaimConstants evaluate_claim_constants(const mpq_class& rho0, const mpq_class& omega0,
                                        int digits);

// ---- stages, exposed so tests can compare routes -----------------------------------

/// Claim 10, 11 and the Sliver Theorem from (log10 m, log10 rho1, log10 c12, c5, omega0),
/// entirely in log form.
struct LateStage {
  Interval log10_log10_nu0;
  Interval log10_log10_delta0;
  Interval log10_neg_log10_sigma0;
  bool has_plain_logs = false;  // the next three are set
  Interval log10_nu0;
  Interval log10_delta0;
  Interval neg_log10_sigma0;
};
LateStage late_stage_log_route(const Interval& log10_m, const Interval& log10_rho1,
                               const Interval& log10_c12, const Interval& c5,
                               const mpq_class& omega0, mpfr_prec_t prec);

/// The same three constants formed directly (nu0 = (2/(1-w))^m (2 rho1/sqrt(1-4w^2))^(m-1),
/// delta0 = (2 nu0^2+1)^3, sigma0 = c5 (1-4w^2) w^2 / (8 c12 rho1^2 nu0^2 (2 nu0^2+1)^9)),
/// then logged.  Only usable when nu0 fits the exponent range (synthetic small m, rho1).
LateStage late_stage_direct(const Interval& m, const Interval& rho1, const Interval& c12,
                            const Interval& c5, const mpq_class& omega0, mpfr_prec_t prec);

/// Claims 6-10 formed directly (c_T = 64 rho0^2 M^c etc.), for the log-vs-direct test.
/// eta0 uses the cancellation-free numerator (1/4 - w^2) / (rho1 + c12); m uses
/// 1 - cos(x) = 2 sin^2(x/2).  Needs the values to fit MPFR's exponent range
/// (rho0 up to about 100).
struct DirectRoute {
  Interval cT, rho1, c12, eta0, m;
};
DirectRoute direct_route(const mpq_class& rho0, const mpq_class& omega0, mpfr_prec_t prec);

/// The printed, cancelling forms, kept to show why they are not used:
/// eta0 = 1/2 atan((rho1 - sqrt(rho1^2 + w^2 - 1/4)) / sqrt(w^2 + 1/4)) and
/// m = 2 / (1 - cos(eta0/4)).  Both are still valid enclosures, but at ordinary precision
/// the first one contains 0 (all digits cancel) and the second one throws
/// std::domain_error (division by an enclosure of 1 - cos(x) that contains 0).
Interval eta0_printed_form(const Interval& rho1, const mpq_class& omega0);
Interval m_printed_form(const Interval& eta0);

}  // namespace sliverkit::constants
