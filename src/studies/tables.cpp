// SPDX-License-Identifier: MIT
#include "studies/tables.hpp"

#include "constants/parameters.hpp"
#include "io/atomic_file.hpp"
#include "io/parse_number.hpp"
#include "studies/mesh_report.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace sliverkit::studies {
namespace {

using nlohmann::json;

/// Which surface stands in for which of the paper's (experiments/DATASETS.md).
const std::map<std::string, std::string>& substitutes() {
  static const std::map<std::string, std::string> m{
      {"permutahedron", "regenerated: CGAL Skin_surface_3 of the 24 balls (radius² 0.4, shrink 0.5), isotropic remeshing"},
      {"wheel", "libcgal-demo `pinion.off` (sharp edges kept as polylines), isotropic remeshing"},
      {"toothA", "ToothB with every vertex jittered in its tangent plane (a poor triangulation of the same surface)"},
      {"toothB", "libcgal-demo `blobby.off`, isotropic remeshing (a good triangulation)"},
      {"head", "libcgal-demo `head.off`, isotropic remeshing"},
      {"hog", "libcgal-demo `pig.off`, isotropic remeshing"}};
  return m;
}

std::string printf_double(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

/// An integer with thousands separators ("43,569").
std::string thousands(long long n) {
  std::string digits = std::to_string(n < 0 ? -n : n), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return n < 0 ? "-" + out : out;
}
std::string thousands(const json& n) { return thousands(n.get<long long>()); }

/// A value as the paper's transcription holds it: a string as is ("53 min"), an integer in
/// digits, a missing one as "None".
std::string plain(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "None";
  return v.dump();
}

std::string duration(double s) { return s < 60 ? printf_double("%.1f s", s) : printf_double("%.1f min", s / 60); }
std::string duration(const json& s) {
  if (s.is_null()) return "–";
  if (s.is_string()) return s.get<std::string>();
  return duration(s.get<double>());
}

std::string f2(const json& x) { return x.is_null() ? "–" : printf_double("%.2f", x.get<double>()); }
std::string f3(const json& x) { return x.is_null() ? "–" : printf_double("%.3f", x.get<double>()); }
std::string fmt_min(const json& x) { return x.is_null() ? "–" : printf_double("%.3f°", x.get<double>()); }
std::string pct(long long a, long long b) { return b == 0 ? "–" : printf_double("%.1f%%", 100.0 * a / b); }
std::string change(double from, double to) { return printf_double("%+.1f%%", 100.0 * (to - from) / from); }

bool truthy(const json& v) { return !v.is_null() && !v.empty(); }

/// A row in the layout of the paper's Tables 1-5: #vert, #tri, #tet, run time, r/l min avg
/// max, zeta min avg max (null: "–").
struct Row {
  json vert, tri, tet, time, rl, zeta;
};

/// Our rows (B, I, R, X and X+), and the stages I, R, X (X+) by name.
std::pair<std::map<std::string, Row>, std::vector<std::pair<std::string, const json*>>> stage_rows(const json& o) {
  std::map<std::string, Row> rows;
  const json& b = o["B"];
  rows["B"] = {b["vertices"], b["triangles"], nullptr, b["seconds"],
               json::array({b["ratio_min"], b["ratio_avg"], b["ratio_max"]}), nullptr};
  std::vector<std::pair<std::string, const json*>> stages{{"I", &o["I"]}, {"R", &o["R"]}, {"X", &o["X"]}};
  if (o.contains("X_plus") && truthy(o["X_plus"])) stages.push_back({"X+", &o["X_plus"]});
  for (const auto& [name, s] : stages) {
    const json& a = (*s)["all"];
    rows[name] = {(*s)["vertices"], nullptr, a["tetrahedra"], (*s)["seconds"],
                  json::array({a["min_radius_edge"], a["avg_radius_edge"], a["max_radius_edge"]}),
                  json::array({a["min_dihedral_deg"], a["avg_dihedral_deg"], a["max_dihedral_deg"]})};
  }
  return {rows, stages};
}

void main_table(std::ostream& os, const std::map<std::string, Row>& rows, const std::vector<std::string>& order) {
  os << "| | #vert | #tri | #tet | run time | r/l min | avg | max | ζ min | avg | max |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& name : order) {
    const auto it = rows.find(name);
    if (it == rows.end()) continue;
    const Row& r = it->second;
    const auto count = [](const json& n) { return n.is_null() ? std::string("–") : thousands(n); };
    os << "| " << name << " | " << count(r.vert) << " | " << count(r.tri) << " | " << count(r.tet) << " | "
       << duration(r.time);
    if (truthy(r.rl))
      for (const auto& x : r.rl) os << " | " << f2(x);
    else
      os << " | – | – | –";
    if (truthy(r.zeta))
      os << " | " << f3(r.zeta[0]) << " | " << f2(r.zeta[1]) << " | " << f2(r.zeta[2]);
    else
      os << " | – | – | –";
    os << " |\n";
  }
}

/// The distributions (the paper's lower half of Tables 1, 2, 4, 5): r/l and zeta bins,
/// interior and next to the boundary apart.  `dist`: "X, int" -> [r/l bins, zeta bins].
void dist_table(std::ostream& os, const json& dist) {
  os << "| | r/l 0–1 | 1–2 | 2–3 | 3–10 | ≥10 | ζ 0–5 | 5–10 | 10–20 | 20–40 | 40–71 |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const char* name : {"I, int", "I, bd", "R, int", "R, bd", "X, int", "X, bd", "X+, int", "X+, bd"}) {
    if (!dist.contains(name)) continue;
    os << "| " << name;
    for (const auto& bins : dist[name])
      for (const auto& c : bins) os << " | " << thousands(c);
    os << " |\n";
  }
}

json our_dist(const std::vector<std::pair<std::string, const json*>>& stages) {
  json d = json::object();
  for (const auto& [name, s] : stages) {
    d[name + ", int"] = json::array({(*s)["interior"]["radius_edge_bins"]["counts"], (*s)["interior"]["dihedral_true_bins"]["counts"]});
    d[name + ", bd"] = json::array({(*s)["next_to_boundary"]["radius_edge_bins"]["counts"], (*s)["next_to_boundary"]["dihedral_true_bins"]["counts"]});
  }
  return d;
}

long long slivers(const json& s) { return s["all"]["slivers"]["dihedral_below_5_deg_true"].get<long long>(); }

/// The paper's slivers (zeta < 5 degrees) of a stage: the first zeta bin, interior plus
/// next to the boundary; none when the paper gives no distributions (Table 3).
std::optional<long long> paper_slivers(const json& p, const std::string& stage) {
  if (!truthy(p["dist"])) return std::nullopt;
  return p["dist"][stage + ", int"][1][0].get<long long>() + p["dist"][stage + ", bd"][1][0].get<long long>();
}

double time_ratio(const json& o) {
  return o["X"]["seconds"].get<double>() / std::max(o["R"]["seconds"].get<double>(), 1e-9);
}

/// One paper table with ours beside it; `o` the report.
void data_set_section(std::ostream& os, const json& p, const std::string& name, const json& o, double wall,
                      const std::string& suffix) {
  const auto [rows, stages] = stage_rows(o);
  const std::string title = p["title"].get<std::string>();
  const auto sub = substitutes().find(name);
  os << "## Table " << plain(p["table"]) << ": " << title << "\n\n";
  os << "Ours: `" << name << suffix << ".off` — " << (sub == substitutes().end() ? "" : sub->second)
     << ". Protection: " << plain(o["B"]["splits"]) << " edge splits (" << plain(o["B"]["initially_unprotected"])
     << " triangles initially unprotected).\n\n";
  main_table(os, rows, {"B", "I", "R", "X", "X+"});
  os << "\nThe paper's Table " << plain(p["table"]) << ":\n\n";
  std::map<std::string, Row> prow;
  for (const auto& [k, v] : p["rows"].items()) prow[k] = {v["vert"], v["tri"], v["tet"], v["time"], v["rl"], v["zeta"]};
  main_table(os, prow, {"B", "I", "R", "X"});
  os << "\nDistributions, ours:\n\n";
  dist_table(os, our_dist(stages));
  os << "\n";
  if (truthy(p["dist"])) {
    os << "The paper's:\n\n";
    dist_table(os, p["dist"]);
    os << "\n";
  } else {
    os << "The paper gives no distributions for this table (" << (p.contains("text") ? plain(p["text"]) : "")
       << ").\n\n";
  }
  // Comparison
  const long long sI = slivers(o["I"]), sR = slivers(o["R"]), sX = slivers(o["X"]);
  const auto pI = paper_slivers(p, "I"), pR = paper_slivers(p, "R"), pX = paper_slivers(p, "X");
  const double tR = o["R"]["all"]["tetrahedra"].get<double>(), tX = o["X"]["all"]["tetrahedra"].get<double>();
  const double ptR = p["rows"]["R"]["tet"].get<double>(), ptX = p["rows"]["X"]["tet"].get<double>();
  os << "Comparison:\n\n";
  os << "- slivers (ζ < 5°) I → R → X: ours " << thousands(sI) << " → " << thousands(sR) << " → " << thousands(sX)
     << " (R removes " << pct(sI - sR, sI) << ", X removes " << pct(sR - sX, sR) << " of the rest)";
  if (pI)
    os << "; paper " << thousands(*pI) << " → " << thousands(*pR) << " → " << thousands(*pX) << " (R "
       << pct(*pI - *pR, *pI) << ", X " << pct(*pR - *pX, *pR) << ")";
  os << ".\n";
  const json &xi = o["X"]["interior"], &xb = o["X"]["next_to_boundary"];
  os << "- after X: min ζ interior " << fmt_min(xi["min_dihedral_deg"]) << " (" << plain(xi["slivers"]["dihedral_below_5_deg_true"])
     << " slivers), next to the boundary " << fmt_min(xb["min_dihedral_deg"]) << " ("
     << plain(xb["slivers"]["dihedral_below_5_deg_true"]) << " slivers); paper: min ζ " << fmt_min(p["rows"]["X"]["zeta"][0])
     << " overall";
  if (truthy(p["dist"]))
    os << ", " << plain(p["dist"]["X, int"][1][0]) << " interior and " << plain(p["dist"]["X, bd"][1][0])
       << " boundary slivers";
  os << ".\n";
  os << "- #tet change by X: ours " << change(tR, tX) << ", paper " << change(ptR, ptX) << ".\n";
  os << "- time of X / time of R: ours " << duration(o["X"]["seconds"]) << " / " << duration(o["R"]["seconds"])
     << " = " << printf_double("%.2f", time_ratio(o)) << "; paper " << plain(p["rows"]["X"]["time"]) << " / "
     << plain(p["rows"]["R"]["time"]) << ".\n";
  os << "- exact checks: X cross-checked " << thousands(o["decisions"]) << " pumping decisions, "
     << plain(o["mismatches"]) << " mismatches (the exact answer used); validation I/R/X "
     << (o["ok"].get<bool>() ? "ok" : "FAILED") << "; " << thousands(o["X_limits"]["capped_by_boundary"])
     << " vertices limited by a protecting sphere.\n";
  const json* xp = o.contains("X_plus") && truthy(o["X_plus"]) ? &o["X_plus"] : nullptr;
  if (xp) {
    const json &pi = (*xp)["interior"], &pb = (*xp)["next_to_boundary"];
    os << "- **X+** (beyond the paper): " << thousands((*xp)["spheres"]["shifted"]) << " of "
       << thousands((*xp)["spheres"]["triangles"]) << " protecting spheres shifted (mean shift "
       << f2((*xp)["spheres"]["mean_shift_over_radius"]) << " R); min ζ interior " << fmt_min(pi["min_dihedral_deg"])
       << " (" << plain(pi["slivers"]["dihedral_below_5_deg_true"]) << " slivers), next to the boundary "
       << fmt_min(pb["min_dihedral_deg"]) << " (" << plain(pb["slivers"]["dihedral_below_5_deg_true"]) << " slivers); "
       << thousands((*xp)["limits"]["capped_by_boundary"]) << " vertices limited; validation "
       << ((*xp)["ok"].get<bool>() ? "ok" : "FAILED") << ", " << plain((*xp)["mismatches"]) << " mismatches in "
       << thousands((*xp)["decisions"]) << " decisions.\n";
  }
  os << "- phases: B " << duration(o["B"]["seconds"]) << ", I " << duration(o["I"]["seconds"]) << ", R "
     << duration(o["R"]["seconds"]) << ", X " << duration(o["X"]["seconds"]);
  if (xp) os << ", X+ " << duration((*xp)["seconds"]);
  os << "; the whole command (with exact validation, statistics, files, figure) " << duration(wall) << ".\n\n";
  os << "![" << title << ": boundary, then the slivers after I, R, X" << (xp ? ", X+" : "") << "](tables/" << name
     << ".png)\n\n";
}

void summary_row(std::ostream& os, const json& p, const json& o) {
  const auto pI = paper_slivers(p, "I"), pR = paper_slivers(p, "R"), pX = paper_slivers(p, "X");
  const json* xp = o.contains("X_plus") && truthy(o["X_plus"]) ? &o["X_plus"] : nullptr;
  const json& xb = o["X"]["next_to_boundary"];
  os << "| " << p["title"].get<std::string>() << " | " << thousands(slivers(o["I"])) << " → "
     << thousands(slivers(o["R"])) << " → " << thousands(slivers(o["X"])) << " | "
     << (pI ? thousands(*pI) + " → " + thousands(*pR) + " → " + thousands(*pX) : "–") << " | "
     << fmt_min(o["X"]["interior"]["min_dihedral_deg"]) << " / " << fmt_min(xb["min_dihedral_deg"]) << " | "
     << fmt_min(p["rows"]["X"]["zeta"][0]) << " | ";
  if (xp)
    os << plain(xb["slivers"]["dihedral_below_5_deg_true"]) << " → " << plain((*xp)["next_to_boundary"]["slivers"]["dihedral_below_5_deg_true"])
       << " | " << fmt_min(xb["min_dihedral_deg"]) << " → " << fmt_min((*xp)["next_to_boundary"]["min_dihedral_deg"])
       << " | ";
  else
    os << "– | – | ";
  os << change(o["R"]["all"]["tetrahedra"].get<double>(), o["X"]["all"]["tetrahedra"].get<double>()) << " / "
     << change(p["rows"]["R"]["tet"].get<double>(), p["rows"]["X"]["tet"].get<double>()) << " | "
     << printf_double("%.2f", time_ratio(o)) << " |\n";
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::InputError("cannot read '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// One data set through `sliverkit mesh --boundary-aware --sliver-refinement off` (the paper's
/// pipeline, X+ beside it; its other parameters the defaults), in
/// memory; its files into RUNS/NAME/, its report to RUNS/NAME.json, its figure to
/// FIGURES/NAME.png.
TablesRun run_data_set(const TablesDataSet& d, const TablesOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  TablesRun run{d.name, nullptr, "", 0};
  bounded::PipelineOptions po;
  po.keep_cells = true;
  po.boundary_aware = true;
  po.refine_slivers = false;  // the paper's pipeline: its tables have no refinement after X
  if (o.progress) po.progress = [&](const std::string& s) { o.progress(d.name + ": " + s); };
  try {
    const bounded::PipelineResult r = mesh_pipeline(d.surface, po);
    json report = mesh_report(d.surface, po, r);
    const auto files = mesh_output_files(r, report, render_mesh_report(d.surface, r, report), true);
    const std::string dir = o.runs_dir + "/" + d.name;
    // write_file_atomically makes the directories (an unwritable one is bad input, exit 2)
    for (const auto& [file, bytes] : files) {
      io::write_file_atomically(dir + "/" + file, bytes);
      if (file == "slivers.png") io::write_file_atomically(o.figures_dir + "/" + d.name + ".png", bytes);
    }
    io::write_file_atomically(o.runs_dir + "/" + d.name + ".json", report.dump(2) + "\n");
    run.report = std::move(report);
  } catch (const io::InputError& e) {
    run.error = e.what();
  } catch (const constants::ParameterError& e) {
    run.error = e.what();
  } catch (const std::exception& e) {
    run.error = std::string("internal error: ") + e.what();
  }
  run.wall_seconds = seconds_since(t0);
  return run;
}

}  // namespace

bool TablesResult::all_ok() const {
  return std::all_of(runs.begin(), runs.end(), [](const TablesRun& r) {
    return !r.report.is_null() && r.report["ok"].get<bool>() &&
           (r.report["X_plus"].is_null() || r.report["X_plus"]["ok"].get<bool>());
  });
}

namespace {

/// The shape render_tables reads the paper's tables in (it indexes them without checks): a
/// schema violation is an InputError naming the table and the field, not undefined behaviour
/// (fuzz_paper_tables: a table without rows.R made render_tables read past a std::map's end).
class PaperSchema {
 public:
  explicit PaperSchema(std::string path) : path_(std::move(path)) {}

  void check(const json& p) {
    if (!p.is_object() || !p.contains("tables") || !p["tables"].is_array()) fail("no \"tables\" array");
    for (size_t i = 0; i < p["tables"].size(); ++i) {
      where_ = "table " + std::to_string(i + 1);
      const json& t = p["tables"][i];
      if (!t.is_object()) fail("not an object");
      for (const char* key : {"table", "name", "title", "rows", "dist"})
        if (!t.contains(key)) fail(std::string("no \"") + key + "\"");
      if (!t["name"].is_string()) fail("\"name\" is not a string");
      where_ += " (" + io::quoted_text(t["name"].get<std::string>()) + ")";
      if (!t["title"].is_string()) fail("\"title\" is not a string");
      if (!t["table"].is_number_integer() && !t["table"].is_string()) fail("\"table\" is neither a number nor a string");
      rows(t["rows"]);
      dist(t["dist"]);
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw io::InputError(path_ + ": " + (where_.empty() ? "" : where_ + ": ") + what);
  }

  static bool count(const json& v) {
    return v.is_null() || (v.is_number_integer() && v.get<long long>() >= 0 && v.get<long long>() < (1LL << 53));
  }
  static bool number_or_null(const json& v) { return v.is_null() || v.is_number(); }
  static bool triple(const json& v) {
    return v.is_null() || (v.is_array() && v.size() == 3 && std::all_of(v.begin(), v.end(), number_or_null));
  }

  void rows(const json& r) {
    if (!r.is_object()) fail("\"rows\" is not an object");
    for (const auto& [stage, row] : r.items()) {
      const std::string at = "rows." + io::quoted_text(stage);
      if (!row.is_object()) fail(at + " is not an object");
      for (const char* key : {"vert", "tri", "tet", "time", "rl", "zeta"})
        if (!row.contains(key)) fail(at + " has no \"" + key + "\"");
      for (const char* key : {"vert", "tri", "tet"})
        if (!count(row[key])) fail(at + "." + key + " is not null or a count (an integer in [0, 2^53))");
      if (!row["time"].is_null() && !row["time"].is_string() && !row["time"].is_number())
        fail(at + ".time is not null, a string or a number");
      if (!triple(row["rl"])) fail(at + ".rl is not null or three numbers");
      if (!triple(row["zeta"])) fail(at + ".zeta is not null or three numbers");
    }
    for (const char* stage : {"R", "X"}) {
      if (!r.contains(stage)) fail(std::string("rows has no \"") + stage + "\" (the comparison needs R and X)");
      if (!r[stage]["tet"].is_number()) fail(std::string("rows.") + stage + ".tet is not a number (the comparison needs it)");
    }
    if (!r["X"]["zeta"].is_array()) fail("rows.X.zeta is not three numbers (the comparison needs it)");
  }

  void dist(const json& d) {
    if (d.is_null() || ((d.is_object() || d.is_array()) && d.empty())) return;  // no distributions
    if (!d.is_object()) fail("\"dist\" is neither null nor an object");
    for (const char* key : {"I, int", "I, bd", "R, int", "R, bd", "X, int", "X, bd", "X+, int", "X+, bd"}) {
      if (!d.contains(key)) {
        if (key[1] == '+') continue;  // X+ is ours, the paper has none
        fail(std::string("dist has no \"") + key + "\"");
      }
      const json& v = d[key];
      const auto bins = [](const json& b) { return b.is_array() && b.size() == 5 && std::all_of(b.begin(), b.end(), count) &&
                                                   std::none_of(b.begin(), b.end(), [](const json& c) { return c.is_null(); }); };
      if (!v.is_array() || v.size() != 2 || !bins(v[0]) || !bins(v[1]))
        fail(std::string("dist.") + key + " is not two lists of five counts");
    }
  }

  std::string path_, where_;
};

}  // namespace

json read_paper_tables(const std::string& path) {
  json p;
  try {
    p = json::parse(read_text(path));
  } catch (const json::exception& e) {
    // One readable line: nlohmann escapes most control characters (not all) and quotes the
    // whole last token read ("last read: '0<U+0009><U+0009>...", 2 KB of it; fuzz_paper_tables).
    std::string what = e.what();
    for (char& c : what)
      if (static_cast<unsigned char>(c) < 32 || c == 127) c = '?';
    if (what.size() > 240) what = what.substr(0, 240) + "...";
    throw io::InputError(path + ": " + what);
  }
  PaperSchema(path).check(p);
  return p;
}

std::vector<std::string> paper_table_names(const json& paper) {
  std::vector<std::string> names;
  for (const auto& t : paper["tables"]) names.push_back(t["name"].get<std::string>());
  return names;
}

std::string render_tables(const json& paper, const std::vector<TablesRun>& runs, const TablesPage& page) {
  std::ostringstream os;
  os << "# Tables 1–5 of the experimental paper, reproduced\n\n"
        "Generated by `experiments/tables.sh` (one command: builds the data sets, runs `sliverkit mesh "
        "--boundary-aware --sliver-refinement off` (the paper's pipeline) on each, writes this file and the figures); do not edit by hand.\n"
     << "Revision " << page.revision << "; this machine: 2 cores (shared), one process at a time, one core each. "
     << "Whole reproduction: **" << duration(page.wall_seconds) << "** wall time, data sets included.\n\n"
     << "Conventions, as in the paper: a tetrahedron is *next to the boundary* (bd) if one of its vertices lies on the "
        "boundary, *interior* (int) otherwise; a *sliver* has minimum dihedral angle ζ < 5°; r/l is circumradius over "
        "shortest edge; R refines every tetrahedron with r/l > 1 by sink insertion (except where the sink would lie in a "
        "protecting sphere); X pumps every vertex once, worst first, criterion ζ, ω₀ = 0.45, interior weights limited by "
        "the protecting (equator) spheres and boundary weights by the non-incident ones (the paper's Section 3). Every "
        "stage is validated exactly (a triangulation of the domain, every interior facet locally regular, every boundary "
        "triangle certified a face of the weighted Delaunay triangulation) and every pumping decision of X is "
        "cross-checked against exact rational arithmetic. **X+** is beyond the paper (see the end).\n\n"
        "Run time: ours is this machine (seconds of each phase; validation and statistics not included); the paper's "
        "is theirs (2005). Data sets: `experiments/DATASETS.md` says which surface substitutes which; the originals are "
        "not public, so the counts differ and only the trends compare.\n\n";
  std::vector<std::pair<const json*, const TablesRun*>> summary;
  for (const auto& p : paper["tables"]) {
    const std::string name = p["name"].get<std::string>();
    const auto run = std::find_if(runs.begin(), runs.end(), [&](const TablesRun& r) { return r.name == name; });
    if (run == runs.end() || run->report.is_null()) {
      const std::string why = run == runs.end()       ? "not run (tables.sh was given other data sets)"
                              : run->error.empty()    ? "failed"
                                                      : run->error.substr(run->error.find_last_of('\n') + 1);
      os << "## Table " << plain(p["table"]) << ": " << p["title"].get<std::string>() << "\n\n"
         << "**Not reproduced:** `" << why << "`\n\n";
      summary.push_back({&p, nullptr});
      continue;
    }
    data_set_section(os, p, name, run->report, run->wall_seconds, page.suffix);
    summary.push_back({&p, &*run});
  }
  os << "## Summary\n\n"
        "| data set | slivers I → R → X (ours) | paper | min ζ X int / bd (ours) | paper min ζ X | bd slivers X → X+ "
        "| min ζ bd X → X+ | #tet by X (ours / paper) | X / R time (ours) |\n"
        "|---|---|---|---|---:|---|---|---|---:|\n";
  for (const auto& [p, run] : summary) {
    if (!run)
      os << "| " << (*p)["title"].get<std::string>() << " | not reproduced | | | | | | | |\n";
    else
      summary_row(os, *p, run->report);
  }
  os << "\n## Beyond the paper: X+ (protecting spheres shifted outward)\n\n"
        "The paper limits every interior vertex's weight by its power distance to the *equator sphere* of every boundary "
        "triangle, and every boundary vertex's by the non-incident ones (Section 3); it leaves slivers next to the "
        "boundary and guesses that the limits are why. The equator sphere is one member of a pencil: every sphere through "
        "the triangle's three vertices, centre c + s·n on the normal line, protects the triangle as long as no other "
        "vertex is inside it. The power of a vertex x is π_s(x) = π_0(x) − 2s·n·(x − c): moving the centre outward "
        "(s > 0) raises the limit of every vertex on the inner side of the triangle's plane — the interior next to the "
        "boundary and, where the surface is convex, the neighbouring boundary vertices — and lowers it for those on the "
        "outer side. X+ chooses, per triangle, s = half the value at which the first outer-side vertex would touch the "
        "sphere (so those keep at least half their limit), at most s·|n| = R (a sphere of radius √2·R), exactly "
        "(`EquatorSpheres::shift_outward`), and runs the same exudation from the same R under these limits. Its result is "
        "validated exactly like X: every boundary triangle is certified a face of the final weighted Delaunay "
        "triangulation (pencil certificate), every vertex's weight is checked against the shifted spheres and the Weight "
        "Property.\n\n"
     << "Data sets: " << page.datasets_report << "\n\n";
  return os.str();
}

TablesResult tables_study(const json& paper, const TablesOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  TablesResult result;
  for (const auto& d : o.datasets) {
    result.runs.push_back(run_data_set(d, o));
    const auto& r = result.runs.back();
    if (o.progress)
      o.progress(d.name + (r.report.is_null() ? ": " + r.error : std::string(" done")) + " in " +
                 printf_double("%.2f s", r.wall_seconds));
  }
  TablesPage page = o.page;
  page.wall_seconds += seconds_since(t0);
  result.markdown = render_tables(paper, result.runs, page);
  return result;
}

}  // namespace sliverkit::studies
