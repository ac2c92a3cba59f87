// SPDX-License-Identifier: MIT
// The one place that runs gnuplot: every plot of the kit (ratio-angle scatter, histograms,
// skylines) is a script plus data files rendered to PNG bytes here, in a private temporary
// directory removed afterwards; the caller writes the PNG atomically.
#pragma once
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sliverkit::io {

/// gnuplot is missing or failed; what() says which and how to fix it.
struct PlotError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

bool have_gnuplot();

/// `s` as a double-quoted gnuplot string literal.
std::string gnuplot_string(const std::string& s);

/// Writes each (name, content) of `files` into a fresh temporary directory, runs gnuplot on
/// `script` there (the script refers to the files by name and must `set output "plot.png"`),
/// and returns the PNG's bytes.
std::string gnuplot_png(const std::string& script, const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace sliverkit::io
