// SPDX-License-Identifier: MIT
// The MPI side of `sliverkit sigma0` (issue 8, item 5), behind a small interface so that
// <mpi.h> is included by one translation unit only (sigma0_mpi.cpp).  MPI is optional at
// build time (CMake's find_package(MPI COMPONENTS CXX) defines SLIVERKIT_HAVE_MPI for that
// file alone); without it, or when the process was not started by an MPI launcher (mpirun,
// mpiexec, srun), a Session is one rank and MPI is never touched.
#pragma once
#include <string>

namespace sliverkit::studies::sigma0_mpi {

/// True when this sliverkit was built with MPI.
bool compiled_in();

/// "OMPI_COMM_WORLD_SIZE=2" (or PMIX_RANK / PMI_SIZE / PMI_RANK ...): the environment
/// variable by which an MPI launcher announced itself; empty when there is none.
std::string launcher();

/// One MPI session for the duration of a sweep: MPI_Init in the constructor when started by
/// a launcher, MPI_Finalize in the destructor.  Throws InputError when started by a launcher
/// with more than one process but built without MPI (every process would run the whole
/// sweep and write the same files).
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Ranks on this node (MPI_COMM_TYPE_SHARED), for the default number of local jobs.
  int local_size() const { return local_size_; }

  /// Rank 0's text to every rank (collective).
  void broadcast(std::string& text) const;
  /// A finished run's line, from a rank != 0 to rank 0 (small, eager).
  void send_to_root(const std::string& line) const;
  /// From a rank != 0 after its last line: an empty line, sent synchronously (returns once
  /// rank 0 has received it), so that no rank waits in a busy-polling MPI collective while
  /// the others still work (on a shared machine that spinning would take their CPU).
  void done_to_root() const;
  /// On rank 0: one pending line from any rank, without blocking; false when there is none.
  bool try_receive(std::string& line) const;
  /// MPI_Abort(code) on a multi-rank session (an error on one rank must not leave the
  /// others waiting); returns on a one-rank session.
  void abort(int code) const;

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1, local_size_ = 1;
};

}  // namespace sliverkit::studies::sigma0_mpi
