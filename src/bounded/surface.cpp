// SPDX-License-Identifier: MIT
// The only translation unit with CGAL's surface readers and Polygon_mesh_processing's checks
// (the isotropic remeshing of `mesh --remesh` is in remesh.cpp).
#include "bounded/surface.hpp"
#include "io/parse_number.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/PLY/PLY_reader.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>

namespace sliverkit::bounded {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using SM = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

std::string xyz(const Vec3<double>& p) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return os.str();
}

SM to_surface_mesh(const Surface& s) {
  std::vector<Point> pts;
  pts.reserve(s.points.size());
  for (const auto& p : s.points) pts.emplace_back(p.x, p.y, p.z);
  std::vector<std::vector<std::size_t>> polys;
  polys.reserve(s.triangles.size());
  for (const auto& t : s.triangles) polys.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  SM sm;
  PMP::polygon_soup_to_polygon_mesh(pts, polys, sm);
  return sm;
}

int find(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

/// The names of a surface's elements in messages: "point 7", "triangle 12", and, when the
/// lines they were read from are known, the error's "<path>:<line>: " prefix (the first
/// element named) and " (line L)" after every other element named.
struct Names {
  const SourceLines* lines;
  long first_line = 0;  // the line of the first element named, for the prefix

  std::string element(const char* kind, long i, const std::vector<long>* at) {
    std::string s = std::string(kind) + " " + std::to_string(i);
    if (!lines || !at || i < 0 || static_cast<size_t>(i) >= at->size()) return s;
    const long l = (*at)[static_cast<size_t>(i)];
    if (first_line == 0) {
      first_line = l;
      return s;
    }
    return s + " (line " + std::to_string(l) + ")";
  }
  std::string point(long i) { return element("point", i, lines ? &lines->point_lines : nullptr); }
  std::string triangle(long i) { return element("triangle", i, lines ? &lines->triangle_lines : nullptr); }
  /// The SurfaceError of `what`, prefixed with the path and the first named element's line.
  SurfaceError error(const std::string& what) const {
    if (!lines || first_line == 0) return SurfaceError(what);
    return SurfaceError(lines->path + ":" + std::to_string(first_line) + ": " + what);
  }
};

/// The combinatorial checks: indices, degenerate faces, closedness, edge manifoldness,
/// orientation consistency, vertex manifoldness.  Throws SurfaceError (naming lines when known).
void check_combinatorics(const Surface& s, const SourceLines* lines) {
  const int n = static_cast<int>(s.points.size());
  if (s.triangles.empty()) throw SurfaceError("the surface has no triangles");
  for (int i = 0; i < n; ++i) {
    const auto& p = s.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      Names m{lines};
      throw m.error(m.point(i) + " has a non-finite coordinate");
    }
  }
  {  // duplicate points
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    const auto key = [&](int i) { return std::make_tuple(s.points[i].x, s.points[i].y, s.points[i].z); };
    std::sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
    for (int i = 1; i < n; ++i)
      if (key(order[i]) == key(order[i - 1])) {
        Names m{lines};  // a before b: the first named gives the line of the prefix
        const std::string a = m.point(std::min(order[i], order[i - 1]));
        const std::string b = m.point(std::max(order[i], order[i - 1]));
        throw m.error(a + " and " + b + " coincide at " + xyz(s.points[order[i]]));
      }
  }
  std::vector<char> used(n, 0);
  for (size_t f = 0; f < s.triangles.size(); ++f) {
    const auto& t = s.triangles[f];
    for (int v : t) {
      if (v < 0 || v >= n) {
        Names m{lines};
        throw m.error(m.triangle(static_cast<long>(f)) + " has a vertex index out of range");
      }
      used[v] = 1;
    }
    const auto& a = s.points[t[0]];
    const auto& b = s.points[t[1]];
    const auto& c = s.points[t[2]];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
        CGAL::collinear(Point(a.x, a.y, a.z), Point(b.x, b.y, b.z), Point(c.x, c.y, c.z))) {
      Names m{lines};
      throw m.error(m.triangle(static_cast<long>(f)) + " is degenerate (its vertices are collinear)");
    }
  }
  for (int i = 0; i < n; ++i)
    if (!used[i]) {
      Names m{lines};
      throw m.error(m.point(i) + " is not a vertex of any triangle");
    }
  // Each undirected edge must be used by exactly two triangles, in opposite directions.
  std::map<std::pair<int, int>, std::vector<std::pair<int, bool>>> edges;  // (min,max) -> (face, forward)
  for (size_t f = 0; f < s.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = s.triangles[f][k], b = s.triangles[f][(k + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back({static_cast<int>(f), a < b});
    }
  size_t border = 0;
  std::pair<int, int> border_example{-1, -1};
  int border_triangle = -1;
  for (const auto& [e, uses] : edges) {
    if (uses.size() == 1) {
      if (border++ == 0) border_example = e, border_triangle = uses[0].first;
    } else if (uses.size() > 2) {
      Names m{lines};
      const std::string t = m.triangle(uses[0].first);
      throw m.error("edge (" + std::to_string(e.first) + ", " + std::to_string(e.second) + ") is non-manifold: " +
                    std::to_string(uses.size()) + " triangles share it, e.g. " + t);
    } else if (uses[0].second == uses[1].second) {
      Names m{lines};
      const std::string a = m.triangle(uses[0].first);
      const std::string b = m.triangle(uses[1].first);
      throw m.error(a + " and " + b + " are inconsistently oriented across edge (" + std::to_string(e.first) + ", " +
                    std::to_string(e.second) + ")");
    }
  }
  if (border > 0) {
    Names m{lines};
    const std::string t = m.triangle(border_triangle);
    throw m.error("the surface is not closed: " + std::to_string(border) + " border edges, e.g. (" +
                  std::to_string(border_example.first) + ", " + std::to_string(border_example.second) + ") of " + t);
  }
  // Vertex manifoldness: the triangles around each vertex form one fan (connected through the
  // edges at that vertex).
  std::vector<std::vector<int>> around(n);
  for (size_t f = 0; f < s.triangles.size(); ++f)
    for (int v : s.triangles[f]) around[v].push_back(static_cast<int>(f));
  for (int v = 0; v < n; ++v) {
    const auto& fs = around[v];
    std::vector<int> parent(fs.size());
    std::iota(parent.begin(), parent.end(), 0);
    std::map<int, int> first_with;  // other vertex of an edge at v -> local face
    for (size_t i = 0; i < fs.size(); ++i)
      for (int w : s.triangles[fs[i]]) {
        if (w == v) continue;
        auto [it, fresh] = first_with.emplace(w, static_cast<int>(i));
        if (!fresh) parent[find(parent, static_cast<int>(i))] = find(parent, it->second);
      }
    int fans = 0;
    for (size_t i = 0; i < fs.size(); ++i) fans += find(parent, static_cast<int>(i)) == static_cast<int>(i);
    if (fans != 1) {
      Names m{lines};
      throw m.error(m.element("vertex", v, lines ? &lines->point_lines : nullptr) + " is non-manifold: " +
                    std::to_string(fans) + " fans of triangles meet there");
    }
  }
}

/// The kit's reader of ASCII OFF (read_surface's .off; surface.hpp states the grammar).
/// CGAL 5.5's OFF reader is not used: fuzzing it through read_surface (tests/fuzz) found a
/// 30-byte file announcing 10^9 vertices (it resizes its vectors to the header's counts
/// before reading, and its header's halfedge estimate int(2.1 * (V + F + 10)) overflows),
/// casts of out-of-range doubles to indices, and colour entries read past the end of a line's
/// numbers.  This reader is strict: what it accepts, CGAL's reads the same way (the fuzz
/// oracle checks it).  Errors: "<path>:<line>: <problem>".
class OffReader {
 public:
  OffReader(const std::string& path, const std::string& text) : path_(path), text_(text) {}

  void read(std::vector<Vec3<double>>& points, std::vector<Triangle>& triangles, SourceLines& lines) {
    lines.path = path_;
    if (!next_line()) fail(1, "empty file, expected 'OFF'");
    // COFF (a colour on each vertex line: r g b [a], numbers, ignored) is common in CGAL's own
    // demo data (cactus.off, dino.off); the other variants are refused by name.
    const bool coloured = tok_[0] == "COFF";
    if (tok_[0] != "OFF" && !coloured) {
      static const char* variants[] = {"NOFF", "CNOFF", "STOFF", "4OFF", "nOFF", "SKEL"};
      for (const char* v : variants)
        if (tok_[0] == v)
          fail(line_, std::string("the OFF variant '") + v + "' is not supported (plain ASCII OFF: 'OFF', then 'V F E')");
      fail(line_, "expected 'OFF', found " + io::quoted_text(tok_[0]));
    }
    std::vector<std::string> counts(tok_.begin() + 1, tok_.end());
    if (counts.empty()) {
      if (!next_line()) fail(line_, "the file ends before the counts 'V F E'");
      counts = tok_;
    }
    if (counts[0] == "BINARY") fail(line_, "binary OFF is not supported (plain ASCII OFF only)");
    if (counts.size() != 3) fail(line_, "expected the counts 'V F E', found " + std::to_string(counts.size()) + " fields");
    const long long nv = integer(counts[0], "vertex count");
    const long long nf = integer(counts[1], "face count");
    integer(counts[2], "edge count");
    // Each vertex and face is a line of its own: no more is reserved than the file has lines.
    // (pos_ is one past the end when the counts' line ended the file without a '\n'.)
    const auto from = text_.begin() + static_cast<long>(std::min(pos_, text_.size()));
    const long long lines_left = static_cast<long long>(std::count(from, text_.end(), '\n')) + 1;
    points.reserve(static_cast<size_t>(std::min(nv, lines_left)));
    for (long long i = 0; i < nv; ++i) {
      if (!next_line()) fail(line_, "the file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
      if (!coloured && tok_.size() != 3)
        fail(line_, "vertex " + std::to_string(i) + ": expected 3 coordinates, found " + std::to_string(tok_.size()));
      if (coloured && tok_.size() != 6 && tok_.size() != 7)
        fail(line_, "vertex " + std::to_string(i) + ": expected 3 coordinates and a colour (3 or 4 numbers), found " +
                        std::to_string(tok_.size()) + " fields");
      points.push_back({coordinate(tok_[0]), coordinate(tok_[1]), coordinate(tok_[2])});
      lines.point_lines.push_back(line_);
      if (coloured) colour(3);  // checked, ignored
    }
    triangles.reserve(static_cast<size_t>(std::min(nf, lines_left)));
    for (long long f = 0; f < nf; ++f) {
      if (!next_line()) fail(line_, "the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
      const long long n = integer(tok_[0], "face size");
      if (n != 3) fail(line_, "face " + std::to_string(f) + " has " + tok_[0] + " vertices (triangle meshes only)");
      if (tok_.size() < 4) fail(line_, "face " + std::to_string(f) + ": expected 3 vertex indices, found " + std::to_string(tok_.size() - 1));
      Triangle t;
      for (int k = 0; k < 3; ++k) {
        const long long v = integer(tok_[1 + k], "vertex index");
        if (v >= nv) fail(line_, "face " + std::to_string(f) + ": vertex index " + tok_[1 + k] + " is out of range (" + std::to_string(nv) + " vertices)");
        t[k] = static_cast<int>(v);
      }
      // Trailing numbers: in OFF ignored (by CGAL's reader too); in COFF a face colour, which
      // CGAL's reader reads: 3 or 4 numbers (1 would be a colour-map index, 2 are read past).
      const size_t extra = tok_.size() - 4;
      if (coloured && extra != 0 && extra != 3 && extra != 4)
        fail(line_, "face " + std::to_string(f) + ": expected a colour of 3 or 4 numbers after the indices, found " +
                        std::to_string(extra));
      if (coloured && extra > 0)
        colour(4);
      else
        for (size_t k = 4; k < tok_.size(); ++k) coordinate(tok_[k]);  // numbers, ignored
      triangles.push_back(t);
      lines.triangle_lines.push_back(line_);
    }
    if (next_line()) fail(line_, "more than the header's " + std::to_string(nf) + " faces");
  }

 private:
  [[noreturn]] void fail(long line, const std::string& what) const {
    throw SurfaceError(path_ + ":" + std::to_string(line) + ": " + what);
  }

  static bool space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

  /// The tokens of the next line holding any (a '#' token starts a comment to the end of the
  /// line; a '#' inside a token is an error); false at the end of the file.
  bool next_line() {
    while (pos_ < text_.size()) {
      const size_t end = std::min(text_.find('\n', pos_), text_.size());
      ++line_;
      tok_.clear();
      for (size_t i = pos_; i < end;) {
        while (i < end && space(text_[i])) ++i;
        const size_t b = i;
        while (i < end && !space(text_[i])) ++i;
        if (i == b) break;
        if (text_[b] == '#') break;
        tok_.emplace_back(text_, b, i - b);
        if (tok_.back().find('#') != std::string::npos) fail(line_, "'#' inside " + io::quoted_text(tok_.back()) + " (a comment starts after a space)");
      }
      pos_ = end + 1;
      if (!tok_.empty()) return true;
    }
    return false;
  }

  /// The colour r g b [a] at tok_[first...]: numbers, and r g b either all integers in
  /// [0, 255] or all in [0, 1], the two forms CGAL's OFF reader converts to bytes (anything
  /// else is an out-of-range float-to-byte conversion there, undefined behaviour: found by
  /// fuzz_surface_off's oracle, which reads every accepted file with CGAL's reader too).
  void colour(size_t first) const {
    double c[3];
    for (size_t k = first; k < tok_.size(); ++k) {
      const double v = coordinate(tok_[k]);
      if (k < first + 3) c[k - first] = v;
    }
    const bool bytes = std::all_of(c, c + 3, [](double v) { return std::floor(v) == v && v >= 0 && v <= 255; });
    const bool unit = std::all_of(c, c + 3, [](double v) { return v >= 0 && v <= 1; });
    if (!bytes && !unit)
      fail(line_, "the colour " + io::quoted_text(tok_[first]) + " " + io::quoted_text(tok_[first + 1]) + " " + io::quoted_text(tok_[first + 2]) +
                      " is neither three integers in [0, 255] nor three numbers in [0, 1]");
  }

  /// A non-negative decimal integer (digits only, below 2^31).
  long long integer(const std::string& t, const char* what) const {
    if (t.empty() || t.size() > 10 || t.find_first_not_of("0123456789") != std::string::npos)
      fail(line_, std::string("the ") + what + " is not a non-negative integer below 2^31: " + io::quoted_text(t));
    const long long v = std::stoll(t);
    if (v >= (1LL << 31)) fail(line_, std::string("the ") + what + " is not a non-negative integer below 2^31: " + io::quoted_text(t));
    return v;
  }

  /// A finite decimal number: [+-] digits [. digits] [e [+-] digits] (no hex, inf or nan),
  /// within the range of doubles (no overflow, no underflow), read correctly rounded.
  double coordinate(const std::string& t) const {
    size_t i = 0;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    const size_t int_begin = i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i;
    size_t digits = i - int_begin;
    if (i < t.size() && t[i] == '.') {
      const size_t frac_begin = ++i;
      while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i;
      digits += i - frac_begin;
    }
    bool ok = digits > 0;
    if (ok && i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
      ++i;
      if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
      const size_t exp_begin = i;
      while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i;
      ok = i > exp_begin;
    }
    if (!ok || i != t.size()) fail(line_, "not a decimal number: " + io::quoted_text(t));
    errno = 0;
    const double v = std::strtod(t.c_str(), nullptr);
    // Overflow is an error; underflow is not (strtod's ERANGE with a subnormal or zero result
    // is the correctly rounded value: a vertex one ulp from the plane z = 0 is at 5e-324).
    if (!std::isfinite(v)) fail(line_, "the number " + io::quoted_text(t) + " is outside the range of doubles");
    return v;
  }

  const std::string& path_;
  const std::string& text_;
  size_t pos_ = 0;
  long line_ = 0;
  std::vector<std::string> tok_;
};

/// The guard in front of CGAL 5.5's PLY reader (read_surface's .ply).  Reading its code
/// (CGAL/IO/PLY.h, PLY/PLY_reader.h) for what fuzzing read_surface would hit: a 'property'
/// line before any 'element' calls back() on an empty vector; a list's size is read from the
/// file and the list resized to it before its entries are read (a 4-byte count of 2^31 on a
/// 200-byte file: 8 GB, then 2^31 failing reads), and at the end of the file the size is an
/// uninitialised variable; an element's count ('element face 10^18' with no property) is looped
/// over with nothing to read; a vertex property x, y or z that is not float or double, or a
/// colour or halfedge property of an unexpected type, is a null pointer dereferenced.  This
/// reads the header as CGAL does and walks the body with CGAL's own value reader, rejecting
/// those inputs (each of which CGAL's reader also fails on, when it does not crash) with a
/// message; "" when CGAL may read the file.
class PlyGuard {
 public:
  explicit PlyGuard(const std::string& text) : in_(text), size_(text.size()) {}

  std::string hazard() {
    const bool read = header();
    if (orphan_) return problem_;  // CGAL's header reader has already failed on it
    if (!read) return "";          // CGAL's header reader rejects the file: nothing to guard
    if (!end_header_) return "no 'end_header' line";
    if (!types_ok()) return problem_;
    const Probe probe(format_);
    for (const auto& e : elements_) {
      if (e.number > remaining())
        return "element '" + e.name + "' announces " + std::to_string(e.number) + " items, more than the " +
               std::to_string(remaining()) + " bytes after them";
      for (std::size_t j = 0; j < e.number; ++j)
        for (const auto& p : e.props) {
          if (p.list) {
            const std::size_t n = read_size(probe, p.size);
            if (in_.fail()) return "the file ends or is malformed inside element '" + e.name + "' (item " + std::to_string(j) + ")";
            if (n > remaining())
              return "element '" + e.name + "' item " + std::to_string(j) + " has a list of " + std::to_string(n) +
                     " entries, more than the " + std::to_string(remaining()) + " bytes after it";
            for (std::size_t i = 0; i < n && !in_.fail(); ++i) skip(probe, p.value);
          } else {
            skip(probe, p.value);
          }
          if (in_.fail()) return "the file ends or is malformed inside element '" + e.name + "' (item " + std::to_string(j) + ")";
        }
    }
    return "";
  }

 private:
  enum class Kind { int8, uint8, int16, uint16, int32, uint32, float32, float64, none };
  struct Property {
    std::string name;
    bool list = false;
    Kind size = Kind::none, value = Kind::none;
  };
  struct Element {
    std::string name;
    std::size_t number = 0;
    std::vector<Property> props;
  };
  /// CGAL's reader of one value (PLY_read_number::read<T>: ASCII through >>, chars through
  /// short, floats through CGAL's iformat; binary with the file's byte order).
  struct Probe : CGAL::IO::internal::PLY_read_number {
    explicit Probe(std::size_t format) : PLY_read_number("", format) {}
    void get(std::istream&) const override {}
    template <class T>
    T value(std::istream& s) const {
      return this->template read<T>(s);
    }
  };

  static Kind kind(const std::string& t) {
    if (t == "char" || t == "int8") return Kind::int8;
    if (t == "uchar" || t == "uint8") return Kind::uint8;
    if (t == "short" || t == "int16") return Kind::int16;
    if (t == "ushort" || t == "uint16") return Kind::uint16;
    if (t == "int" || t == "int32") return Kind::int32;
    if (t == "uint" || t == "uint32") return Kind::uint32;
    if (t == "float" || t == "float32") return Kind::float32;
    if (t == "double" || t == "float64") return Kind::float64;
    return Kind::none;
  }

  std::size_t remaining() {
    const auto at = in_.tellg();
    return at < 0 ? 0 : size_ - static_cast<std::size_t>(at);
  }

  /// PLY_reader::init, line for line: false where it returns false.
  bool header() {
    std::string line;
    std::size_t number = 0;
    while (std::getline(in_, line)) {
      std::istringstream iss(line);
      ++number;
      if (number == 1) {
        std::string signature;
        if (!(iss >> signature) || signature != "ply") return false;
      } else if (number == 2) {
        std::string tag, format, version;
        if (!(iss >> tag >> format >> version)) return false;
        if (format == "ascii") format_ = 0;
        else if (format == "binary_little_endian") format_ = 1;
        else if (format == "binary_big_endian") format_ = 2;
        else return false;
      } else {
        std::string keyword;
        if (!(iss >> keyword)) return false;
        if (keyword == "property") {
          std::string type, name;
          if (!(iss >> type >> name)) return false;
          Property p;
          if (type == "list") {
            std::string index_type;
            p.list = true;
            p.size = kind(name);
            name.clear();
            if (!(iss >> index_type >> name)) return false;
            p.value = kind(index_type);
            if (p.size == Kind::float32 || p.size == Kind::float64 || p.size == Kind::none || p.value == Kind::none)
              continue;  // CGAL skips the property
          } else {
            p.value = kind(type);
            if (p.value == Kind::none) continue;  // CGAL skips the property
          }
          p.name = name;
          if (elements_.empty()) {
            orphan_ = true;
            problem_ = "a 'property' line before any 'element' line";
            return true;
          }
          elements_.back().props.push_back(p);
        } else if (keyword == "element") {
          std::string type;
          std::size_t n = 0;
          if (!(iss >> type >> n)) return false;
          elements_.push_back({io::printable_text(type), n, {}});
        } else if (keyword == "end_header") {
          end_header_ = true;
          break;
        }
      }
    }
    return true;
  }

  static const Property* first(const Element& e, const std::string& name) {
    for (const auto& p : e.props)
      if (p.name == name) return &p;
    return nullptr;
  }

  static bool scalar(const Property* p, Kind k) { return p && !p->list && p->value == k; }

  /// The properties read_PLY assigns through a cast that must not fail: colours (uchar) when
  /// the element has them, a vertex's x, y, z (float or double), a halfedge's source and
  /// target (uint).
  bool types_ok() {
    for (const auto& e : elements_) {
      const auto wrong = [&](const std::string& name, const char* type) {
        problem_ = "element '" + e.name + "': property '" + io::printable_text(name) + "' must be " + type;
        return false;
      };
      const bool vertex = e.name == "vertex" || e.name == "vertices", face = e.name == "face" || e.name == "faces";
      if (vertex || face) {
        const auto u8 = [&](const char* n) { return scalar(first(e, n), Kind::uint8); };
        if ((u8("red") || u8("r")) && (u8("green") || u8("g")) && (u8("blue") || u8("b"))) {
          // Named arrays, not a conditional between two braced lists: the arrays behind those
          // die before the loop body runs (colored_tetra.ply of CGAL's data read freed names).
          static const char* const kFull[] = {"red", "green", "blue"};
          static const char* const kShort[] = {"r", "g", "b"};
          for (const char* n : u8("red") ? kFull : kShort)
            if (first(e, n) && !u8(n)) return wrong(n, "uchar");
        }
      }
      if (vertex)
        for (const char* n : {"x", "y", "z"})
          if (const Property* p = first(e, n); p && !scalar(p, Kind::float32) && !scalar(p, Kind::float64))
            return wrong(n, "float or double");
      if (e.name == "halfedge")
        for (const char* n : {"source", "target"})
          if (const Property* p = first(e, n); p && !scalar(p, Kind::uint32)) return wrong(n, "uint");
    }
    return true;
  }

  std::size_t read_size(const Probe& p, Kind k) {
    switch (k) {
      case Kind::int8: return static_cast<std::size_t>(p.value<boost::int8_t>(in_));
      case Kind::uint8: return static_cast<std::size_t>(p.value<boost::uint8_t>(in_));
      case Kind::int16: return static_cast<std::size_t>(p.value<boost::int16_t>(in_));
      case Kind::uint16: return static_cast<std::size_t>(p.value<boost::uint16_t>(in_));
      case Kind::int32: return static_cast<std::size_t>(p.value<boost::int32_t>(in_));
      case Kind::uint32: return static_cast<std::size_t>(p.value<boost::uint32_t>(in_));
      default: return 0;
    }
  }

  void skip(const Probe& p, Kind k) {
    switch (k) {
      case Kind::int8: p.value<boost::int8_t>(in_); break;
      case Kind::uint8: p.value<boost::uint8_t>(in_); break;
      case Kind::int16: p.value<boost::int16_t>(in_); break;
      case Kind::uint16: p.value<boost::uint16_t>(in_); break;
      case Kind::int32: p.value<boost::int32_t>(in_); break;
      case Kind::uint32: p.value<boost::uint32_t>(in_); break;
      case Kind::float32: p.value<float>(in_); break;
      case Kind::float64: p.value<double>(in_); break;
      case Kind::none: break;
    }
  }

  std::istringstream in_;
  std::size_t size_;
  std::size_t format_ = 0;
  bool end_header_ = false, orphan_ = false;
  std::string problem_;
  std::vector<Element> elements_;
};

}  // namespace

Surface check_surface(Surface s, const SourceLines* lines) {
  check_combinatorics(s, lines);
  SM sm = to_surface_mesh(s);
  if (num_faces(sm) != s.triangles.size()) throw SurfaceError("the triangles do not form a polygon mesh");
  std::vector<std::pair<SM::Face_index, SM::Face_index>> pairs;
  PMP::self_intersections(sm, std::back_inserter(pairs));
  if (!pairs.empty()) {
    const int f = static_cast<int>(std::min(pairs[0].first, pairs[0].second));
    const int g = static_cast<int>(std::max(pairs[0].first, pairs[0].second));
    Names m{lines};
    const std::string a = m.triangle(f);
    const std::string b = m.triangle(g);
    throw m.error("the surface intersects itself: " + std::to_string(pairs.size()) + " pairs of triangles, e.g. " +
                  a + " and " + b);
  }
  bool flipped = false;
  if (!PMP::does_bound_a_volume(sm)) {
    for (auto& t : s.triangles) std::swap(t[1], t[2]);
    if (!PMP::does_bound_a_volume(to_surface_mesh(s)))
      throw SurfaceError("the surface does not bound a volume (its components are not consistently oriented)");
    flipped = true;
  }
  if (sgn(six_volume(s)) < 0) {  // all faces inward: flip to outward
    for (auto& t : s.triangles) std::swap(t[1], t[2]);
    flipped = !flipped;
  }
  if (flipped) s.reoriented = true;
  return s;
}

Surface read_surface(const std::string& path) {
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t>> polys;
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != "off" && ext != "ply" && ext != "stl" && ext != "obj")
    throw SurfaceError("unsupported surface format '" + path + "' (use .off, .ply, .stl or .obj)");
  {
    std::ifstream probe(path);
    if (!probe) throw SurfaceError("cannot open surface file '" + path + "'");
  }
  Surface s;
  if (ext == "off") {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw SurfaceError("cannot read surface file '" + path + "'");
    const std::string content = text.str();
    SourceLines lines;
    OffReader(path, content).read(s.points, s.triangles, lines);
    return check_surface(std::move(s), &lines);
  }
  if (ext == "ply") {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const std::string problem = PlyGuard(text.str()).hazard();
    if (!problem.empty()) throw SurfaceError("cannot read surface file '" + path + "' (malformed ply: " + problem + ")");
  }
  bool ok = false;
  try {
    ok = CGAL::IO::read_polygon_soup(path, pts, polys, CGAL::parameters::verbose(false));
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok) throw SurfaceError("cannot read surface file '" + path + "' (malformed " + ext + ")");
  s.points.reserve(pts.size());
  for (const auto& p : pts) s.points.push_back({p.x(), p.y(), p.z()});
  for (size_t f = 0; f < polys.size(); ++f) {
    if (polys[f].size() != 3)
      throw SurfaceError("face " + std::to_string(f) + " has " + std::to_string(polys[f].size()) +
                         " vertices (triangle meshes only)");
    Triangle t;
    for (int k = 0; k < 3; ++k) {
      if (polys[f][k] >= pts.size()) throw SurfaceError("face " + std::to_string(f) + " has a vertex index out of range");
      t[k] = static_cast<int>(polys[f][k]);
    }
    s.triangles.push_back(t);
  }
  return check_surface(std::move(s));
}

Exact six_volume(const Surface& s) {
  Exact v = 0;
  for (const auto& t : s.triangles) {
    const Vec3<Exact> a{Exact(s.points[t[0]].x), Exact(s.points[t[0]].y), Exact(s.points[t[0]].z)};
    const Vec3<Exact> b{Exact(s.points[t[1]].x), Exact(s.points[t[1]].y), Exact(s.points[t[1]].z)};
    const Vec3<Exact> c{Exact(s.points[t[2]].x), Exact(s.points[t[2]].y), Exact(s.points[t[2]].z)};
    v += geometry::det3(a, b, c);
  }
  return v;
}

std::vector<int> side_of_surface(const Surface& s, const std::vector<Vec3<double>>& queries) {
  if (queries.empty()) return {};
  const SM sm = to_surface_mesh(s);
  const CGAL::Side_of_triangle_mesh<SM, K> side(sm);
  std::vector<int> out;
  out.reserve(queries.size());
  for (const auto& q : queries) {
    const CGAL::Bounded_side b = side(Point(q.x, q.y, q.z));
    out.push_back(b == CGAL::ON_BOUNDED_SIDE ? 1 : b == CGAL::ON_BOUNDARY ? 0 : -1);
  }
  return out;
}

std::string format_off(const Surface& s) {
  std::ostringstream os;
  os.precision(17);
  os << "OFF\n" << s.points.size() << " " << s.triangles.size() << " 0\n";
  for (const auto& p : s.points) os << p.x << " " << p.y << " " << p.z << "\n";
  for (const auto& t : s.triangles) os << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return os.str();
}

}  // namespace sliverkit::bounded
