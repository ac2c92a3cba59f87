// SPDX-License-Identifier: MIT
// A uniform grid of axis-aligned boxes (points are boxes of size 0) for the bounded
// pipeline's neighbourhood queries: vertices near an equator sphere, equator spheres near a
// vertex.  Queries only propose candidates; every decision on them is exact.
//
// Cost: a box is stored in every cell it meets, and a query visits every cell its box meets,
// clipped to the range of cells that hold anything.  A box meeting more than `kLargeCells`
// cells (e.g. the equator sphere of a needle triangle, which may be 10^5 times the model's
// size) is kept in a separate list that every query visits instead: without the clipping and
// the list, one such sphere made a query or an insertion loop over (2R/h)^3 cells (issue 16:
// protection sat in its first round for minutes on 422- and 519-vertex surfaces).
#pragma once
#include "geometry/vec3.hpp"

#include <algorithm>
#include <array>
#include <climits>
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
    if (id >= static_cast<int>(stamp_.size())) stamp_.resize(id + 1, 0);
    double count = 1;
    for (int a = 0; a < 3; ++a) count *= static_cast<double>(hi[a] - lo[a]) + 1;
    if (count > kLargeCells) {
      large_.push_back(id);
      return;
    }
    for (int a = 0; a < 3; ++a) {
      used_lo_[a] = std::min(used_lo_[a], lo[a]);
      used_hi_[a] = std::max(used_hi_[a], hi[a]);
    }
    for (long i = lo[0]; i <= hi[0]; ++i)
      for (long j = lo[1]; j <= hi[1]; ++j)
        for (long k = lo[2]; k <= hi[2]; ++k) cells_[key(i, j, k)].push_back(id);
  }

  /// Calls f(id) once for every item whose box may meet b (a superset).
  template <class F>
  void query(const Box& b, F f) const {
    ++now_;
    for (int id : large_)
      if (stamp_[id] != now_) {
        stamp_[id] = now_;
        f(id);
      }
    auto lo = cell(b.lo), hi = cell(b.hi);
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::max(lo[a], used_lo_[a]);
      hi[a] = std::min(hi[a], used_hi_[a]);
    }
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
  static constexpr double kLargeCells = 4096;
  /// The cell of p, its indices clamped to +-2^40 (a box may reach far beyond the model).
  std::array<long, 3> cell(const geometry::Vec3<double>& p) const {
    const auto index = [&](double x) {
      const double i = std::floor(x / h_);
      return static_cast<long>(std::clamp(i, -0x1p40, 0x1p40));
    };
    return {index(p.x), index(p.y), index(p.z)};
  }
  static std::uint64_t key(long i, long j, long k) {
    const auto u = [](long x) { return static_cast<std::uint64_t>(x + (1L << 20)) & ((1ULL << 21) - 1); };
    return u(i) << 42 | u(j) << 21 | u(k);
  }
  double h_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
  std::vector<int> large_;  ///< items meeting more than kLargeCells cells
  std::array<long, 3> used_lo_{LONG_MAX, LONG_MAX, LONG_MAX}, used_hi_{LONG_MIN, LONG_MIN, LONG_MIN};
  mutable std::vector<std::uint64_t> stamp_;
  mutable std::uint64_t now_ = 0;
};

}  // namespace sliverkit::bounded
