// SPDX-License-Identifier: MIT
// The calculator's report on one weighted tetrahedron (studies/tet_report.hpp): exact
// fields on the corner tetrahedron, the input checks, the rounding of --as-double.
#include "io/atomic_file.hpp"
#include "studies/tet_report.hpp"

#include <catch2/catch.hpp>

using namespace sliverkit::studies;
using sliverkit::geometry::Exact;
using sliverkit::geometry::WeightedPoint;

namespace {

/// The corner tetrahedron 0, e1, e2, e3 (unweighted), omega0 = 9/20.
TetInput corner() {
  TetInput in;
  in.tet = {WeightedPoint<Exact>{{0, 0, 0}, 0}, WeightedPoint<Exact>{{1, 0, 0}, 0},
            WeightedPoint<Exact>{{0, 1, 0}, 0}, WeightedPoint<Exact>{{0, 0, 1}, 0}};
  in.omega0 = Exact(9, 20);
  return in;
}

}  // namespace

TEST_CASE("tet_report: exact shape of the corner tetrahedron", "[studies]") {
  const TetInput in = corner();
  REQUIRE_NOTHROW(validate(in, false));
  const auto r = tet_report(in);
  const auto& t = r["tetrahedron"];
  CHECK(t["volume"]["exact"] == "1/6");
  CHECK(t["orientation"] == "positive");
  CHECK(t["shortest_edge"]["L2"]["exact"] == "1");
  // The circumsphere passes through the four corners: centre (1/2, 1/2, 1/2), X^2 = 3/4.
  CHECK(t["circumsphere"]["centre"]["exact"] == nlohmann::json({"1/2", "1/2", "1/2"}));
  CHECK(t["circumsphere"]["X2"]["exact"] == "3/4");
  // Unweighted: the orthosphere is the circumsphere.
  CHECK(t["orthosphere"]["Z2"]["exact"] == "3/4");
  CHECK(t["dihedral"].size() == 6);
  REQUIRE(r["apices"].size() == 4);
  CHECK(r["apices"][0]["apex"] == "p");
  CHECK(r["apices"][0]["face"] == "qrs");
  const std::string text = render_tet_report(r);
  CHECK(text.find("Apex s over face pqr") != std::string::npos);
}

TEST_CASE("tet_report: bad input is rejected naming the problem", "[studies]") {
  using sliverkit::io::InputError;
  TetInput in = corner();
  in.omega0 = Exact(1, 2);
  CHECK_THROWS_WITH(validate(in, false), Catch::Contains("omega0 must lie in (0, 1/2)"));
  in = corner();
  in.tet[3].point = in.tet[2].point;
  CHECK_THROWS_AS(validate(in, false), InputError);
  in = corner();
  in.tet[0].weight = Exact(1, 4);  // above omega0^2 N(p)^2 = 81/400
  CHECK_THROWS_WITH(validate(in, false), Catch::Contains("exceeds omega0^2 N(p)^2"));
  CHECK_NOTHROW(validate(in, true));
}

TEST_CASE("tet_report: parse_weighted_point and rounded_to_doubles", "[studies]") {
  const auto w = parse_weighted_point("1/3, 0.1, 2, 1/4", "point 1");
  CHECK(w.point.x == Exact(1, 3));
  CHECK(w.point.y == Exact(1, 10));
  CHECK(w.weight == Exact(1, 4));
  CHECK_THROWS_AS(parse_weighted_point("1,2", "point 1"), sliverkit::io::InputError);
  TetInput in = corner();
  in.tet[1].point.x = Exact(1, 3);
  const TetInput r = rounded_to_doubles(in);
  CHECK(r.tet[1].point.x == Exact(1.0 / 3.0));
  CHECK(r.tet[1].point.x != Exact(1, 3));
  CHECK(r.tet[0].point == in.tet[0].point);
}
