// SPDX-License-Identifier: MIT
// Point files: bit-exact round trips in both formats, and every malformed input rejected
// with "<file>:<line>: ..." (io/point_file.hpp).
#include "io/point_file.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <tuple>

using sliverkit::geometry::Vec3;
using namespace sliverkit::io;

namespace {

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

/// A random double in [0, 1) drawn over the whole exponent range: subnormals, tiny values,
/// values just below 1, plus exact 0.
double random_unit_double(std::mt19937_64& g) {
  switch (g() % 8) {
    case 0: return std::ldexp(static_cast<double>(g() % 1000 + 1), -1074);  // subnormal
    case 1: return std::nextafter(1.0, 0.0) - std::ldexp(static_cast<double>(g() % 64), -53);
    case 2: return 0.0;
    case 3: return std::ldexp(static_cast<double>(g() >> 11), -53 - static_cast<int>(g() % 1000));
    default: return static_cast<double>(g() >> 11) * 0x1p-53;
  }
}

std::vector<Vec3<double>> random_points(std::mt19937_64& g, size_t n) {
  std::vector<Vec3<double>> p;
  while (p.size() < n) p.push_back({random_unit_double(g), random_unit_double(g), random_unit_double(g)});
  // Drop accidental duplicates (several zeros): the reader rejects them by design.
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) {
    return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  std::shuffle(p.begin(), p.end(), g);
  return p;
}

std::string error_of(const std::string& text, const std::string& name, PointFormat f) {
  try {
    parse_points(text, name, f);
  } catch (const PointFileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("point files round-trip bit-exactly in both formats", "[io]") {
  std::mt19937_64 g(sliverkit::testing::test_seed("point round trip"));
  for (int round = 0; round < 20; ++round) {
    const auto pts = random_points(g, 500);
    for (PointFormat f : {PointFormat::pts, PointFormat::xyz}) {
      const auto back = parse_points(format_points(pts, f), "mem", f);
      REQUIRE(back.size() == pts.size());
      for (size_t i = 0; i < pts.size(); ++i) {
        REQUIRE(bits(back[i].x) == bits(pts[i].x));
        REQUIRE(bits(back[i].y) == bits(pts[i].y));
        REQUIRE(bits(back[i].z) == bits(pts[i].z));
      }
      // Writing what was read gives the same bytes (determinism).
      REQUIRE(format_points(back, f) == format_points(pts, f));
    }
  }
}

TEST_CASE("the extremes of the unit interval survive both formats", "[io]") {
  const std::vector<Vec3<double>> pts{{0.0, std::nextafter(1.0, 0.0), 0x1p-1074},
                                      {0x1p-1022, std::nextafter(0x1p-1022, 0.0), 0.1},
                                      {1.0 / 3.0, 2.0 / 3.0, std::nextafter(0.5, 1.0)}};
  for (PointFormat f : {PointFormat::pts, PointFormat::xyz}) {
    const auto back = parse_points(format_points(pts, f), "mem", f);
    REQUIRE(back.size() == 3);
    for (size_t i = 0; i < 3; ++i) {
      CHECK(bits(back[i].x) == bits(pts[i].x));
      CHECK(bits(back[i].y) == bits(pts[i].y));
      CHECK(bits(back[i].z) == bits(pts[i].z));
    }
  }
}

TEST_CASE("the file's extension selects the format; files round-trip through disk", "[io]") {
  CHECK(point_format_from_path("a/b.pts") == PointFormat::pts);
  CHECK(point_format_from_path("p.xyz") == PointFormat::xyz);
  CHECK_THROWS_AS(point_format_from_path("p.txt"), PointFileError);
  CHECK_THROWS_AS(point_format_from_path("xyz"), PointFileError);
  std::mt19937_64 g(sliverkit::testing::test_seed("point files on disk"));
  const auto pts = random_points(g, 100);
  const auto dir = std::filesystem::temp_directory_path();
  for (const char* name : {"sliverkit_test_points.pts", "sliverkit_test_points.xyz"}) {
    const std::string path = (dir / name).string();
    {
      std::ofstream out(path, std::ios::binary);
      out << format_points(pts, point_format_from_path(path));
    }
    const auto back = read_points(path);
    REQUIRE(back.size() == pts.size());
    for (size_t i = 0; i < pts.size(); ++i) CHECK(bits(back[i].z) == bits(pts[i].z));
    std::filesystem::remove(path);
  }
  CHECK_THROWS_WITH(read_points((dir / "no_such_file_sliverkit.xyz").string()),
                    Catch::Contains("no_such_file_sliverkit.xyz:0: cannot open"));
}

TEST_CASE("malformed .xyz files are rejected naming file and line", "[io]") {
  const auto f = PointFormat::xyz;
  CHECK(error_of("0.1 0.2 0.3\n0.4 0.5\n", "a.xyz", f) == "a.xyz:2: expected 3 coordinates, found 2");
  CHECK(error_of("0.1 0.2 0.3 0.4\n", "a.xyz", f) == "a.xyz:1: expected 3 coordinates, found 4");
  CHECK(error_of("0.1 0.2 0.3\n0.4 0.5x 0.6\n", "a.xyz", f) == "a.xyz:2: not a number: '0.5x'");
  CHECK(error_of("0.1 abc 0.3\n", "a.xyz", f) == "a.xyz:1: not a number: 'abc'");
  CHECK(error_of("0.1 0.2 0.3\n\n0.4 nan 0.6\n", "a.xyz", f) == "a.xyz:3: NaN is not a coordinate: 'nan'");
  CHECK(error_of("inf 0.2 0.3\n", "a.xyz", f) == "a.xyz:1: infinite coordinate: 'inf'");
  CHECK(error_of("0.1 0.2 1\n", "a.xyz", f).rfind("a.xyz:1: z = '1' lies outside [0, 1)", 0) == 0);
  CHECK(error_of("0.1 -0.2 0.5\n", "a.xyz", f).rfind("a.xyz:1: y = '-0.2' lies outside", 0) == 0);
  CHECK(error_of("0.1 0.2 0.3\n0.5 0.5 0.5\n# c\n0.1 0.2 0.3\n", "a.xyz", f) ==
        "a.xyz:4: duplicate point (same coordinates as line 1)");
  // 0.1 written two ways is the same double: a duplicate.
  CHECK(error_of("0.1 0.2 0.3\n0x1.999999999999ap-4 0.2 0.3\n", "a.xyz", f) ==
        "a.xyz:2: duplicate point (same coordinates as line 1)");
  CHECK(error_of("3\n0.1 0.2 0.3\n0.4 0.5 0.6\n", "a.xyz", f) ==
        "a.xyz:1: the count line announces 3 points, the file has 2");
  CHECK(error_of("", "a.xyz", f) == "a.xyz:1: no points");
  // Accepted: a count line, comments, blank lines, CRLF line ends.
  CHECK(parse_points("2\r\n# comment\r\n0.1 0.2 0.3\r\n\r\n0.4 0.5 0.6\r\n", "a.xyz", f).size() == 2);
}

TEST_CASE("malformed .pts files are rejected naming file and line", "[io]") {
  const auto f = PointFormat::pts;
  CHECK(error_of("0x1p-1 0x1p-2 0x1p-3\n", "b.pts", f) == "b.pts:1: bad header, expected 'sliverkit-points 1 <count>'");
  CHECK(error_of("sliverkit-points 1 -3\n", "b.pts", f).rfind("b.pts:1: bad header", 0) == 0);
  CHECK(error_of("sliverkit-points 2 1\n0x1p-1 0x1p-2 0x1p-3\n", "b.pts", f).rfind("b.pts:1: bad header", 0) == 0);
  CHECK(error_of("sliverkit-points 1 3\n0x1p-1 0x1p-2 0x1p-3\n0x1p-2 0x1p-2 0x1p-3\n", "b.pts", f) ==
        "b.pts:3: the header announces 3 points, the file ends after 2");
  CHECK(error_of("sliverkit-points 1 1\n0x1p-1 0x1p-2 0x1p-3\n0x1p-2 0x1p-2 0x1p-3\n", "b.pts", f) ==
        "b.pts:3: more points than the header's count 1");
  CHECK(error_of("sliverkit-points 1 2\n0x1p-1 0x1p-2 0x1p-3\n\n0x1p-2 0x1p-2 0x1p-3\n", "b.pts", f) ==
        "b.pts:3: blank line inside the point list");
  CHECK(error_of("sliverkit-points 1 1\n0x1p-1 0x1q-2 0x1p-3\n", "b.pts", f) == "b.pts:2: not a number: '0x1q-2'");
  CHECK(error_of("sliverkit-points 1 1\n0x1p+0 0x1p-2 0x1p-3\n", "b.pts", f).rfind("b.pts:2: x = '0x1p+0' lies outside", 0) == 0);
  CHECK(error_of("sliverkit-points 1 2\n0x1p-1 0x1p-2 0x1p-3\n0x1p-1 0x1p-2 0x1p-3\n", "b.pts", f) ==
        "b.pts:3: duplicate point (same coordinates as line 2)");
  CHECK(error_of("sliverkit-points 1 1\n-nan 0x1p-2 0x1p-3\n", "b.pts", f) == "b.pts:2: NaN is not a coordinate: '-nan'");
  // Trailing blank lines are fine.
  CHECK(parse_points("sliverkit-points 1 1\n0x1p-1 0x1p-2 0x1p-3\n\n\n", "b.pts", f).size() == 1);
}

namespace {

std::string weights_error_of(const std::string& text, const std::string& name) {
  try {
    parse_weights(text, name);
  } catch (const PointFileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("weights files round-trip bit-exactly, any finite double", "[io]") {
  std::mt19937_64 g(sliverkit::testing::test_seed("weights round trip"));
  std::vector<double> w{0.0, -0.0, 0x1p-1074, -0x1p-1074, std::nextafter(0x1p-1022, 0.0), 1.0 / 3.0,
                        -2.5, 1e300, -std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  for (int i = 0; i < 500; ++i) w.push_back((g() % 2 ? -1 : 1) * random_unit_double(g) * std::ldexp(1.0, int(g() % 64) - 32));
  const std::string text = format_weights(w);
  const auto back = parse_weights(text, "mem");
  REQUIRE(back.size() == w.size());
  for (size_t i = 0; i < w.size(); ++i) REQUIRE(bits(back[i]) == bits(w[i]));
  CHECK(format_weights(back) == text);
  CHECK(parse_weights(format_weights({}), "mem").empty());
  // Decimals are read too (correctly rounded); trailing blank lines and CRLF are fine.
  CHECK(parse_weights("sliverkit-weights 1 2\r\n0.1\r\n-1e-3\r\n\n", "mem") == std::vector<double>{0.1, -1e-3});
  const auto path = (std::filesystem::temp_directory_path() / "sliverkit_test_weights.weights").string();
  {
    std::ofstream out(path, std::ios::binary);
    out << text;
  }
  CHECK(read_weights(path).size() == w.size());
  std::filesystem::remove(path);
  CHECK_THROWS_WITH(read_weights(path), Catch::Contains("sliverkit_test_weights.weights:0: cannot open"));
}

TEST_CASE("malformed weights files are rejected naming file and line", "[io]") {
  CHECK(weights_error_of("", "w") == "w:1: empty file, expected the header 'sliverkit-weights 1 <count>'");
  CHECK(weights_error_of("sliverkit-points 1 1\n0x1p-1\n", "w") == "w:1: bad header, expected 'sliverkit-weights 1 <count>'");
  CHECK(weights_error_of("sliverkit-weights 2 1\n0x1p-1\n", "w").rfind("w:1: bad header", 0) == 0);
  CHECK(weights_error_of("sliverkit-weights 1 -1\n", "w").rfind("w:1: bad header", 0) == 0);
  CHECK(weights_error_of("sliverkit-weights 1 3\n0x1p-1\n0x1p-2\n", "w") ==
        "w:3: the header announces 3 weights, the file ends after 2");
  CHECK(weights_error_of("sliverkit-weights 1 1\n0x1p-1\n0x1p-2\n", "w") == "w:3: more weights than the header's count 1");
  CHECK(weights_error_of("sliverkit-weights 1 2\n0x1p-1\n\n0x1p-2\n", "w") == "w:3: blank line inside the weight list");
  CHECK(weights_error_of("sliverkit-weights 1 1\n0x1p-1 0x1p-2\n", "w") == "w:2: expected one weight, found 2 fields");
  CHECK(weights_error_of("sliverkit-weights 1 2\n0x1p-1\n0x1q-2\n", "w") == "w:3: not a number: '0x1q-2'");
  CHECK(weights_error_of("sliverkit-weights 1 1\n-nan\n", "w") == "w:2: NaN is not a weight: '-nan'");
  CHECK(weights_error_of("sliverkit-weights 1 1\ninf\n", "w") == "w:2: infinite weight: 'inf'");
  CHECK(weights_error_of("sliverkit-weights 1 1\n1e999\n", "w") == "w:2: too large for a double: '1e999'");
  CHECK(weights_error_of("sliverkit-weights 1 1\n0x1p+1024\n", "w") == "w:2: too large for a double: '0x1p+1024'");
  // A huge count on a short file is an error, not an allocation.
  CHECK(weights_error_of("sliverkit-weights 1 999999999999\n0x1p-1\n", "w") ==
        "w:2: the header announces 999999999999 weights, the file ends after 1");
}

// Speed: experiments/bench_statistics_io (benchmarks, not timed tests).
TEST_CASE("10^6 points round-trip through .pts bit for bit, through .xyz in count", "[io][slow]") {
  std::mt19937_64 g(sliverkit::testing::test_seed("point file round trip"));
  std::vector<Vec3<double>> pts(1000000);
  for (auto& p : pts) p = {static_cast<double>(g() >> 11) * 0x1p-53, static_cast<double>(g() >> 11) * 0x1p-53,
                           static_cast<double>(g() >> 11) * 0x1p-53};
  const auto back = parse_points(format_points(pts, PointFormat::pts), "mem", PointFormat::pts);
  CHECK(back == pts);
  CHECK(parse_points(format_points(pts, PointFormat::xyz), "mem", PointFormat::xyz).size() == pts.size());
}
