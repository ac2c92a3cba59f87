// SPDX-License-Identifier: MIT
// Claim 13 (Section 6, "Pumping motion"), verified exactly: H(P) = H(0) - P^2/(2D), as the
// rational identity H(P) D = H(0) D - P^2/2 with H(P) D computed directly from the
// orthosphere; with it the identities of its proof (Z^2 = H(P)^2 + Y^2, the orthocentre moves
// on the normal line through the orthocentre of q^r^s^) and the existence interval W_qrs
// against direct emptiness tests at weights inside, on and outside its end points.
#include "geometry/apex.hpp"
#include "geometry/existence_interval.hpp"
#include "geometry/random_configuration.hpp"
#include "support/exact_generators.hpp"
#include "support/seed.hpp"

#include <rapidcheck/catch.h>

#include <catch2/catch.hpp>

using namespace sliverkit::geometry;
using sliverkit::testing::gen_point;
using sliverkit::testing::gen_rational;
using sliverkit::testing::gen_weighted_point;

TEST_CASE("Claim 13: H(P) D = H(0) D - P^2/2 exactly", "[claim13][rapidcheck]") {
  rc::prop("affine law against the orthosphere", [] {
    const auto p = *gen_point();
    const auto q = *gen_weighted_point(), r = *gen_weighted_point(), s = *gen_weighted_point();
    const Exact P2 = *gen_rational(64, 8);
    const auto frame = apex_frame(p, q, r, s);
    RC_PRE(frame.ok());
    const WeightedPoint<Exact> ph{p, P2};
    const auto hd = height_times_distance(ph, q, r, s);
    RC_ASSERT(hd.ok());
    RC_ASSERT(*hd == frame->HD(P2));
    // Proof steps: H(0) D = (D^2 + E^2 - Y^2)/2 with Y the orthocircle radius of q^r^s^ ...
    RC_ASSERT(frame->HD0 == Exact((frame->D2 + frame->E2 - frame->orthocircle.weight) / 2));
    // ... Z^2 = H(P)^2 + Y^2 ...
    const auto z = orthosphere(ph, q, r, s);
    RC_ASSERT(z->weight == Exact(frame->H2(P2) + frame->orthocircle.weight));
    // ... and Z^2 + P^2 = (H(P) - D)^2 + E^2, i.e. |z - p|^2 = H^2 - 2 HD + D^2 + E^2.
    RC_ASSERT(squared_distance(z->point, p) ==
              Exact(frame->H2(P2) - 2 * frame->HD(P2) + frame->D2 + frame->E2));
    // z moves on the normal line through y: (z - y) is parallel to n.
    const Vec3<Exact> zy = z->point - frame->orthocircle.point;
    RC_ASSERT(sign_of(squared_norm(cross(zy, frame->normal))) == Sign::zero);
  });
}

TEST_CASE("existence interval agrees with direct emptiness tests", "[claim13][existence]") {
  ConfigurationSampler sampler(sliverkit::testing::test_seed("existence_interval"));
  const Exact omega0(0.45);
  int bounded = 0, checked = 0;
  for (int i = 0; i < 3000; ++i) {
    const auto c = sampler.sample(i % 2 ? ConfigurationKind::general : ConfigurationKind::sliver, 10);
    std::array<WeightedPoint<Exact>, 4> t;
    for (int j = 0; j < 4; ++j) t[j] = convert<Exact>(c.tet[j]);
    std::vector<WeightedPoint<Exact>> others;
    for (const auto& u : c.others) others.push_back(convert<Exact>(u));
    const auto w = existence_interval(t[0].point, t[1], t[2], t[3], others, omega0);
    REQUIRE(w.ok());
    const auto empty_at = [&](const Exact& P2) {
      const auto e = orthosphere_is_empty({t[0].point, P2}, t[1], t[2], t[3], others);
      REQUIRE(e.ok());
      return *e;
    };
    const auto& U = w->unrestricted;
    std::vector<Exact> probes{Exact(-4), Exact(0), Exact(1, 3), Exact(5)};
    const Exact eps(1, 1 << 20);
    if (U.lo) probes.insert(probes.end(), {*U.lo, Exact(*U.lo - eps), Exact(*U.lo + eps)});
    if (U.hi) probes.insert(probes.end(), {*U.hi, Exact(*U.hi - eps), Exact(*U.hi + eps)});
    if (U.lo && U.hi) probes.push_back(Exact((*U.lo + *U.hi) / 2));
    if (U.lo && U.hi && !U.empty) ++bounded;
    for (const auto& P2 : probes) {
      REQUIRE(U.contains(P2) == empty_at(P2));
      ++checked;
    }
    // W_qrs is the part of W(p) = [0, omega0^2 N^2] where the orthosphere is empty.
    REQUIRE(*w->weight.lo == 0);
    if (!w->in_weight.empty) {
      REQUIRE(w->unrestricted.contains(*w->in_weight.lo));
      REQUIRE(w->weight.contains(*w->in_weight.hi));
      REQUIRE(sign_of(w->width()) != Sign::negative);
    }
  }
  INFO("bounded intervals: " << bounded << ", probes " << checked);
  CHECK(bounded > 100);
}
