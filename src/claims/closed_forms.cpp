// SPDX-License-Identifier: MIT
#include "claims/closed_forms.hpp"

#include <cmath>
#include <cstdio>

namespace sliverkit::claims {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Notation of the derivations below.  Ratio Property [rho0] of a triangle is X <= rho0 L;
/// with the law of sines (an edge is 2X sin of the opposite angle) it says that every angle
/// is at least alpha = asin(1/(2 rho0)) (the shortest edge is opposite the smallest angle,
/// which is at most pi/3).  The triangles of Claims 3 and 4 are exactly the triangles with
/// all angles >= alpha.  Weight Property [omega0] of the search's weights: 0 <= P_i^2 <=
/// omega0^2 N_i^2, N_i the distance from p_i to its nearest other vertex.
struct Params {
  double rho0, omega0, alpha, cos_alpha;
  bool rho0_ge_inv_sqrt2;  ///< rho0 >= 1/sqrt(2), decided exactly: alpha <= pi/4
};

Params params(const Exact& rho0, const Exact& omega0) {
  const double r = rho0.get_d();
  return {r, omega0.get_d(), std::asin(0.5 / r), std::sqrt(1 - 1 / (4 * r * r)), 2 * rho0 * rho0 >= 1};
}

ClosedForm form(double value, std::string formula, std::string attained, bool proved = true) {
  return {value, std::move(formula), std::move(attained), proved};
}

// ---- Claim 3: c3 X^2 <= |pqr| <= C3 X^2, c3 = 1/(4 rho0^3), C3 = pi.
// |pqr| = 2 X^2 sin A sin B sin C.  log sin is concave, so over the polytope {A, B, C >=
// alpha, A + B + C = pi} the product is smallest at a vertex, (alpha, alpha, pi - 2 alpha),
// where |pqr|/X^2 = 2 sin^2 alpha sin 2 alpha = cos(alpha)/(2 rho0^3); and largest at the
// centre (pi/3 each, allowed since rho0 >= sqrt(6)/4 > 1/sqrt(3)): 3 sqrt(3)/4.
std::optional<ClosedForm> claim3(const std::string& step, const Params& p) {
  if (step == "lower")
    return form(1 / (2 * p.cos_alpha), "1/(2 cos alpha) = rho0/sqrt(4 rho0^2 - 1), alpha = asin(1/(2 rho0))",
                "isosceles triangle with angles alpha, alpha, pi - 2 alpha (X = rho0 L)");
  if (step == "upper")
    return form(3 * std::sqrt(3.0) / (4 * kPi), "3 sqrt(3)/(4 pi)", "equilateral triangle");
  // X <= rho0 L: the ratio X/(rho0 L) is 1 on every triangle at the Ratio Property's boundary.
  if (step == "edges_at_least") return form(1, "1", "any triangle with X = rho0 L");
  // Longest edge 2X sin(largest angle); the largest angle ranges over [pi/3, pi - 2 alpha], so
  // the ratio (longest edge)/(2X) reaches 1 (a right angle) iff pi - 2 alpha >= pi/2.
  if (step == "half_longest") {
    if (p.rho0_ge_inv_sqrt2) return form(1, "1 (rho0 >= 1/sqrt(2))", "right triangle with angles >= alpha");
    return form(std::sin(2 * p.alpha), "sin(2 alpha) (rho0 < 1/sqrt(2))",
                "isosceles triangle with angles alpha, alpha, pi - 2 alpha");
  }
  return std::nullopt;
}

// ---- Claim 4: c4 X <= Z <= C4 X, c4 = sqrt(1 - 4 omega0^2), C4 = 1 + 2 rho0 omega0^2.
// With X = 1 and u_i = p_i - x on the unit circle, the orthocentre z = x + d satisfies
// 2 d.(u_j - u_i) = P_i^2 - P_j^2 and Z^2 = |d - u_i|^2 - P_i^2: d is affine in the weights
// and Z^2 is convex in them (|d|^2 convex, the rest affine), so the maxima of Z^2 and of |d|
// over the weight box are at its vertices (P_i^2 in {0, omega0^2 N_i^2}).
//  - lower: the equilateral triangle with all three weights omega0^2 L^2 = 3 omega0^2 X^2 has
//    d = 0 and Z^2 = X^2 (1 - 3 omega0^2), ratio sqrt((1 - 4 omega0^2)/(1 - 3 omega0^2)),
//    independent of rho0.  Its maximality (min Z/X over shapes and weights) is numerical: a
//    grid scan (shapes x weight levels) and the random-start search find nothing larger.
//  - upper: the isosceles triangle with angles alpha, alpha, pi - 2 alpha, its apex a (the
//    vertex of the large angle, whose edges are the short ones, X/rho0) at weight omega0^2
//    X^2/rho0^2 and the others 0: 2 d.(u_b - u_a) = P_a^2 with u_a.u_b = cos 2 alpha gives d =
//    -omega0^2 u_a, so Z^2 = |d - u_b|^2 = (1 + omega0^2)^2 - omega0^2/rho0^2.  Maximality is
//    numerical (scan over the shapes at every vertex of the weight box, and the search).
//  - distance: |x - z| = |d| = omega0^2 X at that configuration (and on the equilateral one
//    with one weight maximal), ratio omega0^2 X/(2 rho0 omega0^2 X) = 1/(2 rho0): the step's
//    constant 2 rho0 is loose by 2 rho0.  Maximality numerical, as above.
//  - strip_width_edge: W = |P^2 - Q^2|/(2|p - q|) <= omega0^2 N_p^2/(2|p - q|) <= omega0^2
//    |p - q|/2, equality when Q = 0, P^2 = omega0^2 |p - q|^2 and N_p = |p - q|: sup 1.
//  - strip_width: from the above, W <= omega0^2 N_p/2 and N_p <= 2X cos(alpha/2) (a vertex of
//    angle theta has edges 2X sin B, 2X sin C with B + C = pi - theta <= pi - alpha; the
//    smaller is at most 2X sin((pi - alpha)/2)), so W/(omega0^2 X) <= cos(alpha/2), attained at
//    the apex of the isosceles triangle with apex angle alpha (P^2 = omega0^2 N_p^2, Q = 0).
//  - weights_vs_2X: max P_i^2/(omega0^2 (2X)^2) <= N_p^2/(4X^2) <= cos^2(alpha/2), the same
//    apex (the step's ratio is of the squares themselves, not their roots).
std::optional<ClosedForm> claim4(const std::string& step, const Params& p) {
  const double w2 = p.omega0 * p.omega0, r = p.rho0;
  const double cos_half = std::sqrt((1 + p.cos_alpha) / 2);
  if (step == "lower")
    return form(std::sqrt((1 - 4 * w2) / (1 - 3 * w2)), "sqrt((1 - 4 omega0^2)/(1 - 3 omega0^2))",
                "equilateral triangle, all weights omega0^2 L^2 (z = x)", false);
  if (step == "upper")
    return form(std::sqrt((1 + w2) * (1 + w2) - w2 / (r * r)) / (1 + 2 * r * w2),
                "sqrt((1 + omega0^2)^2 - omega0^2/rho0^2)/(1 + 2 rho0 omega0^2)",
                "isosceles triangle with angles alpha, alpha, pi - 2 alpha, apex weight omega0^2 L^2, others 0",
                false);
  if (step == "distance")
    return form(1 / (2 * r), "1/(2 rho0) (|x - z| <= omega0^2 X)",
                "isosceles triangle (alpha, alpha, pi - 2 alpha), apex weight omega0^2 L^2, others 0", false);
  if (step == "strip_width_edge")
    return form(1, "1", "P^2 = omega0^2 |p - q|^2 with N_p = |p - q|, Q = 0");
  if (step == "strip_width")
    return form(cos_half, "cos(alpha/2)", "apex of the isosceles triangle with apex angle alpha, P^2 = omega0^2 N_p^2");
  if (step == "weights_vs_2X")
    return form(cos_half * cos_half, "cos^2(alpha/2) = (1 + cos alpha)/2",
                "apex of the isosceles triangle with apex angle alpha, P^2 = omega0^2 N_p^2");
  return std::nullopt;
}

// ---- Claim 5: c5 D/Y <= sigma <= C5 D/Y, c5 = c3/24 = 1/(96 rho0^3), C5 = pi rho0^3/3.
// V = |qrs| D/3 and |qrs| = abc/(4Y) (a, b, c the edges of qrs), so sigma Y/D = abc/(12 L^3)
// with L the shortest edge of the tetrahedron (L <= a, b, c).
//  - lower: the ratio is c5 D/(sigma Y) = L^3/(8 rho0^3 abc) <= 1/(8 rho0^3), equality iff
//    a = b = c = L (e.g. the regular tetrahedron, X/L = sqrt(6)/4 <= rho0).
//  - upper: the ratio is sigma Y/(C5 D) = abc/(4 pi rho0^3 L^3), and abc = 4 |qrs| Y <=
//    3 sqrt(3) Y^3 <= 3 sqrt(3) X^3 <= 3 sqrt(3) rho0^3 L^3: sup 3 sqrt(3)/(4 pi).  Attained
//    when qrs is an equilateral great triangle of the circumsphere (Y = X) and p is on the
//    sphere at distance X/rho0 from q and farther from r, s: p on the meridian through q
//    reaches every distance in (0, sqrt(2) X] from q while staying farther from r and s, so
//    this needs X/rho0 <= sqrt(2) X, i.e. rho0 >= 1/sqrt(2); below, none is known.
//  - Y_vs_L (Y/rho0 <= L): Y <= X <= rho0 L, equality at the same configuration.
//  - face_ratio (Y <= rho0 L(qrs)): Y <= X and L(qrs) >= L give <= 1; equality when qrs is
//    a great triangle with shortest edge X/rho0 and p at its pole (distance sqrt(2) X >= X/rho0).
//  - L_vs_Y (L <= 2Y): L <= L(qrs) <= sqrt(3) Y (a triangle's shortest edge is at most that of
//    the equilateral one with its circumradius): sqrt(3)/2, attained by the regular tetrahedron.
//  - claim3_lower, claim3_upper: Claim 3 on the face qrs, which has Ratio Property [rho0]
//    (face_ratio); the isosceles face (alpha, alpha, pi - 2 alpha) is a great triangle with
//    p at its pole when rho0 >= 1/sqrt(2) (as for face_ratio); the equilateral face is the
//    regular tetrahedron's.
std::optional<ClosedForm> claim5(const std::string& step, const Params& p) {
  const double r3 = p.rho0 * p.rho0 * p.rho0;
  const char* great = "face qrs an equilateral great triangle (Y = X), p on the sphere at distance X/rho0 from q";
  if (step == "lower") return form(1 / (8 * r3), "1/(8 rho0^3)", "face qrs equilateral with side L (regular tetrahedron)");
  if (step == "L_vs_Y") return form(std::sqrt(3.0) / 2, "sqrt(3)/2", "regular tetrahedron");
  if (step == "claim3_upper") return form(3 * std::sqrt(3.0) / (4 * kPi), "3 sqrt(3)/(4 pi)", "regular tetrahedron");
  if (!p.rho0_ge_inv_sqrt2) return std::nullopt;
  if (step == "upper") return form(3 * std::sqrt(3.0) / (4 * kPi), "3 sqrt(3)/(4 pi) (rho0 >= 1/sqrt(2))", great);
  if (step == "Y_vs_L") return form(1, "1 (rho0 >= 1/sqrt(2))", great);
  if (step == "face_ratio")
    return form(1, "1 (rho0 >= 1/sqrt(2))", "face qrs a great triangle with shortest edge X/rho0, p at its pole");
  if (step == "claim3_lower")
    return form(1 / (2 * p.cos_alpha), "1/(2 cos alpha) (rho0 >= 1/sqrt(2))",
                "face qrs a great isosceles triangle (alpha, alpha, pi - 2 alpha), p at its pole");
  return std::nullopt;
}

}  // namespace

std::optional<ClosedForm> closed_form(int claim, const std::string& step, const Exact& rho0, const Exact& omega0) {
  const Params p = params(rho0, omega0);
  switch (claim) {
    case 3: return claim3(step, p);
    case 4: return claim4(step, p);
    case 5: return claim5(step, p);
    default: return std::nullopt;
  }
}

std::string closed_form_text(const std::optional<ClosedForm>& cf) {
  if (!cf) return "closed form: none known";
  char b[48];
  std::snprintf(b, sizeof b, "%.7g", cf->value);
  return std::string("closed form ") + b + " = " + cf->formula + " (" + cf->attained +
         (cf->proved ? "" : "; maximality numerical, not proved") + ")";
}

}  // namespace sliverkit::claims
