// SPDX-License-Identifier: MIT
// Point sets S0 in [0,1)^3 on disk, read back bit-exactly.  Two formats, chosen by the
// file name's extension:
//  - `.pts` (native): a header line "sliverkit-points 1 <count>", then one point per line,
//    three C99 hexadecimal floats ("%a": 0x1.8p-1), so every double is written exactly;
//  - `.xyz` (plain): one point per line, three decimals with 17 significant digits (enough
//    for any double to round-trip through a correctly rounded reader: glibc's strtod,
//    CGAL's and most tools' point readers).  Blank lines and '#' comment lines are skipped;
//    an optional first line holding a single integer is the point count (CGAL writes one).
// Readers reject malformed input with a PointFileError whose message names the file and
// line ("p.xyz:17: ..."): wrong counts, text in numbers, NaN/Inf, coordinates outside
// [0, 1), duplicate points.  Writers return the file's content as a string; the caller writes
// it atomically (cli::write_file_atomically), so a failed run never leaves a partial file.
#pragma once
#include "geometry/vec3.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace sliverkit::io {

/// A malformed point file; what() is one line "<file>:<line>: <problem>" (line 0 when the
/// problem concerns the whole file, e.g. it cannot be opened).
struct PointFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class PointFormat { pts, xyz };

/// The format selected by the extension of `path` (".pts" or ".xyz", case-sensitive);
/// throws PointFileError for any other extension.
PointFormat point_format_from_path(const std::string& path);

/// Content of a point file in `format`.  Does not validate the points (a writer writes
/// what it is given); `read_points` of the result returns the same doubles bit for bit.
std::string format_points(const std::vector<geometry::Vec3<double>>& points, PointFormat format);

/// Parses the content of a point file; `name` is the file name used in error messages.
std::vector<geometry::Vec3<double>> parse_points(const std::string& text, const std::string& name,
                                                 PointFormat format);

/// Reads and validates the point file at `path` (format from the extension).
std::vector<geometry::Vec3<double>> read_points(const std::string& path);

/// A weights file (`sliverkit exude --weights`, `sliverkit mesh`'s X.weights): the line
/// "sliverkit-weights 1 N", then N weights as C99 hex floats, one per line (bit-exact).
std::string format_weights(const std::vector<double>& weights);

/// Parses the content of a weights file (`name` in messages): the header
/// "sliverkit-weights 1 N", then N lines of one number each (hex floats as written, or any
/// decimal strtod reads, correctly rounded), then only blank lines.  Any finite double is a
/// weight here (which weights are admissible is the Weight Property's business, elsewhere).
/// PointFileError "<name>:<line>: ..." on a bad header, a wrong count, a blank line or text
/// in the list, NaN, an infinity or a number too large for a double.
std::vector<double> parse_weights(const std::string& text, const std::string& name);

/// Reads the weights file at `path`; PointFileError "<path>:0: ..." when it cannot be opened.
std::vector<double> read_weights(const std::string& path);

}  // namespace sliverkit::io
