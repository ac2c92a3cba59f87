// SPDX-License-Identifier: MIT
// `mesh SURFACE` as a study (studies/mesh_report.hpp): the pipeline on a cube file, its
// report, summary and the output directory's files in writing order.
#include "bounded/surface.hpp"
#include "io/atomic_file.hpp"
#include "studies/mesh_report.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <unistd.h>

using namespace sliverkit;

TEST_CASE("mesh_report: the unit cube through B -> I -> R -> X", "[studies][mesh]") {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("sliverkit-cube-" + std::to_string(::getpid()) + ".off")).string();
  io::write_file_atomically(path,
                            "OFF\n8 12 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n3 0 2 1\n3 0 3 2\n"
                            "3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n");
  bounded::PipelineOptions o;
  o.keep_cells = true;
  const auto r = studies::mesh_pipeline(path, o);
  std::filesystem::remove(path);
  const auto j = studies::mesh_report(path, o, r);
  CHECK(j["ok"] == true);
  CHECK(j["surface"] == path);
  CHECK(j["B"]["input_triangles"] == 12);
  CHECK(j["parameters"]["criterion"] == "zeta");
  CHECK(j["parameters"]["order"] == "worst-first");
  CHECK(j["X"]["vertices"] == r.X.mesh.points.size());
  CHECK(j["X_plus"].is_null());
  const std::string md = studies::render_mesh_report(path, r, j);
  CHECK(md.rfind("# sliverkit mesh: " + path + "\n\n", 0) == 0);
  CHECK(md.find("validation (exact): I ok, R ok, X ok") != std::string::npos);

  const auto files = studies::mesh_output_files(r, j, md, false);
  std::vector<std::string> names;
  for (const auto& f : files) names.push_back(f.first);
  CHECK(names == std::vector<std::string>{"I.mesh", "I.vtu", "R.mesh", "R.vtu", "X.mesh", "X.vtu", "boundary.off",
                                          "X.weights", "table.csv", "report.json", "table.md"});
  CHECK(files.back().second == md);  // no figure asked for: no link
  CHECK(files[9].second == j.dump(2) + "\n");

  CHECK_THROWS_WITH(studies::mesh_pipeline(path + ".missing", o), Catch::StartsWith(path + ".missing: "));
}
