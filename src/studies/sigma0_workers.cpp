// SPDX-License-Identifier: MIT
#include "studies/sigma0_workers.hpp"

#include "sliverkit_revision.h"
#include "exudation/exude.hpp"
#include "io/atomic_file.hpp"
#include "pointsets/generators.hpp"
#include "resources/memory_budget.hpp"
#include "studies/periodic_run.hpp"
#include "studies/sigma0_csv.hpp"
#include "studies/sigma0_mpi.hpp"
#include "studies/sigma0_report.hpp"
#include "triangulation/refine.hpp"

#include <poll.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <tuple>
#include <utility>

namespace sliverkit::studies::sigma0 {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// Shape values (min sigma, min dihedral, max r/l) to 12 significant digits: the pipeline evaluates
/// them in double on a snapshot whose periodic offsets depend on CGAL's address order, so
/// the last 2-3 of 17 digits vary between identical runs (the extremes themselves are
/// decided exactly); 12 digits are reproducible.
std::string g12(double v) { return fmt("%.12g", v); }

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void write_all(int fd, const std::string& s) {
  for (size_t off = 0; off < s.size();) {
    const ssize_t w = write(fd, s.data() + off, s.size() - off);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) throw std::runtime_error("write to the sweep's supervisor failed");
    off += static_cast<size_t>(w);
  }
}

/// Forks a child that runs `child(fd)`, `fd` the write end of a pipe, and exits with its
/// return value; returns the child's pid and the read end.
std::pair<pid_t, int> fork_with_pipe(const std::function<int(int)>& child) {
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error("pipe() failed");
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork() failed");
  if (pid == 0) {
    close(fd[0]);
    const int code = child(fd[1]);
    close(fd[1]);
    _exit(code);
  }
  close(fd[1]);
  return {pid, fd[0]};
}

/// run_periodic in a forked child, its report (exude_report) sent back through a pipe, so a
/// crash of one run (a signal) is recorded as a failed run instead of ending the sweep.  A
/// failed exact validation is an error of the run, as for `sliverkit exude`.
json run_isolated(const std::vector<geometry::Vec3<double>>& points, const PeriodicRunOptions& options,
                  const json& input) {
  const auto [pid, from_child] = fork_with_pipe([&](int to_parent) {
    std::string out;
    int code = 0;
    try {
      const PeriodicRun run = run_periodic(points, options);
      if (!run.validation.ok())
        throw io::InputError("exact validation of the exuded triangulation failed: " +
                             run.validation.regular.first_problem);
      out = exude_report(run, input).dump();
    } catch (const std::exception& e) {
      out = sanitize(e.what());
      code = 3;
    }
    for (size_t off = 0; off < out.size();) {
      const ssize_t w = write(to_parent, out.data() + off, out.size() - off);
      if (w <= 0) break;
      off += static_cast<size_t>(w);
    }
    return code;
  });
  std::string text;
  char buf[65536];
  for (ssize_t r; (r = read(from_child, buf, sizeof buf)) > 0;) text.append(buf, static_cast<size_t>(r));
  close(from_child);
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFSIGNALED(status))
    throw std::runtime_error("crashed with signal " + std::to_string(WTERMSIG(status)) + " in the exude pipeline");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error(text.empty() ? "the run failed" : text);
  return json::parse(text);
}

/// The rows of `mine` (indices into plan.runs, ascending), computed in this (worker) process:
/// each point set generated and refined once, in memory, and each run the periodic pipeline
/// in a forked child (run_isolated).  Each finished row goes to `fd` as the line
/// "index<TAB>csv line".  Timings: seconds_refinement is the point set's refinement (in this
/// worker), seconds_exudation the pipeline's exudation alone, seconds_run the run (fork,
/// triangulation, exudation, validation, statistics) without the refinement.
void work(const Plan& plan, const std::vector<size_t>& mine, int fd) {
  const auto& o = plan.o;
  size_t current = static_cast<size_t>(-1);
  triangulation::RefinementResult ref;
  json input;  // where the points came from, as studies::load_points records it
  std::string refine_error;
  double seconds_refinement = 0;
  for (const size_t idx : mine) {
    const RunSpec& s = plan.runs[idx];
    if (s.pset != current) {  // one point set per (rho0, n, generator, seed), reused by its runs
      current = s.pset;
      refine_error.clear();
      const auto t0 = std::chrono::steady_clock::now();
      try {
        pointsets::GeneratorOptions g;
        g.generator = pointsets::parse_generator(o.generator);
        g.n = s.n;
        g.seed = s.seed;
        triangulation::RefinementOptions ro;
        ro.rho0 = parse_double(s.rho0, "--rho0");
        ref = triangulation::refine_to_ratio(pointsets::generate_points(g), ro);
        input = {{"input", {{"n", s.n}, {"rho0", ro.rho0}, {"seed", s.seed}, {"generator", o.generator}}},
                 {"refinement", {{"n_initial", s.n}, {"rho0", ro.rho0}, {"reached", ref.reached},
                                 {"max_radius_edge", ref.max_ratio}, {"seconds", since(t0)}}}};
      } catch (const std::exception& e) {
        refine_error = e.what();
      }
      seconds_refinement = since(t0);
    }
    Row r = key_row(plan, s);
    r["seconds_refinement"] = fmt("%.3f", seconds_refinement);
    const auto t1 = std::chrono::steady_clock::now();
    if (!refine_error.empty()) {
      r["status"] = sanitize("failed:refinement: " + refine_error);
    } else {
      r["rho0_achieved"] = g12(ref.max_ratio);
      r["refinement_reached"] = ref.reached ? "1" : "0";
      r["vertices"] = std::to_string(ref.points.size());
      if (!ref.reached) {
        r["status"] = sanitize("failed:refinement: " + ref.stop_reason);
      } else {
        try {
          PeriodicRunOptions po;
          po.exude.seed = s.seed;
          po.exude.omega0 = parse_double(s.omega0, "--omega0");
          po.exude.criterion = exudation::parse_criterion(s.criterion);
          po.exude.order = exudation::parse_order(s.order);
          po.exude.check = exudation::parse_check(o.check);
          const json j = run_isolated(ref.points, po, input);
          const auto& b = j["before"];
          const auto& a = j["after"];
          r["status"] = "ok";
          r["min_sigma_before"] = g12(j["min_sigma_before"].get<double>());
          r["min_sigma_after"] = g12(j["min_sigma_after"].get<double>());
          r["min_zeta_before_deg"] = g12(j["min_dihedral_before_deg"].get<double>());
          r["min_zeta_after_deg"] = g12(j["min_dihedral_after_deg"].get<double>());
          r["min_sine_zeta_before_deg"] = g12(j["min_sine_dihedral_before_deg"].get<double>());
          r["min_sine_zeta_after_deg"] = g12(j["min_sine_dihedral_after_deg"].get<double>());
          r["slivers_zeta5_before"] = std::to_string(b["slivers"]["dihedral_below_5_deg_true"].get<size_t>());
          r["slivers_zeta5_after"] = std::to_string(a["slivers"]["dihedral_below_5_deg_true"].get<size_t>());
          r["slivers_sigma001_before"] = std::to_string(b["slivers"]["sigma_below_threshold"].get<size_t>());
          r["slivers_sigma001_after"] = std::to_string(a["slivers"]["sigma_below_threshold"].get<size_t>());
          const auto p1 = [](const json& stats) {
            const auto& v = stats["sigma_percentile"]["value"];
            return v.is_null() ? std::string() : g12(v["value"].get<double>());
          };
          r["p1_sigma_before"] = p1(b);
          r["p1_sigma_after"] = p1(a);
          r["tetrahedra_before"] = std::to_string(b["tetrahedra"].get<size_t>());
          r["tetrahedra_after"] = std::to_string(a["tetrahedra"].get<size_t>());
          r["weights_changed"] = std::to_string(j["weights_changed"].get<size_t>());
          r["fraction_weights_changed"] = g17(j["fraction_weights_changed"].get<double>());
          r["decisions"] = std::to_string(j["decisions"].get<size_t>());
          r["mismatches"] = std::to_string(j["mismatches"].get<size_t>());
          r["seconds_exudation"] = fmt("%.3f", j["seconds"].get<double>());
        } catch (const std::exception& e) {  // recorded, never dropped
          r["status"] = sanitize(std::string("failed:") + e.what());
        }
      }
    }
    r["seconds_run"] = fmt("%.3f", since(t1));
    write_all(fd, std::to_string(idx) + "\t" + csv_line(r));
  }
}

/// One local worker: a forked process running work() on its share, its rows coming back
/// through a pipe.
struct Worker {
  pid_t pid = -1;
  int fd = -1;
  std::string buffer;
  std::vector<size_t> runs;
  std::set<size_t> received;
};

Worker spawn_worker(const Plan& plan, std::vector<size_t> runs, size_t jobs) {
  Worker w;
  w.runs = std::move(runs);
  std::tie(w.pid, w.fd) = fork_with_pipe([&](int to_supervisor) {
    // The memory budget is the process's; this worker's share of it (a run over its share is
    // recorded as failed, the others go on).
    if (jobs > 1 && resources::memory_budget() > 0)
      resources::set_memory_budget(resources::memory_budget() / jobs,
                                   resources::memory_budget_origin() + ", shared by " + std::to_string(jobs) + " jobs");
    try {
      work(plan, w.runs, to_supervisor);
    } catch (const std::exception& e) {
      std::cerr << "sliverkit sigma0: worker: " << e.what() << std::endl;
      return 4;
    }
    return 0;
  });
  return w;
}

/// --jobs 0: the cores this process may run on; divided among the ranks of this node unless
/// the launcher bound each rank to its own cores (Open MPI's mpirun binds to cores at -np 2).
size_t default_jobs(const sigma0_mpi::Session& mpi) {
  cpu_set_t set;
  CPU_ZERO(&set);
  long usable = sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : 0;
  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  if (usable <= 0) usable = online > 0 ? online : 1;
  if (online > 0 && usable < online) return static_cast<size_t>(usable);  // bound: use what we were given
  return static_cast<size_t>(std::max<long>(1, usable / std::max(1, mpi.local_size())));
}

SweepSummary sweep(const Plan& plan, const sigma0_mpi::Session& mpi) {
  const auto& o = plan.o;
  const bool root = mpi.rank() == 0;
  const auto t_all = std::chrono::steady_clock::now();
  const std::string csv_path = o.out + "/sigma0.csv";
  Csv csv;
  csv.git_revision = SLIVERKIT_GIT_REVISION;
  csv.code_revision = SLIVERKIT_CODE_REVISION;
  csv.command = plan.command;
  SweepSummary summary;
  std::map<size_t, Row> rows;  // rank 0: every row so far, by run index
  std::string resumed_text;    // the run indices rank 0 resumed from the CSV, to every rank
  if (root) {
    std::error_code ec;
    fs::create_directories(o.out, ec);
    if (ec) throw io::InputError("--out " + o.out + ": " + ec.message());
    if (o.resume && fs::exists(csv_path)) rows = resumable_rows(read_csv(csv_path), plan, csv_path, csv.code_revision);
    for (const auto& [i, r] : rows) resumed_text += std::to_string(i) + ",";
    csv.rows.clear();
    for (const auto& [i, r] : rows) csv.rows.push_back(r);
    io::write_file_atomically(csv_path, format_csv(csv));
  }
  mpi.broadcast(resumed_text);
  std::set<size_t> resumed;
  for (const auto& s : split(resumed_text, ','))
    if (!s.empty()) resumed.insert(std::stoul(s));
  std::vector<size_t> todo;
  for (size_t i = 0; i < plan.runs.size(); ++i)
    if (!resumed.count(i)) todo.push_back(i);

  // Static sharding, two levels: the t-th run to do goes to rank t mod K, and the u-th run of
  // a rank to its local worker u mod J.  Each worker refines the point sets of its runs.
  const size_t nranks = static_cast<size_t>(mpi.size()), rank = static_cast<size_t>(mpi.rank());
  std::vector<std::vector<size_t>> of_rank(nranks);
  for (size_t t = 0; t < todo.size(); ++t) of_rank[t % nranks].push_back(todo[t]);
  const std::vector<size_t>& mine = of_rank[rank];
  const size_t jobs = std::max<size_t>(1, std::min(o.jobs ? o.jobs : default_jobs(mpi), mine.size()));
  std::vector<Worker> workers;
  for (size_t j = 0; j < jobs && j < mine.size(); ++j) {
    std::vector<size_t> share;
    for (size_t u = j; u < mine.size(); u += jobs) share.push_back(mine[u]);
    workers.push_back(spawn_worker(plan, std::move(share), jobs));
  }

  const size_t total = plan.runs.size();
  auto last_write = std::chrono::steady_clock::now();
  const auto store = [&](const std::string& line) {  // rank 0: one finished run
    const size_t tab = line.find('\t');
    if (tab == std::string::npos) throw std::runtime_error("sigma0: malformed row line from a worker");
    const size_t idx = std::stoul(line.substr(0, tab));
    std::string text = line.substr(tab + 1);
    if (!text.empty() && text.back() == '\n') text.pop_back();
    const auto cells = split(text, ',');
    if (idx >= total || cells.size() != kColumns.size() || rows.count(idx))
      throw std::runtime_error("sigma0: bad or duplicate row " + std::to_string(idx) + " from a worker");
    Row r;
    for (size_t c = 0; c < kColumns.size(); ++c) r[kColumns[c]] = cells[c];
    rows.emplace(idx, r);
    if (!o.quiet)
      std::cerr << "sigma0: " << rows.size() << "/" << total << " rho0 " << r["rho0_target"] << " n " << r["n"] << " ("
                << r["vertices"] << " vertices) seed " << r["seed"] << " omega0 " << r["omega0"] << " " << r["order"]
                << " " << r["criterion"] << ": " << (r["status"] == "ok" ? "sigma0 " + r["min_sigma_after"] : r["status"])
                << " [" << fmt("%.0f", since(t_all)) << " s]" << std::endl;
    if (since(last_write) >= 2.0) {  // the finished rows survive an interruption (--resume)
      csv.rows.clear();
      for (const auto& [i, row] : rows) csv.rows.push_back(row);
      io::write_file_atomically(csv_path, format_csv(csv));
      last_write = std::chrono::steady_clock::now();
    }
  };
  const auto deliver = [&](const std::string& line) { root ? store(line) : mpi.send_to_root(line); };

  // Rank 0 runs until it has every row and every other rank's end marker (an empty line,
  // sent synchronously after that rank's last row; MPI keeps the order of one sender's lines).
  size_t open = workers.size(), ranks_done = 1;
  while (open > 0 || (root && (rows.size() < total || ranks_done < nranks))) {
    std::vector<pollfd> pfds;
    std::vector<Worker*> polled;
    for (auto& w : workers)
      if (w.fd >= 0) pfds.push_back({w.fd, POLLIN, 0}), polled.push_back(&w);
    const int timeout_ms = nranks > 1 || pfds.empty() ? 20 : -1;
    const int ready = poll(pfds.data(), pfds.size(), timeout_ms);
    if (ready < 0 && errno != EINTR) throw std::runtime_error("poll() failed");
    for (size_t i = 0; ready > 0 && i < pfds.size(); ++i) {
      if (!(pfds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Worker& w = *polled[i];
      char buf[65536];
      const ssize_t got = read(w.fd, buf, sizeof buf);
      if (got < 0 && errno == EINTR) continue;
      if (got > 0) {
        w.buffer.append(buf, static_cast<size_t>(got));
        for (size_t nl; (nl = w.buffer.find('\n')) != std::string::npos;) {
          const std::string line = w.buffer.substr(0, nl + 1);
          w.buffer.erase(0, nl + 1);
          w.received.insert(std::stoul(line.substr(0, line.find('\t'))));
          deliver(line);
        }
        continue;
      }
      // The worker is done (or died): every run of its share not received is a failed row.
      close(w.fd);
      w.fd = -1;
      --open;
      int status = 0;
      waitpid(w.pid, &status, 0);
      const std::string why = WIFSIGNALED(status) ? "crashed with signal " + std::to_string(WTERMSIG(status))
                                                  : "exited with code " + std::to_string(WEXITSTATUS(status));
      for (const size_t idx : w.runs)
        if (!w.received.count(idx)) {
          Row r = key_row(plan, plan.runs[idx]);
          r["status"] = sanitize("failed:the worker process " + why + " (refinement or bookkeeping) before this run");
          deliver(std::to_string(idx) + "\t" + csv_line(r));
        }
    }
    if (root) {
      std::string line;
      while (mpi.try_receive(line)) line.empty() ? void(++ranks_done) : store(line);
    }
  }
  mpi.done_to_root();
  if (root) {
    csv.rows.clear();
    for (const auto& [i, r] : rows) csv.rows.push_back(r);
    io::write_file_atomically(csv_path, format_csv(csv));
    write_report(o.out, csv);
    summary.root = true;
    summary.runs = csv.rows.size();
    for (const auto& r : csv.rows) summary.failed += r.at("status") != "ok";
    summary.resumed = resumed.size();
    summary.ranks = nranks;
    summary.jobs = jobs;
    summary.seconds = since(t_all);
    summary.csv_path = csv_path;
  }
  return summary;
}

}  // namespace

SweepSummary run_sweep(const Plan& plan) {
  sigma0_mpi::Session mpi;
  if (mpi.size() == 1) return sweep(plan, mpi);
  try {
    return sweep(plan, mpi);
  } catch (const std::exception& e) {  // one rank's error must not leave the others waiting
    std::cerr << "sliverkit: error: rank " << mpi.rank() << ": " << e.what() << std::endl;
    mpi.abort(2);
    throw;
  }
}

}  // namespace sliverkit::studies::sigma0
