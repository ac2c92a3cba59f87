// SPDX-License-Identifier: MIT
// The memory budget (memory_budget.hpp; issue 18, deliverable 6).
#include "resources/memory_budget.hpp"

#include <gmp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <new>

namespace sliverkit::resources {

namespace {

std::atomic<std::uint64_t> g_budget{0};
std::string g_origin;  // set before any check runs (set_memory_budget), read only afterwards

constexpr std::uint64_t kMiB = 1024ull * 1024;
constexpr std::uint64_t kMinimumBudget = 16 * kMiB;

// GMP cannot recover from a failed allocation (its manual: the allocation functions must not
// return); under the backstop an allocation GMP asks for may be refused, so the kit's hooks end
// the process with the one-line error the command prints for an exceeded budget (exit 4).
// Outputs are written to a temporary and renamed, so none is left half-written.
[[noreturn]] void gmp_out_of_memory(std::size_t size) {
  char line[256];
  const int n = std::snprintf(line, sizeof line,
                              "sliverkit: error: memory budget: an exact-arithmetic allocation of %zu bytes was "
                              "refused under the budget of %.1f MiB (--memory-budget)\n",
                              size, static_cast<double>(g_budget.load()) / kMiB);
  if (n > 0) (void)!write(2, line, static_cast<std::size_t>(std::min<int>(n, sizeof line - 1)));
  _exit(4);
}

void* gmp_allocate(std::size_t size) {
  void* p = std::malloc(size);
  if (!p) gmp_out_of_memory(size);
  return p;
}

void* gmp_reallocate(void* old, std::size_t, std::size_t size) {
  void* p = std::realloc(old, size);
  if (!p) gmp_out_of_memory(size);
  return p;
}

void gmp_free(void* p, std::size_t) { std::free(p); }

std::uint64_t cgroup_limit() {
  std::ifstream f("/sys/fs/cgroup/memory.max");
  std::string s;
  if (!(f >> s) || s == "max") return 0;
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  return (errno == 0 && end && *end == '\0') ? v : 0;
}

bool sanitized_build() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#else
  return false;
#endif
#else
  return false;
#endif
}

}  // namespace

std::uint64_t physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGESIZE);
  std::uint64_t bytes = (pages > 0 && page > 0) ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) : 0;
  const std::uint64_t cg = cgroup_limit();
  if (cg > 0 && (bytes == 0 || cg < bytes)) bytes = cg;
  return bytes;
}

std::uint64_t resident_bytes() {
  std::ifstream f("/proc/self/statm");
  unsigned long long size = 0, resident = 0;
  if (!(f >> size >> resident)) return 0;
  return resident * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

std::string format_bytes(std::uint64_t bytes) {
  char s[64];
  const double b = static_cast<double>(bytes);
  if (bytes >= 1024 * kMiB)
    std::snprintf(s, sizeof s, "%.2f GiB", b / (1024.0 * kMiB));
  else
    std::snprintf(s, sizeof s, "%.1f MiB", b / kMiB);
  return s;
}

std::uint64_t parse_memory_budget(const std::string& text) {
  if (text == "none") return 0;
  const auto bad = [&](const std::string& why) {
    return MemoryBudgetSyntaxError("--memory-budget '" + text.substr(0, 40) + "': " + why);
  };
  if (text.empty()) throw bad("empty (a size like 2G or 512M, a percentage like 75%, or none)");
  std::size_t i = 0;
  while (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.')) ++i;
  const std::string number = text.substr(0, i), suffix = text.substr(i);
  if (number.empty() || std::count(number.begin(), number.end(), '.') > 1 || number == ".")
    throw bad("not a size (a size like 2G or 512M, a percentage like 75%, or none)");
  const double v = std::strtod(number.c_str(), nullptr);
  double bytes;
  if (suffix == "%") {
    if (!(v > 0 && v <= 100)) throw bad("a percentage must be in (0, 100]");
    const std::uint64_t phys = physical_memory_bytes();
    if (phys == 0) throw bad("the machine's physical memory is unknown; give a size");
    bytes = v / 100 * static_cast<double>(phys);
  } else {
    double unit;
    if (suffix.empty() || suffix == "B")
      unit = 1;
    else if (suffix == "K" || suffix == "KiB")
      unit = 1024;
    else if (suffix == "M" || suffix == "MiB")
      unit = 1024.0 * 1024;
    else if (suffix == "G" || suffix == "GiB")
      unit = 1024.0 * 1024 * 1024;
    else if (suffix == "T" || suffix == "TiB")
      unit = 1024.0 * 1024 * 1024 * 1024;
    else
      throw bad("unknown unit '" + suffix.substr(0, 8) + "' (K, M, G, T, or %)");
    bytes = v * unit;
  }
  if (!(bytes < 1.8e19)) throw bad("too large");
  if (bytes < static_cast<double>(kMinimumBudget)) throw bad("under 16 MiB, less than the process itself needs");
  return static_cast<std::uint64_t>(bytes);
}

void set_memory_budget(std::uint64_t bytes, const std::string& origin) {
  // The limit the process had before any budget, restored when the budget is lifted.
  static const rlimit original = [] {
    rlimit r{RLIM_INFINITY, RLIM_INFINITY};
    (void)getrlimit(RLIMIT_DATA, &r);
    return r;
  }();
  g_origin = origin;
  g_budget.store(bytes);
  if (bytes == 0) {
    rlimit r{};
    if (getrlimit(RLIMIT_DATA, &r) == 0 && r.rlim_cur != original.rlim_cur) {
      r.rlim_cur = original.rlim_cur;
      (void)setrlimit(RLIMIT_DATA, &r);
    }
    return;
  }
  mp_set_memory_functions(gmp_allocate, gmp_reallocate, gmp_free);
  // The backstop: private writable memory (the heap and anonymous mappings) capped a quarter
  // (at least 256 MiB) above the budget.  Not under AddressSanitizer, whose shadow memory is
  // reserved address space many times the heap.
  if (sanitized_build()) return;
  const std::uint64_t cap = bytes + std::max<std::uint64_t>(bytes / 4, 256 * kMiB);
  rlimit r{};
  if (getrlimit(RLIMIT_DATA, &r) != 0) return;
  if (original.rlim_cur != RLIM_INFINITY && cap > original.rlim_cur) return;  // a lower limit was set
  if (r.rlim_max != RLIM_INFINITY && cap > r.rlim_max) return;
  r.rlim_cur = static_cast<rlim_t>(cap);
  (void)setrlimit(RLIMIT_DATA, &r);
}

std::uint64_t memory_budget() { return g_budget.load(); }

std::string memory_budget_origin() { return g_origin; }

void check_memory(const char* stage, std::size_t vertices, double peak_per_vertex) {
  const std::uint64_t budget = g_budget.load();
  if (budget == 0) return;
  const std::uint64_t rss = resident_bytes();
  const double predicted = kBaseBytes + static_cast<double>(vertices) * peak_per_vertex;
  if (rss <= budget && predicted <= static_cast<double>(budget)) return;
  const std::string size = "at " + std::to_string(vertices) + " vertices (" + stage + ")";
  if (rss > budget)
    throw MemoryBudgetExceeded("memory budget: " + size + ", " + format_bytes(rss) + " resident, over the budget of " +
                               format_bytes(budget) + " (" + g_origin + ")");
  char per_vertex[32];
  std::snprintf(per_vertex, sizeof per_vertex, "%.1f", peak_per_vertex / 1024);
  throw MemoryBudgetExceeded("memory budget: " + size + ", the run would need about " +
                             format_bytes(static_cast<std::uint64_t>(predicted)) + " (" +
                             "16 MiB and " + std::string(per_vertex) + " KiB per vertex, experiments/MEMORY.md), over the budget of " + format_bytes(budget) +
                             " (" + g_origin + ")");
}

}  // namespace sliverkit::resources
