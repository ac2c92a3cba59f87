#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Issue 16, deliverable 2: `sliverkit mesh` with default options on every surface of CGAL's demo
# data (Debian's libcgal-demo, data/meshes/*.off|.ply|.stl|.obj), CGAL's Mesh_3 beside each row.
#
#   experiments/corpus.sh [--build DIR] [--work DIR] [--timeout S] [--only NAME,...] [--report FILE]
#
# For every surface file:
#  - its vertex count (from the file) and `make_datasets check` (CGAL's Polygon_mesh_processing:
#    triangles, closed, 2-manifold, no degenerate face, no self-intersection, outward; the
#    interior dihedral angles at its edges);
#  - files with 30,000 vertices or more are listed as out of scope; every other file goes to
#    `sliverkit mesh FILE --json` (default options) under `timeout S` (default 120): a rejected
#    surface is listed with the one-line reason the kit gives; an accepted one with its vertex
#    counts, the time of each phase, the exact validation, and min ζ and slivers (ζ < 5°) after X,
#    interior and next to the boundary apart;
#  - CGAL: `bench_cgal_mesh FILE --features 60` (make_mesh_3 with Mesh_3's sharp-feature
#    protection, edges sharper than 60° detected, + exude_mesh_3), sized to our X vertex count
#    (`--target-vertices`) where ours succeeded, else at its default size (the mean edge
#    length), under the same timeout.
# Writes the report (markdown; default WORK/CORPUS.md) through a temporary file and a rename.
# Needs libcgal-demo (scripts/bootstrap.sh installs it).  Takes about 30-40 minutes on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build work= timeout_s=120 only= report=
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --timeout) timeout_s=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --report) report=$2; shift 2 ;;
    *) echo "corpus.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
build=$(realpath -m "$build")
work=$(realpath -m "${work:-$build/corpus}")
report=$(realpath -m "${report:-$work/CORPUS.md}")
for b in sliverkit bench_cgal_mesh make_datasets; do
  [ -x "$build/$b" ] || { echo "corpus.sh: $build/$b not built (cmake --build $build --target $b)" >&2; exit 2; }
done
tarball=
for t in /usr/share/doc/libcgal-dev/data.tar.gz /usr/share/doc/libcgal-demo/data.tar.gz; do
  [ -f "$t" ] && tarball=$t && break
done
[ -n "$tarball" ] || { echo "corpus.sh: CGAL's demo data not found: install libcgal-demo (scripts/bootstrap.sh)" >&2; exit 2; }
mkdir -p "$work/runs"
[ -d "$work/data/meshes" ] || tar xzf "$tarball" -C "$work" data/meshes
start=$(date +%s)
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
files=()
for f in "$work"/data/meshes/*; do
  case "$f" in *.off|*.OFF|*.ply|*.PLY|*.stl|*.STL|*.obj|*.OBJ) ;; *) continue ;; esac
  name=$(basename "$f")
  if [ -n "$only" ] && ! [[ ",$only," == *",${name%.*},"* || ",$only," == *",$name,"* ]]; then continue; fi
  files+=("$f")
done
[ ${#files[@]} -gt 0 ] || { echo "corpus.sh: no surface selected" >&2; exit 2; }
# Wall clock of a command, its exit code kept: run_timed OUT ERR CMD...
run_timed() {
  local o=$1 e=$2; shift 2
  local t0 t1 rc=0
  t0=$(date +%s.%N)
  timeout "$timeout_s" "$@" >"$o" 2>"$e" || rc=$?
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" -v rc="$rc" 'BEGIN { printf "%d %.2f\n", rc, b - a }'
}
for f in "${files[@]}"; do
  name=$(basename "$f")
  d=$work/runs/$name
  rm -rf "$d"; mkdir -p "$d"
  python3 - "$f" >"$d/vertices" <<'PY' || echo "?" >"$d/vertices"
import sys, re
p = sys.argv[1]; ext = p.rsplit(".", 1)[-1].lower()
data = open(p, "rb").read()
if ext == "off":
    toks = re.sub(rb"#[^\n]*", b"", data).split()
    i = 1 if toks[0].upper().endswith(b"OFF") else 0
    print(int(toks[i]))
elif ext == "ply":
    m = re.search(rb"element\s+vertex\s+(\d+)", data); print(int(m.group(1)))
elif ext == "obj":
    print(sum(1 for l in data.splitlines() if l.startswith(b"v ")))
else:  # stl: distinct vertices of the triangles are not known before merging; report the corners
    if data[:5].lower() == b"solid" and b"facet" in data[:1000]:
        print(len(set(re.findall(rb"vertex\s+(\S+\s+\S+\s+\S+)", data))))
    else:
        import struct; n = struct.unpack("<I", data[80:84])[0]
        pts = set(data[84 + 50 * k + 12 + 12 * j: 84 + 50 * k + 24 + 12 * j] for k in range(n) for j in range(3)); print(len(pts))
PY
  "$build/make_datasets" check "$f" >"$d/check.txt" 2>"$d/check.err" || true
  v=$(cat "$d/vertices")
  if [[ $v =~ ^[0-9]+$ ]] && [ "$v" -ge 30000 ]; then
    echo "skipped" >"$d/status"
    continue
  fi
  read -r rc secs < <(run_timed "$d/ours.json" "$d/ours.err" "$build/sliverkit" mesh "$f" --out "$d/out" --no-figure --quiet --json)
  echo "$rc $secs" >"$d/ours.status"
  nX=
  if [ "$rc" = 0 ]; then
    nX=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['X']['vertices'])" "$d/ours.json")
  fi
  # CGAL only on surfaces CGAL accepts too (its reader and checks are the same PMP ones)
  if [ -s "$d/check.txt" ]; then
    if [ -n "$nX" ]; then
      read -r rc2 secs2 < <(run_timed "$d/cgal.json" "$d/cgal.err" "$build/bench_cgal_mesh" "$f" --features 60 --target-vertices "$nX")
    else
      read -r rc2 secs2 < <(run_timed "$d/cgal.json" "$d/cgal.err" "$build/bench_cgal_mesh" "$f" --features 60)
    fi
    echo "$rc2 $secs2" >"$d/cgal.status"
  fi
  echo "corpus.sh: $name: ours exit $rc in $secs s" >&2
done
end=$(date +%s)
tmp=$(mktemp "$report.XXXXXX")
trap 'rm -f "$tmp"' EXIT
python3 - "$work" "$timeout_s" "$((end - start))" "$load_before" "$(cut -d' ' -f1-3 /proc/loadavg)" "$tarball" "${files[@]}" >"$tmp" <<'PY'
import json, os, re, sys
work, timeout_s, wall, load0, load1, tarball = sys.argv[1:7]
files = sys.argv[7:]
def read(p, default=""):
    try:
        return open(p).read().strip()
    except OSError:
        return default
def load(p):
    try:
        return json.load(open(p))
    except Exception:
        return None
def num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)
f1 = lambda x, n=1: f"{x:.{n}f}" if num(x) else "–"
def first_line(s):
    s = s.strip().splitlines()
    s = s[-1] if s else ""
    s = re.sub(r"^sliverkit: error: ", "", s)
    s = re.sub(r"^\S*/data/meshes/", "", s)
    return s.replace("|", "/")
rows, rejected, skipped, failed = [], [], [], []
counts = dict(total=0, scope=0, rejected=0, accepted=0, meshed=0, validated=0, clean=0, failed=0)
for f in files:
    name = os.path.basename(f); d = f"{work}/runs/{name}"
    counts["total"] += 1
    v = read(f"{d}/vertices", "?")
    chk = read(f"{d}/check.txt")
    kv = dict(re.findall(r"(\w+)=(\S+)", chk))
    if read(f"{d}/status") == "skipped":
        skipped.append(f"{name} ({v} vertices)"); continue
    counts["scope"] += 1
    rc, secs = (read(f"{d}/ours.status", "? ?").split() + ["?"])[:2]
    o = load(f"{d}/ours.json") if rc == "0" else None
    cs = read(f"{d}/cgal.status", "")
    c = load(f"{d}/cgal.json") if cs.startswith("0 ") else None
    csecs = cs.split()[1] if cs else "–"
    cg = "–"
    if c:
        a = c["after"]
        cg = (f"{c['vertices']} | {f1(c['seconds_make_mesh_3'], 2)} + {f1(c['seconds_exude'], 2)} s | "
              f"{f1(a['interior']['min_dihedral'], 2)} / {f1(a['next_to_boundary']['min_dihedral'], 2)} | "
              f"{a['interior']['cells_below_5']} / {a['next_to_boundary']['cells_below_5']}")
    elif cs:
        cg = f"failed (exit {cs.split()[0]} after {csecs} s{', timeout' if cs.split()[0] == '124' else ''}) | – | – | –"
    else:
        cg = "– | – | – | –"
    crease = f"{kv['min_dihedral']}° ({kv.get('sharp_edges', '?')})" if "min_dihedral" in kv else "–"
    if o is None and rc == "2" and not chk:
        counts["rejected"] += 1
        rejected.append(f"| {name} | {v} | {first_line(read(f'{d}/ours.err'))} |")
        continue
    counts["accepted"] += 1
    if o is None:
        counts["failed"] += 1
        why = "timeout after " + timeout_s + " s" if rc == "124" else first_line(read(f"{d}/ours.err"))
        rows.append(f"| {name} | {v} | {crease} | **failed** | – | – | {secs} s | – | – | – | {why[:160]} | {cg} |")
        continue
    counts["meshed"] += 1
    ok = bool(o.get("ok"))
    counts["validated"] += ok
    X = o["X"]
    sl_i = X["interior"]["slivers"]["dihedral_below_5_deg_true"]; sl_b = X["next_to_boundary"]["slivers"]["dihedral_below_5_deg_true"]
    zi = X["interior"].get("min_dihedral_deg"); zb = X["next_to_boundary"].get("min_dihedral_deg")
    clean = ok and sl_i == 0 and sl_b == 0
    counts["clean"] += clean
    rows.append(f"| {name} | {v} | {crease} | {'ok' if ok else '**NOT VALID**'} | {o['B']['vertices']} / {X['vertices']} | "
                f"{f1(o['B']['seconds'], 2)} s | {f1(o['seconds_total'], 2)} s | {f1(zi, 2)} / {f1(zb, 2)} | {sl_i} / {sl_b} | "
                f"{o['R']['vertices'] - o['B']['vertices']} | {'no sliver' if clean else '**slivers left**'} | {cg} |")
print("# Every closed surface of CGAL's demo data through `sliverkit mesh` (issue 16, deliverable 2)\n")
print(f"Generated by `experiments/corpus.sh` ({os.path.basename(tarball)} of Debian's libcgal-demo, every "
      f"`data/meshes/*.off|ply|stl|obj`), timeout {timeout_s} s per run, {wall} s wall in all; load average "
      f"{load0} before, {load1} after (2 cores).")
print("REVISION_LINE\n")
print(f"- {counts['total']} files; {len(skipped)} with 30,000 vertices or more (out of scope); "
      f"{counts['rejected']} rejected by the kit's surface checks (below, with the kit's one-line reason); "
      f"**{counts['accepted']} valid surfaces**: {counts['meshed']} meshed ({counts['validated']} pass the exact validation, "
      f"{counts['clean']} end X with no sliver, interior or next to the boundary), **{counts['failed']} failed**.")
print("- Columns: input min interior dihedral angle at an edge (in parentheses: edges below 5°, the issue's crease "
      "exception); validation (exact, of I, R and X); vertices after protection (B) and in X; protection's time (B) and "
      "the whole run (`seconds_total`: B → I → R → X with `--check cross` and the exact validation, file writing "
      "excluded); min ζ after X, interior / next to the boundary (true dihedral angle, degrees); slivers after X "
      "(ζ < 5°), interior / next to the boundary; sinks inserted by R; then CGAL's Mesh_3 (`make_mesh_3` with "
      "sharp-feature protection at 60° + `exude_mesh_3`, sized to our X vertex count where we succeeded, else its "
      "default size): vertices, times, min dihedral and cells below 5° after exudation, interior / next to the boundary.")
print("- **A surface that fails is not done**: every failed row below is an open defect of protection (issue 16, "
      "deliverable 1), not a property of the surface.\n")
print("| surface | #vert | input min dihedral (edges < 5°) | validation | #vert B / X | protection | total | min ζ X int / bd | "
      "slivers X int / bd | sinks | verdict | CGAL #vert | CGAL make + exude | CGAL min ζ int / bd | CGAL < 5° int / bd |")
print("|---|---:|---|---|---|---:|---:|---|---|---:|---|---:|---|---|---|")
print("\n".join(rows))
print("\n## Rejected by the kit's surface checks\n")
print("| surface | #vert | the kit's reason (`sliverkit mesh`, exit 2) |\n|---|---:|---|")
print("\n".join(rejected))
print("\n## Out of scope (30,000 vertices or more)\n")
print(", ".join(skipped) if skipped else "none")
PY
if [ -f "$root/scripts/provenance.sh" ] && git -C "$root" rev-parse --git-dir >/dev/null 2>&1; then
  source "$root/scripts/provenance.sh"
  line="$(provenance_line "$0" "$root/experiments/bench_cgal_mesh.cpp" "$root/experiments/make_datasets.cpp") Binary: \`$("$build/sliverkit" --version)\`."
else
  line="(no git checkout: code revision unknown)"
fi
sed -i "s|^REVISION_LINE$|$line|" "$tmp"
mv "$tmp" "$report"
trap - EXIT
echo "corpus.sh: wrote $report" >&2
