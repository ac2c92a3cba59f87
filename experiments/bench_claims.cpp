// SPDX-License-Identifier: MIT
// Exact claim checks per second on one core, per claim (issue 6, "Measure"): configurations
// are drawn first by the claim's own hard-case sampler (not timed), then every step of the
// claim is decided exactly on each (hypothesis check + evaluate, timed).  Claims 12 and 14
// are also timed without their extreme slivers (2^-k lifts with k ~ 3000-20000 bits).
// Usage: bench_claims [seed] [rho0] [omega0]   -> CSV on stdout (with seed and git revision)
#include "sliverkit_revision.h"
#include "claims/claim_check.hpp"

#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace sliverkit::claims;

namespace {

double rate(const ClaimCheck& c, const Context& ctx, const std::vector<Configuration>& cfs, double min_seconds) {
  std::vector<StepOutcome> out(c.steps.size());
  long n = 0;
  // CPU time of this process (one thread): the figure per core, even on a loaded machine.
  const auto cpu = [] {
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  };
  const double t0 = cpu();
  double dt = 0;
  do {
    for (const auto& cf : cfs) {
      if (!c.check_hypotheses(cf, ctx).empty()) continue;
      c.evaluate(cf, ctx, out);
      ++n;
    }
    dt = cpu() - t0;
  } while (dt < min_seconds);
  return n / dt;
}

}  // namespace

int main(int argc, char** argv) {
  const std::uint64_t seed = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1;
  const Exact rho0(argc > 2 ? argv[2] : "1"), omega0(argc > 3 ? argv[3] : "9/20");
  const Context ctx = make_context(rho0, omega0);
  std::printf("# bench_claims seed=%llu rho0=%s omega0=%s git=%s\n", static_cast<unsigned long long>(seed),
              rho0.get_str().c_str(), omega0.get_str().c_str(), SLIVERKIT_GIT_REVISION);
  std::printf("claim,configurations,steps,checks_per_second,step_decisions_per_second,variant\n");
  for (const auto& c : claim_checks()) {
    for (int variant = 0; variant < ((c.number == 12 || c.number == 14) ? 2 : 1); ++variant) {
      Rng rng(seed * 1000 + c.number);
      std::vector<Configuration> cfs;
      while (cfs.size() < 400) {
        Configuration cf = c.sample(rng, ctx);
        if (variant == 1) {
          // Drop lifts below 2^-80 (the extreme slivers).
          bool extreme = false;
          for (const auto& w : cf.points)
            for (const Exact* x : {&w.point.x, &w.point.y, &w.point.z})
              if (mpz_sizeinbase(x->get_den_mpz_t(), 2) > 400) extreme = true;
          if (extreme) continue;
        }
        if (c.check_hypotheses(cf, ctx).empty()) cfs.push_back(cf);
      }
      const double r = rate(c, ctx, cfs, 1.0);
      std::printf("%d,%zu,%zu,%.0f,%.0f,%s\n", c.number, cfs.size(), c.steps.size(), r, r * c.steps.size(),
                  variant == 0 ? "sampler" : "no_extreme_slivers");
      std::fflush(stdout);
    }
  }
  return 0;
}
