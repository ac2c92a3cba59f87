// SPDX-License-Identifier: MIT
// The floating-point paths against the exact one.  Plain double agrees with the exact
// result on well-conditioned input; the interval path (double with outward rounding) either
// encloses the exact value or says Status::uncertain, and on exactly degenerate input never
// claims a value: ill-conditioning is flagged, not silently answered.
#include "geometry/apex.hpp"
#include "geometry/orthosphere.hpp"
#include "geometry/random_configuration.hpp"
#include "geometry/tetra_quality.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

using namespace sliverkit::geometry;

namespace {

bool encloses(const Interval& i, const Exact& x) { return Exact(i.inf()) <= x && x <= Exact(i.sup()); }

template <class To, class From>
std::array<WeightedPoint<To>, 4> convert_tet(const std::array<WeightedPoint<From>, 4>& t) {
  return {convert<To>(t[0]), convert<To>(t[1]), convert<To>(t[2]), convert<To>(t[3])};
}

}  // namespace

TEST_CASE("double path agrees with the exact path on well-conditioned input", "[geometry][double]") {
  ConfigurationSampler sampler(sliverkit::testing::test_seed("double_well_conditioned"));
  int tested = 0;
  for (int i = 0; i < 5000; ++i) {
    const auto c = sampler.sample(ConfigurationKind::general, 0);
    const auto td = c.tet;
    const auto tq = convert_tet<Exact>(td);
    auto qe = sliverkit::geometry::tetra_quality<Exact>({tq[0].point, tq[1].point, tq[2].point, tq[3].point});
    // well-conditioned: volume and radius-edge ratio bounded
    if (!qe || abs(qe->volume6) < Exact(1, 20) || qe->radius_edge2 > 9) continue;
    ++tested;
    auto ze = orthosphere(tq[0], tq[1], tq[2], tq[3]);
    auto zd = orthosphere(td[0], td[1], td[2], td[3]);
    REQUIRE(zd.ok());
    const double scale = std::sqrt(std::abs(to_double(ze->weight))) + 1.0;
    CHECK(std::abs(zd->point.x - to_double(ze->point.x)) < 1e-11 * scale);
    CHECK(std::abs(zd->point.y - to_double(ze->point.y)) < 1e-11 * scale);
    CHECK(std::abs(zd->point.z - to_double(ze->point.z)) < 1e-11 * scale);
    CHECK(std::abs(zd->weight - to_double(ze->weight)) < 1e-11 * scale * scale);
    auto fe = apex_frame(tq[0].point, tq[1], tq[2], tq[3]);
    auto fd = apex_frame(td[0].point, td[1], td[2], td[3]);
    REQUIRE(fd.ok());
    CHECK(fd->HD0 == Approx(to_double(fe->HD0)).margin(1e-11));
    CHECK(fd->D2 == Approx(to_double(fe->D2)).margin(1e-11));
    auto qd = sliverkit::geometry::tetra_quality<double>({td[0].point, td[1].point, td[2].point, td[3].point});
    REQUIRE(qd.ok());
    CHECK(qd->sigma.to_double() == Approx(qe->sigma.to_double()).epsilon(1e-9));
    for (int e = 0; e < 6; ++e)
      CHECK(qd->dihedral[e].degrees() == Approx(qe->dihedral[e].degrees()).margin(1e-8));
  }
  CHECK(tested > 1000);
}

TEST_CASE("interval path encloses the exact value or flags ill-conditioning", "[geometry][interval]") {
  ConfigurationSampler sampler(sliverkit::testing::test_seed("interval_certificate"));
  int flagged = 0, certified = 0, plain_double_answered_degenerate = 0;
  for (int i = 0; i < 6000; ++i) {
    const ConfigurationKind kind = i % 3 == 0   ? ConfigurationKind::coplanar
                                   : i % 3 == 1 ? ConfigurationKind::sliver
                                                : ConfigurationKind::cap;
    const auto c = sampler.sample(kind, 0);
    const auto tq = convert_tet<Exact>(c.tet);
    const auto ti = convert_tet<Interval>(c.tet);
    auto ze = orthosphere(tq[0], tq[1], tq[2], tq[3]);
    auto zi = orthosphere(ti[0], ti[1], ti[2], ti[3]);
    if (!ze) {
      // Exactly degenerate: the interval path must not claim a sphere.
      REQUIRE(ze.status() == Status::degenerate);
      REQUIRE_FALSE(zi.ok());
      if (orthosphere(c.tet[0], c.tet[1], c.tet[2], c.tet[3]).ok()) ++plain_double_answered_degenerate;
      ++flagged;
      continue;
    }
    if (zi.status() == Status::uncertain) {
      ++flagged;
      continue;
    }
    REQUIRE(zi.ok());
    REQUIRE(encloses(zi->point.x, ze->point.x));
    REQUIRE(encloses(zi->point.y, ze->point.y));
    REQUIRE(encloses(zi->point.z, ze->point.z));
    REQUIRE(encloses(zi->weight, ze->weight));
    auto fe = apex_frame(tq[0].point, tq[1], tq[2], tq[3]);
    auto fi = apex_frame(ti[0].point, ti[1], ti[2], ti[3]);
    if (fi.ok()) {
      REQUIRE(encloses(fi->HD0, fe->HD0));
      REQUIRE(encloses(fi->D2, fe->D2));
    }
    // The sign of the volume (orientation) is certified or flagged, never wrong.
    auto qi = sliverkit::geometry::tetra_quality<Interval>({ti[0].point, ti[1].point, ti[2].point, ti[3].point});
    auto qe = sliverkit::geometry::tetra_quality<Exact>({tq[0].point, tq[1].point, tq[2].point, tq[3].point});
    if (qi.ok()) REQUIRE(qi->sigma.sign == qe->sigma.sign);
    ++certified;
  }
  INFO("certified " << certified << ", flagged " << flagged << ", plain double answered "
                    << plain_double_answered_degenerate << " exactly degenerate inputs");
  CHECK(certified > 1000);
  CHECK(flagged > 1000);
}
