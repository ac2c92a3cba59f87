// SPDX-License-Identifier: MIT
#include "io/gnuplot.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sliverkit::io {
namespace {

namespace fs = std::filesystem;

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

std::string gnuplot_string(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    if (c != '\n') q += c;
  }
  return q + "\"";
}

std::string gnuplot_png(const std::string& script, const std::vector<std::pair<std::string, std::string>>& files) {
  if (!have_gnuplot())
    throw PlotError("plotting needs gnuplot, which is not on PATH (Debian: apt-get install gnuplot-nox)");
  std::string tmpl = (fs::temp_directory_path() / "sliverkit-plot-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw PlotError("cannot create a temporary directory for gnuplot");
  struct Cleanup {
    fs::path p;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(p, ec);
    }
  } cleanup{tmpl};
  const fs::path dir = tmpl;
  for (const auto& [name, content] : files) {
    std::ofstream out(dir / name, std::ios::binary);
    out << content;
    if (!out) throw PlotError("cannot write the plot data " + name);
  }
  {
    std::ofstream gp(dir / "plot.gp");
    gp << script;
    if (!gp) throw PlotError("cannot write the gnuplot script");
  }
  const std::string cmd = "cd " + shell_quote(dir.string()) + " && gnuplot plot.gp >gnuplot.log 2>&1";
  const int status = std::system(cmd.c_str());
  const fs::path png = dir / "plot.png";
  if (status != 0 || !fs::exists(png)) {
    std::ifstream l(dir / "gnuplot.log");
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

}  // namespace sliverkit::io
