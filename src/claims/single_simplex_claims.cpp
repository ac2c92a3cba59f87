// SPDX-License-Identifier: MIT
// Claims 1-5 and 12-14 of "Sliver Exudation" (Sections 3, 4, 6): the claims about one
// simplex, each with every step of its proof decided exactly (proofs/claimNN.md lists
// the steps in the same order as the StepSpec vectors below).
#include "claims/claim_check.hpp"
#include "claims/samplers.hpp"

#include "geometry/apex.hpp"
#include "geometry/existence_interval.hpp"
#include "geometry/orthosphere.hpp"

#include <algorithm>
#include <cmath>

namespace sliverkit::claims {
namespace {

using geometry::cross;
using geometry::dot;
using geometry::squared_distance;
using geometry::squared_norm;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// LHS^2 <= RHS^2 for non-negative LHS, RHS given by their squares.
StepOutcome sq_le(const Exact& l2, const Exact& r2) {
  return {le(l2, r2), log10_ratio_from_squares(l2, r2)};
}
/// LHS <= RHS for non-negative quantities (ratio of the quantities themselves).
StepOutcome lin_le(const Exact& l, const Exact& r) { return {le(l, r), log10_ratio(l, r)}; }
/// LHS^2 <= K^2 R^2 with K^2 enclosed in [k_lo, k_hi]; the ratio uses k_lo.
StepOutcome sq_le_enclosed(const Exact& l2, const Exact& k_lo, const Exact& k_hi, const Exact& r2) {
  return {le_enclosed(l2, k_lo, k_hi, r2), log10_ratio_from_squares(l2, Exact(k_lo * r2))};
}
StepOutcome from_sign(int s, double log10_ratio) {
  return {s >= 0 ? Verdict::held : Verdict::violated, log10_ratio};
}
StepOutcome na() { return {}; }

Exact max_weight(const std::vector<WPoint>& pts) {
  Exact m = pts[0].weight;
  for (const auto& w : pts) m = std::max(m, w.weight);
  return m;
}

std::string tet_hypotheses(const Configuration& c, const Context& ctx, bool weights) {
  if (c.points.size() != 4) return "needs 4 points";
  if (weights) {
    auto w = check_weight_property(c.points, ctx.omega0);
    if (!w.empty()) return w;
  }
  return check_ratio_property(c.points, ctx.rho0);
}

// ---------------------------------------------------------------- Claim 1 (Section 3)
ClaimCheck claim01() {
  ClaimCheck c;
  c.number = 1;
  c.title = "orthogonality is inherited by cross-sections through p";
  c.statement = "If (p, P^2) _|_ (z, Z^2) then any plane through p intersects the two spheres in two "
                "orthogonal circles.";
  c.hypotheses = "p^ _|_ z^ exactly (Z^2 = |p - z|^2 - P^2, possibly negative); any plane through p "
                 "(normal n != 0); for the corollary, two spheres orthogonal to p^ and q^";
  c.steps = {
      {"orthogonal_circles", "|u - v|^2 = U^2 + V^2 (u = p, U^2 = P^2, v = foot of z, V^2 = Z^2 - |z - v|^2)",
       StepKind::identity, StepRole::conclusion},
      {"pythagoras", "|u - v|^2 = |u - z|^2 - |z - v|^2", StepKind::identity, StepRole::step},
      {"orthogonality", "|u - z|^2 = P^2 + Z^2", StepKind::identity, StepRole::step},
      {"line_corollary", "all circles orthogonal to p^ and q^ meet line pq in the same two points",
       StepKind::identity, StepRole::step},
  };
  c.sample = [](Rng& rng, const Context&) {
    Configuration cf;
    const auto rp = [&rng] {
      return Vec3<Exact>{random_dyadic(rng, -1, 1, 12), random_dyadic(rng, -1, 1, 12), random_dyadic(rng, -1, 1, 12)};
    };
    WPoint p{rp(), rng.coin(0.3) ? Exact(0) : random_dyadic(rng, -0.5, 0.5, 12)};
    WPoint z{rp(), 0};
    z.weight = squared_distance(p.point, z.point) - p.weight;
    Vec3<Exact> n = rp();
    if (rng.coin(0.2)) n = cross(z.point - p.point, rp());  // plane through p and z
    if (squared_norm(n) == 0) n = {1, 0, 0};
    WPoint q{rp(), random_dyadic(rng, -0.5, 0.5, 12)};
    if (q.point == p.point) q.point.x += 1;
    cf.points = {p, z, WPoint{n, 0}, q};
    // Two spheres orthogonal to p^ and q^: centres on the radical plane 2 c.(q - p) = k.
    const Vec3<Exact> e = q.point - p.point;
    const Exact k = squared_norm(q.point) - squared_norm(p.point) + p.weight - q.weight;
    for (int i = 0; i < 2; ++i) {
      Vec3<Exact> cc = rp();
      const Exact t = (k - 2 * dot(cc, e)) / (2 * squared_norm(e));
      cc = cc + t * e;
      cf.others.push_back({cc, squared_distance(cc, p.point) - p.weight});
    }
    return cf;
  };
  c.check_hypotheses = [](const Configuration& cf, const Context&) -> std::string {
    if (cf.points.size() != 4 || cf.others.size() != 2) return "needs p^, z^, n, q^ and two spheres";
    const auto& p = cf.points[0];
    if (geometry::power_distance(p, cf.points[1]) != 0) return "p^ and z^ are not orthogonal";
    if (squared_norm(cf.points[2].point) == 0) return "zero plane normal";
    if (cf.points[3].point == p.point) return "p = q";
    for (const auto& s : cf.others)
      if (geometry::power_distance(p, s) != 0 || geometry::power_distance(cf.points[3], s) != 0)
        return "corollary sphere not orthogonal to p^ and q^";
    return "";
  };
  c.evaluate = [](const Configuration& cf, const Context&, std::vector<StepOutcome>& out) {
    const auto& p = cf.points[0];
    const auto& z = cf.points[1];
    const auto& n = cf.points[2].point;
    const Vec3<Exact> v = z.point - Exact(dot(z.point - p.point, n) / squared_norm(n)) * n;
    const Exact U2 = p.weight, V2 = z.weight - squared_distance(z.point, v);
    const Exact uv2 = squared_distance(p.point, v);
    out[0] = identity_outcome(uv2 == U2 + V2);
    out[1] = identity_outcome(uv2 == squared_distance(p.point, z.point) - squared_distance(z.point, v));
    out[2] = identity_outcome(squared_distance(p.point, z.point) == p.weight + z.weight);
    // |p + s(q - p) - c|^2 = W^2: coefficients (|q-p|^2, -2 (c - p).(q - p), |c - p|^2 - W^2).
    const auto coeffs = [&](const WPoint& s) {
      const Vec3<Exact> e = cf.points[3].point - p.point;
      return std::make_pair(Exact(-2 * dot(s.point - p.point, e)),
                            Exact(squared_distance(s.point, p.point) - s.weight));
    };
    out[3] = identity_outcome(coeffs(cf.others[0]) == coeffs(cf.others[1]));
  };
  return c;
}

// ---------------------------------------------------------------- Claim 2 (Section 4)
ClaimCheck claim02() {
  ClaimCheck c;
  c.number = 2;
  c.title = "weighted distance ~ Euclidean distance";
  c.statement = "If a pair of spheres p^, q^ has Weight Property [omega0] then ||p - q|| ~ ||p^ - q^||, "
                "c2 = sqrt(1 - 2 omega0^2), C2 = 1.";
  c.hypotheses = "0 <= P^2, Q^2 <= omega0^2 |p - q|^2";
  c.steps = {
      {"lower", "c2 |p - q| <= ||p^ - q^||", StepKind::inequality, StepRole::conclusion},
      {"upper", "||p^ - q^|| <= C2 |p - q|", StepKind::inequality, StepRole::conclusion},
      {"definition", "||p^ - q^||^2 = |p - q|^2 - P^2 - Q^2", StepKind::identity, StepRole::step},
      {"weight_sum", "P^2 + Q^2 <= 2 omega0^2 |p - q|^2", StepKind::inequality, StepRole::step},
  };
  c.layout = {2, true, true};
  c.sample = [](Rng& rng, const Context& ctx) {
    Configuration cf;
    cf.points.resize(2);
    for (auto& w : cf.points)
      w.point = {random_dyadic(rng, 0, 1), random_dyadic(rng, 0, 1), random_dyadic(rng, 0, 1)};
    if (cf.points[0].point == cf.points[1].point) cf.points[1].point.x += 1;
    assign_weights(rng, cf.points, ctx.omega0);
    return cf;
  };
  c.check_hypotheses = [](const Configuration& cf, const Context& ctx) -> std::string {
    if (cf.points.size() != 2) return "needs 2 points";
    if (cf.points[0].point == cf.points[1].point) return "p = q";
    return check_weight_property(cf.points, ctx.omega0);
  };
  c.evaluate = [](const Configuration& cf, const Context& ctx, std::vector<StepOutcome>& out) {
    const auto &p = cf.points[0], &q = cf.points[1];
    const Exact d2 = squared_distance(p.point, q.point);
    const Exact w2 = d2 - p.weight - q.weight;
    const Exact c2sq = 1 - 2 * ctx.omega0_sq();
    out[0] = sq_le(c2sq * d2, w2);
    out[1] = sq_le(w2, d2);
    out[2] = identity_outcome(geometry::power_distance(p, q) == w2);
    out[3] = lin_le(p.weight + q.weight, 2 * ctx.omega0_sq() * d2);
  };
  return c;
}

// ---------------------------------------------------------------- Claim 3 (Section 4)
ClaimCheck claim03() {
  ClaimCheck c;
  c.number = 3;
  c.title = "area ~ squared circumradius";
  c.statement = "If pqr has Ratio Property [rho0] then X^2 ~ |pqr|, c3 = 1/(4 rho0^3), C3 = pi.";
  c.hypotheses = "X/L <= rho0 for the triangle (X circumradius, L shortest edge)";
  c.steps = {
      {"lower", "c3 X^2 <= |pqr|", StepKind::inequality, StepRole::conclusion},
      {"upper", "|pqr| <= C3 X^2 (C3 = pi, enclosed)", StepKind::inequality, StepRole::conclusion},
      {"area_formula", "|pqr| = |p-q| |q-r| |r-p| / (4X)", StepKind::identity, StepRole::step},
      {"central_angle", "angle pxr = 2 psi (psi the angle at q): cos(pxr) = 1 - 2 sin^2 psi",
       StepKind::identity, StepRole::step},
      {"edges_at_least", "every edge >= X / rho0", StepKind::inequality, StepRole::step},
      {"half_longest", "longest edge <= 2X", StepKind::inequality, StepRole::step},
  };
  c.layout = {3, false, true, true};
  c.sample = [](Rng& rng, const Context& ctx) {
    Configuration cf;
    cf.points = sample_triangle(rng, ctx.rho0, random_triangle_kind(rng));
    return cf;
  };
  c.check_hypotheses = [](const Configuration& cf, const Context& ctx) -> std::string {
    if (cf.points.size() != 3) return "needs 3 points";
    return check_ratio_property(cf.points, ctx.rho0);
  };
  c.evaluate = [](const Configuration& cf, const Context& ctx, std::vector<StepOutcome>& out) {
    const auto &p = cf.points[0].point, &q = cf.points[1].point, &r = cf.points[2].point;
    const auto circ = geometry::circumcircle(p, q, r);
    const Exact X2 = circ->weight;
    const Vec3<Exact> x = circ->point;
    const Vec3<Exact> n = cross(p - q, r - q);
    const Exact A2 = squared_norm(n) / 4;
    const Exact c2 = squared_distance(p, q), a2 = squared_distance(q, r), b2 = squared_distance(r, p);
    const Exact L2 = std::min({a2, b2, c2}), M2 = std::max({a2, b2, c2});
    const Exact r3 = ctx.rho0 * ctx.rho0 * ctx.rho0;
    out[0] = sq_le(X2 * X2 / (16 * r3 * r3), A2);
    out[1] = sq_le_enclosed(A2, ctx.k.pi_lo * ctx.k.pi_lo, ctx.k.pi_hi * ctx.k.pi_hi, X2 * X2);
    out[2] = identity_outcome(16 * A2 * X2 == a2 * b2 * c2);
    out[3] = identity_outcome(dot(p - x, r - x) * c2 * a2 == X2 * (c2 * a2 - 2 * squared_norm(n)));
    out[4] = sq_le(X2, ctx.rho0 * ctx.rho0 * L2);
    out[5] = sq_le(M2, 4 * X2);
  };
  return c;
}

// ---------------------------------------------------------------- Claim 4 (Section 4)
/// Fig. 6 at a vertex of a triangle with normal n, in-edge e1 and out-edge e2: the perpendicular
/// bisectors k, l of the edges run along tk = n x e1, tl = n x e2, and d = z - x is
/// (an tk + bn tl) / Gram (Gram = Tkk Tll - Tkl^2 > 0), so z lies in the sector of k, l between
/// sgn(an) tk and sgn(bn) tl.
struct BisectorFrame {
  Exact dk, dl;    ///< d.tk, d.tl
  Exact Tkk, Tll;  ///< |tk|^2, |tl|^2
  Exact an, bn;    ///< d's coordinates along tk, tl, times the Gram determinant
};
BisectorFrame bisector_frame(const Vec3<Exact>& n, const Vec3<Exact>& e1, const Vec3<Exact>& e2, const Vec3<Exact>& d) {
  const Vec3<Exact> tk = cross(n, e1), tl = cross(n, e2);
  BisectorFrame f{dot(d, tk), dot(d, tl), squared_norm(tk), squared_norm(tl), 0, 0};
  const Exact Tkl = dot(tk, tl);
  f.an = f.dk * f.Tll - f.dl * Tkl;
  f.bn = f.dl * f.Tkk - f.dk * Tkl;
  return f;
}

/// The repaired parallelogram step of Claim 4 (paper-constants/ERRATA.md, E3), decided exactly
/// on the triangle tri (Weight Property [omega0] holds) with circumcentre x and orthocentre z = x + d,
/// X2 = X^2.  At a vertex v with edges e1 = v - u (in) and e2 = w - v (out), the perpendicular
/// bisectors k, l of the edges run along tk = n x e1, tl = n x e2 (bisector_frame); with d = a tk + b tl
/// the sector of k, l that contains z lies between sgn(a) tk and sgn(b) tl and has cosine
/// cos 2phi = sgn(a) sgn(b) e1.e2 / (|e1||e2|): for sgn(a) sgn(b) >= 0 it is the angle between e1 and e2,
/// pi - psi_v.  Then z is the far vertex of the parallelogram of the strips between k, l and their
/// power bisectors, of widths W_i = |P_i^2 - Q_i^2| / (2 |e_i|), and
///   |x - z|^2 = (W1^2 + W2^2 + 2 W1 W2 cos 2phi) / sin^2 2phi <= W^2 max(1/sin^2 phi, 1/sin^2 2phi)
/// (a convex function of (W1, W2) on [0, W]^2, largest at (W, W) or (W, 0)); as first argued E3
/// kept only 1/sin phi, which fails for phi > 60 degrees with unequal widths.  out[0..4] are the
/// steps E3_pair_sin_phi .. E3_distance.
void evaluate_e3_repair(const WPoint* const tri[3], const Vec3<Exact>& d, const Exact& X2, const Context& ctx,
                        StepOutcome* out) {
  const Exact d2 = squared_norm(d);
  if (sgn(d2) == 0) {  // z = x: |x - z| = 0, no parallelogram is needed
    for (int i = 0; i < 5; ++i) out[i] = na();
    return;
  }
  const Exact rho2 = ctx.rho0 * ctx.rho0, w2 = ctx.omega0_sq(), w4 = w2 * w2;
  const Vec3<Exact> n = cross(tri[1]->point - tri[0]->point, tri[2]->point - tri[0]->point);
  for (int v = 1; v <= 3; ++v) {  // q, r, p: the paper's pair (pq, qr) first
    const WPoint &a = *tri[(v + 2) % 3], &b = *tri[v % 3], &c = *tri[(v + 1) % 3];
    const Vec3<Exact> e1 = b.point - a.point, e2 = c.point - b.point;
    const BisectorFrame f = bisector_frame(n, e1, e2, d);
    if (sgn(f.an) * sgn(f.bn) < 0) continue;  // the sector of angle psi_v
    const Exact e1sq = squared_norm(e1), e2sq = squared_norm(e2);
    const Exact cc = dot(e1, e2), M = e1sq * e2sq;  // cos 2phi = cc / sqrt(M)
    const Exact dw1 = a.weight - b.weight, dw2 = b.weight - c.weight;
    const Exact W1 = dw1 * dw1 / (4 * e1sq), W2 = dw2 * dw2 / (4 * e2sq);  // squared strip widths
    const Exact Wsq = std::max(W1, W2);
    const double cos2phi = cc.get_d() / std::sqrt(M.get_d());
    const double sin2_phi = std::max(0.0, (1 - cos2phi) / 2);     // sin^2 phi
    const Exact sin2_2phi = 1 - cc * cc / M;                      // sin^2 2phi, rational
    const double sin2_2phi_d = sin2_2phi.get_d();
    const Exact kappa = 1 - 1 / (2 * rho2);  // sin phi >= 1/(2 rho0)  iff  cos 2phi <= kappa
    out[0] = from_sign(sign_a_plus_b_sqrt(Exact(-cc), kappa, M), 0.5 * std::log10((1 / (4 * rho2.get_d())) / sin2_phi));
    out[1] = {le(Exact(M / (4 * rho2)), Exact(M - cc * cc)),
              0.5 * std::log10((1 / (4 * rho2.get_d())) / sin2_2phi_d)};
    // d2 sin^2 phi <= W^2  iff  (2 W^2 - d2) sqrt(M) + d2 cc >= 0.
    const int as_stated = sign_a_plus_b_sqrt(Exact(d2 * cc), Exact(2 * Wsq - d2), M);
    const double l_phi = 0.5 * std::log10(d2.get_d() * sin2_phi / Wsq.get_d());
    const double l_2phi = 0.5 * std::log10(d2.get_d() * sin2_2phi_d / Wsq.get_d());
    out[2] = from_sign(as_stated, l_phi);
    const bool by_2phi = d2 * sin2_2phi <= Wsq;
    out[3] = {as_stated >= 0 || by_2phi ? Verdict::held : Verdict::violated, std::min(l_phi, l_2phi)};
    // W^2 <= 4 rho0^2 omega0^4 X^2 sin^2 phi  iff  (B - 2 W^2) sqrt(M) - B cc >= 0, B = 4 rho0^2 omega0^4 X^2;
    // W^2 <= B sin^2 2phi, rational.
    const Exact B = 4 * rho2 * w4 * X2;
    const bool phi_ok = sign_a_plus_b_sqrt(Exact(-B * cc), Exact(B - 2 * Wsq), M) >= 0;
    const bool two_phi_ok = Wsq <= B * sin2_2phi;
    out[4] = {phi_ok && two_phi_ok ? Verdict::held : Verdict::violated,
              0.5 * std::max(std::log10(Wsq.get_d() / (B.get_d() * sin2_phi)),
                             std::log10(Wsq.get_d() / (B.get_d() * sin2_2phi_d)))};
    return;
  }
  out[0] = {Verdict::violated, kInf};  // no vertex has the sector pi - psi containing z
  for (int i = 1; i < 5; ++i) out[i] = na();
}

ClaimCheck claim04() {
  ClaimCheck c;
  c.number = 4;
  c.title = "circumradius ~ orthoradius of a triangle";
  c.statement = "If p^, q^, r^ have Weight Property [omega0] and pqr has Ratio Property [rho0] then X ~ Z, "
                "c4 = sqrt(1 - 4 omega0^2), C4 = 1 + 2 rho0 omega0^2.";
  c.hypotheses = "pairwise Weight Property [omega0]; X/L <= rho0 for the triangle";
  c.steps = {
      {"lower", "c4 X <= Z", StepKind::inequality, StepRole::conclusion},
      {"upper", "Z <= C4 X", StepKind::inequality, StepRole::conclusion},
      {"min_weighted_distance", "Z^2 >= min_i ||x - p_i^||^2 = X^2 - max_i P_i^2", StepKind::inequality,
       StepRole::step},
      {"weights_vs_2X", "max_i P_i^2 <= omega0^2 (2X)^2", StepKind::inequality, StepRole::step},
      {"z_on_power_bisectors", "2 (z - x).(q - p) = P^2 - Q^2 and 2 (z - x).(r - q) = Q^2 - R^2",
       StepKind::identity, StepRole::step},
      {"strip_width_edge", "W = |P^2 - Q^2| / (2|p - q|) <= omega0^2 |p - q| / 2 (every edge)",
       StepKind::inequality, StepRole::step},
      {"strip_width", "W <= omega0^2 X (every edge)", StepKind::inequality, StepRole::step},
      {"sin_phi", "sin phi >= 1/(2 rho0) (2 phi the parallelogram angle at x, edges pq, qr)",
       StepKind::inequality, StepRole::step},
      {"sin_xi", "sin xi >= sin phi (xi >= phi the larger angle between xz and k, l)", StepKind::inequality,
       StepRole::step},
      {"distance_vs_phi", "|x - z| <= omega0^2 X / sin phi", StepKind::inequality, StepRole::step},
      {"distance", "|x - z| <= 2 rho0 omega0^2 X", StepKind::inequality, StepRole::step},
      {"triangle_inequality", "Z <= X + |x - z|", StepKind::inequality, StepRole::step},
      // ERRATA E3: the repair of the sin_phi / sin_xi steps (both fail on samples, see TIGHTNESS.md).
      {"E3_pair_sin_phi",
       "some vertex v has the sector of its two edges' bisectors that contains z of angle 2 phi = pi - psi_v; "
       "for the first such vertex (q, r, p) sin phi >= 1/(2 rho0) (violated if no vertex has one)",
       StepKind::inequality, StepRole::repair, "", "E3"},
      {"E3_pair_sin_2phi", "sin 2phi >= 1/(2 rho0) for the same pair", StepKind::inequality, StepRole::repair, "",
       "E3"},
      {"E3_parallelogram_as_stated",
       "|x - z| <= W / sin phi, W the larger strip width of the pair's two edges (E3 as first argued)",
       StepKind::inequality, StepRole::repair, "", "E3"},
      {"E3_parallelogram", "|x - z| <= W max(1/sin phi, 1/sin 2phi) (a parallelogram with strip widths <= W)",
       StepKind::inequality, StepRole::repair, "", "E3"},
      {"E3_distance", "W max(1/sin phi, 1/sin 2phi) <= 2 rho0 omega0^2 X: the chain to Z <= C4 X closes",
       StepKind::inequality, StepRole::repair, "", "E3"},
  };
  c.layout = {3, true, true, true};
  c.sample = [](Rng& rng, const Context& ctx) {
    Configuration cf;
    cf.points = sample_triangle(rng, ctx.rho0, random_triangle_kind(rng));
    assign_weights(rng, cf.points, ctx.omega0);
    return cf;
  };
  c.check_hypotheses = [](const Configuration& cf, const Context& ctx) -> std::string {
    if (cf.points.size() != 3) return "needs 3 points";
    auto w = check_weight_property(cf.points, ctx.omega0);
    return w.empty() ? check_ratio_property(cf.points, ctx.rho0) : w;
  };
  c.evaluate = [](const Configuration& cf, const Context& ctx, std::vector<StepOutcome>& out) {
    const auto &p = cf.points[0], &q = cf.points[1], &r = cf.points[2];
    const auto circ = geometry::circumcircle(p.point, q.point, r.point);
    const auto orth = geometry::orthocircle(p, q, r);
    const Exact X2 = circ->weight, Z2 = orth->weight;
    const Vec3<Exact> d = orth->point - circ->point;
    const Exact d2 = squared_norm(d);
    const Exact w2 = ctx.omega0_sq(), w4 = w2 * w2, rho2 = ctx.rho0 * ctx.rho0;
    // Conclusions.
    if (sgn(Z2) <= 0) out[0] = {Verdict::violated, kInf};
    else out[0] = sq_le((1 - 4 * w2) * X2, Z2);
    const Exact C4 = 1 + 2 * ctx.rho0 * w2;
    out[1] = sgn(Z2) <= 0 ? StepOutcome{Verdict::held, -kInf} : sq_le(Z2, C4 * C4 * X2);
    // Z^2 >= X^2 - max P^2 (compared as squares, the printed form).
    const Exact mw = max_weight(cf.points);
    out[2] = {le(X2 - mw, Z2), sgn(Z2) <= 0 ? kInf : log10_ratio(X2 - mw, Z2)};
    out[3] = lin_le(mw, 4 * w2 * X2);
    out[4] = identity_outcome(2 * dot(d, q.point - p.point) == p.weight - q.weight &&
                              2 * dot(d, r.point - q.point) == q.weight - r.weight);
    const WPoint* tri[3] = {&p, &q, &r};
    StepOutcome e5{Verdict::held, -kInf}, e6{Verdict::held, -kInf};
    for (int i = 0; i < 3; ++i) {
      const WPoint &a = *tri[i], &b = *tri[(i + 1) % 3];
      const Exact e2 = squared_distance(a.point, b.point);
      const Exact dw = abs(Exact(a.weight - b.weight));
      const StepOutcome s5 = lin_le(dw, w2 * e2);
      const StepOutcome s6 = sq_le(dw * dw, 4 * w4 * X2 * e2);
      if (s5.verdict == Verdict::violated) e5.verdict = Verdict::violated;
      if (s6.verdict == Verdict::violated) e6.verdict = Verdict::violated;
      e5.log10_ratio = std::max(e5.log10_ratio, s5.log10_ratio);
      e6.log10_ratio = std::max(e6.log10_ratio, s6.log10_ratio);
    }
    out[5] = e5;
    out[6] = e6;
    // The parallelogram of k, k^ (edge pq) and l, l^ (edge qr), Fig. 6.
    const Vec3<Exact> n = cross(q.point - p.point, r.point - p.point);
    const Vec3<Exact> e1 = q.point - p.point, e2 = r.point - q.point;
    const auto [dk, dl, Tkk, Tll, an, bn] = bisector_frame(n, e1, e2, d);
    if (sgn(d2) == 0 || sgn(an) == 0 || sgn(bn) == 0) {
      out[7] = out[8] = out[9] = na();  // z on k or l: no parallelogram
    } else {
      const int s = sgn(an) * sgn(bn);
      const Exact cc = s * dot(e1, e2), M = squared_norm(e1) * squared_norm(e2);
      // cos(2 phi) = cc / sqrt(M); sin^2 phi = (1 - cos 2phi)/2.
      const double cos2phi = cc.get_d() / std::sqrt(M.get_d());
      const double sin2phi = std::max(0.0, (1 - cos2phi) / 2);
      const Exact kappa = 1 - 1 / (2 * rho2);  // sin phi >= 1/(2 rho0) iff cos 2phi <= kappa
      out[7] = from_sign(sign_a_plus_b_sqrt(Exact(-cc), kappa, M),
                         0.5 * std::log10((1 / (4 * rho2.get_d())) / sin2phi));
      // xi: the larger angle between d and sa tk, sb tl (smaller cosine).
      const Exact ca = sgn(an) * dk, cb = sgn(bn) * dl;  // cos xi_k ~ ca / sqrt(Tkk)
      // sign(ca/sqrt(Tkk) - cb/sqrt(Tll)) = sign(ca sqrt(Tll) - cb sqrt(Tkk)).
      const auto cmp_sqrt = [](const Exact& x, const Exact& A, const Exact& y, const Exact& B) {
        const int sx = sgn(x), sy = sgn(y);
        if (sx != sy) return sx > sy ? 1 : -1;
        if (sx == 0) return 0;
        const int c2 = cmp(Exact(x * x * A), Exact(y * y * B));
        return sx > 0 ? c2 : -c2;
      };
      const bool xi_is_k = cmp_sqrt(ca, Tll, cb, Tkk) <= 0;  // cos xi_k <= cos xi_l
      const Exact dt = xi_is_k ? dk : dl, T = xi_is_k ? Tkk : Tll;
      const Exact sin2xi = 1 - dt * dt / (d2 * T);
      out[8] = from_sign(sign_a_plus_b_sqrt(cc, Exact(2 * sin2xi - 1), M),
                         0.5 * std::log10(sin2phi / sin2xi.get_d()));
      // |d|^2 sin^2 phi <= omega0^4 X^2  iff  (2 w4 X2 - d2) sqrt(M) + d2 cc >= 0.
      out[9] = from_sign(sign_a_plus_b_sqrt(Exact(d2 * cc), Exact(2 * w4 * X2 - d2), M),
                         0.5 * std::log10(d2.get_d() * sin2phi / Exact(w4 * X2).get_d()));
    }
    out[10] = sq_le(d2, 4 * rho2 * w4 * X2);
    if (sgn(Z2) <= 0) {
      out[11] = {Verdict::held, -kInf};
    } else {
      const double ratio = std::sqrt(Z2.get_d()) / (std::sqrt(X2.get_d()) + std::sqrt(d2.get_d()));
      out[11] = from_sign(sign_a_plus_b_sqrt(Exact(X2 + d2 - Z2), Exact(2), Exact(X2 * d2)), std::log10(ratio));
    }
    evaluate_e3_repair(tri, d, X2, ctx, out.data() + 12);
  };
  return c;
}

/// Quantities of the tetrahedron pqrs seen from apex p over qrs (Claims 5, 12, 14).
struct TetData {
  Exact det2, L2, sigma2, A2, Lqrs2;
  geometry::ApexFrame<Exact> frame;
};
TetData tet_data(const Configuration& cf) {
  const auto& v = cf.points;
  const Exact det = geometry::det3(v[1].point - v[0].point, v[2].point - v[0].point, v[3].point - v[0].point);
  TetData t{det * det, shortest_edge2(v), 0, 0, 0, *geometry::apex_frame(v[0].point, v[1], v[2], v[3])};
  t.sigma2 = t.det2 / (36 * t.L2 * t.L2 * t.L2);
  t.A2 = squared_norm(cross(v[2].point - v[1].point, v[3].point - v[1].point)) / 4;
  t.Lqrs2 = shortest_edge2({v[1], v[2], v[3]});
  return t;
}

Configuration sample_tet_config(Rng& rng, const Context& ctx, bool weights, bool extreme) {
  Configuration cf;
  // Extreme slivers are lifted by 2^-k with 2^-k below omega0^2 / rho1 (Claims 12, 14).
  const int bits = static_cast<int>(std::ceil((ctx.log10_rho1 + 12) * 3.3219280948873623));
  TetraKind kind = random_tetra_kind(rng, extreme);
  if (kind == TetraKind::cap) kind = TetraKind::sliver;  // caps violate Ratio Property
  cf.points = sample_tetrahedron(rng, ctx.rho0, kind, kind == TetraKind::sliver_extreme ? bits : 60);
  if (kind == TetraKind::sliver_extreme && !check_ratio_property(cf.points, ctx.rho0).empty())
    cf.points = sample_tetrahedron(rng, ctx.rho0, TetraKind::sliver, 60);
  if (weights) assign_weights(rng, cf.points, ctx.omega0);
  return cf;
}

// ---------------------------------------------------------------- Claim 5 (Section 4)
ClaimCheck claim05() {
  ClaimCheck c;
  c.number = 5;
  c.title = "D/Y ~ sigma";
  c.statement = "If a tetrahedron pqrs has Ratio Property [rho0] then D/Y ~ sigma, c5 = c3/24, "
                "C5 = C3 rho0^3/3 (D distance of p from plane qrs, Y circumradius of qrs, sigma = V/L^3).";
  c.hypotheses = "X/L <= rho0 for the tetrahedron";
  c.steps = {
      {"lower", "c5 D/Y <= sigma", StepKind::inequality, StepRole::conclusion},
      {"upper", "sigma <= C5 D/Y (C5 = pi rho0^3/3, enclosed)", StepKind::inequality, StepRole::conclusion},
      {"volume", "V = |qrs| D / 3", StepKind::identity, StepRole::step},
      {"face_ratio", "qrs has Ratio Property [rho0]: Y <= rho0 L(qrs)", StepKind::inequality, StepRole::step},
      {"Y_vs_L", "Y / rho0 <= L", StepKind::inequality, StepRole::step},
      {"L_vs_Y", "L <= 2Y", StepKind::inequality, StepRole::step},
      {"claim3_lower", "c3 Y^2 <= |qrs| (Claim 3)", StepKind::inequality, StepRole::step},
      {"claim3_upper", "|qrs| <= C3 Y^2 (Claim 3)", StepKind::inequality, StepRole::step},
      // ERRATA E4: Y_vs_L holds through the tetrahedron's circumsphere, not through qrs alone.
      {"E4_section", "Y <= X (the circumcircle of qrs is a section of the circumsphere), so Y / rho0 <= X / rho0 <= L",
       StepKind::inequality, StepRole::repair, "", "E4"},
  };
  c.layout = {4, false, true, true};
  c.sample = [](Rng& rng, const Context& ctx) { return sample_tet_config(rng, ctx, false, false); };
  c.check_hypotheses = [](const Configuration& cf, const Context& ctx) { return tet_hypotheses(cf, ctx, false); };
  c.evaluate = [](const Configuration& cf, const Context& ctx, std::vector<StepOutcome>& out) {
    const TetData t = tet_data(cf);
    const Exact Y2 = t.frame.circumcircle.weight, D2 = t.frame.D2;
    const Exact r3 = ctx.rho0 * ctx.rho0 * ctx.rho0, rho2 = ctx.rho0 * ctx.rho0;
    const Exact c5 = 1 / (96 * r3);
    out[0] = sq_le(c5 * c5 * D2, t.sigma2 * Y2);
    const Exact C5lo = ctx.k.pi_lo * r3 / 3, C5hi = ctx.k.pi_hi * r3 / 3;
    out[1] = sq_le_enclosed(t.sigma2 * Y2, C5lo * C5lo, C5hi * C5hi, D2);
    out[2] = identity_outcome(t.det2 / 4 == t.A2 * D2);
    out[3] = sq_le(Y2, rho2 * t.Lqrs2);
    out[4] = sq_le(Y2, rho2 * t.L2);
    out[5] = sq_le(t.L2, 4 * Y2);
    out[6] = sq_le(Y2 * Y2 / (16 * r3 * r3), t.A2);
    out[7] = sq_le_enclosed(t.A2, ctx.k.pi_lo * ctx.k.pi_lo, ctx.k.pi_hi * ctx.k.pi_hi, Y2 * Y2);
    out[8] = sq_le(Y2, circumradius2(cf.points));
  };
  return c;
}

// ---------------------------------------------------------------- Claim 12 (Section 6)
const char* kNeedsClaim7 =
    "Claim 7: Del S has Ratio Property [rho0] and pqrs is a tetrahedron of Del S^ (not given by the "
    "statement, which speaks of one tetrahedron)";

ClaimCheck claim12() {
  ClaimCheck c;
  c.number = 12;
  c.title = "the orthocentre height H(P) is O(L) while the orthosphere is empty";
  c.statement = "If p^, q^, r^, s^ have Weight Property [omega0] and pqrs has Ratio Property [rho0] then "
                "[-c12 L, c12 L] contains all values of H(P) for which the orthosphere of pqrs is empty, "
                "c12 = sqrt(rho1^2 + omega0^2 - 1/4).";
  c.hypotheses = "Weight Property [omega0] of the four spheres (P^2 at 0, omega0^2 N(p)^2 or between); "
                 "X/L <= rho0; one tetrahedron, so its orthosphere is empty of the other vertices";
  c.steps = {
      {"as_printed", "|H(P)| <= c12 L (one tetrahedron, hypotheses as printed)", StepKind::inequality,
       StepRole::conclusion},
      {"given_claim7", "|H(P)| <= c12 L on the configurations where Z <= rho1 L holds", StepKind::inequality,
       StepRole::conclusion, kNeedsClaim7},
      {"own_rho1", "|H(P)| <= c12' L with rho1 := Z/L of this tetrahedron (tightness of the proof)",
       StepKind::inequality, StepRole::conclusion},
      {"pythagoras", "Z^2 = H(P)^2 + Y^2 (Y orthocircle radius of q^r^s^)", StepKind::identity, StepRole::step},
      {"claim7", "Z <= rho1 L (Claim 7)", StepKind::inequality, StepRole::step, kNeedsClaim7},
      {"X_vs_L", "X >= L/2 (X circumradius of qrs)", StepKind::inequality, StepRole::step},
      {"claim4_lower", "Y >= sqrt(1 - 4 omega0^2) X (Claim 4 on q^r^s^)", StepKind::inequality, StepRole::step},
      {"combined", "H(P)^2 <= rho1^2 L^2 - (1 - 4 omega0^2) X^2", StepKind::inequality, StepRole::step,
       kNeedsClaim7},
  };
  c.layout = {4, true, true};
  c.sample = [](Rng& rng, const Context& ctx) { return sample_tet_config(rng, ctx, true, true); };
  c.check_hypotheses = [](const Configuration& cf, const Context& ctx) { return tet_hypotheses(cf, ctx, true); };
  c.evaluate = [](const Configuration& cf, const Context& ctx, std::vector<StepOutcome>& out) {
    const TetData t = tet_data(cf);
    const Exact P2 = cf.points[0].weight;
    const Exact H2 = t.frame.H2(P2), Yo2 = t.frame.orthocircle.weight, Xc2 = t.frame.circumcircle.weight;
    const auto z = geometry::orthosphere(cf.points[0], cf.points[1], cf.points[2], cf.points[3]);
    const Exact Z2 = z->weight, L2 = t.L2, w2 = ctx.omega0_sq();
    const auto& k = ctx.k;
    out[0] = sq_le_enclosed(H2, k.c12_sq_lo, k.c12_sq_hi, L2);
    out[4] = sgn(Z2) <= 0 ? StepOutcome{Verdict::held, -kInf} : sq_le_enclosed(Z2, k.rho1_sq_lo, k.rho1_sq_hi, L2);
    out[1] = out[4].verdict == Verdict::held ? out[0] : na();
    const Exact own = Z2 + (w2 - Exact(1, 4)) * L2;  // c12'^2 L^2 with rho1'^2 = Z^2 / L^2
    out[2] = sgn(own) <= 0 ? StepOutcome{sgn(H2) == 0 ? Verdict::held : Verdict::violated, kInf} : sq_le(H2, own);
    out[3] = identity_outcome(Z2 == H2 + Yo2);
    out[5] = sq_le(L2, 4 * Xc2);
    out[6] = sq_le((1 - 4 * w2) * Xc2, Yo2);
    out[7] = out[4].verdict == Verdict::held
                 ? StepOutcome{le_enclosed(Exact(H2 + (1 - 4 * w2) * Xc2), k.rho1_sq_lo, k.rho1_sq_hi, L2),
                               log10_ratio(Exact(H2 + (1 - 4 * w2) * Xc2), Exact(k.rho1_sq_lo * L2))}
                 : na();
  };
  return c;
}

// ---------------------------------------------------------------- Claim 13 (Section 6)
ClaimCheck claim13() {
  ClaimCheck c;
  c.number = 13;
  c.title = "pumping motion: H(P) = H(0) - P^2/(2D)";
  c.statement = "H(P) = H(0) - P^2/(2D)  (checked as H(P) D = H(0) D - P^2/2, both sides rational).";
  c.hypotheses = "any non-degenerate tetrahedron, any weights (including negative), slivers and caps";
  c.steps = {
      {"law", "H(P) D (from the orthosphere) = H(0) D - P^2/2", StepKind::identity, StepRole::conclusion},
      {"constant_term", "H(0) D = (D^2 + E^2 - Y^2)/2", StepKind::identity, StepRole::step},
      {"pythagoras", "Z^2 = H(P)^2 + Y^2", StepKind::identity, StepRole::step},
      {"apex", "Z^2 + P^2 = (H(P) - D)^2 + E^2", StepKind::identity, StepRole::step},
      {"normal_line", "z lies on the normal line through the orthocentre of q^r^s^", StepKind::identity,
       StepRole::step},
  };
  c.sample = [](Rng& rng, const Context& ctx) {
    Configuration cf;
    TetraKind kind = random_tetra_kind(rng, false);
    cf.points = sample_tetrahedron(rng, ctx.rho0, kind, 60);
    for (auto& w : cf.points) w.weight = random_dyadic(rng, -0.5, 0.5, 16);
    if (rng.coin()) assign_weights(rng, cf.points, ctx.omega0);
    return cf;
  };
  c.check_hypotheses = [](const Configuration& cf, const Context&) -> std::string {
    if (cf.points.size() != 4) return "needs 4 points";
    const auto& v = cf.points;
    if (!geometry::apex_frame(v[0].point, v[1], v[2], v[3])) return "degenerate tetrahedron";
    return "";
  };
  c.evaluate = [](const Configuration& cf, const Context&, std::vector<StepOutcome>& out) {
    const auto& v = cf.points;
    const auto f = *geometry::apex_frame(v[0].point, v[1], v[2], v[3]);
    const Exact P2 = v[0].weight;
    const auto hd = geometry::height_times_distance(v[0], v[1], v[2], v[3]);
    out[0] = identity_outcome(hd && *hd == f.HD(P2));
    out[1] = identity_outcome(f.HD0 == (f.D2 + f.E2 - f.orthocircle.weight) / 2);
    const auto z = geometry::orthosphere(v[0], v[1], v[2], v[3]);
    out[2] = identity_outcome(z->weight == f.H2(P2) + f.orthocircle.weight);
    out[3] = identity_outcome(z->weight + P2 == f.H2(P2) - 2 * f.HD(P2) + f.D2 + f.E2);
    out[4] = identity_outcome(sgn(squared_norm(cross(z->point - f.orthocircle.point, f.normal))) == 0);
  };
  return c;
}

// ---------------------------------------------------------------- Claim 14 (Section 6)
ClaimCheck claim14() {
  ClaimCheck c;
  c.number = 14;
  c.title = "subinterval length |W_qrs| <= c sigma Y^2";
  c.statement = "The length of the subinterval defined by pqrs is |W_qrs| <= c sigma Y^2, c = 8 c12 / c5 "
                "(Y circumradius of qrs).";
  c.hypotheses = "as in Claims 5 and 12: Weight Property [omega0] of q^, r^, s^ (and of every P^2 in "
                 "W(p)), X/L <= rho0; W_qrs the weights P^2 in W(p) = [0, omega0^2 N(p)^2] for which the "
                 "orthosphere is empty of the `others` (none: one tetrahedron)";
  const char* needs5 =
      "Claim 5: Ratio Property [rho0] of pqrs (given here, but the Sliver Theorem applies Claim 14 to "
      "tetrahedra of K, which need not have it)";
  c.steps = {
      {"as_printed", "|W_qrs| <= (8 c12 / c5) sigma Y^2", StepKind::inequality, StepRole::conclusion},
      {"own_rho1", "|W_qrs| <= (8 c12' / c5) sigma Y^2 with rho1 := max over W_qrs of Z/L",
       StepKind::inequality, StepRole::conclusion},
      {"claim13_endpoints", "P^2 = 2D (H(0) - H(P)) at both end points of W_qrs (orthosphere vs law)",
       StepKind::identity, StepRole::step},
      {"claim12_window", "W_qrs within [2D(H(0) - c12 L), 2D(H(0) + c12 L)]", StepKind::inequality,
       StepRole::step, kNeedsClaim7},
      {"window_length", "|W_qrs| <= 4 c12 D L", StepKind::inequality, StepRole::step, kNeedsClaim7},
      {"L_vs_Y", "L <= 2Y", StepKind::inequality, StepRole::step},
      {"claim5", "D/Y <= sigma / c5 (Claim 5)", StepKind::inequality, StepRole::step, needs5},
      {"window_length_own_rho1", "|W_qrs| <= 4 c12' D L with rho1 := max Z/L", StepKind::inequality,
       StepRole::step},
  };
  c.layout = {4, true, true};
  c.sample = [](Rng& rng, const Context& ctx) {
    Configuration cf = sample_tet_config(rng, ctx, true, true);
    if (rng.coin(0.4)) {
      // Other weighted points near the tetrahedron: they cut W_qrs down to a true subinterval.
      const int n = rng.uniform_int(1, 6);
      Vec3<Exact> centre{0, 0, 0};
      for (const auto& w : cf.points) centre = centre + Exact(1, 4) * w.point;
      const Exact L = sqrt(shortest_edge2(cf.points).get_d());
      for (int i = 0; i < n; ++i) {
        const Vec3<Exact> off{random_dyadic(rng, -2, 2, 10), random_dyadic(rng, -2, 2, 10),
                              random_dyadic(rng, -2, 2, 10)};
        WPoint u{centre + L * off, 0};
        u.weight = random_dyadic(rng, 0, 1, 10) * ctx.omega0_sq() * L * L;
        cf.others.push_back(u);
      }
    }
    return cf;
  };
  c.check_hypotheses = [](const Configuration& cf, const Context& ctx) -> std::string {
    auto h = tet_hypotheses(cf, ctx, true);
    if (!h.empty()) return h;
    for (const auto& u : cf.others)
      for (const auto& v : cf.points)
        if (u.point == v.point) return "an other point coincides with a vertex";
    return "";
  };
  c.evaluate = [](const Configuration& cf, const Context& ctx, std::vector<StepOutcome>& out) {
    const auto& v = cf.points;
    const auto ei = geometry::existence_interval(v[0].point, v[1], v[2], v[3], cf.others, ctx.omega0);
    if (!ei) {
      for (auto& o : out) o = na();
      return;
    }
    const auto& W = ei->in_weight;
    if (W.empty) {
      for (auto& o : out) o = na();
      out[0] = out[1] = {Verdict::held, -kInf};  // no subinterval: nothing to bound
      return;
    }
    const TetData t = tet_data(cf);
    const Exact lo = *W.lo, hi = *W.hi, w = hi - lo, wsq = w * w;
    const Exact Y2 = t.frame.circumcircle.weight, D2 = t.frame.D2, L2 = t.L2, w2 = ctx.omega0_sq();
    const Exact r3 = ctx.rho0 * ctx.rho0 * ctx.rho0, c5 = 1 / (96 * r3), K14 = 64 / (c5 * c5);
    const auto& k = ctx.k;
    const Exact sY4 = t.sigma2 * Y2 * Y2;
    out[0] = sq_le_enclosed(wsq, K14 * k.c12_sq_lo, K14 * k.c12_sq_hi, sY4);
    // rho1' = max of Z/L over W_qrs: Z^2 = H^2 + Y^2 is convex in P^2, so at an end point.
    const auto Zsq = [&](const Exact& P2) {
      return geometry::orthosphere(WPoint{v[0].point, P2}, v[1], v[2], v[3])->weight;
    };
    const Exact Zmax2 = std::max(Zsq(lo), Zsq(hi));
    const Exact c12own = Zmax2 / L2 + w2 - Exact(1, 4);
    out[1] = sgn(c12own) <= 0 ? StepOutcome{sgn(wsq) == 0 ? Verdict::held : Verdict::violated, kInf}
                              : sq_le(wsq, K14 * c12own * sY4);
    const auto hd_lo = geometry::height_times_distance(WPoint{v[0].point, lo}, v[1], v[2], v[3]);
    const auto hd_hi = geometry::height_times_distance(WPoint{v[0].point, hi}, v[1], v[2], v[3]);
    out[2] = identity_outcome(hd_lo && hd_hi && *hd_lo == t.frame.HD(lo) && *hd_hi == t.frame.HD(hi) &&
                              lo == 2 * (t.frame.HD0 - t.frame.HD(lo)) && hi == 2 * (t.frame.HD0 - t.frame.HD(hi)));
    // |H(P)| <= c12 L at both end points (then on all of W_qrs: H is affine in P^2).
    StepOutcome s3{Verdict::held, -kInf};
    for (const Exact& P2 : {lo, hi}) {
      const Exact hd = t.frame.HD(P2);
      const StepOutcome e = sq_le_enclosed(Exact(hd * hd), k.c12_sq_lo, k.c12_sq_hi, Exact(L2 * D2));
      if (e.verdict != Verdict::held && s3.verdict != Verdict::violated) s3.verdict = e.verdict;
      s3.log10_ratio = std::max(s3.log10_ratio, e.log10_ratio);
    }
    out[3] = s3;
    out[4] = sq_le_enclosed(wsq, 16 * k.c12_sq_lo, 16 * k.c12_sq_hi, Exact(D2 * L2));
    out[5] = sq_le(L2, 4 * Y2);
    out[6] = sq_le(c5 * c5 * D2, t.sigma2 * Y2);
    out[7] = sgn(c12own) <= 0 ? StepOutcome{sgn(wsq) == 0 ? Verdict::held : Verdict::violated, kInf}
                              : sq_le(wsq, 16 * c12own * D2 * L2);
  };
  return c;
}

}  // namespace

void append_single_simplex_claims(std::vector<ClaimCheck>& out) {
  out.push_back(claim01());
  out.push_back(claim02());
  out.push_back(claim03());
  out.push_back(claim04());
  out.push_back(claim05());
  out.push_back(claim12());
  out.push_back(claim13());
  out.push_back(claim14());
}

}  // namespace sliverkit::claims
