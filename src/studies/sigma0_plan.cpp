// SPDX-License-Identifier: MIT
#include "studies/sigma0_plan.hpp"

#include "io/atomic_file.hpp"
#include "io/parse_number.hpp"

#include <cmath>
#include <cstdlib>
#include <utility>

namespace sliverkit::studies::sigma0 {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::vector<std::string> parse_list(const std::string& text, const std::string& what) {
  auto items = split(text, ',');
  for (const auto& s : items)
    if (s.empty()) throw io::InputError(what + ": empty item in the list " + io::quoted_text(text));
  return items;
}

double parse_double(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw io::InputError(what + ": not a number: " + io::quoted_text(text));
  return v;
}

std::string run_key(const std::string& rho0, const std::string& n, const std::string& generator,
                    const std::string& seed, const std::string& omega0, const std::string& order,
                    const std::string& criterion) {
  return rho0 + "|" + n + "|" + generator + "|" + seed + "|" + omega0 + "|" + order + "|" + criterion;
}

Plan make_plan(const Options& o) {
  const auto rho0s = parse_list(o.rho0, "--rho0"), omegas = parse_list(o.omega0, "--omega0"),
             ns = parse_list(o.n, "--n"), orders = parse_list(o.order, "--order"),
             crits = parse_list(o.criterion, "--criterion");
  std::vector<size_t> nvals;
  for (const auto& s : ns) {
    if (s.find_first_not_of("0123456789") != std::string::npos)
      throw io::InputError("--n: not a positive integer: '" + s + "'");
    const size_t v = std::stoul(s);
    if (v < 4) throw io::InputError("--n must be at least 4: " + s);
    nvals.push_back(v);
  }
  if (o.seeds < 1 || o.seeds > 1000) throw io::InputError("--seeds must lie in [1, 1000]");
  if (o.jobs > 1024) throw io::InputError("--jobs must lie in [0, 1024] (0: the cores this process may use)");
  if (o.pair_n_rho0 && nvals.size() != rho0s.size())
    throw io::InputError("--pair-n-rho0: --n needs as many values as --rho0 (" + std::to_string(rho0s.size()) + ")");

  Plan p;
  p.o = o;
  p.command = "sliverkit sigma0 --rho0 " + o.rho0 + " --omega0 " + o.omega0 + " --n " + o.n + " --generator " +
              o.generator + " --order " + o.order + " --criterion " + o.criterion + " --seeds " +
              std::to_string(o.seeds) + " --seed-base " + std::to_string(o.seed_base) + " --check " + o.check +
              (o.pair_n_rho0 ? " --pair-n-rho0" : "") + " --out " + o.out;
  std::vector<std::pair<std::string, size_t>> groups;  // (rho0, n)
  for (size_t i = 0; i < rho0s.size(); ++i)
    if (o.pair_n_rho0)
      groups.push_back({rho0s[i], nvals[i]});
    else
      for (size_t n : nvals) groups.push_back({rho0s[i], n});
  size_t pset = 0;
  for (const auto& [rho0, n] : groups)
    for (size_t k = 0; k < o.seeds; ++k, ++pset)
      for (const auto& om : omegas)
        for (const auto& ord : orders)
          for (const auto& crit : crits) p.runs.push_back({pset, rho0, n, o.seed_base + k, om, ord, crit});
  return p;
}

}  // namespace sliverkit::studies::sigma0
