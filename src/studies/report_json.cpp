// SPDX-License-Identifier: MIT
#include "studies/report_json.hpp"

namespace sliverkit::studies {

nlohmann::json validation_counts_json(const triangulation::ValidationReport& v) {
  return {{"cells", v.cells},
          {"non_regular_facets", v.non_regular_facets},
          {"cospherical_facets", v.cospherical_facets},
          {"non_positive_cells", v.non_positive_cells},
          {"adjacency_errors", v.adjacency_errors},
          {"missing_vertices", v.missing_vertices}};
}

nlohmann::json decision_counters_json(const exudation::DecisionCounters& c) {
  return {{"pops", c.pops}, {"pop_mismatches", c.pop_mismatches},
          {"invariant_checks", c.invariant_checks}, {"invariant_violations", c.invariant_violations},
          {"argmax", c.argmax}, {"argmax_mismatches", c.argmax_mismatches},
          {"inside", c.inside}, {"inside_mismatches", c.inside_mismatches},
          {"limit", c.limit}, {"limit_mismatches", c.limit_mismatches},
          {"pumps_compared", c.outcomes}, {"pumps_changed_had_double_been_trusted", c.outcome_changes}};
}

nlohmann::json mismatch_log_json(const std::vector<exudation::MismatchRecord>& log) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& m : log) a.push_back({{"vertex", m.vertex}, {"kind", m.kind}, {"detail", m.detail}});
  return a;
}

}  // namespace sliverkit::studies
