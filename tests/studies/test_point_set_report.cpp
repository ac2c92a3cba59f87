// SPDX-License-Identifier: MIT
// `points` as a study (studies/point_set_report.hpp): generated, refined to Ratio Property
// [rho0], certified exactly; the report agrees with the points it returns.
#include "studies/point_set_report.hpp"

#include <catch2/catch.hpp>

using namespace sliverkit;

TEST_CASE("point_set_report: refined to rho0 = 1 and certified", "[studies][points]") {
  studies::PointSetStudy s;
  s.generator.n = 200;
  s.generator.seed = 3;
  s.refinement.rho0 = 1.0;
  s.self_check = true;
  auto [points, report] = studies::point_set_report(s);
  CHECK(report["generator"] == "uniform");
  CHECK(report["n_initial"] == 200);
  REQUIRE(report["refinement"]["reached"] == true);
  CHECK(report["ratio_property_holds"] == true);
  CHECK(report["max_radius_edge"].get<double>() <= 1.0);
  CHECK(report["vertices"].get<size_t>() == points.size());
  CHECK(report["refinement"]["inserted"].get<size_t>() == points.size() - 200);
  CHECK(report["validation"]["delaunay_exact"] == true);
  report["out"] = "p.pts";
  const std::string text = studies::render_point_set_report(report);
  CHECK(text.rfind("points: 200 uniform points (seed 3), refined to rho0 = 1: reached", 0) == 0);
  CHECK(text.find("written: p.pts") != std::string::npos);
}

TEST_CASE("point_set_report: without refinement there is no refinement record", "[studies][points]") {
  studies::PointSetStudy s;
  s.generator.n = 100;
  s.refinement.rho0 = 0;
  const auto r = studies::point_set_report(s);
  CHECK(r.points.size() == 100);
  CHECK_FALSE(r.report.contains("refinement"));
  CHECK_FALSE(r.report.contains("ratio_property_holds"));
}
