// SPDX-License-Identifier: MIT
#include "studies/point_source.hpp"

#include "constants/parameters.hpp"
#include "io/atomic_file.hpp"
#include "io/point_file.hpp"
#include "pointsets/generators.hpp"
#include "resources/memory_budget.hpp"
#include "triangulation/periodic_triangulation.hpp"
#include "triangulation/refine.hpp"

#include <chrono>
#include <cmath>

namespace sliverkit::studies {

std::vector<geometry::Vec3<double>> load_points(const PointSource& s, nlohmann::json& record) {
  if (!s.file.empty()) {
    try {
      record["input"] = s.file;
      auto points = io::read_points(s.file);
      resources::check_memory("the point file", points.size(), resources::PeakPerVertex::periodic_exudation);
      return points;
    } catch (const io::PointFileError& e) {
      throw io::InputError(e.what());
    }
  }
  if (s.n < 4) throw io::InputError("give --points FILE or --n N (N >= 4) with --rho0 R --seed S");
  if (s.rho0 != 0 && !constants::rho0_in_range(s.rho0))
    throw io::InputError("--rho0 must be 0 (no refinement) or at least sqrt(6)/4 ~ 0.6124");
  pointsets::GeneratorOptions g;
  try {
    g.generator = pointsets::parse_generator(s.generator);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(e.what());
  }
  g.n = s.n;
  g.seed = s.seed;
  record["input"] = {{"n", s.n}, {"rho0", s.rho0}, {"seed", s.seed}, {"generator", s.generator}};
  resources::check_memory("the generated point set", s.n, resources::PeakPerVertex::periodic_exudation);
  auto points = pointsets::generate_points(g);
  if (s.rho0 == 0) return points;
  triangulation::RefinementOptions ro;
  ro.rho0 = s.rho0;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const auto ref = triangulation::refine_to_ratio(points, ro);
    record["refinement"] = {
        {"n_initial", s.n},          {"rho0", s.rho0}, {"reached", ref.reached},
        {"max_radius_edge", ref.max_ratio},
        {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
    return ref.points;
  } catch (const triangulation::TriangulationError& e) {
    throw io::InputError(e.what());
  }
}

}  // namespace sliverkit::studies
