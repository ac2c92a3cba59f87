// SPDX-License-Identifier: MIT
// What every fuzz target shares: the contract checks.  A violated contract (a message that is
// not one line, a round trip that changes a value, an exception of the wrong type) aborts with
// a message on stderr, which libFuzzer records as a crash and the replay test as a failure.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace sliverkit::fuzz {

[[noreturn]] inline void violated(const std::string& what) {
  std::fprintf(stderr, "fuzz: contract violated: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

inline void require(bool ok, const std::string& what) {
  if (!ok) violated(what);
}

inline std::string text_of(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// An error message a user can read in one terminal line: not empty, no line break, no other
/// control character, at most 1000 characters (long tokens are to be shortened).
inline bool one_line(const std::string& s) {
  if (s.empty() || s.size() > 1000) return false;
  for (char c : s)
    if (static_cast<unsigned char>(c) < 32 || c == 127) return false;
  return true;
}

inline void require_one_line(const std::string& message, const char* where) {
  if (!one_line(message)) violated(std::string(where) + ": the error message is not one line: '" + message + "'");
}

/// True when `message` starts with "<name>:<digits>: ".
inline bool names_file_and_line(const std::string& message, const std::string& name) {
  if (message.compare(0, name.size() + 1, name + ":") != 0) return false;
  size_t i = name.size() + 1, j = i;
  while (j < message.size() && message[j] >= '0' && message[j] <= '9') ++j;
  return j > i && message.compare(j, 2, ": ") == 0;
}

/// A file holding the input under the given file name, in a directory of this process's own
/// (a reader that takes a path gets one); rewritten for every input.
inline std::string write_input(const std::string& file_name, const uint8_t* data, size_t size) {
  struct Dir {
    std::string path;
    Dir() {
      path = (std::filesystem::temp_directory_path() / "sliverkit-fuzz-XXXXXX").string();
      if (!mkdtemp(path.data())) violated("cannot create a temporary directory");
    }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir;
  const std::string path = dir.path + "/" + file_name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) violated("cannot write " + path);
  return path;
}

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace sliverkit::fuzz
