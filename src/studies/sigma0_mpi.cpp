// SPDX-License-Identifier: MIT
// The only translation unit that includes <mpi.h> (sigma0_mpi.hpp).  Built with MPI when
// CMake found it (SLIVERKIT_HAVE_MPI, set for this file alone); otherwise the same interface
// is one rank.
#include "studies/sigma0_mpi.hpp"

#include "io/atomic_file.hpp"

#ifdef SLIVERKIT_HAVE_MPI
#define OMPI_SKIP_MPICXX 1   // the C API only
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace sliverkit::studies::sigma0_mpi {
namespace {

/// Variables set by Open MPI's mpirun (OMPI_COMM_WORLD_*), PMIx launchers (srun --mpi=pmix,
/// prterun: PMIX_RANK) and PMI-1/2 launchers (MPICH's hydra, srun --mpi=pmi2: PMI_*).
constexpr const char* kLauncherVariables[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"};

#ifdef SLIVERKIT_HAVE_MPI
constexpr int kLineTag = 8;  // issue 8
#endif

}  // namespace

bool compiled_in() {
#ifdef SLIVERKIT_HAVE_MPI
  return true;
#else
  return false;
#endif
}

std::string launcher() {
  for (const char* v : kLauncherVariables)
    if (const char* s = std::getenv(v)) return std::string(v) + "=" + s;
  return "";
}

Session::Session() {
  if (launcher().empty()) return;  // not started by a launcher: one process, MPI untouched
#ifdef SLIVERKIT_HAVE_MPI
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) MPI_Init(nullptr, nullptr);
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &local_size_);
  MPI_Comm_free(&node);
#else
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* s = std::getenv(v); s && std::atoi(s) > 1)
      throw io::InputError(std::string("sigma0: started by an MPI launcher (") + v + "=" + s +
                       ") but this sliverkit was built without MPI (install libopenmpi-dev and re-run cmake)");
#endif
}

Session::~Session() {
#ifdef SLIVERKIT_HAVE_MPI
  if (!active_) return;
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
#endif
}

void Session::broadcast(std::string& text) const {
#ifdef SLIVERKIT_HAVE_MPI
  if (!active_ || size_ == 1) return;
  unsigned long long n = text.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  text.resize(n);
  for (unsigned long long off = 0; off < n;) {  // in chunks: MPI counts are int
    const int chunk = static_cast<int>(std::min<unsigned long long>(n - off, 1u << 30));
    MPI_Bcast(&text[off], chunk, MPI_CHAR, 0, MPI_COMM_WORLD);
    off += chunk;
  }
#else
  (void)text;
#endif
}

void Session::send_to_root(const std::string& line) const {
#ifdef SLIVERKIT_HAVE_MPI
  if (!active_ || rank_ == 0) return;
  MPI_Send(line.data(), static_cast<int>(line.size()), MPI_CHAR, 0, kLineTag, MPI_COMM_WORLD);
#else
  (void)line;
#endif
}

bool Session::try_receive(std::string& line) const {
#ifdef SLIVERKIT_HAVE_MPI
  if (!active_ || size_ == 1) return false;
  int flag = 0;
  MPI_Status st;
  MPI_Iprobe(MPI_ANY_SOURCE, kLineTag, MPI_COMM_WORLD, &flag, &st);
  if (!flag) return false;
  int count = 0;
  MPI_Get_count(&st, MPI_CHAR, &count);
  std::vector<char> buf(static_cast<size_t>(count) + 1);
  MPI_Recv(buf.data(), count, MPI_CHAR, st.MPI_SOURCE, kLineTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  line.assign(buf.data(), static_cast<size_t>(count));
  return true;
#else
  (void)line;
  return false;
#endif
}

void Session::done_to_root() const {
#ifdef SLIVERKIT_HAVE_MPI
  if (!active_ || rank_ == 0) return;
  char none = 0;
  MPI_Ssend(&none, 0, MPI_CHAR, 0, kLineTag, MPI_COMM_WORLD);
#endif
}

void Session::abort(int code) const {
#ifdef SLIVERKIT_HAVE_MPI
  if (active_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
#else
  (void)code;
#endif
}

}  // namespace sliverkit::studies::sigma0_mpi
