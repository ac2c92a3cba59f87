// SPDX-License-Identifier: MIT
// Independent oracle: every exact construction of src/geometry/ against CGAL's kernel with
// an exact number type (Simple_cartesian<mpq_class>) and CGAL's exact predicates (Epick),
// on 10^4+ random configurations, nearly degenerate ones included.
#include "geometry/apex.hpp"
#include "geometry/existence_interval.hpp"
#include "geometry/orthosphere.hpp"
#include "geometry/random_configuration.hpp"
#include "geometry/tetra_quality.hpp"
#include "support/seed.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/mpq_class.h>

#include <catch2/catch.hpp>

using namespace sliverkit::geometry;
using KQ = CGAL::Simple_cartesian<mpq_class>;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

KQ::Weighted_point_3 to_cgal_q(const WeightedPoint<double>& w) {
  return {KQ::Point_3(w.point.x, w.point.y, w.point.z), mpq_class(w.weight)};
}
Epick::Weighted_point_3 to_cgal_d(const WeightedPoint<double>& w) {
  return {Epick::Point_3(w.point.x, w.point.y, w.point.z), w.weight};
}

const ConfigurationKind kKinds[] = {ConfigurationKind::general, ConfigurationKind::sliver,
                                    ConfigurationKind::cap, ConfigurationKind::coplanar};

}  // namespace

TEST_CASE("orthosphere, orthocircle, power side agree with CGAL's exact kernel", "[geometry][cgal]") {
  ConfigurationSampler sampler(sliverkit::testing::test_seed("cgal_oracle"));
  const KQ kq;
  const Epick ke;
  int compared = 0, degenerate = 0, near_degenerate = 0, predicates = 0;
  for (int i = 0; i < 14000; ++i) {
    const ConfigurationKind kind = kKinds[i % 4];
    const RandomConfiguration c = sampler.sample(kind, 2);
    std::array<WeightedPoint<Exact>, 4> t;
    for (int j = 0; j < 4; ++j) t[j] = convert<Exact>(c.tet[j]);
    auto z = orthosphere(t[0], t[1], t[2], t[3]);
    const auto cq = [&](int j) { return to_cgal_q(c.tet[j]); };
    const bool cgal_coplanar =
        kq.orientation_3_object()(cq(0).point(), cq(1).point(), cq(2).point(), cq(3).point()) ==
        CGAL::COPLANAR;
    REQUIRE(cgal_coplanar == !z.ok());
    if (!z) {
      REQUIRE(z.status() == Status::degenerate);
      ++degenerate;
      continue;
    }
    if (kind != ConfigurationKind::general) ++near_degenerate;
    const auto centre = kq.construct_weighted_circumcenter_3_object()(cq(0), cq(1), cq(2), cq(3));
    const mpq_class radius2 =
        kq.compute_squared_radius_smallest_orthogonal_sphere_3_object()(cq(0), cq(1), cq(2), cq(3));
    REQUIRE(z->point.x == centre.x());
    REQUIRE(z->point.y == centre.y());
    REQUIRE(z->point.z == centre.z());
    REQUIRE(z->weight == radius2);
    ++compared;

    // Orthocircle of the face (q, r, s) against CGAL's weighted circumcentre of three points.
    auto y = orthocircle(t[1], t[2], t[3]);
    if (y) {
      const auto yc = kq.construct_weighted_circumcenter_3_object()(cq(1), cq(2), cq(3));
      const mpq_class yr2 = kq.compute_squared_radius_smallest_orthogonal_sphere_3_object()(cq(1), cq(2), cq(3));
      REQUIRE(y->point.x == yc.x());
      REQUIRE(y->point.y == yc.y());
      REQUIRE(y->point.z == yc.z());
      REQUIRE(y->weight == yr2);
    }

    // Power side of each other point: CGAL's oriented power test (ON_POSITIVE_SIDE = inside
    // the power sphere of a positively oriented tetrahedron) against the sign of pi(z^, u^).
    const auto o = ke.orientation_3_object()(to_cgal_d(c.tet[0]).point(), to_cgal_d(c.tet[1]).point(),
                                             to_cgal_d(c.tet[2]).point(), to_cgal_d(c.tet[3]).point());
    for (const auto& u : c.others) {
      const auto side = ke.power_side_of_oriented_power_sphere_3_object()(
          to_cgal_d(c.tet[0]), to_cgal_d(c.tet[1]), to_cgal_d(c.tet[2]), to_cgal_d(c.tet[3]),
          to_cgal_d(u));
      const int ours = static_cast<int>(power_side(*z, convert<Exact>(u)));
      REQUIRE(static_cast<int>(side) * static_cast<int>(o) == -ours);
      ++predicates;
    }
  }
  INFO("compared " << compared << ", degenerate " << degenerate);
  CHECK(compared >= 10000);
  CHECK(near_degenerate >= 5000);
  CHECK(degenerate >= 2000);
  CHECK(predicates >= 2 * compared);
}

TEST_CASE("circumradius and volume agree with CGAL's exact kernel", "[geometry][cgal]") {
  ConfigurationSampler sampler(sliverkit::testing::test_seed("cgal_quality"));
  const KQ kq;
  for (int i = 0; i < 10000; ++i) {
    const RandomConfiguration c = sampler.sample(kKinds[i % 3], 0);
    std::array<Vec3<Exact>, 4> v;
    std::array<KQ::Point_3, 4> w;
    for (int j = 0; j < 4; ++j) {
      v[j] = convert<Exact>(c.tet[j].point);
      w[j] = KQ::Point_3(c.tet[j].point.x, c.tet[j].point.y, c.tet[j].point.z);
    }
    auto q = sliverkit::geometry::tetra_quality(v);
    REQUIRE(q.ok());
    REQUIRE(q->volume6 == 6 * kq.compute_volume_3_object()(w[0], w[1], w[2], w[3]));
    REQUIRE(q->circumradius2 == kq.compute_squared_radius_3_object()(w[0], w[1], w[2], w[3]));
    // Dihedral angles: CGAL's approximate_dihedral_angle (degrees, double) to 1e-6 degrees
    // on well-shaped input.
    if (i % 3 == 0) {
      using Epick3 = Epick::Point_3;
      for (int e = 0; e < 6; ++e) {
        const auto& k = sliverkit::geometry::kEdges[e];
        const auto P = [&](int j) { return Epick3(c.tet[j].point.x, c.tet[j].point.y, c.tet[j].point.z); };
        const double ref = std::abs(CGAL::approximate_dihedral_angle(P(k[0]), P(k[1]), P(k[2]), P(k[3])));
        REQUIRE(q->dihedral[e].degrees() == Approx(ref).margin(1e-6));
      }
    }
  }
}
