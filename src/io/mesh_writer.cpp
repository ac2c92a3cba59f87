// SPDX-License-Identifier: MIT
#include "io/mesh_writer.hpp"

#include "io/file_extension.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

namespace sliverkit::io {
namespace {

using triangulation::PeriodicMesh;

/// The unwrapped vertices: (index, offset) pairs in order of first appearance, and each
/// cell's four output vertex numbers (0-based).
struct Unwrapped {
  std::vector<std::pair<int, triangulation::Offset>> vertices;
  std::vector<std::array<long, 4>> cells;
};

Unwrapped unwrap(const PeriodicMesh& mesh) {
  Unwrapped u;
  std::map<std::tuple<int, int, int, int>, long> number;
  u.cells.reserve(mesh.cells.size());
  for (const auto& c : mesh.cells) {
    std::array<long, 4> out{};
    for (int i = 0; i < 4; ++i) {
      const auto key = std::make_tuple(c.vertex[i], c.offset[i][0], c.offset[i][1], c.offset[i][2]);
      auto it = number.find(key);
      if (it == number.end()) {
        it = number.emplace(key, static_cast<long>(u.vertices.size())).first;
        u.vertices.emplace_back(c.vertex[i], c.offset[i]);
      }
      out[i] = it->second;
    }
    u.cells.push_back(out);
  }
  return u;
}

void append(std::string& s, const char* fmt, double v) {
  char buf[40];
  const int n = std::isnan(v) ? std::snprintf(buf, sizeof buf, "nan") : std::snprintf(buf, sizeof buf, fmt, v);
  s.append(buf, static_cast<size_t>(n));
}

void append_point(std::string& s, const PeriodicMesh& mesh, const std::pair<int, triangulation::Offset>& v) {
  const auto& p = mesh.points[static_cast<size_t>(v.first)];
  append(s, "%.17g", p.x + v.second[0]);
  s += ' ';
  append(s, "%.17g", p.y + v.second[1]);
  s += ' ';
  append(s, "%.17g", p.z + v.second[2]);
}

std::string medit(const PeriodicMesh& mesh, const std::vector<quality::CellMeasures>& cells) {
  const Unwrapped u = unwrap(mesh);
  std::string s = "MeshVersionFormatted 2\nDimension 3\n\nVertices\n" + std::to_string(u.vertices.size()) + "\n";
  for (const auto& v : u.vertices) {
    append_point(s, mesh, v);
    s += ' ' + std::to_string(v.first + 1) + '\n';
  }
  s += "\nTetrahedra\n" + std::to_string(u.cells.size()) + "\n";
  for (size_t k = 0; k < u.cells.size(); ++k) {
    for (long v : u.cells[k]) s += std::to_string(v + 1) + ' ';
    s += std::to_string(static_cast<int>(cells[k].shape)) + '\n';
  }
  s += "\nEnd\n";
  return s;
}

std::string vtu(const PeriodicMesh& mesh, const std::vector<quality::CellMeasures>& cells,
                const std::vector<CellField>& extra) {
  const Unwrapped u = unwrap(mesh);
  std::string s =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <UnstructuredGrid>\n"
      "    <Piece NumberOfPoints=\"" + std::to_string(u.vertices.size()) + "\" NumberOfCells=\"" +
      std::to_string(u.cells.size()) + "\">\n"
      "      <Points>\n"
      "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& v : u.vertices) {
    s += "          ";
    append_point(s, mesh, v);
    s += '\n';
  }
  s += "        </DataArray>\n      </Points>\n      <Cells>\n"
       "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& c : u.cells)
    s += "          " + std::to_string(c[0]) + ' ' + std::to_string(c[1]) + ' ' + std::to_string(c[2]) + ' ' +
         std::to_string(c[3]) + '\n';
  s += "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (size_t k = 0; k < u.cells.size(); ++k) s += "          " + std::to_string(4 * (k + 1)) + '\n';
  s += "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (size_t k = 0; k < u.cells.size(); ++k) s += "          10\n";  // VTK_TETRA
  s += "        </DataArray>\n      </Cells>\n      <CellData Scalars=\"zeta\">\n";
  const auto field = [&](const char* name, auto get) {
    s += std::string("        <DataArray type=\"Float64\" Name=\"") + name + "\" format=\"ascii\">\n";
    for (const auto& c : cells) {
      s += "          ";
      append(s, "%.17g", get(c));
      s += '\n';
    }
    s += "        </DataArray>\n";
  };
  field("sigma", [](const quality::CellMeasures& c) { return c.sigma; });
  field("zeta", [](const quality::CellMeasures& c) { return c.zeta_true_deg; });
  field("zeta_folded", [](const quality::CellMeasures& c) { return c.zeta_folded_deg; });
  field("radius_edge", [](const quality::CellMeasures& c) { return c.radius_edge; });
  s += "        <DataArray type=\"Int32\" Name=\"shape_class\" format=\"ascii\">\n";
  for (const auto& c : cells) s += "          " + std::to_string(static_cast<int>(c.shape)) + '\n';
  s += "        </DataArray>\n";
  for (const auto& f : extra) {
    s += "        <DataArray type=\"Int32\" Name=\"" + f.name + "\" format=\"ascii\">\n";
    for (int v : f.values) s += "          " + std::to_string(v) + '\n';
    s += "        </DataArray>\n";
  }
  s += "      </CellData>\n      <PointData>\n"
       "        <DataArray type=\"Int64\" Name=\"point_index\" format=\"ascii\">\n";
  for (const auto& v : u.vertices) s += "          " + std::to_string(v.first) + '\n';
  s += "        </DataArray>\n      </PointData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return s;
}

}  // namespace

MeshFormat mesh_format_from_path(const std::string& path) {
  static constexpr std::array<geometry::EnumName<MeshFormat>, 2> extensions{
      {{MeshFormat::medit, ".mesh"}, {MeshFormat::vtu, ".vtu"}}};
  return format_from_extension<FileExtensionError>(extensions, path, path, "mesh");
}

std::string format_mesh(const PeriodicMesh& mesh, const std::vector<quality::CellMeasures>& cells,
                        MeshFormat format, const std::vector<CellField>& extra) {
  if (cells.size() != mesh.cells.size())
    throw std::invalid_argument("format_mesh: one CellMeasures per cell is required");
  for (const auto& f : extra)
    if (f.values.size() != mesh.cells.size())
      throw std::invalid_argument("format_mesh: field " + f.name + " needs one value per cell");
  return format == MeshFormat::medit ? medit(mesh, cells) : vtu(mesh, cells, extra);
}

}  // namespace sliverkit::io
