// SPDX-License-Identifier: MIT
// A file's format chosen by the extension of its name (point files .pts/.xyz, meshes
// .mesh/.vtu, plots .png): case-sensitive, and a name that is only the extension ("xyz",
// ".vtu") has none.  The formats of a kind are one table of {format, ".ext"} rows
// (geometry/enum_names.hpp), so the extension of a format is written once.
#pragma once
#include "geometry/enum_names.hpp"

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace sliverkit::io {

/// A file name whose extension names no format of its kind (format_from_extension below).
struct FileExtensionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Does `path` end in `extension` (".png") after at least one other character?
inline bool has_extension(const std::string& path, const std::string& extension) {
  const size_t n = extension.size();
  return path.size() > n && path.compare(path.size() - n, n, extension) == 0;
}

/// The format of the first row of `extensions` whose extension ends `path`; otherwise throws
/// Error("<where>: unknown <kind> file extension (use .a, .b or .c)"), the extensions in the
/// table's order (`where` is the path, or "path:0" for errors that name a file and line).
template <class Error, class Format, std::size_t N>
Format format_from_extension(const std::array<geometry::EnumName<Format>, N>& extensions, const std::string& path,
                             const std::string& where, const std::string& kind) {
  std::string known;
  for (std::size_t i = 0; i < N; ++i) {
    if (has_extension(path, extensions[i].name)) return extensions[i].value;
    known += std::string(i == 0 ? "" : i + 1 == N ? " or " : ", ") + extensions[i].name;
  }
  throw Error(where + ": unknown " + kind + " file extension (use " + known + ")");
}

}  // namespace sliverkit::io
