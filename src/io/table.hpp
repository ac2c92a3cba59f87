// SPDX-License-Identifier: MIT
// A table of text cells: a header row and rows, rendered as aligned text (first column
// left, the others right-aligned) and as markdown.
#pragma once
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace sliverkit::io {

/// A table: a header row and rows of cells; rendered as aligned text and as markdown.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  std::string text() const {
    std::vector<size_t> w(header.size(), 0);
    const auto widen = [&](const std::vector<std::string>& r) {
      for (size_t i = 0; i < r.size(); ++i) w[i] = std::max(w[i], r[i].size());
    };
    widen(header);
    for (const auto& r : rows) widen(r);
    std::ostringstream os;
    const auto line = [&](const std::vector<std::string>& r) {
      os << " ";
      for (size_t i = 0; i < r.size(); ++i) {
        os << (i ? "  " : " ");
        if (i == 0)
          os << r[i] << std::string(w[i] - r[i].size(), ' ');
        else
          os << std::string(w[i] - r[i].size(), ' ') << r[i];
      }
      os << "\n";
    };
    line(header);
    for (const auto& r : rows) line(r);
    return os.str();
  }
  std::string markdown() const {
    std::ostringstream os;
    const auto line = [&](const std::vector<std::string>& r) {
      os << "|";
      for (const auto& c : r) os << " " << c << " |";
      os << "\n";
    };
    line(header);
    os << "|";
    for (size_t i = 0; i < header.size(); ++i) os << (i ? " ---: |" : " --- |");
    os << "\n";
    for (const auto& r : rows) line(r);
    return os.str();
  }
};

}  // namespace sliverkit::io
