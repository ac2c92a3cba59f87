// SPDX-License-Identifier: MIT
// The tables of `sliverkit constants` (constants/constant_tables.hpp): the grid is checked
// whole before any evaluation, results come rho0-major, and every format has its shape.
#include "constants/constant_tables.hpp"
#include "constants/parameters.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <string>

using namespace sliverkit::constants;

namespace {

size_t lines(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST_CASE("constant_tables: evaluate_grid checks the whole grid first", "[constants]") {
  CHECK_THROWS_WITH(evaluate_grid({mpq_class(1)}, {mpq_class(3, 10), mpq_class(1, 2)}, 10),
                    Catch::Contains("omega0 must lie in the open interval (0, 1/2)"));
  CHECK_THROWS_WITH(evaluate_grid({mpq_class(1)}, {mpq_class(3, 10)}, 3), Catch::Contains("--digits"));
  CHECK_THROWS_AS(evaluate_grid({mpq_class(1, 2)}, {mpq_class(3, 10)}, 10), ParameterError);
}

TEST_CASE("constant_tables: one row per grid point in every format", "[constants]") {
  const auto results = evaluate_grid({mpq_class(1), mpq_class(2)}, {mpq_class(3, 10), mpq_class(9, 20)}, 10);
  REQUIRE(results.size() == 4);
  CHECK(results[1].rho0 == 1);
  CHECK(results[1].omega0 == mpq_class(9, 20));
  CHECK(results[2].rho0 == 2);

  const std::string csv = render_constants(results, TableFormat::csv);
  CHECK(csv.rfind("rho0,omega0,digits,", 0) == 0);
  CHECK(lines(csv) == 5);
  CHECK(csv.find("\n2,0.45,10,") != std::string::npos);

  const auto json = nlohmann::json::parse(render_constants(results, TableFormat::json));
  REQUIRE(json.is_array());
  CHECK(json.size() == 4);
  CHECK(json[3]["rho0"] == "2");
  CHECK(json[3]["omega0"] == "0.45");
  // One result: an object, not an array; every enclosure has lo <= hi as decimals.
  const auto one = nlohmann::json::parse(render_constants({results[0]}, TableFormat::json));
  REQUIRE(one.is_object());
  CHECK(std::stod(one["c2"]["lo"].get<std::string>()) <= std::stod(one["c2"]["hi"].get<std::string>()));

  const std::string md = render_constants(results, TableFormat::markdown);
  CHECK(lines(md) == 2 + 4);
  CHECK(md.find("| 1 | 0.3 |") != std::string::npos);
  const std::string table = render_constants({results[0]}, TableFormat::table);
  CHECK(table.rfind("rho0 = 1, omega0 = 0.3 (exact decimals)", 0) == 0);
}

TEST_CASE("constant_tables: the catalog lists every constant", "[constants]") {
  const size_t n = constant_catalog().size();
  const auto json = nlohmann::json::parse(render_catalog(TableFormat::json));
  REQUIRE(json.size() == n);
  CHECK(json[0]["name"] == constant_catalog()[0].name);
  CHECK(render_catalog(TableFormat::table) == render_catalog(TableFormat::markdown));
  CHECK(lines(render_catalog(TableFormat::markdown)) == n + 2);
  CHECK(render_catalog(TableFormat::csv).rfind("name,symbol,claim,", 0) == 0);
}
