// SPDX-License-Identifier: MIT
// Explicit instantiation of the geometry core for the three number types the kit uses,
// so a template error in any of them is caught when the library builds.
#include "geometry/apex.hpp"
#include "geometry/critical_weight.hpp"
#include "geometry/existence_interval.hpp"
#include "geometry/tetrahedron_evaluation.hpp"
#include "geometry/tetra_quality.hpp"

namespace sliverkit::geometry {

#define SLIVERKIT_INSTANTIATE(FT)                                                            \
  template Outcome<Sphere<FT>> orthosphere(const WeightedPoint<FT>&, const WeightedPoint<FT>&, \
                                           const WeightedPoint<FT>&, const WeightedPoint<FT>&); \
  template Outcome<Sphere<FT>> orthocircle(const WeightedPoint<FT>&, const WeightedPoint<FT>&, \
                                           const WeightedPoint<FT>&);                          \
  template Outcome<ApexFrame<FT>> apex_frame(const Vec3<FT>&, const WeightedPoint<FT>&,        \
                                             const WeightedPoint<FT>&, const WeightedPoint<FT>&); \
  template Outcome<FT> height_times_distance(const WeightedPoint<FT>&, const WeightedPoint<FT>&, \
                                             const WeightedPoint<FT>&, const WeightedPoint<FT>&); \
  template Outcome<FT> critical_weight(const Vec3<FT>&, const std::array<WeightedPoint<FT>, 4>&);

SLIVERKIT_INSTANTIATE(Exact)
SLIVERKIT_INSTANTIATE(double)
SLIVERKIT_INSTANTIATE(Interval)

template Outcome<ExistenceInterval<Exact>> existence_interval(
    const Vec3<Exact>&, const WeightedPoint<Exact>&, const WeightedPoint<Exact>&,
    const WeightedPoint<Exact>&, const std::vector<WeightedPoint<Exact>>&, const Exact&);
template Outcome<ExistenceInterval<double>> existence_interval(
    const Vec3<double>&, const WeightedPoint<double>&, const WeightedPoint<double>&,
    const WeightedPoint<double>&, const std::vector<WeightedPoint<double>>&, const double&);

template Outcome<TetraQuality<geometry::Exact>> tetra_quality(const std::array<Vec3<geometry::Exact>, 4>&);
template Outcome<TetraQuality<double>> tetra_quality(const std::array<Vec3<double>, 4>&);
template Outcome<TetraQuality<geometry::Interval>> tetra_quality(
    const std::array<Vec3<geometry::Interval>, 4>&);
template Outcome<TetrahedronEvaluation<Exact>> evaluate_tetrahedron(
    const std::array<WeightedPoint<Exact>, 4>&, const std::vector<WeightedPoint<Exact>>&, const Exact&);
template Outcome<TetrahedronEvaluation<double>> evaluate_tetrahedron(
    const std::array<WeightedPoint<double>, 4>&, const std::vector<WeightedPoint<double>>&, const double&);
}  // namespace sliverkit::geometry
