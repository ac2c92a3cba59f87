// SPDX-License-Identifier: MIT
// The nine-class taxonomy (theory paper, Section 2) on hand-made tetrahedra of each class.
#include "quality/shape_taxonomy.hpp"

#include <catch2/catch.hpp>

using namespace sliverkit::quality;
using V = Vec3<double>;
using Tet = std::array<V, 4>;

namespace {

ShapeClass cls(const Tet& t, double eps = 0.1) { return classify_shape(t, eps); }

/// Every vertex order gives the same class (the definitions never depend on labels).
void check_all_orders(const Tet& t, ShapeClass expected, double eps = 0.1) {
  std::array<int, 4> p{0, 1, 2, 3};
  do {
    const Tet u{t[p[0]], t[p[1]], t[p[2]], t[p[3]]};
    INFO("order " << p[0] << p[1] << p[2] << p[3]);
    CHECK(to_string(cls(u, eps)) == std::string(to_string(expected)));
  } while (std::next_permutation(p.begin(), p.end()));
}

}  // namespace

TEST_CASE("taxonomy: a hand-made tetrahedron of each class", "[quality][taxonomy]") {
  const double s = 1.0 / std::sqrt(2.0);
  check_all_orders({V{1, 0, -s}, V{-1, 0, -s}, V{0, 1, s}, V{0, -1, s}}, ShapeClass::good);
  // Needles (four vertices close to a line).
  check_all_orders({V{0, 0, 0}, V{0.01, 0, 0}, V{0, 0.01, 0}, V{1, 0.03, 0.02}}, ShapeClass::spire);       // 3-1
  check_all_orders({V{0, 0, 0}, V{0.5, 0.01, 0}, V{0.5, 0, 0.01}, V{1, 0.003, 0.002}}, ShapeClass::spear);  // 1-2-1
  check_all_orders({V{0, 0, 0}, V{0.33, 0.01, 0}, V{0.66, 0, 0.01}, V{1, 0.004, -0.003}}, ShapeClass::spindle);
  check_all_orders({V{0, 0, 0}, V{0.01, 0.005, 0}, V{0.5, 0.01, 0.003}, V{1, 0, 0.01}}, ShapeClass::spike);  // 2-1-1
  check_all_orders({V{0, 0, 0}, V{0, 0.01, 0}, V{1, 0, 0.01}, V{1.003, 0.008, 0}}, ShapeClass::splinter);   // 2-2
  // Flat ones (vertices close to a plane).
  check_all_orders({V{0, 0, 0.01}, V{0, 0, -0.01}, V{1, -0.5, 0}, V{1, 0.5, 0}}, ShapeClass::wedge);
  check_all_orders({V{0, 0, 0}, V{0.5, 0.01, 0}, V{1, 0, 0}, V{0.5, 1, 0.01}}, ShapeClass::spade);
  check_all_orders({V{0, 0, 0}, V{1, 0, 0}, V{0.5, 0.9, 0}, V{0.5, 0.3, 0.02}}, ShapeClass::cap);
  check_all_orders({V{0, 0, 0.02}, V{1, 0, -0.02}, V{1, 1, 0.02}, V{0, 1, -0.02}}, ShapeClass::sliver);
}

TEST_CASE("taxonomy: the fuzzy threshold decides between good and bad", "[quality][taxonomy]") {
  // A cap whose smallest dihedral angle is about atan(0.02 / 0.3) = 0.0666 rad.
  const Tet cap{V{0, 0, 0}, V{1, 0, 0}, V{0.5, 0.9, 0}, V{0.5, 0.3, 0.02}};
  CHECK(cls(cap, 0.1) == ShapeClass::cap);
  CHECK(cls(cap, 0.05) == ShapeClass::good);
  // A wedge's short edge stops being short for a small eps: it becomes a spade or sliver
  // by its faces, never a needle.
  const Tet wedge{V{0, 0, 0.01}, V{0, 0, -0.01}, V{1, -0.5, 0}, V{1, 0.5, 0}};
  CHECK(cls(wedge, 0.3) == ShapeClass::wedge);
  CHECK(cls(wedge, 0.001) == ShapeClass::good);
  CHECK(valid_fuzzy_epsilon(0.1));
  CHECK_FALSE(valid_fuzzy_epsilon(0.0));
  CHECK_FALSE(valid_fuzzy_epsilon(1.0 / 3.0));
  CHECK_THROWS(classify_shape(Tet{V{0, 0, 0}, V{1, 0, 0}, V{0, 1, 0}, V{1, 1, 0}}, 0.1));
}
