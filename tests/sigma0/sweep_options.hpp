// SPDX-License-Identifier: MIT
// Small sweeps for the sigma0 tests: the options of a grid, everything else at its default.
#pragma once
#include "studies/sigma0_plan.hpp"

#include <cstddef>
#include <string>

namespace sliverkit::testing {

inline studies::sigma0::Options sweep_options(const std::string& rho0, const std::string& omega0,
                                              const std::string& n, const std::string& order, size_t seeds) {
  studies::sigma0::Options o;
  o.rho0 = rho0;
  o.omega0 = omega0;
  o.n = n;
  o.order = order;
  o.seeds = seeds;
  return o;
}

}  // namespace sliverkit::testing
