// SPDX-License-Identifier: MIT
// The fused evaluations (template on FT, and the integer-scaled exact one) against the
// reference constructions, value for value; the double fused path against the exact one.
#include "geometry/apex.hpp"
#include "geometry/random_configuration.hpp"
#include "geometry/tetrahedron_evaluation.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

using namespace sliverkit::geometry;

namespace {

void require_same_interval(const RealInterval<Exact>& a, const RealInterval<Exact>& b) {
  REQUIRE(a.empty == b.empty);
  if (a.empty) return;
  REQUIRE(a.lo.has_value() == b.lo.has_value());
  REQUIRE(a.hi.has_value() == b.hi.has_value());
  if (a.lo) REQUIRE(*a.lo == *b.lo);
  if (a.hi) REQUIRE(*a.hi == *b.hi);
}

void require_matches_reference(const TetrahedronEvaluation<Exact>& ev,
                               const std::array<WeightedPoint<Exact>, 4>& t,
                               const std::vector<WeightedPoint<Exact>>& others, const Exact& omega0) {
  const auto z = orthosphere(t[0], t[1], t[2], t[3]);
  REQUIRE(z.ok());
  REQUIRE(ev.orthosphere.point == z->point);
  REQUIRE(ev.orthosphere.weight == z->weight);
  const auto f = apex_frame(t[0].point, t[1], t[2], t[3]);
  REQUIRE(ev.HD0 == f->HD0);
  REQUIRE(ev.D2 == f->D2);
  const auto w = existence_interval(t[0].point, t[1], t[2], t[3], others, omega0);
  require_same_interval(ev.existence.unrestricted, w->unrestricted);
  require_same_interval(ev.existence.weight, w->weight);
  require_same_interval(ev.existence.in_weight, w->in_weight);
  const auto q = sliverkit::geometry::tetra_quality<Exact>({t[0].point, t[1].point, t[2].point, t[3].point});
  REQUIRE(ev.sigma.sign == q->sigma.sign);
  REQUIRE(ev.sigma.square == q->sigma.square);
}

}  // namespace

TEST_CASE("fused evaluations equal the reference constructions exactly", "[geometry][evaluation]") {
  ConfigurationSampler sampler(sliverkit::testing::test_seed("fused_evaluation"));
  const ConfigurationKind kinds[] = {ConfigurationKind::general, ConfigurationKind::sliver,
                                     ConfigurationKind::cap, ConfigurationKind::coplanar};
  int compared = 0;
  for (int i = 0; i < 4000; ++i) {
    auto c = sampler.sample(kinds[i % 4], 6);
    // Some neighbours coincide with q, r, s (no constraint); some configurations are scaled
    // far from 1 to exercise the integer scaling (2^-400 .. 2^300).
    if (i % 5 == 0) c.others.push_back(c.tet[1 + i % 3]);
    if (i % 7 == 0) {
      const int s = (i % 2 ? -400 : 300);
      for (auto* v : {&c.tet[0], &c.tet[1], &c.tet[2], &c.tet[3]}) {
        v->point = {std::ldexp(v->point.x, s), std::ldexp(v->point.y, s), std::ldexp(v->point.z, s)};
        v->weight = std::ldexp(v->weight, 2 * s);
      }
      for (auto& v : c.others) {
        v.point = {std::ldexp(v.point.x, s), std::ldexp(v.point.y, s), std::ldexp(v.point.z, s)};
        v.weight = std::ldexp(v.weight, 2 * s);
      }
    }
    std::array<WeightedPoint<Exact>, 4> t;
    for (int j = 0; j < 4; ++j) t[j] = convert<Exact>(c.tet[j]);
    std::vector<WeightedPoint<Exact>> others;
    for (const auto& u : c.others) others.push_back(convert<Exact>(u));
    const Exact omega0(0.45);
    const auto generic = evaluate_tetrahedron(t, others, omega0);
    const auto integer = evaluate_tetrahedron_exact(c.tet, c.others, 0.45);
    REQUIRE(generic.status() == integer.status());
    if (!generic) {
      REQUIRE(kinds[i % 4] == ConfigurationKind::coplanar);
      continue;
    }
    require_matches_reference(*generic, t, others, omega0);
    require_matches_reference(*integer, t, others, omega0);
    ++compared;
  }
  CHECK(compared > 2900);
}

TEST_CASE("fused double evaluation agrees with the exact one on well-conditioned input",
          "[geometry][evaluation][double]") {
  ConfigurationSampler sampler(sliverkit::testing::test_seed("fused_double"));
  int tested = 0;
  for (int i = 0; i < 3000; ++i) {
    const auto c = sampler.sample(ConfigurationKind::general, 6);
    const auto ex = evaluate_tetrahedron_exact(c.tet, c.others, 0.45);
    if (!ex || abs(ex->D2) < Exact(1, 100) || ex->orthosphere.weight > 4) continue;
    const auto d = evaluate_tetrahedron(c.tet, c.others, 0.45);
    REQUIRE(d.ok());
    ++tested;
    CHECK(d->orthosphere.weight == Approx(to_double(ex->orthosphere.weight)).margin(1e-10));
    CHECK(d->HD0 == Approx(to_double(ex->HD0)).margin(1e-10));
    CHECK(d->sigma.to_double() == Approx(ex->sigma.to_double()).epsilon(1e-9));
    CHECK(d->existence.in_weight.empty == ex->existence.in_weight.empty);
  }
  CHECK(tested > 500);
}
