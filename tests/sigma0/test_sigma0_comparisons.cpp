// SPDX-License-Identifier: MIT
// The family of paired comparisons of the sigma0 report (studies/sigma0_comparisons.hpp) on
// hand-made rows: which comparisons are made (orders at equal rho0, n, omega0; adjacent rho0
// levels only at n with median vertex counts within 5%; adjacent omega0 levels), the pairing
// by seed, the direction counts per endpoint, the effect sizes, and Holm over the family.
#include "studies/sigma0_comparisons.hpp"

#include "quality/sample_statistics.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

using namespace sliverkit::studies::sigma0;

namespace {

Row row(const std::string& rho0, const std::string& n, const std::string& omega0, const std::string& order, int seed,
        double sigma, long slivers, long vertices, bool with_p1 = true) {
  const auto s = [](double v) { return std::to_string(v); };
  return {{"rho0_target", rho0}, {"n", n}, {"omega0", omega0}, {"order", order}, {"seed", std::to_string(seed)},
          {"generator", "uniform"}, {"criterion", "sigma"}, {"status", "ok"}, {"vertices", std::to_string(vertices)},
          {"min_sigma_after", s(sigma)}, {"p1_sigma_after", with_p1 ? s(2 * sigma) : ""},
          {"slivers_sigma001_after", std::to_string(slivers)}, {"slivers_zeta5_after", std::to_string(slivers)}};
}

std::vector<const PairedTest*> find(const Family& f, const std::string& kind, const std::string& endpoint) {
  std::vector<const PairedTest*> v;
  for (const auto& t : f.tests)
    if (t.kind == kind && t.endpoint == endpoint) v.push_back(&t);
  return v;
}

}  // namespace

TEST_CASE("sigma0 comparisons: orders paired by seed, rho0 at matched vertex counts, omega0, Holm", "[sigma0]") {
  std::vector<Row> rows;
  // rho0 1 at n 10 (about 1000 vertices) and rho0 2 at n 400 (1040: 4% apart) and n 300
  // (900: 11% apart); omega0 0.3 and 0.49; random and worst-first; 8 seeds.
  for (int seed = 1; seed <= 8; ++seed)
    for (const char* om : {"0.3", "0.49"})
      for (const char* ord : {"random", "worst-first"}) {
        const double up = std::string(ord) == "worst-first" ? 0.01 * seed : 0;  // worst-first better in every pair
        const double om_up = std::string(om) == "0.49" ? 0.001 : 0;
        rows.push_back(row("1", "10", om, ord, seed, 0.02 + up + om_up, 5 - (up > 0), 1000 + seed));
        rows.push_back(row("2", "400", om, ord, seed, 0.03 + up + om_up, 3, 1040 + seed));
        rows.push_back(row("2", "300", om, ord, seed, 0.01 + up, 3, 900 + seed));
      }
  const Family f = paired_comparisons(rows, 0.95, 2000, 7);
  // Orders: 3 (rho0, n) x 2 omega0 strata x 4 endpoints.
  const auto orders = find(f, "order", "min_sigma_after");
  REQUIRE(orders.size() == 6);
  for (const auto* t : orders) {
    CHECK(t->a == "worst-first");
    CHECK(t->b == "random");
    CHECK(t->pairs == 8);
    CHECK(t->a_better == 8);
    CHECK(t->b_better == 0);
    CHECK(t->rank_biserial == 1);
    CHECK(t->p == Approx(2.0 / 256));  // exact: all 8 signs positive
    CHECK(t->hodges_lehmann == Approx(0.045));  // Walsh averages of 0.01 k, k = 1..8
    CHECK(t->hl_lo <= t->hodges_lehmann);
    CHECK(t->hl_hi >= t->hodges_lehmann);
  }
  // Fewer slivers is better: worst-first has one fewer at rho0 1 -> A better.
  const auto sl = find(f, "order", "slivers_sigma001_after");
  REQUIRE(sl.size() == 6);
  CHECK(sl[0]->stratum == "rho0 = 1, n = 10, omega0 = 0.3");
  CHECK(sl[0]->a_better == 8);
  CHECK(sl[0]->hodges_lehmann == -1);
  CHECK(sl[1]->a_better == 0);  // rho0 2: ties in every pair
  CHECK(sl[1]->p == 1);
  // rho0: only n 400 vs 10 (4% apart) is compared; n 300 (11%) is not.
  const auto rho = find(f, "rho0", "min_sigma_after");
  REQUIRE(rho.size() == 4);  // 2 omega0 x 2 orders
  for (const auto* t : rho) {
    CHECK(t->a == "2");
    CHECK(t->b == "1");
    CHECK(t->stratum.find("n = 400 vs 10") != std::string::npos);
    CHECK(t->vertices_a == Approx(1044.5));
    CHECK(t->vertices_b == Approx(1004.5));
    CHECK(t->hodges_lehmann == Approx(0.01));
  }
  // omega0: adjacent levels, on the same point sets; rho0 2 n 300 has no omega0 effect.
  const auto om = find(f, "omega0", "min_sigma_after");
  REQUIRE(om.size() == 6);  // 3 (rho0, n) x 2 orders
  CHECK(om[0]->a == "0.49");
  CHECK(om[0]->hodges_lehmann == Approx(0.001));
  // Holm over the whole family: every adjusted p >= its raw p, the family's smallest one
  // multiplied by the family size.
  CHECK(f.tests.size() == 4 * (6 + 4 + 6));
  double smallest = 1, smallest_adj = 1;
  for (const auto& t : f.tests) {
    CHECK(t.p_holm >= t.p);
    CHECK(t.p_holm <= 1);
    smallest = std::min(smallest, t.p), smallest_adj = std::min(smallest_adj, t.p_holm);
  }
  CHECK(smallest_adj == Approx(std::min(1.0, smallest * f.tests.size())));
  CHECK(f.notes.empty());
}

TEST_CASE("sigma0 comparisons: unmatched vertex counts and old CSVs give notes, not tests", "[sigma0]") {
  std::vector<Row> rows;
  for (int seed = 1; seed <= 4; ++seed)
    for (const char* ord : {"random", "worst-first"}) {
      rows.push_back(row("1", "10", "0.3", ord, seed, 0.02, 1, 1000, false));
      rows.push_back(row("2", "10", "0.3", ord, seed, 0.03, 1, 60, false));
    }
  const Family f = paired_comparisons(rows, 0.95, 500, 1);
  CHECK(find(f, "rho0", "min_sigma_after").empty());
  CHECK(find(f, "order", "p1_sigma_after").empty());  // the column is empty: left out
  CHECK(find(f, "order", "min_sigma_after").size() == 2);
  REQUIRE(f.notes.size() == 2);
  CHECK(f.notes[0].find("rho0 2 vs 1: not compared") != std::string::npos);
  CHECK(f.notes[1].find("p1_sigma_after") != std::string::npos);
  // Deterministic: the same rows give the same family.
  const Family g = paired_comparisons(rows, 0.95, 500, 1);
  REQUIRE(g.tests.size() == f.tests.size());
  for (size_t i = 0; i < f.tests.size(); ++i) CHECK(g.tests[i].hl_lo == f.tests[i].hl_lo);
}
