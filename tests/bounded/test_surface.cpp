// SPDX-License-Identifier: MIT
// bounded/surface: a surface the pipeline cannot mesh is rejected with a one-line reason (open,
// inconsistently oriented, non-manifold, self-intersecting, non-finite, coincident or degenerate
// points); an inward-oriented one is reoriented.
#include "bounded/surface.hpp"
#include "bounded/surfaces.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

using namespace sliverkit;
using bounded::Surface;

TEST_CASE("bounded: bad surfaces are rejected with a one-line reason", "[bounded]") {
  const auto rejects = [](Surface s, const std::string& what) {
    try {
      bounded::check_surface(std::move(s));
      FAIL("accepted a surface that should be rejected: " << what);
    } catch (const bounded::SurfaceError& e) {
      const std::string msg = e.what();
      INFO(msg);
      CHECK(msg.find(what) != std::string::npos);
      CHECK(msg.find('\n') == std::string::npos);
    }
  };
  Surface open = testing::box(1, 1, 1);
  open.triangles.pop_back();
  rejects(open, "not closed");
  Surface flipped = testing::box(1, 1, 1);
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  rejects(flipped, "inconsistently oriented");
  Surface nonmanifold = testing::box(1, 1, 1);  // a third triangle on edge (0, 1)
  nonmanifold.points.push_back({0.5, -1, 0.5});
  nonmanifold.triangles.push_back({0, 1, 8});
  rejects(nonmanifold, "non-manifold");
  Surface two = testing::box(1, 1, 1);  // two overlapping cubes
  for (const auto& p : testing::box(1, 1, 1).points) two.points.push_back({p.x + 0.5, p.y + 0.5, p.z + 0.5});
  for (const auto& t : testing::box(1, 1, 1).triangles) two.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  rejects(two, "intersects itself");
  Surface nan = testing::box(1, 1, 1);
  nan.points[3].y = std::nan("");
  rejects(nan, "non-finite");
  Surface dup = testing::box(1, 1, 1);
  dup.points[7] = dup.points[6];
  rejects(dup, "coincide");
  Surface flat = testing::box(1, 1, 1);
  flat.points.push_back({0.5, 0, 0});
  flat.triangles.push_back({0, 1, 8});
  rejects(flat, "degenerate");
  Surface inward = testing::box(1, 1, 1);
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);
  CHECK(bounded::check_surface(inward).reoriented);
  CHECK_THROWS_AS(bounded::read_surface("/nonexistent/surface.off"), bounded::SurfaceError);
  CHECK_THROWS_AS(bounded::read_surface("surface.xyz"), bounded::SurfaceError);
}

namespace {

/// read_surface of `text` written to a temporary file (extension `ext`): the error message
/// (without the path and ':' when it starts with them), or "" when read.
std::string surface_error(const std::string& text, const std::string& ext) {
  const std::string path = (std::filesystem::temp_directory_path() / ("sliverkit_test_surface." + ext)).string();
  {
    std::ofstream out(path, std::ios::binary);
    out << text;
  }
  std::string msg;
  try {
    bounded::read_surface(path);
  } catch (const bounded::SurfaceError& e) {
    msg = e.what();
  }
  std::filesystem::remove(path);
  const std::string prefix = path + ":";
  return msg.rfind(prefix, 0) == 0 ? msg.substr(prefix.size()) : msg;
}

std::string off_error(const std::string& text) { return surface_error(text, "off"); }

const std::string kTetOff = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";

}  // namespace

TEST_CASE("bounded: the kit's OFF reader accepts plain OFF and names the line of a defect", "[bounded]") {
  CHECK(off_error(kTetOff) == "");
  CHECK(off_error("# comment\n\nOFF 4 4 0 # counts\n0 0 0\n1 0 0 # v1\n0 1 0\n0 0 1\n3 0 2 1 255 0 0\n3 0 1 3\n"
                  "3 1 2 3\r\n3 0 3 2\n\n# end\n") == "");
  CHECK(off_error("") == "1: empty file, expected 'OFF'");
  // COFF (CGAL's cactus.off, dino.off): a colour on each vertex line, read as numbers and ignored.
  CHECK(off_error("COFF\n4 4 0\n0 0 0 192 192 192 255\n1 0 0 1 1 1\n0 1 0 0 0 0 0\n0 0 1 9 9 9 9\n3 0 2 1\n"
                  "3 0 1 3\n3 1 2 3\n3 0 3 2\n") == "");
  CHECK(off_error("COFF\n4 4 0\n0 0 0\n") == "3: vertex 0: expected 3 coordinates and a colour (3 or 4 numbers), found 3 fields");
  CHECK(off_error("COFF\n4 4 0\n0 0 0 1 1 red\n") == "3: not a decimal number: 'red'");
  // Colours CGAL's reader can convert to bytes only (fuzz_surface_off: 256 made it convert out
  // of range); face colours too (mesh_with_colors.off has them), 3 or 4 numbers.
  CHECK(off_error("COFF\n4 4 0\n0 0 0 255 0 0 255\n1 5 0 256 0 0 255\n") ==
        "4: the colour '256' '0' '0' is neither three integers in [0, 255] nor three numbers in [0, 1]");
  CHECK(off_error("COFF\n4 4 0\n0 0 0 255 0.5 0 1\n") ==
        "3: the colour '255' '0.5' '0' is neither three integers in [0, 255] nor three numbers in [0, 1]");
  CHECK(off_error("COFF\n4 4 0\n0 0 0 1 1 1\n1 0 0 1 1 1\n0 1 0 1 1 1\n0 0 1 1 1 1\n3 0 2 1 0.9 0 0\n"
                  "3 0 1 3\n3 1 2 3 0 0 0.9 1\n3 0 3 2\n") == "");
  CHECK(off_error("COFF\n4 4 0\n0 0 0 1 1 1\n1 0 0 1 1 1\n0 1 0 1 1 1\n0 0 1 1 1 1\n3 0 2 1 7\n") ==
        "7: face 0: expected a colour of 3 or 4 numbers after the indices, found 1");
  CHECK(off_error("NOFF\n4 4 0\n") == "1: the OFF variant 'NOFF' is not supported (plain ASCII OFF: 'OFF', then 'V F E')");
  CHECK(off_error("OFF BINARY\n") == "1: binary OFF is not supported (plain ASCII OFF only)");
  CHECK(off_error("OFF\n4 4\n") == "2: expected the counts 'V F E', found 2 fields");
  // A header announcing more than the file holds: an error, and no more reserved than the file has lines.
  CHECK(off_error("OFF\n1000000000 1000000000 0\n0 0 0\n") == "3: the file ends after 1 of 1000000000 vertices");
  CHECK(off_error("OFF\n10000 0 0") == "2: the file ends after 0 of 10000 vertices");  // no '\n' after the counts
  CHECK(off_error("OFF\n-4 4 0\n") == "2: the vertex count is not a non-negative integer below 2^31: '-4'");
  CHECK(off_error("OFF\n4 4 0\n0 0 0\n1 0\n") == "4: vertex 1: expected 3 coordinates, found 2");
  CHECK(off_error("OFF\n4 4 0\n0 0 0\n1 0 nan\n") == "4: not a decimal number: 'nan'");
  CHECK(off_error("OFF\n4 4 0\n0 0 0\n1 0 0x1p3\n") == "4: not a decimal number: '0x1p3'");
  CHECK(off_error("OFF\n4 4 0\n0 0 0\n1 0 1e999\n") == "4: the number '1e999' is outside the range of doubles");
  // The shape checks name the line of the point or triangle at fault too (issue 18).
  CHECK(off_error("OFF\n4 4 0\n0 0 0\n1 0 0\n2 0 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n") ==
        "7: triangle 0 is degenerate (its vertices are collinear)");
  CHECK(off_error("OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n# faces\n3 0 2 1\n3 0 1 3\n3 1 2 3\n") ==
        "8: the surface is not closed: 3 border edges, e.g. (0, 2) of triangle 0");
  CHECK(off_error("OFF\n5 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 0\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n") ==
        "4: point 1 and point 4 (line 7) coincide at (1, 0, 0)");
  CHECK(off_error("OFF\n5 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n9 9 9\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n") ==
        "7: point 4 is not a vertex of any triangle");
  CHECK(off_error("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 2 3\n") ==
        "7: triangle 0 and triangle 3 (line 10) are inconsistently oriented across edge (0, 2)");
  // Underflow is rounding, not an error: a vertex one ulp below the plane z = 0 (issue 18).
  CHECK(off_error("OFF\n4 4 0\n0 0 -5e-324\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n") == "");
  CHECK(off_error("OFF\n4 4 0\n0 0 1e-400\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n") == "");
  CHECK(off_error("OFF\n4 4 0\n0 0 0#c\n") == "3: '#' inside '0#c' (a comment starts after a space)");
  CHECK(off_error("OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n4 0 1 2 3\n") == "7: face 0 has 4 vertices (triangle meshes only)");
  CHECK(off_error("OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 4\n") ==
        "7: face 0: vertex index 4 is out of range (4 vertices)");
  CHECK(off_error("OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 -2\n") ==
        "7: the vertex index is not a non-negative integer below 2^31: '-2'");
  CHECK(off_error("OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n") == "7: the file ends after 1 of 2 faces");
  CHECK(off_error(kTetOff + "3 0 1 2\n") == "11: more than the header's 4 faces");
}

TEST_CASE("bounded: PLY files CGAL's reader would crash on are rejected first", "[bounded]") {
  const std::string head = "ply\nformat ascii 1.0\n";
  const std::string vertices = "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string faces = "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
  CHECK(surface_error(head + vertices + faces + body, "ply") == "");
  // Vertex colours (as CGAL's colored_tetra.ply has them): the guard checks their types, and
  // once read a dangling list of their names (the file then stopped with 'internal error').
  const std::string coloured = "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                               "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  CHECK(surface_error(head + coloured + faces + "0 0 0 1 2 3\n1 0 0 4 5 6\n0 1 0 7 8 9\n0 0 1 0 0 0\n"
                      "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n", "ply") == "");
  const auto malformed = [](const std::string& text) {
    const std::string msg = surface_error(text, "ply");
    const auto at = msg.find("(malformed ply: ");
    return at == std::string::npos ? msg : msg.substr(at);
  };
  CHECK(malformed(head + "property float x\n" + vertices + faces + body) ==
        "(malformed ply: a 'property' line before any 'element' line)");
  CHECK(malformed(head + vertices + "element face 1\nproperty list int int vertex_indices\nend_header\n"
                  "0 0 0\n1 0 0\n0 1 0\n0 0 1\n2147483647 0 1 2\n")
            .rfind("(malformed ply: element 'face' item 0 has a list of 2147483647 entries, more than the ", 0) == 0);
  CHECK(malformed(head + vertices + "element face 1\nproperty list int int vertex_indices\nend_header\n"
                  "0 0 0\n1 0 0\n0 1 0\n0 0 1\n") ==
        "(malformed ply: the file ends or is malformed inside element 'face' (item 0))");
  CHECK(malformed(head + "element vertex 1\nproperty int x\nproperty float y\nproperty float z\nend_header\n0 0 0\n") ==
        "(malformed ply: element 'vertex': property 'x' must be float or double)");
  CHECK(malformed(head + "element face 1000000000000\nend_header\n") ==
        "(malformed ply: element 'face' announces 1000000000000 items, more than the 0 bytes after them)");
  CHECK(malformed(head + vertices) == "(malformed ply: no 'end_header' line)");
}
