// SPDX-License-Identifier: MIT
// The plan of the empirical sigma0 sweep (theory paper, Section 8, "Experiments"; issue 8):
// the options as typed, the grid of runs they expand to, in the canonical order, and the
// key that names a run.  A run's index in the plan is its row's place in sigma0.csv,
// however the runs are shared out (sigma0_workers.hpp).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace sliverkit::studies::sigma0 {

/// The sweep's options; the lists are comma lists of the text the user typed (the CSV keeps
/// that text: "2" stays "2", never "2.0").
struct Options {
  std::string rho0 = "1,1.5,2", omega0 = "0.1,0.2,0.3,0.45", n = "300", generator = "uniform";
  std::string order = "random,worst-first", criterion = "sigma", check = "cross";
  size_t seeds = 5;
  std::uint64_t seed_base = 1;
  std::string out = "sigma0-out", report_only;
  size_t jobs = 0;  ///< local worker processes per rank; 0: the cores this process may use
  bool pair_n_rho0 = false, quiet = false, resume = false;
};

/// One run: the point set (rho0, n, generator, seed) it exudes and its (omega0, order,
/// criterion).
struct RunSpec {
  size_t pset;  ///< the point set's index; the runs of one point set are consecutive
  std::string rho0;
  size_t n;
  std::uint64_t seed;
  std::string omega0, order, criterion;
};

struct Plan {
  Options o;
  std::string command;  ///< what the sweep computes (not --jobs, --resume: they change no row)
  std::vector<RunSpec> runs;
};

/// `s` cut at every `sep` (n separators: n + 1 fields, empty ones kept).
std::vector<std::string> split(const std::string& s, char sep);

/// A comma list; io::InputError "<what>: empty item in the list '<text>'".
std::vector<std::string> parse_list(const std::string& text, const std::string& what);

/// A finite decimal (strtod, the whole text); io::InputError "<what>: not a number: '<text>'".
double parse_double(const std::string& text, const std::string& what);

/// The key of a run: its seven key columns joined by '|' (how --resume matches old rows).
std::string run_key(const std::string& rho0, const std::string& n, const std::string& generator,
                    const std::string& seed, const std::string& omega0, const std::string& order,
                    const std::string& criterion);

/// The runs of `o` in the canonical order: point sets rho0 x n (zipped with --pair-n-rho0)
/// x seeds; within a point set omega0 x order x criterion.  Checks the sweep's shape (list
/// items, --n integers >= 4, --seeds in [1, 1000], --jobs in [0, 1024], the zip's lengths)
/// and throws io::InputError; the values of rho0, omega0 and the names of orders, criteria,
/// check and generator are the caller's to check (the command does, before any run).
Plan make_plan(const Options& o);

}  // namespace sliverkit::studies::sigma0
