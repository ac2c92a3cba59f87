// SPDX-License-Identifier: MIT
// Benchmark (issue 3): every Claim constant for 400 (rho0, omega0) pairs at 50 significant
// digits, on one core.  Goal: under 1 s.  Prints one JSON object with the timings and the
// git revision.  Usage: bench_constants [digits] [repetitions]
#include "sliverkit_revision.h"
#include "constants/claim_constants.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <vector>

int main(int argc, char** argv) {
  using namespace sliverkit::constants;
  const int digits = argc > 1 ? std::atoi(argv[1]) : 50;
  const int reps = argc > 2 ? std::atoi(argv[2]) : 5;
  // 20 x 20 grid: rho0 = 0.65, 0.80, ..., 3.50; omega0 = 0.002, 0.026, ..., 0.458.
  std::vector<std::pair<mpq_class, mpq_class>> pairs;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      mpq_class r(65 + 15 * i, 100), w(2 + 24 * j, 1000);
      r.canonicalize();
      w.canonicalize();
      pairs.emplace_back(r, w);
    }
  std::vector<double> seconds;
  double checksum = 0;
  for (int rep = 0; rep < reps; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& [r, w] : pairs) {
      const ClaimConstants c = evaluate_claim_constants(r, w, digits);
      checksum += c.get("log10_neg_log10_sigma0").mid_double();
    }
    const auto t1 = std::chrono::steady_clock::now();
    seconds.push_back(std::chrono::duration<double>(t1 - t0).count());
  }
  std::sort(seconds.begin(), seconds.end());
  std::cout << "{\"benchmark\": \"constants\", \"pairs\": " << pairs.size() << ", \"digits\": " << digits
            << ", \"repetitions\": " << reps << ", \"min_seconds\": " << seconds.front()
            << ", \"median_seconds\": " << seconds[seconds.size() / 2]
            << ", \"max_seconds\": " << seconds.back() << ", \"checksum\": " << checksum / reps
            << ", \"git_revision\": \"" << SLIVERKIT_GIT_REVISION << "\"}\n";
  return 0;
}
