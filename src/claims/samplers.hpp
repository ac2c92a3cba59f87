// SPDX-License-Identifier: MIT
// Seeded samplers of exact configurations for the claim checks, weighted toward the hard
// cases of the proofs: weights at the extremes 0 and omega0^2 N^2, radius-edge ratio at the
// bound rho0 (chords of length X/rho0 on an exactly rational circle), obtuse triangles,
// near-degenerate slivers (four exactly cocircular points, one lifted by 2^-k, k up to
// `max_lift_bits`), caps, and nearly regular tetrahedra.  Every point is exact: circles use
// the rational parametrisation ((1 - t^2)/(1 + t^2), 2t/(1 + t^2)) and a rational rotation
// (from an integer quaternion), so "cocircular" is exact, not rounded.
#pragma once
#include "claims/claim_check.hpp"

#include <array>

namespace sliverkit::claims {

/// Small exact rational k / 2^bits with k uniform in [-2^bits, 2^bits] * scale.
Exact random_dyadic(Rng& rng, double lo, double hi, int bits = 20);

/// A rational rotation matrix R (rows) from a random integer quaternion: R R^T = I exactly.
std::array<Vec3<Exact>, 3> random_rotation(Rng& rng);
Vec3<Exact> rotate(const std::array<Vec3<Exact>, 3>& R, const Vec3<Exact>& v);

/// Point on the unit circle at angle about `theta` (exactly on the circle).
Vec3<Exact> circle_point(double theta);

/// Weight of point i: 0, the maximum omega0^2 N_i^2 (N_i the distance to the nearest other
/// point of `pts`), or a uniform fraction of it; each with probability 1/3.  `mode` >= 0
/// forces 0 (zero), 1 (max), 2 (fraction).
void assign_weights(Rng& rng, std::vector<WPoint>& pts, const Exact& omega0, int mode = -1);

enum class TriangleKind { random, ratio_bound, obtuse_bound };
/// A triangle (embedded in R^3 by a rational rotation) with Ratio Property [rho0] (retries
/// until it holds), unweighted.
std::vector<WPoint> sample_triangle(Rng& rng, const Exact& rho0, TriangleKind kind);

enum class TetraKind { random, sliver, sliver_extreme, near_regular, cap };
/// A tetrahedron (apex first).  random / sliver / near_regular satisfy Ratio Property [rho0]
/// (retries, then falls back to a rescaled sliver); cap and sliver_extreme need not be
/// retried (cap usually violates it).  `max_lift_bits` bounds the 2^-k lift of slivers;
/// sliver_extreme uses k in [max_lift_bits/2, max_lift_bits].
std::vector<WPoint> sample_tetrahedron(Rng& rng, const Exact& rho0, TetraKind kind,
                                       int max_lift_bits = 60);

/// Picks a kind with weights favouring the hard cases.
TetraKind random_tetra_kind(Rng& rng, bool allow_extreme);
TriangleKind random_triangle_kind(Rng& rng);

}  // namespace sliverkit::claims
