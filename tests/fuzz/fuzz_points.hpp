// SPDX-License-Identifier: MIT
// The point-file targets (fuzz_xyz, fuzz_pts): io::parse_points on arbitrary text.
// Oracle: an accepted file holds finite points in [0, 1)^3, no two equal, and format_points of
// them, in either format, reads back as the same doubles bit for bit; a rejected one throws
// io::PointFileError whose message is one line "<name>:<line>: <problem>".
#pragma once
#include "fuzz_support.hpp"
#include "io/point_file.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace sliverkit::fuzz {

inline void same_points(const std::vector<geometry::Vec3<double>>& a, const std::vector<geometry::Vec3<double>>& b,
                        const char* what) {
  require(a.size() == b.size(), std::string(what) + ": the point count changed");
  for (size_t i = 0; i < a.size(); ++i)
    require(same_bits(a[i].x, b[i].x) && same_bits(a[i].y, b[i].y) && same_bits(a[i].z, b[i].z),
            std::string(what) + ": point " + std::to_string(i) + " changed");
}

inline int fuzz_points(io::PointFormat format, const uint8_t* data, size_t size) {
  const std::string name = format == io::PointFormat::pts ? "fuzz.pts" : "fuzz.xyz";
  std::vector<geometry::Vec3<double>> pts;
  try {
    pts = io::parse_points(text_of(data, size), name, format);
  } catch (const io::PointFileError& e) {
    require_one_line(e.what(), "parse_points");
    require(names_file_and_line(e.what(), name), std::string("the message does not name the line: ") + e.what());
    return 0;
  }
  require(!pts.empty() || format == io::PointFormat::pts, "an .xyz file without points was accepted");
  for (const auto& p : pts)
    for (double c : {p.x, p.y, p.z}) require(std::isfinite(c) && c >= 0.0 && c < 1.0, "a coordinate outside [0, 1)");
  auto sorted = pts;
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
    return std::make_tuple(a.x, a.y, a.z) < std::make_tuple(b.x, b.y, b.z);
  });
  for (size_t i = 1; i < sorted.size(); ++i)
    require(!(sorted[i - 1].x == sorted[i].x && sorted[i - 1].y == sorted[i].y && sorted[i - 1].z == sorted[i].z),
            "two equal points were accepted");
  for (const auto f : {io::PointFormat::pts, io::PointFormat::xyz}) {
    const char* what = f == io::PointFormat::pts ? "round trip through .pts" : "round trip through .xyz";
    std::vector<geometry::Vec3<double>> again;
    try {
      again = io::parse_points(io::format_points(pts, f), f == io::PointFormat::pts ? "again.pts" : "again.xyz", f);
    } catch (const io::PointFileError& e) {
      if (pts.empty() && f == io::PointFormat::xyz) continue;  // an empty .pts has no .xyz form
      violated(std::string(what) + ": the written file is rejected: " + e.what());
    }
    same_points(pts, again, what);
  }
  return 0;
}

}  // namespace sliverkit::fuzz
