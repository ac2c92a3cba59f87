// SPDX-License-Identifier: MIT
#include "claims/runner.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace sliverkit::claims {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::uint64_t mix(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  Rng r(seed ^ (a * 0x100000001B3ull) ^ (b * 0xC2B2AE3D27D4EB4Full));
  r.next();
  return r.next();
}

bool evaluate_safely(const ClaimCheck& check, const Configuration& cf, const Context& ctx,
                     std::vector<StepOutcome>& out) {
  if (!check.check_hypotheses(cf, ctx).empty()) return false;
  out.assign(check.steps.size(), StepOutcome{});
  check.evaluate(cf, ctx, out);
  return true;
}

std::vector<Exact> simpler_candidates(const Exact& x) {
  std::vector<Exact> c{Exact(0)};
  const double d = x.get_d();
  if (!std::isfinite(d)) return c;
  for (int j = 0; j <= 24; j += 1) {
    const double s = std::ldexp(1.0, j);
    Exact q(static_cast<long>(std::llround(d * s)));
    q /= Exact(s);
    if (q != x) c.push_back(q);
  }
  return c;
}

/// Complexity of a rational: bits of numerator and denominator.
size_t bits(const Exact& q) {
  return mpz_sizeinbase(q.get_num_mpz_t(), 2) + mpz_sizeinbase(q.get_den_mpz_t(), 2);
}

}  // namespace

Configuration shrink_counterexample(const ClaimCheck& check, const Context& ctx, Configuration cf, int step) {
  std::vector<StepOutcome> out;
  const auto still_violates = [&](const Configuration& c) {
    try {
      return evaluate_safely(check, c, ctx, out) && out[step].verdict == Verdict::violated;
    } catch (const std::exception&) {
      return false;
    }
  };
  for (int pass = 0; pass < 3; ++pass) {
    bool changed = false;
    std::vector<Exact*> slots;
    for (auto* list : {&cf.points, &cf.others})
      for (auto& w : *list) slots.insert(slots.end(), {&w.point.x, &w.point.y, &w.point.z, &w.weight});
    for (Exact* s : slots) {
      const Exact orig = *s;
      for (const Exact& cand : simpler_candidates(orig)) {
        if (bits(cand) >= bits(orig)) continue;
        *s = cand;
        if (still_violates(cf)) {
          changed = true;
          break;
        }
        *s = orig;
      }
    }
    if (!changed) break;
  }
  return cf;
}

namespace {

/// Samples `samples_per_point` configurations at each context of `grid` from `sample` and tallies
/// every step (and, if `together`, the conclusions per sample).  Shrinks the first violation of
/// each step when `shrink`.
void sample_and_tally(const ClaimCheck& check, const std::function<Configuration(Rng&, const Context&)>& sample,
                      std::uint64_t stream, const std::vector<Context>& grid, long samples_per_point,
                      std::uint64_t seed, bool shrink, long& samples, long& rejected, std::vector<StepTally>& steps,
                      Tally* together, double& extreme) {
  const Baseline* b = check.baseline ? &*check.baseline : nullptr;
  steps.assign(check.steps.size(), StepTally{});
  std::vector<StepOutcome> out;
  for (size_t g = 0; g < grid.size(); ++g) {
    const Context& ctx = grid[g];
    Rng rng(mix(seed, stream, g));
    for (long i = 0; i < samples_per_point; ++i) {
      const Configuration cf = sample(rng, ctx);
      if (!evaluate_safely(check, cf, ctx, out)) {
        ++rejected;
        continue;
      }
      ++samples;
      if (b && b->measure) {
        const double m = b->measure(cf);
        if (std::isnan(extreme) || (b->smallest ? m < extreme : m > extreme)) extreme = m;
      }
      bool any_violated = false, any_undecided = false, all_held = true, any_conclusion = false;
      double sup = -kInf;
      for (size_t s = 0; s < out.size(); ++s) {
        StepTally& t = steps[s];
        switch (out[s].verdict) {
          case Verdict::held: ++t.held; break;
          case Verdict::violated: ++t.violated; break;
          case Verdict::undecided: ++t.undecided; break;
          case Verdict::not_applicable: ++t.not_applicable; break;
        }
        if (check.steps[s].role == StepRole::conclusion) {
          any_conclusion = true;
          any_violated = any_violated || out[s].verdict == Verdict::violated;
          any_undecided = any_undecided || out[s].verdict == Verdict::undecided;
          all_held = all_held && out[s].verdict == Verdict::held;
          if (out[s].verdict != Verdict::not_applicable) sup = std::max(sup, out[s].log10_ratio);
        }
        if (out[s].verdict != Verdict::not_applicable && out[s].log10_ratio > t.sup_log10_ratio) {
          t.sup_log10_ratio = out[s].log10_ratio;
          t.worst = cf;
          t.sup_rho0 = ctx.rho0;
          t.sup_omega0 = ctx.omega0;
        }
        if (out[s].verdict == Verdict::violated && !t.counterexample) {
          t.counterexample = shrink ? shrink_counterexample(check, ctx, cf, static_cast<int>(s)) : cf;
          t.cx_rho0 = ctx.rho0;
          t.cx_omega0 = ctx.omega0;
        }
      }
      if (!together || !any_conclusion) continue;
      if (any_violated) ++together->violated;
      else if (any_undecided) ++together->undecided;
      else if (all_held) ++together->held;
      else ++together->not_applicable;
      together->sup_log10_ratio = std::max(together->sup_log10_ratio, sup);
    }
  }
}

}  // namespace

ClaimRun run_claim(const ClaimCheck& check, const std::vector<Context>& grid, long samples_per_point,
                   std::uint64_t seed, bool shrink) {
  const auto t0 = std::chrono::steady_clock::now();
  ClaimRun run;
  run.check = &check;
  sample_and_tally(check, check.sample, static_cast<std::uint64_t>(check.number), grid, samples_per_point, seed,
                   shrink, run.samples, run.rejected, run.steps, nullptr, run.own_extreme);
  if (check.baseline)  // its own stream: the claim's samples are the same with or without it
    sample_and_tally(check, check.baseline->sample, 2000 + static_cast<std::uint64_t>(check.number), grid,
                     samples_per_point, seed, false, run.baseline_samples, run.baseline_rejected, run.baseline_steps,
                     &run.baseline_conclusions, run.baseline_extreme);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

ClaimStatus step_status(const ClaimCheck& check, size_t step, const ClaimRun& run) {
  const StepSpec& spec = check.steps[step];
  return decide_status(run.steps[step], spec.kind == StepKind::identity,
                       spec.role != StepRole::step ? check.approximation : Approximation{});
}

std::string baseline_extremes(const ClaimCheck& check, const ClaimRun& run) {
  if (!check.baseline || !check.baseline->measure || std::isnan(run.baseline_extreme)) return "";
  return extremes_text(check.baseline->quantity, check.baseline->smallest, run.baseline_extreme, run.own_extreme);
}

ClaimStatus claim_status(const ClaimCheck& check, const ClaimRun& run) {
  std::vector<ClaimStatus> cs;
  std::vector<std::string> ids;
  for (size_t s = 0; s < check.steps.size(); ++s) {
    if (check.steps[s].role != StepRole::conclusion) continue;
    cs.push_back(step_status(check, s, run));
    ids.push_back(check.steps[s].id);
  }
  const ClaimStatus st = combine_statuses(cs, ids);
  if (!check.baseline) return st;
  return apply_baseline(st, check.baseline->name, run.baseline_conclusions, baseline_extremes(check, run));
}

double claim_sup_log10_ratio(const ClaimCheck& check, const ClaimRun& run) {
  double best = -kInf;
  for (size_t s = 0; s < check.steps.size(); ++s)
    if (check.steps[s].role == StepRole::conclusion) best = std::max(best, run.steps[s].sup_log10_ratio);
  return best;
}

long claim_violations(const ClaimCheck& check, const ClaimRun& run) {
  long v = 0;
  for (size_t s = 0; s < check.steps.size(); ++s)
    if (check.steps[s].role == StepRole::conclusion) v += run.steps[s].violated;
  return v;
}

// ---------------------------------------------------------------------------- search

namespace {

/// N(p_i)^2 among the first n points of the configuration (-1 if there is no other point).
Exact nearest_distance2(const Configuration& cf, int i, int n) {
  Exact n2 = -1;
  for (int j = 0; j < n; ++j)
    if (j != i) {
      const Exact d2 = geometry::squared_distance(cf.points[i].point, cf.points[j].point);
      if (n2 < 0 || d2 < n2) n2 = d2;
    }
  return n2;
}

std::vector<double> encode(const Configuration& cf, const SearchLayout& lay, const Exact& omega0) {
  std::vector<double> x;
  for (int i = 0; i < lay.n_points; ++i) {
    const auto& p = cf.points[i].point;
    x.insert(x.end(), {p.x.get_d(), p.y.get_d(), p.z.get_d()});
  }
  if (lay.weighted) {
    for (int i = 0; i < lay.n_points; ++i) {
      const Exact n2 = nearest_distance2(cf, i, lay.n_points);
      const Exact cap = omega0 * omega0 * n2;
      x.push_back(sgn(cap) > 0 ? Exact(cf.points[i].weight / cap).get_d() : 0.0);
    }
  }
  return x;
}

Configuration decode(const std::vector<double>& x, const SearchLayout& lay, const Exact& omega0) {
  Configuration cf;
  cf.points.resize(lay.n_points);
  for (int i = 0; i < lay.n_points; ++i)
    cf.points[i].point = {Exact(x[3 * i]), Exact(x[3 * i + 1]), Exact(x[3 * i + 2])};
  if (lay.weighted) {
    for (int i = 0; i < lay.n_points; ++i) {
      const Exact n2 = nearest_distance2(cf, i, lay.n_points);
      const double f = std::min(1.0, std::max(0.0, x[3 * lay.n_points + i]));
      cf.points[i].weight = Exact(f) * omega0 * omega0 * n2;
    }
  }
  return cf;
}

}  // namespace

SearchResult search_bound(const ClaimCheck& check, const Context& ctx, int step, std::uint64_t seed,
                          long iterations) {
  SearchResult res;
  res.step = step;
  res.rho0 = ctx.rho0;
  res.omega0 = ctx.omega0;
  const SearchLayout& lay = check.layout;
  if (!lay.searchable) return res;
  Rng rng(mix(seed, 1000 + static_cast<std::uint64_t>(check.number), static_cast<std::uint64_t>(step)));
  std::vector<StepOutcome> out;
  const auto objective = [&](const Configuration& cf) {
    ++res.evaluations;
    try {
      if (!evaluate_safely(check, cf, ctx, out)) return -kInf;
    } catch (const std::exception&) {
      return -kInf;
    }
    const auto& o = out[step];
    if (o.verdict == Verdict::not_applicable || std::isnan(o.log10_ratio)) return -kInf;
    return o.log10_ratio;
  };
  const int ncoord = 3 * lay.n_points;
  const long restarts = std::max<long>(1, std::min<long>(8, iterations / 400));
  const long per_restart = iterations / restarts;
  for (long rs = 0; rs < restarts; ++rs) {
    // Start: the best of a few samples of the claim's own (hard-case) sampler.
    std::vector<double> x;
    double f = -kInf;
    for (int k = 0; k < 16; ++k) {
      Configuration cf = check.sample(rng, ctx);
      if (static_cast<int>(cf.points.size()) != lay.n_points) continue;
      const auto y = encode(cf, lay, ctx.omega0);
      const double fy = objective(decode(y, lay, ctx.omega0));
      if (x.empty() || fy > f) {
        x = y;
        f = fy;
      }
    }
    if (x.empty()) continue;
    double scale = 0.05;
    int fails = 0;
    for (long it = 0; it < per_restart; ++it) {
      std::vector<double> y = x;
      const int mode = rng.uniform_int(0, 3);
      if (mode == 0) {
        for (int i = 0; i < ncoord; ++i) y[i] += scale * rng.normal();
      } else if (mode <= 2) {
        const int i = rng.uniform_int(0, static_cast<int>(y.size()) - 1);
        y[i] += scale * rng.normal();
      } else if (lay.weighted) {
        const int i = ncoord + rng.uniform_int(0, lay.n_points - 1);
        y[i] = rng.coin() ? (rng.coin() ? 0.0 : 1.0) : y[i] + scale * rng.normal();
      } else {
        const int i = rng.uniform_int(0, ncoord - 1);
        y[i] += 10 * scale * rng.normal();
      }
      const double fy = objective(decode(y, lay, ctx.omega0));
      if (fy >= f && std::isfinite(fy)) {
        if (fy > f) fails = 0;
        x = y;
        f = fy;
      } else if (++fails > 60) {
        scale *= 0.5;
        fails = 0;
        if (scale < 1e-10) scale = 0.05;
      }
    }
    if (f > res.best_log10_ratio || !res.best) {
      res.best_log10_ratio = f;
      res.best = decode(x, lay, ctx.omega0);
    }
  }
  // The final candidate, evaluated exactly once more for its verdict.
  if (res.best && evaluate_safely(check, *res.best, ctx, out)) {
    res.verdict = out[step].verdict;
    res.best_log10_ratio = out[step].log10_ratio;
  }
  return res;
}

}  // namespace sliverkit::claims
