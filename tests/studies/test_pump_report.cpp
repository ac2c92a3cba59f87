// SPDX-License-Identifier: MIT
// One vertex's prestar sweep as a report (studies/pump_report.hpp): the skyline covers
// W(p) = [0, omega0^2 N(p)^2], the chosen weight lies exactly inside a highest interval, and
// the plot data follow the report.
#include "io/atomic_file.hpp"
#include "studies/pump_report.hpp"

#include <catch2/catch.hpp>

using namespace sliverkit;

namespace {

studies::PumpStudy small_study(long vertex, exudation::Criterion c) {
  studies::PumpStudy s;
  s.vertex = vertex;
  s.points = studies::PointSource{"", 150, 2.0, 2, "uniform"};
  s.omega0 = 0.45;
  s.criterion = c;
  return s;
}

}  // namespace

TEST_CASE("pump_report: the skyline and the chosen weight", "[studies][pump]") {
  for (auto c : {exudation::Criterion::sigma, exudation::Criterion::zeta}) {
    const auto r = studies::pump_report(small_study(1, c));
    INFO("criterion " << exudation::to_string(c));
    CHECK(r["vertex"] == 1);
    CHECK(r["criterion"] == exudation::to_string(c));
    CHECK(r["invariant_violations"] == 0);
    const auto& sky = r["skyline"];
    REQUIRE(!sky.empty());
    CHECK(sky.front()["lo"] == "0");
    CHECK(sky.back()["hi"] == r["t_max"]);
    for (size_t i = 1; i < sky.size(); ++i) CHECK(sky[i]["lo"] == sky[i - 1]["hi"]);
    const size_t best = r["best"].get<size_t>();
    REQUIRE(best < sky.size());
    for (const auto& iv : sky) CHECK(iv["height_decimal"].get<double>() <= sky[best]["height_decimal"].get<double>());
    CHECK(r["weight_inside_exact"] == true);
    CHECK(r["weight_within_limit_exact"] == true);
    CHECK(studies::render_pump_report(r).find("<- chosen") != std::string::npos);
    const io::SkylinePlot p = studies::skyline_plot(r);
    CHECK(p.lo.size() == sky.size());
    CHECK(p.t_max == r["t_max_decimal"].get<double>());
    CHECK(p.weight_quality == sky[best]["quality"].get<double>());
  }
}

TEST_CASE("pump_report: a vertex out of range is bad input", "[studies][pump]") {
  CHECK_THROWS_AS(studies::pump_report(small_study(100000, exudation::Criterion::sigma)), io::InputError);
}
