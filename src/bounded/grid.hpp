// SPDX-License-Identifier: MIT
// A uniform grid of axis-aligned boxes (points are boxes of size 0) for the bounded
// pipeline's neighbourhood queries: vertices near an equator sphere, equator spheres near a
// vertex.  Queries only propose candidates; every decision on them is exact.
#pragma once
#include "geometry/vec3.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace sliverkit::bounded {

struct Box {
  geometry::Vec3<double> lo, hi;
};

class BoxGrid {
 public:
  /// `h` > 0: the cell size.
  explicit BoxGrid(double h) : h_(h) {}

  void insert(int id, const Box& b) {
    const auto lo = cell(b.lo), hi = cell(b.hi);
    for (long i = lo[0]; i <= hi[0]; ++i)
      for (long j = lo[1]; j <= hi[1]; ++j)
        for (long k = lo[2]; k <= hi[2]; ++k) cells_[key(i, j, k)].push_back(id);
    if (id >= static_cast<int>(stamp_.size())) stamp_.resize(id + 1, 0);
  }

  /// Calls f(id) once for every item whose box may meet b (a superset).
  template <class F>
  void query(const Box& b, F f) const {
    ++now_;
    const auto lo = cell(b.lo), hi = cell(b.hi);
    for (long i = lo[0]; i <= hi[0]; ++i)
      for (long j = lo[1]; j <= hi[1]; ++j)
        for (long k = lo[2]; k <= hi[2]; ++k) {
          auto it = cells_.find(key(i, j, k));
          if (it == cells_.end()) continue;
          for (int id : it->second)
            if (stamp_[id] != now_) {
              stamp_[id] = now_;
              f(id);
            }
        }
  }

 private:
  std::array<long, 3> cell(const geometry::Vec3<double>& p) const {
    return {static_cast<long>(std::floor(p.x / h_)), static_cast<long>(std::floor(p.y / h_)),
            static_cast<long>(std::floor(p.z / h_))};
  }
  static std::uint64_t key(long i, long j, long k) {
    const auto u = [](long x) { return static_cast<std::uint64_t>(x + (1L << 20)) & ((1ULL << 21) - 1); };
    return u(i) << 42 | u(j) << 21 | u(k);
  }
  double h_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
  mutable std::vector<std::uint64_t> stamp_;
  mutable std::uint64_t now_ = 0;
};

}  // namespace sliverkit::bounded
