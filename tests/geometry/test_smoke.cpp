// SPDX-License-Identifier: MIT
// Hand-checked values of the constructions on a small exact configuration.
#include "geometry/apex.hpp"
#include "geometry/existence_interval.hpp"
#include "geometry/tetra_quality.hpp"

#include <catch2/catch.hpp>

using namespace sliverkit::geometry;

TEST_CASE("unit corner tetrahedron by hand", "[geometry]") {
  const Vec3<Exact> o{0, 0, 0}, a{1, 0, 0}, b{0, 1, 0}, c{0, 0, 1};
  auto z = circumsphere(o, a, b, c);
  REQUIRE(z.ok());
  CHECK(z->point.x == Exact(1, 2));
  CHECK(z->weight == Exact(3, 4));
  auto q = sliverkit::geometry::tetra_quality<Exact>({o, a, b, c});
  REQUIRE(q.ok());
  CHECK(q->volume6 == 1);
  CHECK(q->shortest_edge2 == 1);
  CHECK(q->sigma.square == Exact(1, 36));
  CHECK(q->radius_edge2 == Exact(3, 4));
  // Dihedral angle at the edge o-a between faces oab and oac is 90 degrees.
  CHECK(q->dihedral[0].sin2 == 1);
  CHECK(q->dihedral[0].cos_sign == Sign::zero);
  // At edge a-b (faces abo, abc): cos = 1/sqrt(3), sin^2 = 2/3.
  CHECK(q->dihedral[3].sin2 == Exact(2, 3));
  CHECK(q->dihedral[3].cos_sign == Sign::positive);
  // Apex c over the face o a b: D = 1, circumcircle of oab radius^2 1/2, H(0) = 1/2.
  auto f = apex_frame<Exact>(c, {o, 0}, {a, 0}, {b, 0});
  REQUIRE(f.ok());
  CHECK(f->D2 == 1);
  CHECK(f->circumcircle.weight == Exact(1, 2));
  CHECK(f->E2 == Exact(1, 2));
  CHECK(f->HD0 == Exact(1, 2));
  CHECK(f->HD(Exact(1)) == 0);  // P^2 = 1 moves the orthocentre into the plane
}

TEST_CASE("degenerate input is reported, never divided by", "[geometry]") {
  const Vec3<Exact> o{0, 0, 0}, a{1, 0, 0}, b{0, 1, 0}, d{1, 1, 0};
  CHECK(circumsphere(o, a, b, d).status() == Status::degenerate);
  CHECK(circumcircle(o, a, Vec3<Exact>{2, 0, 0}).status() == Status::degenerate);
  CHECK(circumsphere(o, o, a, b).status() == Status::degenerate);
  CHECK(apex_frame<Exact>(d, {o, 0}, {a, 0}, {b, 0}).status() == Status::degenerate);
  CHECK_FALSE(sliverkit::geometry::tetra_quality<Exact>({o, a, b, d}).ok());
  CHECK(weight_interval<Exact>(o, {a, o}, Exact(1, 4)).status() == Status::degenerate);
}
