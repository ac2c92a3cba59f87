// SPDX-License-Identifier: MIT
#include "exudation/critical_weight.hpp"

#include "geometry/critical_weight.hpp"
#include "geometry/number.hpp"

#include <cmath>
#include <stdexcept>
#include <type_traits>

namespace sliverkit::exudation {
namespace {

/// p (at offset 0) and the cell's weighted vertex copies, in FT.
template <class FT>
geometry::Vec3<FT> weighted_cell(const Mesh& mesh, int p, const std::array<Ref, 4>& cell,
                                 std::array<geometry::WeightedPoint<FT>, 4>* out) {
  for (int i = 0; i < 4; ++i) (*out)[i] = {position<FT>(mesh.data(), cell[i]), FT(mesh.weight(cell[i].v))};
  return position<FT>(mesh.data(), Ref{p, {0, 0, 0}});
}

}  // namespace

template <class FT>
FT critical_weight(const Mesh& mesh, int p, const std::array<Ref, 4>& cell) {
  std::array<geometry::WeightedPoint<FT>, 4> x;
  const geometry::Vec3<FT> pp = weighted_cell(mesh, p, cell, &x);
  const auto w = geometry::critical_weight(pp, x);
  if (w) return *w;
  if constexpr (std::is_same_v<FT, double>) {
    // The cell is flat in double (vertices a few ulps apart, issue 18's degenerate inputs) but
    // not in exact arithmetic, where a cell of the regular triangulation has positive volume:
    // the exact critical weight, rounded, is the proposal (floating point may propose).
    return geometry::nearest_double(critical_weight<Exact>(mesh, p, cell));
  }
  throw std::logic_error("pump: a flat cell in the triangulation");
}
template double critical_weight(const Mesh&, int, const std::array<Ref, 4>&);
template Exact critical_weight(const Mesh&, int, const std::array<Ref, 4>&);

Certified certified_critical_weight(const Mesh& mesh, int p, const std::array<Ref, 4>& cell) {
  std::array<geometry::WeightedPoint<FastInterval>, 4> x;
  const geometry::Vec3<FastInterval> pp = weighted_cell(mesh, p, cell, &x);
  FastInterval num, den;
  geometry::critical_weight_quotient(pp, x, &num, &den);
  // The enclosure may be unbounded (a denominator straddling 0): comparisons then fall
  // back to the exact value.
  FastInterval iv(-HUGE_VAL, HUGE_VAL);
  if (den.inf() > 0 || den.sup() < 0) iv = num / den;
  const Mesh* mp = &mesh;
  return Certified(geometry::Interval(iv.inf(), iv.sup()),
                   [mp, p, cell] { return critical_weight<Exact>(*mp, p, cell); });
}

}  // namespace sliverkit::exudation
