// SPDX-License-Identifier: MIT
// `stats` as a study (studies/stats_report.hpp): a point file triangulated, proved Delaunay
// exactly, measured; a Ratio Property that fails is bad input.
#include "io/atomic_file.hpp"
#include "io/point_file.hpp"
#include "pointsets/generators.hpp"
#include "studies/stats_report.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <unistd.h>

using namespace sliverkit;

namespace {

/// 300 uniform points (seed 5) in a fresh file; removed at the end of the test.
struct PointFile {
  std::string path = (std::filesystem::temp_directory_path() /
                      ("sliverkit-stats-" + std::to_string(::getpid()) + ".pts")).string();
  PointFile() {
    pointsets::GeneratorOptions g;
    g.n = 300;
    g.seed = 5;
    io::write_file_atomically(path, io::format_points(pointsets::generate_points(g), io::PointFormat::pts));
  }
  ~PointFile() { std::filesystem::remove(path); }
};

}  // namespace

TEST_CASE("stats_report: validated and measured", "[studies][stats]") {
  const PointFile f;
  studies::StatsStudy s;
  s.file = f.path;
  const auto r = studies::stats_report(s);
  CHECK(r.statistics.vertices == 300);
  CHECK(static_cast<size_t>(r.statistics.tetrahedra) == r.mesh.cells.size());
  CHECK(r.validation["ok"] == true);
  CHECK(r.validation["delaunay_exact"] == true);
  CHECK(r.validation["ratio_property"].is_null());
  CHECK(r.validation_line.rfind("exact validation: periodic Delaunay triangulation proved (", 0) == 0);

  s.self_check = false;
  const auto quick = studies::stats_report(s);
  CHECK(quick.validation.is_null());
  CHECK(quick.validation_line.empty());
  CHECK(quick.statistics.tetrahedra == r.statistics.tetrahedra);
}

TEST_CASE("stats_report: an unrefined set fails Ratio Property [0.7]", "[studies][stats]") {
  const PointFile f;
  studies::StatsStudy s;
  s.file = f.path;
  s.rho0 = 0.7;
  CHECK_THROWS_WITH(studies::stats_report(s), Catch::Contains("Ratio Property [0.7] fails"));
  s.file = f.path + ".missing";
  CHECK_THROWS_AS(studies::stats_report(s), io::InputError);
}
