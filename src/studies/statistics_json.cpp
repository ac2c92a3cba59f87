// SPDX-License-Identifier: MIT
#include "studies/statistics_json.hpp"

namespace sliverkit::studies {
namespace {

nlohmann::json bins_json(const quality::Bins& b, const std::array<const char*, 5>& labels) {
  nlohmann::json j = nlohmann::json::object();
  for (size_t k = 0; k < 5; ++k) j[labels[k]] = b.count[k];
  return j;
}

}  // namespace

nlohmann::json statistics_summary_json(const quality::Statistics& s) {
  return {{"tetrahedra", s.tetrahedra},
          {"min_sigma", s.sigma.min.value},
          {"min_dihedral_deg", s.zeta_true.min.value},
          {"min_sine_dihedral_deg", s.zeta_folded.min.value},
          {"max_radius_edge", s.radius_edge.max.value},
          {"slivers_zeta_below_5", s.slivers_zeta_true},
          {"slivers_sine_below_5", s.slivers_zeta_folded},
          {"slivers_sigma", s.slivers_sigma}};
}

nlohmann::json statistics_bins_json(const quality::Statistics& s) {
  nlohmann::json j = statistics_summary_json(s);
  j["dihedral_true_bins"] = bins_json(s.zeta_true_bins, quality::kZetaBinLabels);
  j["dihedral_folded_bins"] = bins_json(s.zeta_folded_bins, quality::kZetaBinLabels);
  j["radius_edge_bins"] = bins_json(s.radius_edge_bins, quality::kRadiusEdgeBinLabels);
  return j;
}

}  // namespace sliverkit::studies
