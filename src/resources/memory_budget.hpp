// SPDX-License-Identifier: MIT
// The memory budget (issue 18, deliverable 6): a run that would exceed the machine stops with a
// one-line error rather than swapping or being killed.  The budget is process-wide (memory is a
// process resource); by default 75% of the machine's physical memory (or of the cgroup's limit,
// when smaller).  It is checked as the work grows, at the places where a job's size becomes
// known (refinement, protection, sink insertion, a point file read), against two figures:
//  - the resident set size now (/proc/self/statm), and
//  - the job's predicted peak, kBaseBytes plus the vertices so far times the job's bytes per
//    vertex (PeakPerVertex below, fitted to experiments/MEMORY.md), since a job's later stages
//    (the regular triangulation, the exact validation) need more than its refinement.
// Behind the checks, an address-space backstop (RLIMIT_DATA, above the budget) turns an
// allocation the model missed into std::bad_alloc (GMP: the kit's allocation hooks), so the run
// ends with the same kind of one-line error rather than the kernel's OOM killer.
#pragma once
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace sliverkit::resources {

/// The budget exceeded (or an allocation refused under it): the message names the stage, the
/// size reached, the figure that exceeded it and the budget.
struct MemoryBudgetExceeded : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A text that is not a memory size (`--memory-budget`): one line naming the problem.
struct MemoryBudgetSyntaxError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// The model of a job's peak resident memory: kBaseBytes (the process with its libraries) plus
/// the vertices times the job's bytes per vertex.  Fitted to experiments/MEMORY.md's
/// measurements (two sizes per job: about 9 MiB and, per vertex, points 3.2 KiB, periodic exude
/// 6.2 KiB, bounded mesh 8.5 KiB) with margins of about 20% for other inputs and allocator
/// slack; memory.sh prints the model beside each measured peak and counts those over it.
constexpr double kBaseBytes = 16.0 * 1024 * 1024;
struct PeakPerVertex {
  static constexpr double points = 4.0 * 1024;              ///< refine a periodic set (`points`)
  static constexpr double periodic_exudation = 7.5 * 1024;  ///< refine, exude, validate (`exude`)
  static constexpr double bounded_mesh = 10.5 * 1024;       ///< B -> I -> R -> X (`mesh`)
};

/// The machine's physical memory in bytes: sysconf, or the cgroup v2 limit when smaller.
std::uint64_t physical_memory_bytes();

/// The process's resident set size in bytes now (0 where /proc/self/statm is not readable).
std::uint64_t resident_bytes();

/// Parses a budget: "none" (no limit), a size with a binary suffix ("512M", "2G", "1.5G",
/// "800000K", a plain number of bytes), or a percentage of physical memory ("75%").  Throws
/// MemoryBudgetSyntaxError naming the problem; a budget under 16 MiB is refused (the process
/// alone is larger).  Returns 0 for "none".
std::uint64_t parse_memory_budget(const std::string& text);

/// Sets the process's budget (0: none) and the address-space backstop above it; `origin` says
/// where it came from, for the messages ("--memory-budget 2G", "default: 75% of 23.4 GiB").
void set_memory_budget(std::uint64_t bytes, const std::string& origin);

/// The budget in force (0: none).  Until set_memory_budget is called, none: a library user
/// opts in; the `sliverkit` command always sets one.
std::uint64_t memory_budget();

/// Where the budget in force came from (set_memory_budget's `origin`).
std::string memory_budget_origin();

/// The check, called as the work grows: `stage` names what is growing ("refinement to Ratio
/// Property"), `vertices` its size now, `peak_per_vertex` the job's bytes per vertex
/// (PeakPerVertex; the predicted peak is kBaseBytes + vertices * peak_per_vertex).  Throws MemoryBudgetExceeded when the resident set or the predicted peak
/// is over the budget; nothing when there is no budget.
void check_memory(const char* stage, std::size_t vertices, double peak_per_vertex);

/// A size in binary units for messages: "12.5 MiB", "3.20 GiB".
std::string format_bytes(std::uint64_t bytes);

}  // namespace sliverkit::resources
