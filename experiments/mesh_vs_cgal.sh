#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Issue "bounded domains", Measure: sliverkit's B -> I -> R -> X (`sliverkit mesh`) and CGAL's
# Mesh_3 (make_mesh_3 + exude_mesh_3, experiments/bench_cgal_mesh.cpp) on the same surface in
# one run, CGAL's mesh sized to our R vertex count (--target-vertices).  Prints a markdown
# table: per data set, the time of each of our phases, CGAL's times, and both final minimum
# dihedral angles (true angle) and sliver counts (zeta < 5 degrees).
#
#   experiments/mesh_vs_cgal.sh [BUILD] [DATADIR] NAME...     (surfaces DATADIR/NAME.off)
# Defaults: BUILD=build, DATADIR=BUILD/datasets (experiments/datasets.sh builds them).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath -m "${1:-$here/build}"); shift || true
data=$(realpath -m "${1:-$build/datasets}"); shift || true
[ $# -gt 0 ] || set -- cube sphere torus wheel_small hog_small permutahedron_small
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "| data set | #vert B | #vert R/X | #tet X | our B | our I | our R | our X (exudation) | our total | our min ζ R → X | our slivers R → X | CGAL #vert | CGAL make_mesh_3 | CGAL exude | CGAL min ζ before → after | CGAL slivers after |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---|---:|---:|---:|---|---:|"
for name in "$@"; do
  surf=$data/$name.off
  [ -f "$surf" ] || { echo "mesh_vs_cgal.sh: no surface $surf (run experiments/datasets.sh)" >&2; exit 2; }
  if ! "$build/sliverkit" mesh "$surf" --out "$out/$name" --quiet --no-figure --json >"$out/$name.json" 2>"$out/$name.err"; then
    echo "| $name | $(head -c 300 "$out/$name.err" | tr '\n|' '  ') |"
    continue
  fi
  nR=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['R']['vertices'])" "$out/$name.json")
  "$build/bench_cgal_mesh" "$surf" --target-vertices "$nR" >"$out/$name.cgal.json" 2>"$out/$name.cgal.err" || true
  python3 - "$name" "$out/$name.json" "$out/$name.cgal.json" <<'PY'
import json, sys
name, ours_p, cgal_p = sys.argv[1:4]
o = json.load(open(ours_p))
try:
    c = json.load(open(cgal_p))
except Exception:
    c = {}
def g(d, *ks, default="?"):
    for k in ks:
        if not isinstance(d, dict) or k not in d: return default
        d = d[k]
    return d
s = lambda x: f"{x:.1f} s" if isinstance(x, (int, float)) else str(x)
f = lambda x, n=2: f"{x:.{n}f}" if isinstance(x, (int, float)) else str(x)
b = c.get("before", {}); a = c.get("after", {})
print(f"| {name} | {o['B']['vertices']} | {o['X']['vertices']} | {o['X']['all']['tetrahedra']} | {s(o['B']['seconds'])} | "
      f"{s(o['I']['seconds'])} | {s(o['R']['seconds'])} | {s(o['X']['seconds'])} | {s(o['seconds_total'])} | "
      f"{f(o['R']['all']['min_dihedral_deg'])} → {f(o['X']['all']['min_dihedral_deg'])} | "
      f"{o['R']['all']['slivers']['dihedral_below_5_deg_true']} → {o['X']['all']['slivers']['dihedral_below_5_deg_true']} | "
      f"{c.get('vertices', '?')} | {s(c.get('seconds_make_mesh_3', '?'))} | {s(c.get('seconds_exude', '?'))} | "
      f"{f(b.get('min_dihedral', '?'))} → {f(a.get('min_dihedral', '?'))} | {a.get('cells_below_5', '?')} |")
PY
done
