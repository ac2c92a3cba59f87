// SPDX-License-Identifier: MIT
// Bad input, and output files that are never half-written: the two contracts every command
// keeps (a one-line error naming the problem, exit 2; an output file appears whole or not at all).
#pragma once
#include <stdexcept>
#include <string>

namespace sliverkit::io {

/// Any bad input (malformed file, NaN, degenerate geometry, parameter out of range, failed
/// exact validation of a result).  The command prints "sliverkit: error: <what>" on one line
/// and exits with code 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Writes `content` to `path` atomically: a temporary beside it, then rename, so a failed
/// run never leaves a half-written file.  Throws InputError if the directory is unwritable.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace sliverkit::io
