// SPDX-License-Identifier: MIT
// Benchmark (moved out of the test suite, which asserts no wall-clock time): the statistics
// of a periodic Delaunay triangulation (quality::compute_statistics, extremes and bins
// decided exactly) and the point files (.pts hex floats, .xyz decimals), write and read.
// Seeded uniform points; prints one line per measurement, or JSON with --json.
// Usage: bench_statistics_io [--points N] [--file-points M] [--seed S] [--json]
#include "io/point_file.hpp"
#include "quality/statistics.hpp"
#include "triangulation/periodic_triangulation.hpp"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace {

using sliverkit::geometry::Vec3;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

std::vector<Vec3<double>> uniform(size_t n, std::mt19937_64& g) {
  std::vector<Vec3<double>> pts(n);
  for (auto& p : pts)
    p = {static_cast<double>(g() >> 11) * 0x1p-53, static_cast<double>(g() >> 11) * 0x1p-53,
         static_cast<double>(g() >> 11) * 0x1p-53};
  return pts;
}

}  // namespace

int main(int argc, char** argv) {
  size_t n = 100000, m = 1000000;
  unsigned long long seed = 1;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--points") && i + 1 < argc) n = std::stoul(argv[++i]);
    else if (!std::strcmp(argv[i], "--file-points") && i + 1 < argc) m = std::stoul(argv[++i]);
    else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) seed = std::stoull(argv[++i]);
    else if (!std::strcmp(argv[i], "--json")) json = true;
    else { std::fprintf(stderr, "usage: bench_statistics_io [--points N] [--file-points M] [--seed S] [--json]\n"); return 2; }
  }
  std::mt19937_64 g(seed);
  const auto mesh = sliverkit::triangulation::periodic_delaunay(uniform(n, g));
  const auto t0 = Clock::now();
  const auto s = sliverkit::quality::compute_statistics(mesh);
  const double t_stats = seconds(t0, Clock::now());
  const auto pts = uniform(m, g);
  double write[2], read[2];
  size_t bytes[2];
  bool same[2];
  for (int k = 0; k < 2; ++k) {
    const auto f = k == 0 ? sliverkit::io::PointFormat::pts : sliverkit::io::PointFormat::xyz;
    const auto a = Clock::now();
    const std::string text = sliverkit::io::format_points(pts, f);
    const auto b = Clock::now();
    const auto back = sliverkit::io::parse_points(text, "mem", f);
    const auto c = Clock::now();
    write[k] = seconds(a, b), read[k] = seconds(b, c), bytes[k] = text.size();
    same[k] = k == 0 ? back == pts : back.size() == pts.size();  // .pts is bit-exact
  }
  if (json) {
    std::printf("{\"seed\": %llu, \"cells\": %ld, \"exact_cells\": %ld, \"seconds_statistics\": %.4f, "
                "\"file_points\": %zu, \"pts\": {\"seconds_write\": %.4f, \"seconds_read\": %.4f, \"bytes\": %zu, "
                "\"bit_exact\": %s}, \"xyz\": {\"seconds_write\": %.4f, \"seconds_read\": %.4f, \"bytes\": %zu}}\n",
                seed, static_cast<long>(s.tetrahedra), static_cast<long>(s.exact_cells), t_stats, m, write[0], read[0],
                bytes[0], same[0] ? "true" : "false", write[1], read[1], bytes[1]);
  } else {
    std::printf("statistics of %ld cells: %.3f s (%ld cells evaluated exactly)\n", static_cast<long>(s.tetrahedra),
                t_stats, static_cast<long>(s.exact_cells));
    for (int k = 0; k < 2; ++k)
      std::printf("%s: write %.3f s, read %.3f s for %zu points (%.1f MB)%s\n", k == 0 ? "pts" : "xyz", write[k],
                  read[k], m, bytes[k] / 1e6, k == 0 ? (same[0] ? ", bit-exact" : ", NOT bit-exact") : "");
  }
  return same[0] && same[1] ? 0 : 1;
}
