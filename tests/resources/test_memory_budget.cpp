// SPDX-License-Identifier: MIT
// The memory budget (src/resources/memory_budget.hpp; issue 18, deliverable 6): the parser of
// --memory-budget, the check as work grows (the resident set and the predicted peak), the
// refinement stopping under it, and the backstop refusing an allocation (C++ and GMP).
#include "resources/memory_budget.hpp"
#include "pointsets/generators.hpp"
#include "triangulation/refine.hpp"

#include <catch2/catch.hpp>

#include <gmpxx.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <new>
#include <vector>

using namespace sliverkit::resources;
using Catch::Matchers::Contains;

namespace {

constexpr std::uint64_t MiB = 1024ull * 1024;

/// Lifts the budget when a test ends, whatever happens in it.
struct BudgetScope {
  BudgetScope(std::uint64_t bytes, const std::string& origin) { set_memory_budget(bytes, origin); }
  ~BudgetScope() { set_memory_budget(0, "none"); }
};

bool sanitized() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#else
  return false;
#endif
}

/// Runs body() in a forked child (the backstop cannot be lifted by the process it limits, in
/// general); returns the child's exit status, or -signal.
template <class F>
int in_child(F body) {
  const pid_t pid = fork();
  if (pid == 0) _exit(body());
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

}  // namespace

TEST_CASE("parse_memory_budget reads sizes, percentages and none", "[resources]") {
  CHECK(parse_memory_budget("none") == 0);
  CHECK(parse_memory_budget("2G") == 2 * 1024 * MiB);
  CHECK(parse_memory_budget("2GiB") == 2 * 1024 * MiB);
  CHECK(parse_memory_budget("512M") == 512 * MiB);
  CHECK(parse_memory_budget("1.5G") == 1536 * MiB);
  CHECK(parse_memory_budget("20000K") == 20000 * 1024ull);
  CHECK(parse_memory_budget("33554432") == 32 * MiB);
  const std::uint64_t phys = physical_memory_bytes();
  REQUIRE(phys > 0);
  CHECK(parse_memory_budget("50%") == phys / 2);
  CHECK(parse_memory_budget("100%") == phys);
}

TEST_CASE("parse_memory_budget refuses what is not a budget, in one line", "[resources]") {
  for (const char* bad : {"", "abc", "G", "12X", "1.2.3G", ".", "-1G", "0%", "101%", "1K", "0", "15M", "1e3G",
                          "99999999999T"}) {
    INFO("'" << bad << "'");
    try {
      parse_memory_budget(bad);
      FAIL("accepted");
    } catch (const MemoryBudgetSyntaxError& e) {
      const std::string m = e.what();
      CHECK_THAT(m, Contains("--memory-budget"));
      CHECK(m.find('\n') == std::string::npos);
    }
  }
}

TEST_CASE("check_memory: nothing without a budget; the predicted peak and the resident set over it stop the work",
          "[resources]") {
  CHECK_NOTHROW(check_memory("anything", 1000000000, PeakPerVertex::bounded_mesh));
  {
    BudgetScope b(1024 * MiB, "test");
    CHECK(memory_budget() == 1024 * MiB);
    CHECK_NOTHROW(check_memory("small", 1000, PeakPerVertex::periodic_exudation));
    try {
      check_memory("the refinement", 200000, PeakPerVertex::periodic_exudation);  // 1.45 GiB predicted
      FAIL("no stop");
    } catch (const MemoryBudgetExceeded& e) {
      const std::string m = e.what();
      CHECK_THAT(m, Contains("memory budget: at 200000 vertices (the refinement), the run would need"));
      CHECK_THAT(m, Contains("would need about 1.45 GiB (16 MiB and 7.5 KiB per vertex"));
      CHECK_THAT(m, Contains("over the budget of 1.00 GiB (test)"));
    }
  }
  CHECK(memory_budget() == 0);
  const std::uint64_t rss = resident_bytes();
  REQUIRE(rss > 16 * MiB / 4);  // a test process with its libraries
  if (rss > 16 * MiB) {  // the resident-set check, with a budget the process is already over
    BudgetScope b(16 * MiB, "test");
    CHECK_THROWS_WITH(check_memory("x", 1, 1), Contains("memory budget: at 1 vertices (x), ") && Contains("resident, over the budget of 16.0 MiB"));
  }
}

TEST_CASE("the refinement to Ratio Property stops under a budget it would exceed", "[resources]") {
  sliverkit::pointsets::GeneratorOptions g;
  g.n = 500;
  g.seed = 1;
  sliverkit::triangulation::RefinementOptions ro;
  ro.rho0 = 1.0;  // 500 points refine to about 8700 (experiments/MEMORY.md): ~80 MiB predicted
  BudgetScope b(48 * MiB, "test");
  try {
    (void)sliverkit::triangulation::refine_to_ratio(sliverkit::pointsets::generate_points(g), ro);
    FAIL("no stop");
  } catch (const MemoryBudgetExceeded& e) {
    CHECK_THAT(e.what(), Contains("vertices (the refinement to Ratio Property)"));
  }
}

TEST_CASE("the backstop above the budget refuses an allocation: bad_alloc in C++, a one-line exit 4 in GMP",
          "[resources]") {
  if (sanitized()) {
    WARN("not run: no backstop under AddressSanitizer (its shadow memory is reserved address space)");
    return;
  }
  // C++: 4 GiB under a 64 MiB budget (backstop 320 MiB) is refused.
  CHECK(in_child([] {
          set_memory_budget(64 * MiB, "test");
          try {
            std::vector<char> v(4096 * MiB, 1);
            return v[12345] == 1 ? 1 : 2;
          } catch (const std::bad_alloc&) {
            return 0;
          }
        }) == 0);
  // GMP: 2^33 bits (1 GiB) under the same budget: the kit's allocation hook exits 4.
  CHECK(in_child([] {
          set_memory_budget(64 * MiB, "test");
          mpz_class x = 1;
          x <<= (1ull << 33);
          return x > 0 ? 1 : 2;
        }) == 4);
  // Lifted, the same allocation goes through (the limit the process had is restored).
  CHECK(in_child([] {
          set_memory_budget(64 * MiB, "test");
          set_memory_budget(0, "none");
          std::vector<char> v(512 * MiB, 1);
          return v[12345] == 1 ? 0 : 2;
        }) == 0);
}
