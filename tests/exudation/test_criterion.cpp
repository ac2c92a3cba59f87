// SPDX-License-Identifier: MIT
// The criterion (exudation/criterion.hpp): names round-trip; each score is, exactly, the
// quality it orders (sigma^2, sin^2 of the smallest folded dihedral, -cos|cos| of the
// smallest true dihedral, from geometry/tetra_quality.hpp); the interval enclosure contains
// the exact score; cell_score is the double score of a mesh cell.
#include "exudation/criterion.hpp"
#include "geometry/random_configuration.hpp"
#include "geometry/tetra_quality.hpp"
#include "support/periodic_sets.hpp"
#include "support/seed.hpp"

#include <catch2/catch.hpp>

#include <stdexcept>

using namespace sliverkit;
using namespace sliverkit::exudation;
using geometry::Exact;
using geometry::Vec3;

namespace {

constexpr std::array<Criterion, 3> kCriteria{Criterion::sigma, Criterion::zeta, Criterion::sine};

}  // namespace

TEST_CASE("criterion names round-trip, and unknown names are refused", "[exudation][criterion]") {
  for (Criterion c : kCriteria) CHECK(parse_criterion(to_string(c)) == c);
  CHECK_THROWS_AS(parse_criterion("nope"), std::invalid_argument);
}

TEST_CASE("scores are the qualities they order, exactly, and enclosures contain them", "[exudation][criterion]") {
  geometry::ConfigurationSampler sampler(sliverkit::testing::test_seed("criterion_scores"));
  int compared = 0, flat = 0;
  for (int i = 0; i < 1500; ++i) {
    const auto c = sampler.sample(i % 2 ? geometry::ConfigurationKind::general : geometry::ConfigurationKind::sliver, 0);
    std::array<Vec3<double>, 4> vd;
    std::array<Vec3<Exact>, 4> v;
    std::array<Vec3<FastInterval>, 4> vi;
    for (int j = 0; j < 4; ++j) {
      vd[j] = c.tet[j].point;
      v[j] = geometry::convert<Exact>(vd[j]);
      vi[j] = {FastInterval(vd[j].x), FastInterval(vd[j].y), FastInterval(vd[j].z)};
    }
    const auto q = geometry::tetra_quality(v);
    for (Criterion crit : kCriteria) {
      INFO("configuration " << i << ", criterion " << to_string(crit));
      bool is_flat = false;
      const Exact score = criterion_score(v, crit, &is_flat);
      if (is_flat) {  // a negatively oriented sample: below every real score
        CHECK(score == -2);
        ++flat;
        continue;
      }
      REQUIRE(q);
      const Exact quality = crit == Criterion::sigma  ? Exact(q->sigma.square)
                            : crit == Criterion::sine ? Exact(q->min_dihedral(geometry::DihedralConvention::folded).sin2)
                                                      : Exact(-q->min_dihedral(geometry::DihedralConvention::true_angle).cos2_signed());
      REQUIRE(score == quality);
      FastInterval enclosure;
      {
        CGAL::Protect_FPU_rounding<true> rounding;
        enclosure = criterion_score_enclosure(vi, crit);
      }
      REQUIRE(Exact(enclosure.inf()) <= score);
      REQUIRE(score <= Exact(enclosure.sup()));
      ++compared;
    }
  }
  CHECK(compared > 1500);
  CHECK(flat > 0);
}

TEST_CASE("cell_score is the double score of a mesh cell", "[exudation][criterion]") {
  const auto set = sliverkit::testing::periodic_set(sliverkit::testing::test_seed("criterion_cell_score"), 80);
  const Mesh mesh(set.del);
  for (Criterion crit : kCriteria)
    for (size_t c = 0; c < mesh.cell_slots(); ++c) {
      const auto t = set.del.tetrahedron(set.del.cells[c]);
      bool flat = false;
      REQUIRE(cell_score(mesh, static_cast<int>(c), crit) == criterion_score(t, crit, &flat));
      REQUIRE_FALSE(flat);
    }
}
