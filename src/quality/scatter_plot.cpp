// SPDX-License-Identifier: MIT
#include "quality/scatter_plot.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sliverkit::quality {
namespace {

namespace fs = std::filesystem;

/// A private temporary directory, removed on scope exit.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "sliverkit-plot-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw PlotError("cannot create a temporary directory for gnuplot");
    path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// good in grey (the bulk), the nine classes in distinct colours, slivers in black.
constexpr const char* kColours[kShapeClassCount] = {"#b0b0b0", "#e41a1c", "#377eb8", "#4daf4a", "#984ea3",
                                                    "#ff7f00", "#a65628", "#f781bf", "#00a0c0", "#000000"};

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string gnuplot_string(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    if (c != '\n') q += c;
  }
  return q + "\"";
}

}  // namespace

std::string ratio_angle_plot_png(const std::vector<CellMeasures>& cells, DihedralConvention convention,
                                 const std::string& title) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    throw PlotError("--plot needs gnuplot, which is not on PATH (Debian: apt-get install gnuplot-nox)");
  TempDir dir;
  const fs::path data = dir.path / "cells.dat", script = dir.path / "plot.gp", png = dir.path / "plot.png",
                 log = dir.path / "gnuplot.log";
  double max_rl = 10;
  {
    std::ofstream out(data);
    // One block per shape class (blank-line separated: gnuplot's "index").
    for (int k = 0; k < kShapeClassCount; ++k) {
      out << "# " << to_string(static_cast<ShapeClass>(k)) << "\n";
      bool any = false;
      for (const auto& c : cells) {
        if (c.degenerate || static_cast<int>(c.shape) != k) continue;
        char buf[64];
        const double z = convention == DihedralConvention::true_angle ? c.zeta_true_deg : c.zeta_folded_deg;
        std::snprintf(buf, sizeof buf, "%.6g %.6g\n", c.radius_edge, z);
        out << buf;
        max_rl = std::max(max_rl, c.radius_edge);
        any = true;
      }
      if (!any) out << "nan nan\n";  // keep the block so the index numbering stays fixed
      out << "\n\n";
    }
    if (!out) throw PlotError("cannot write the plot data to " + data.string());
  }
  {
    std::ofstream gp(script);
    gp << "set terminal pngcairo size 1000,750 noenhanced\n"
       << "set output " << gnuplot_string(png.string()) << "\n"
       << "set title " << gnuplot_string(title) << "\n"
       << "set logscale x\n"
       << "set xrange [0.5:" << std::ceil(max_rl * 1.2) << "]\n"
       << "set yrange [0:75]\n"
       << "set xlabel \"radius-edge ratio r/l (log scale)\"\n"
       << "set ylabel " << gnuplot_string(std::string("minimum dihedral angle zeta, degrees (") +
                                          (convention == DihedralConvention::true_angle ? "true angle" : "folded") + ")")
       << "\n"
       << "set key outside right\n"
       << "set arrow from graph 0, first 5 to graph 1, first 5 nohead dt 2 lc rgb \"gray40\"\n"
       << "set arrow from 1, graph 0 to 1, graph 1 nohead dt 2 lc rgb \"gray40\"\n"
       << "plot ";
    for (int k = 0; k < kShapeClassCount; ++k)
      gp << (k ? ", " : "") << gnuplot_string(data.string()) << " index " << k
         << " using 1:2 with points pt 7 ps " << (k == 0 ? "0.2" : "0.35") << " lc rgb \"" << kColours[k] << "\" title "
         << gnuplot_string(to_string(static_cast<ShapeClass>(k)));
    gp << "\n";
    if (!gp) throw PlotError("cannot write the gnuplot script");
  }
  const std::string cmd = "gnuplot " + shell_quote(script.string()) + " >" + shell_quote(log.string()) + " 2>&1";
  const int status = std::system(cmd.c_str());
  if (status != 0 || !fs::exists(png)) {
    std::ifstream l(log);
    std::string first;
    std::getline(l, first);
    throw PlotError("gnuplot failed (exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                    ")" + (first.empty() ? "" : ": " + first));
  }
  std::ifstream in(png, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace sliverkit::quality
