#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Issue 16: `sliverkit mesh --remesh` (CGAL's isotropic remeshing, sharp edges kept; not the
# surface as given) on the surfaces of CGAL's demo data that the default run does not finish
# cleanly: every row of experiments/CORPUS.md that failed or kept slivers.  Each is meshed with
# default options and --remesh at --remesh-edge-factor 1 (the input's mean edge length) and 0.5,
# timeout 120 s per run, --check cross and the exact validation as always.  Writes a Markdown
# report (default: experiments/REMESH.md); needs a clean tree and a binary built from it.
#   experiments/remesh.sh [--build DIR] [--work DIR] [--report FILE] [--timeout S] [--only a,b]
# About 15-25 minutes on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build work=/tmp/sliverkit-remesh report=$root/experiments/REMESH.md timeout_s=120 only=
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --report) report=$2; shift 2 ;;
    --timeout) timeout_s=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    *) echo "remesh.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
source "$root/scripts/provenance.sh"
provenance_require_clean "$0"
sk=$(provenance_binary "$build")
tarball=
for t in /usr/share/doc/libcgal-dev/data.tar.gz /usr/share/doc/libcgal-demo/data.tar.gz; do
  [ -f "$t" ] && tarball=$t && break
done
[ -n "$tarball" ] || { echo "remesh.sh: CGAL's demo data not found: install libcgal-demo (scripts/bootstrap.sh)" >&2; exit 2; }
mkdir -p "$work/runs"
[ -d "$work/data/meshes" ] || tar xzf "$tarball" -C "$work" data/meshes
# The surfaces: CORPUS.md's rows that failed or kept slivers (or --only).
if [ -n "$only" ]; then
  names=$(tr ',' '\n' <<<"$only")
else
  names=$(grep -E '^\| [^|]+\.(off|ply|stl|obj) \|' "$root/experiments/CORPUS.md" |
          grep -E '\*\*failed\*\*|\*\*slivers left\*\*|\*\*NOT VALID\*\*' | cut -d'|' -f2 | tr -d ' ')
fi
[ -n "$names" ] || { echo "remesh.sh: no surface selected" >&2; exit 2; }
start=$(date +%s)
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
for name in $names; do
  f=$work/data/meshes/$name
  [ -f "$f" ] || { echo "remesh.sh: $f not found" >&2; exit 2; }
  for factor in 1 0.5; do
    d=$work/runs/$name-$factor
    rm -rf "$d"; mkdir -p "$d"
    t0=$(date +%s.%N); rc=0
    timeout "$timeout_s" "$sk" mesh "$f" --remesh --remesh-edge-factor "$factor" --out "$d/out" --no-figure --quiet \
      --json >"$d/run.json" 2>"$d/run.err" || rc=$?
    t1=$(date +%s.%N)
    awk -v a="$t0" -v b="$t1" -v rc="$rc" 'BEGIN { printf "%d %.2f\n", rc, b - a }' >"$d/status"
    echo "remesh.sh: $name x$factor: $(cat "$d/status")" >&2
  done
done
wall=$(( $(date +%s) - start ))
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
line="$(provenance_line "$0") Binary: \`$("$sk" --version)\`."
tmp=$(mktemp "$report.XXXXXX")
python3 - "$work" "$root/experiments/CORPUS.md" "$timeout_s" "$wall" "$load_before" "$load_after" "$line" $names >"$tmp" <<'PY'
import json, sys
work, corpus, timeout_s, wall, lb, la, line = sys.argv[1:8]
names = sys.argv[8:]
default = {}
for l in open(corpus):
    c = [x.strip() for x in l.split("|")]
    if len(c) > 11 and c[1] in names:
        if c[4] != "**failed**":
            default[c[1]] = f"{c[9]} slivers (int / bd)"
        else:
            default[c[1]] = "failed: " + ("timeout" if c[11].startswith("timeout") else "protection" if ": protection: " in c[11] else c[11][:60])
def f(x, d=2):
    return "–" if x is None else f"{x:.{d}f}"
rows, counts = [], {"1": [0, 0, 0], "0.5": [0, 0, 0]}
for n in names:
    cells = [n, default.get(n, "–")]
    for factor in ("1", "0.5"):
        d = f"{work}/runs/{n}-{factor}"
        rc, secs = open(f"{d}/status").read().split()
        try:
            o = json.load(open(f"{d}/run.json"))
        except Exception:
            o = None
        if o is None:
            err = open(f"{d}/run.err").read().strip().splitlines()
            why = "timeout after " + timeout_s + " s" if rc == "124" else (err[-1] if err else f"exit {rc}")
            why = why.replace(work + "/data/meshes/", "").replace("sliverkit: error: ", "")
            cells.append(f"**failed** ({why[:110]})")
            continue
        X, rm = o["X"], o["remesh"]
        si = X["interior"]["slivers"]["dihedral_below_5_deg_true"]; sb = X["next_to_boundary"]["slivers"]["dihedral_below_5_deg_true"]
        ok = bool(o["ok"]); clean = ok and si == 0 and sb == 0
        counts[factor][0] += 1; counts[factor][1] += ok; counts[factor][2] += clean
        verdict = "no sliver" if clean else ("**NOT VALID**" if not ok else "**slivers left**")
        cells.append(f"{verdict}: {rm['input_vertices']} → {rm['vertices']} → {X['vertices']} vertices, min ζ "
                     f"{f(X['interior'].get('min_dihedral_deg'))} / {f(X['next_to_boundary'].get('min_dihedral_deg'))}, "
                     f"slivers {si} / {sb}, distance {rm['max_distance'] / rm['bbox_diagonal']:.2g} diag, volume "
                     f"{100 * rm['volume_change']:+.2f}%, {float(secs):.1f} s")
    rows.append("| " + " | ".join(cells) + " |")
print("# `sliverkit mesh --remesh` on the surfaces the default run does not finish cleanly (issue 16)\n")
print(f"Generated by `experiments/remesh.sh`: every row of `experiments/CORPUS.md` that failed or kept slivers, meshed "
      f"with default options and `--remesh` (CGAL's isotropic remeshing with the edges whose face normals are over 60° "
      f"apart kept; **not the surface as given**) at `--remesh-edge-factor` 1 (the input's mean edge length) and 0.5; "
      f"timeout {timeout_s} s per run, `--check cross` and the exact validation of I, R and X as always; {wall} s wall "
      f"in all; load average {lb} before, {la} after (2 cores).")
print(line + "\n")
for factor in ("1", "0.5"):
    m, v, c = counts[factor]
    print(f"- edge factor {factor}: {m} of {len(names)} meshed, {v} validated, **{c} end X with no sliver** (interior or next to the boundary).")
print("- Each cell: verdict; input → remeshed → X vertices; min ζ after X interior / next to the boundary (degrees); "
      "slivers (ζ < 5°) interior / next to the boundary; the largest distance from a vertex or triangle centroid of "
      "either surface to the other, over the input's bounding-box diagonal (a lower bound on the Hausdorff distance); "
      "the exact change of the enclosed volume; the whole run's time (remeshing, B → I → R → X, validation).")
print("- The default (the surface as given) must succeed by itself (issue 16, deliverable 1, open): `--remesh` is the "
      "alternative for a user who does not need their own triangles, and it changes the geometry by the amounts shown.\n")
print("| surface | default run (CORPUS.md) | `--remesh` (edge factor 1) | `--remesh --remesh-edge-factor 0.5` |")
print("|---|---|---|---|")
print("\n".join(rows))
PY
mv "$tmp" "$report"
echo "remesh.sh: wrote $report (${wall} s)" >&2
