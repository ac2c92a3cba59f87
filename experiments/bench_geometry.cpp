// SPDX-License-Identifier: MIT
// Benchmark (issue 2): throughput of "orthosphere + H(P) + existence interval + sigma^2" per
// tetrahedron, exact (mpq_class) and double, single core, on seeded random weighted
// tetrahedra with K neighbouring weighted points for the existence interval.
// Usage: bench_geometry [--tets N] [--others K] [--seed S] [--json]
#include "geometry/apex.hpp"
#include "geometry/existence_interval.hpp"
#include "geometry/random_configuration.hpp"
#include "geometry/tetrahedron_evaluation.hpp"
#include "geometry/tetra_quality.hpp"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace sliverkit::geometry;

namespace {

struct Sink {
  double acc = 0;
  long count = 0;
};

template <class FT>
void one_tetrahedron(const std::array<WeightedPoint<FT>, 4>& t,
                     const std::vector<WeightedPoint<FT>>& others, const FT& omega0, Sink& sink) {
  auto z = orthosphere(t[0], t[1], t[2], t[3]);
  auto f = apex_frame(t[0].point, t[1], t[2], t[3]);
  auto w = existence_interval(t[0].point, t[1], t[2], t[3], others, omega0);
  auto q = sliverkit::geometry::tetra_quality<FT>({t[0].point, t[1].point, t[2].point, t[3].point});
  if (z && f && w && q) {
    sink.acc += to_double(z->weight) + to_double(f->HD(t[0].weight)) + to_double(w->width()) +
                to_double(q->sigma.square);
    ++sink.count;
  }
}

/// Reference path (separate constructions) or fused path, for number type FT.
enum class Path { reference, fused };

template <class FT>
void fused_tetrahedron(const std::array<WeightedPoint<FT>, 4>& t,
                       const std::vector<WeightedPoint<FT>>& others, const FT& omega0, Sink& sink) {
  auto ev = evaluate_tetrahedron(t, others, omega0);
  if (ev) {
    sink.acc += to_double(ev->orthosphere.weight) + to_double(ev->HD0) + to_double(ev->existence.width()) +
                to_double(ev->sigma.square);
    ++sink.count;
  }
}

double run_integer(const std::vector<RandomConfiguration>& configs, Sink& sink) {
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& c : configs) {
    auto ev = evaluate_tetrahedron_exact(c.tet, c.others, 0.45);
    if (ev) {
      sink.acc += to_double(ev->orthosphere.weight) + to_double(ev->HD0) + to_double(ev->existence.width()) +
                  to_double(ev->sigma.square);
      ++sink.count;
    }
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class FT>
double run(const std::vector<RandomConfiguration>& configs, const FT& omega0, Sink& sink, Path path) {
  std::vector<std::array<WeightedPoint<FT>, 4>> tets;
  std::vector<std::vector<WeightedPoint<FT>>> others;
  for (const auto& c : configs) {
    tets.push_back({convert<FT>(c.tet[0]), convert<FT>(c.tet[1]), convert<FT>(c.tet[2]), convert<FT>(c.tet[3])});
    others.emplace_back();
    for (const auto& u : c.others) others.back().push_back(convert<FT>(u));
  }
  const auto t0 = std::chrono::steady_clock::now();
  if (path == Path::reference)
    for (size_t i = 0; i < tets.size(); ++i) one_tetrahedron(tets[i], others[i], omega0, sink);
  else
    for (size_t i = 0; i < tets.size(); ++i) fused_tetrahedron(tets[i], others[i], omega0, sink);
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double>(t1 - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  long n = 20000;
  int k = 8;
  unsigned long seed = 1;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--tets" && i + 1 < argc) n = std::stol(argv[++i]);
    else if (a == "--others" && i + 1 < argc) k = std::stoi(argv[++i]);
    else if (a == "--seed" && i + 1 < argc) seed = std::stoul(argv[++i]);
    else if (a == "--json") json = true;
    else {
      std::fprintf(stderr, "bench_geometry: error: unknown argument '%s'\n", a.c_str());
      return 2;
    }
  }
  ConfigurationSampler sampler(seed);
  std::vector<RandomConfiguration> configs;
  for (long i = 0; i < n; ++i)
    configs.push_back(sampler.sample(i % 2 ? ConfigurationKind::general : ConfigurationKind::sliver, k));
  struct Row {
    const char* name;
    double rate;
    long count;
  };
  std::vector<Row> rows;
  const auto add = [&](const char* name, double seconds, long items, const Sink& sink) {
    rows.push_back({name, items / seconds, sink.count});
  };
  {
    Sink s;
    add("exact, reference constructions (mpq)", run<Exact>(configs, Exact(0.45), s, Path::reference), n, s);
  }
  {
    Sink s;
    add("exact, fused (mpq)", run<Exact>(configs, Exact(0.45), s, Path::fused), n, s);
  }
  {
    Sink s;
    add("exact, fused integer-scaled (mpz)", run_integer(configs, s), n, s);
  }
  const int reps = 50;  // the double passes are repeated to get a measurable time
  {
    Sink s;
    double sec = 0;
    for (int r = 0; r < reps; ++r) sec += run<double>(configs, 0.45, s, Path::reference);
    add("double, reference constructions", sec, n * reps, s);
  }
  {
    Sink s;
    double sec = 0;
    for (int r = 0; r < reps; ++r) sec += run<double>(configs, 0.45, s, Path::fused);
    add("double, fused", sec, n * reps, s);
  }
  if (json) {
    std::printf("{\"tets\": %ld, \"others\": %d, \"seed\": %lu, \"rows\": [", n, k, seed);
    for (size_t i = 0; i < rows.size(); ++i)
      std::printf("%s{\"path\": \"%s\", \"per_s\": %.0f}", i ? ", " : "", rows[i].name, rows[i].rate);
    std::printf("]}\n");
  } else {
    std::printf("orthosphere + H(P) + existence interval (K=%d neighbours) + sigma^2; %ld tetrahedra "
                "(half general, half slivers), seed %lu, one core\n", k, n, seed);
    for (const auto& r : rows)
      std::printf("  %-40s %12.0f tetrahedra/s  (%ld evaluated)\n", r.name, r.rate, r.count);
  }
  return 0;
}
