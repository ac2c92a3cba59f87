#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Issue "bounded domains", Measure, and issue 16 deliverable 3: sliverkit's B -> I -> R -> X
# (`sliverkit mesh`) beside CGAL's Mesh_3 on the same surface, in one run per data set:
#
#  1. `sliverkit mesh SURFACE --check none`  and  `sliverkit mesh SURFACE --check cross` (the
#     default); R does not depend on --check, so both X stages start from the same R;
#  2. `bench_cgal_mesh boundary.off --from-mesh R.mesh`: CGAL's exude_mesh_3 on that very R
#     (identical input: every tetrahedron of R is a cell of CGAL's triangulation, checked);
#  3. `bench_cgal_mesh SURFACE --target-vertices #R`: CGAL's make_mesh_3 + exude_mesh_3 sized to
#     our vertex count (it resamples the boundary: the same domain, not the same mesh).
#
# Prints two markdown tables: (A) X against exude_mesh_3 on identical input, with the ratios;
# (B) the whole pipeline, exact validation included, against make_mesh_3 + exude_mesh_3.
# Times are wall-clock seconds of the calls alone (file writing excluded on both sides).
# ζ = true minimum dihedral angle in degrees; slivers = cells with ζ < 5°.
#
#   experiments/mesh_vs_cgal.sh [BUILD] [DATADIR] NAME...     (surfaces DATADIR/NAME.off)
# Defaults: BUILD=build, DATADIR=BUILD/datasets (experiments/datasets.sh builds them).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath -m "${1:-$here/build}"); shift || true
data=$(realpath -m "${1:-$build/datasets}"); shift || true
[ $# -gt 0 ] || set -- cube sphere torus wheel_small permutahedron_small
for b in sliverkit bench_cgal_mesh; do
  [ -x "$build/$b" ] || { echo "mesh_vs_cgal.sh: $build/$b not built (cmake --build $build --target $b)" >&2; exit 2; }
done
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
rows=()
for name in "$@"; do
  surf=$data/$name.off
  [ -f "$surf" ] || { echo "mesh_vs_cgal.sh: no surface $surf (run experiments/datasets.sh)" >&2; exit 2; }
  ok=1
  for check in none cross; do
    if ! "$build/sliverkit" mesh "$surf" --check $check --out "$out/$name.$check" --quiet --no-figure --json \
      >"$out/$name.$check.json" 2>"$out/$name.err"; then
      ok=0
      break
    fi
  done
  if [ $ok = 0 ]; then
    rows+=("$name|FAILED: $(head -c 300 "$out/$name.err" | tr '\n|' '  ')")
    continue
  fi
  nR=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['R']['vertices'])" "$out/$name.cross.json")
  "$build/bench_cgal_mesh" "$out/$name.none/boundary.off" --from-mesh "$out/$name.none/R.mesh" \
    >"$out/$name.cgal_x.json" 2>"$out/$name.cgal_x.err" || true
  "$build/bench_cgal_mesh" "$surf" --target-vertices "$nR" >"$out/$name.cgal.json" 2>"$out/$name.cgal.err" || true
  rows+=("$name|ok")
done
python3 - "$out" "${rows[@]}" <<'PY'
import json, sys
out, rows = sys.argv[1], sys.argv[2:]
def load(p):
    try:
        return json.load(open(p))
    except Exception:
        return {}
def num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)
s = lambda x: f"{x:.2f} s" if num(x) else "?"
f = lambda x, n=2: f"{x:.{n}f}" if num(x) else "?"
r = lambda a, b: f"{a / b:.1f}x" if num(a) and num(b) and b > 0 else "?"
A, B = [], []
for row in rows:
    name, status = row.split("|", 1)
    if status != "ok":
        A.append(f"| {name} | {status} |")
        B.append(f"| {name} | {status} |")
        continue
    n = load(f"{out}/{name}.none.json"); c = load(f"{out}/{name}.cross.json")
    if not (n.get("ok") and c.get("ok")):
        A.append(f"| {name} | **the exact validation failed** |")
        B.append(f"| {name} | **the exact validation failed** |")
        continue
    cx = load(f"{out}/{name}.cgal_x.json"); cg = load(f"{out}/{name}.cgal.json")
    sl = lambda o, st: o[st]["all"]["slivers"]["dihedral_below_5_deg_true"]
    zmin = lambda o, st: o[st]["all"]["min_dihedral_deg"]
    cxa = cx.get("after", {}); cxb = cx.get("before", {})
    A.append(f"| {name} | {c['R']['vertices']} | {c['R']['all']['tetrahedra']} | {cx.get('cells_not_found', '?')} | "
             f"{s(n['X']['seconds'])} | {s(c['X']['seconds'])} | {s(cx.get('seconds_exude'))} | "
             f"**{r(cx.get('seconds_exude'), n['X']['seconds'])}** | **{r(cx.get('seconds_exude'), c['X']['seconds'])}** | "
             f"{f(zmin(c, 'R'))} → {f(zmin(n, 'X'))} / {f(zmin(c, 'X'))} | {f(cxb.get('min_dihedral'))} → {f(cxa.get('min_dihedral'))} | "
             f"{sl(n, 'X')} / {sl(c, 'X')} | {cxa.get('cells_below_5', '?')} |")
    ours = c["seconds_total"]
    theirs = cg.get("seconds_make_mesh_3"), cg.get("seconds_exude")
    total = theirs[0] + theirs[1] if all(num(t) for t in theirs) else None
    B.append(f"| {name} | {c['B']['vertices']} | {c['X']['vertices']} | {s(c['B']['seconds'])} | {s(c['I']['seconds'])} | "
             f"{s(c['R']['seconds'])} | {s(c['X']['seconds'])} | {s(ours)} | {cg.get('vertices', '?')} | "
             f"{s(theirs[0])} | {s(theirs[1])} | {s(total)} | **{r(total, ours)}** | {f(zmin(c, 'X'))} | {sl(c, 'X')} | "
             f"{f(cg.get('after', {}).get('min_dihedral'))} | {cg.get('after', {}).get('cells_below_5', '?')} |")
print("## (A) X against CGAL's exude_mesh_3 on identical input\n")
print("Our R; CGAL pumps interior vertices only, X pumps boundary vertices too, under the protecting spheres' caps; "
      "X's time includes the caps.\n")
print("| data set | #vert R | #tet R | R cells CGAL lacks | our X `--check none` | our X `--check cross` | CGAL exude_mesh_3 | "
      "speed-up none | speed-up cross | our min ζ R → X none / cross | CGAL min ζ R → after | our slivers X none / cross | CGAL slivers after |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---|---|---:|")
print("\n".join(A))
print("\n## (B) The whole pipeline against make_mesh_3 + exude_mesh_3\n")
print("Ours: B → I → R → X with `--check cross` and the exact validation of I, R and X; CGAL's mesh sized to our "
      "vertex count (it resamples the boundary: the same domain, not the same mesh).\n")
print("| data set | #vert B | #vert X | our B | our I | our R | our X | our total | CGAL #vert | CGAL make_mesh_3 | CGAL exude | "
      "CGAL total | CGAL total / ours | our min ζ X | our slivers X | CGAL min ζ after | CGAL slivers after |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
print("\n".join(B))
PY
