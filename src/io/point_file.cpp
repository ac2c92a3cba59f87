// SPDX-License-Identifier: MIT
#include "io/point_file.hpp"

#include "io/file_extension.hpp"
#include "io/parse_number.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <numeric>
#include <sstream>

namespace sliverkit::io {
namespace {

constexpr const char* kMagic = "sliverkit-points";
constexpr const char* kVersion = "1";
constexpr const char* kWeightsMagic = "sliverkit-weights";

[[noreturn]] void fail(const std::string& name, long line, const std::string& what) {
  throw PointFileError(name + ":" + std::to_string(line) + ": " + what);
}

/// Splits a line into whitespace-separated tokens.
std::vector<std::string> tokens_of(const char* b, const char* e) {
  std::vector<std::string> out;
  while (b < e) {
    while (b < e && (*b == ' ' || *b == '\t' || *b == '\r' || *b == '\v' || *b == '\f')) ++b;
    const char* s = b;
    while (b < e && !(*b == ' ' || *b == '\t' || *b == '\r' || *b == '\v' || *b == '\f')) ++b;
    if (b > s) out.emplace_back(s, b);
  }
  return out;
}

/// The double written in `token` (decimal or C99 hexadecimal, correctly rounded by strtod);
/// rejects text, NaN and infinities.
double parse_coordinate(const std::string& token, const std::string& name, long line) {
  const char* s = token.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0') fail(name, line, "not a number: " + quoted_text(token));
  if (std::isnan(v)) fail(name, line, "NaN is not a coordinate: " + quoted_text(token));
  if (std::isinf(v)) fail(name, line, "infinite coordinate: " + quoted_text(token));
  return v;
}

/// Reads one point from the tokens of `line`; coordinates must lie in [0, 1).
geometry::Vec3<double> parse_point(const std::vector<std::string>& tok, const std::string& name,
                                   long line) {
  if (tok.size() != 3)
    fail(name, line, "expected 3 coordinates, found " + std::to_string(tok.size()));
  double c[3];
  static const char* axis = "xyz";
  for (int i = 0; i < 3; ++i) {
    c[i] = parse_coordinate(tok[i], name, line);
    if (!(c[i] >= 0.0 && c[i] < 1.0))
      fail(name, line, std::string(1, axis[i]) + " = " + quoted_text(tok[i]) +
                           " lies outside [0, 1) (points of S0 live in the unit cube)");
  }
  return {c[0], c[1], c[2]};
}

bool parse_count(const std::string& token, long& n) {
  if (token.empty() || token.size() > 12) return false;
  for (char ch : token)
    if (ch < '0' || ch > '9') return false;
  n = std::stol(token);
  return true;
}

struct Line {
  long number;
  const char* begin;
  const char* end;
};

/// Every line of the text with its 1-based number (a final line without '\n' included).
std::vector<Line> lines_of(const std::string& text) {
  std::vector<Line> lines;
  const char* p = text.data();
  const char* e = p + text.size();
  long n = 0;
  while (p < e) {
    const char* q = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(e - p)));
    if (!q) q = e;
    lines.push_back({++n, p, q});
    p = q + 1;
  }
  return lines;
}

/// Rejects duplicate points (equal as doubles, so -0 equals +0), naming both lines.
void check_duplicates(const std::vector<geometry::Vec3<double>>& pts, const std::vector<long>& line,
                      const std::string& name) {
  std::vector<size_t> order(pts.size());
  std::iota(order.begin(), order.end(), size_t{0});
  const auto less = [&](size_t a, size_t b) {
    const auto &p = pts[a], &q = pts[b];
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    if (p.z != q.z) return p.z < q.z;
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  // Report the duplicate with the smallest later line, so the message is deterministic.
  long worst_line = -1, first_line = -1;
  for (size_t k = 1; k < order.size(); ++k) {
    const auto &p = pts[order[k - 1]], &q = pts[order[k]];
    if (p.x == q.x && p.y == q.y && p.z == q.z) {
      // order[k - 1] < order[k] within a run of equal points; find the run's first.
      size_t j = k - 1;
      while (j > 0 && pts[order[j - 1]] == q) --j;
      const long later = line[order[k]];
      if (worst_line < 0 || later < worst_line) {
        worst_line = later;
        first_line = line[order[j]];
      }
    }
  }
  if (worst_line >= 0)
    fail(name, worst_line, "duplicate point (same coordinates as line " + std::to_string(first_line) + ")");
}

std::vector<geometry::Vec3<double>> parse_pts(const std::string& text, const std::string& name) {
  const auto lines = lines_of(text);
  if (lines.empty()) fail(name, 1, std::string("empty file, expected the header '") + kMagic + " 1 <count>'");
  const auto head = tokens_of(lines[0].begin, lines[0].end);
  long count = 0;
  if (head.size() != 3 || head[0] != kMagic || head[1] != kVersion || !parse_count(head[2], count))
    fail(name, 1, std::string("bad header, expected '") + kMagic + " 1 <count>'");
  std::vector<geometry::Vec3<double>> pts;
  std::vector<long> where;
  // One point per line: never reserve more than the file has lines (a header announcing
  // 10^12 points on a 60-byte file made this reserve 1.5 GB; found by tests/fuzz).
  pts.reserve(static_cast<size_t>(std::min<long>(count, static_cast<long>(lines.size()))));
  size_t k = 1;
  for (; k < lines.size() && static_cast<long>(pts.size()) < count; ++k) {
    const auto tok = tokens_of(lines[k].begin, lines[k].end);
    if (tok.empty()) fail(name, lines[k].number, "blank line inside the point list");
    pts.push_back(parse_point(tok, name, lines[k].number));
    where.push_back(lines[k].number);
  }
  if (static_cast<long>(pts.size()) < count)
    fail(name, lines.back().number,
         "the header announces " + std::to_string(count) + " points, the file ends after " +
             std::to_string(pts.size()));
  for (; k < lines.size(); ++k)
    if (!tokens_of(lines[k].begin, lines[k].end).empty())
      fail(name, lines[k].number,
           "more points than the header's count " + std::to_string(count));
  check_duplicates(pts, where, name);
  return pts;
}

std::vector<geometry::Vec3<double>> parse_xyz(const std::string& text, const std::string& name) {
  const auto lines = lines_of(text);
  std::vector<geometry::Vec3<double>> pts;
  std::vector<long> where;
  long count = -1, count_line = 0;
  bool first = true;
  for (const auto& l : lines) {
    const auto tok = tokens_of(l.begin, l.end);
    if (tok.empty() || tok[0][0] == '#') continue;
    long n = 0;
    if (first && tok.size() == 1 && parse_count(tok[0], n)) {
      count = n;
      count_line = l.number;
      first = false;
      continue;
    }
    first = false;
    pts.push_back(parse_point(tok, name, l.number));
    where.push_back(l.number);
  }
  if (pts.empty()) fail(name, lines.empty() ? 1 : lines.back().number, "no points");
  if (count >= 0 && count != static_cast<long>(pts.size()))
    fail(name, count_line,
         "the count line announces " + std::to_string(count) + " points, the file has " +
             std::to_string(pts.size()));
  check_duplicates(pts, where, name);
  return pts;
}

}  // namespace

PointFormat point_format_from_path(const std::string& path) {
  static constexpr std::array<geometry::EnumName<PointFormat>, 2> extensions{
      {{PointFormat::pts, ".pts"}, {PointFormat::xyz, ".xyz"}}};
  return format_from_extension<PointFileError>(extensions, path, path + ":0", "point");
}

std::string format_points(const std::vector<geometry::Vec3<double>>& points, PointFormat format) {
  std::string out;
  out.reserve(points.size() * (format == PointFormat::pts ? 66 : 72) + 32);
  char buf[128];
  if (format == PointFormat::pts) {
    out += std::string(kMagic) + " " + kVersion + " " + std::to_string(points.size()) + "\n";
    for (const auto& p : points) {
      const int n = std::snprintf(buf, sizeof buf, "%a %a %a\n", p.x, p.y, p.z);
      out.append(buf, static_cast<size_t>(n));
    }
  } else {
    for (const auto& p : points) {
      const int n = std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", p.x, p.y, p.z);
      out.append(buf, static_cast<size_t>(n));
    }
  }
  return out;
}

std::vector<geometry::Vec3<double>> parse_points(const std::string& text, const std::string& name,
                                                 PointFormat format) {
  return format == PointFormat::pts ? parse_pts(text, name) : parse_xyz(text, name);
}

std::vector<geometry::Vec3<double>> read_points(const std::string& path) {
  const PointFormat format = point_format_from_path(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PointFileError(path + ":0: cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw PointFileError(path + ":0: read error");
  return parse_points(ss.str(), path, format);
}

std::vector<double> parse_weights(const std::string& text, const std::string& name) {
  const auto lines = lines_of(text);
  if (lines.empty()) fail(name, 1, std::string("empty file, expected the header '") + kWeightsMagic + " 1 <count>'");
  const auto head = tokens_of(lines[0].begin, lines[0].end);
  long count = 0;
  if (head.size() != 3 || head[0] != kWeightsMagic || head[1] != kVersion || !parse_count(head[2], count))
    fail(name, 1, std::string("bad header, expected '") + kWeightsMagic + " 1 <count>'");
  std::vector<double> w;
  w.reserve(static_cast<size_t>(std::min<long>(count, static_cast<long>(lines.size()))));
  size_t k = 1;
  for (; k < lines.size() && static_cast<long>(w.size()) < count; ++k) {
    const auto tok = tokens_of(lines[k].begin, lines[k].end);
    const long line = lines[k].number;
    if (tok.empty()) fail(name, line, "blank line inside the weight list");
    if (tok.size() != 1) fail(name, line, "expected one weight, found " + std::to_string(tok.size()) + " fields");
    const char* s = tok[0].c_str();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s, &end);
    if (end == s || *end != '\0') fail(name, line, "not a number: " + quoted_text(tok[0]));
    if (std::isnan(v)) fail(name, line, "NaN is not a weight: " + quoted_text(tok[0]));
    if (std::isinf(v))
      fail(name, line, (errno == ERANGE ? "too large for a double: " : "infinite weight: ") + quoted_text(tok[0]));
    w.push_back(v);
  }
  if (static_cast<long>(w.size()) < count)
    fail(name, lines.back().number,
         "the header announces " + std::to_string(count) + " weights, the file ends after " +
             std::to_string(w.size()));
  for (; k < lines.size(); ++k)
    if (!tokens_of(lines[k].begin, lines[k].end).empty())
      fail(name, lines[k].number, "more weights than the header's count " + std::to_string(count));
  return w;
}

std::vector<double> read_weights(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PointFileError(path + ":0: cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw PointFileError(path + ":0: read error");
  return parse_weights(ss.str(), path);
}

std::string format_weights(const std::vector<double>& weights) {
  std::string s = std::string(kWeightsMagic) + " " + kVersion + " " + std::to_string(weights.size()) + "\n";
  char buf[64];
  for (double x : weights) {
    std::snprintf(buf, sizeof buf, "%a\n", x);
    s += buf;
  }
  return s;
}

}  // namespace sliverkit::io
