// SPDX-License-Identifier: MIT
#include "pointsets/generators.hpp"

#include "geometry/enum_names.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <stdexcept>
#include <tuple>

namespace sliverkit::pointsets {
namespace {

class Uniform01 {
 public:
  explicit Uniform01(std::uint64_t seed) : rng_(seed) {}
  double operator()() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }  // [0, 1)
 private:
  std::mt19937_64 rng_;
};

constexpr std::array<geometry::EnumName<Generator>, 3> kGeneratorNames{{
    {Generator::uniform, "uniform"}, {Generator::jittered, "jittered"}, {Generator::bcc, "bcc"}}};

double wrap(double x) {
  double w = x - std::floor(x);
  return w >= 1.0 ? 0.0 : w;
}

}  // namespace

Generator parse_generator(const std::string& name) { return geometry::parse_name(kGeneratorNames, name, "generator"); }

const char* to_string(Generator g) { return geometry::name_of(kGeneratorNames, g); }

std::vector<geometry::Vec3<double>> generate_points(const GeneratorOptions& o) {
  Uniform01 u(o.seed);
  std::vector<geometry::Vec3<double>> pts;
  const auto lattice = [&](int k, bool centred) {
    const double h = 1.0 / k;
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j)
        for (int l = 0; l < k; ++l)
          for (int c = 0; c < (centred ? 2 : 1); ++c) {
            const double off = c ? 0.5 : 0.0;
            const auto jit = [&] { return (2 * u() - 1) * o.jitter * h; };
            pts.push_back({wrap((i + off) * h + jit()), wrap((j + off) * h + jit()), wrap((l + off) * h + jit())});
          }
  };
  switch (o.generator) {
    case Generator::uniform:
      for (size_t i = 0; i < o.n; ++i) pts.push_back({u(), u(), u()});
      break;
    case Generator::jittered:
      lattice(std::max(2, static_cast<int>(std::lround(std::cbrt(static_cast<double>(o.n))))), false);
      break;
    case Generator::bcc:
      lattice(std::max(2, static_cast<int>(std::lround(std::cbrt(o.n / 2.0)))), true);
      break;
  }
  // Drop exact duplicates (possible in principle for the uniform generator), keeping order.
  std::set<std::tuple<double, double, double>> seen;
  std::vector<geometry::Vec3<double>> out;
  out.reserve(pts.size());
  for (const auto& p : pts)
    if (seen.insert({p.x, p.y, p.z}).second) out.push_back(p);
  return out;
}

}  // namespace sliverkit::pointsets
