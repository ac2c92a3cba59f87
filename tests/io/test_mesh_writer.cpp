// SPDX-License-Identifier: MIT
// Medit .mesh and VTK .vtu output of a PeriodicMesh: unwrapped vertices deduplicated per
// (index, offset), per-cell fields in cell order (io/mesh_writer.hpp).
#include "io/mesh_writer.hpp"

#include <catch2/catch.hpp>

#include <sstream>

using namespace sliverkit;
using triangulation::PeriodicCell;
using triangulation::PeriodicMesh;

namespace {

/// Two cells; the second uses point 0 through the offset (1, 0, 0), so point 0 appears
/// twice among the unwrapped vertices (5 in all).
PeriodicMesh two_cells() {
  PeriodicMesh m;
  m.points = {{0.1, 0.1, 0.1}, {0.9, 0.1, 0.1}, {0.5, 0.8, 0.1}, {0.95, 0.5, 0.9}};
  m.weights.assign(4, 0.0);
  PeriodicCell a{}, b{};
  a.vertex = {0, 1, 2, 3};
  a.offset = {{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}}};
  b.vertex = {1, 2, 0, 3};
  b.offset = {{{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {0, 0, 0}}};
  m.cells = {a, b};
  return m;
}

std::vector<quality::CellMeasures> fields() {
  return {{0.125, 0.75, 30.5, 30.5, quality::ShapeClass::good, false},
          {0.0625, 2.5, 4.25, 4.0, quality::ShapeClass::sliver, false}};
}

}  // namespace

TEST_CASE("Medit .mesh: unwrapped, deduplicated vertices and shape references", "[io][mesh]") {
  const auto text = io::format_mesh(two_cells(), fields(), io::MeshFormat::medit);
  std::istringstream in(text);
  std::string word;
  in >> word >> word >> word >> word;  // MeshVersionFormatted 2 Dimension 3
  in >> word;
  REQUIRE(word == "Vertices");
  int nv = 0;
  in >> nv;
  CHECK(nv == 5);  // 0, 1, 2, 3 and point 0 + (1, 0, 0)
  std::vector<std::array<double, 4>> v(static_cast<size_t>(nv));
  for (auto& p : v) in >> p[0] >> p[1] >> p[2] >> p[3];
  CHECK(v[4][0] == 1.1);  // 0.1 + 1
  CHECK(v[4][3] == 1);    // reference: S0 index 0, plus 1
  in >> word;
  REQUIRE(word == "Tetrahedra");
  int nt = 0;
  in >> nt;
  REQUIRE(nt == 2);
  std::array<int, 5> t0{}, t1{};
  for (int& x : t0) in >> x;
  for (int& x : t1) in >> x;
  CHECK(t0 == std::array<int, 5>{1, 2, 3, 4, 0});
  CHECK(t1 == std::array<int, 5>{2, 3, 5, 4, 9});  // sliver = class 9
  in >> word;
  CHECK(word == "End");
}

TEST_CASE("VTK .vtu: one XML UnstructuredGrid with the per-cell fields", "[io][mesh]") {
  const auto text = io::format_mesh(two_cells(), fields(), io::MeshFormat::vtu);
  CHECK(text.find("<VTKFile type=\"UnstructuredGrid\"") != std::string::npos);
  CHECK(text.find("NumberOfPoints=\"5\" NumberOfCells=\"2\"") != std::string::npos);
  CHECK(text.find("          1 2 4 3\n") != std::string::npos);  // 0-based connectivity of cell 1
  for (const char* name : {"sigma", "zeta", "zeta_folded", "radius_edge", "shape_class", "point_index"})
    CHECK(text.find(std::string("Name=\"") + name + "\"") != std::string::npos);
  CHECK(text.find("          4.25\n") != std::string::npos);  // zeta of cell 1
  CHECK(text.rfind("</VTKFile>\n") == text.size() - 11);
  CHECK(io::mesh_format_from_path("x.vtu") == io::MeshFormat::vtu);
  CHECK(io::mesh_format_from_path("x.mesh") == io::MeshFormat::medit);
  CHECK_THROWS_AS(io::mesh_format_from_path("x.vtk"), io::FileExtensionError);
  CHECK_THROWS_AS(io::format_mesh(two_cells(), {}, io::MeshFormat::vtu), std::invalid_argument);
}
