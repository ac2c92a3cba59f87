#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Byte-identity harness for moves of code (issue 17): runs every command of the kit on the
# README's commands and the test suite's small inputs, and keeps every output (stdout,
# stderr of the error cases, reports, CSVs, weights, meshes, PNGs) under DIR.
#   scripts/golden_outputs.sh SLIVERKIT DIR [--full]   # --full: also the README's `run` (2 min)
#   scripts/golden_outputs.sh --compare DIR_A DIR_B    # byte comparison, timing and revision aside
# The comparison normalizes only what is not deterministic by design: JSON keys containing
# "seconds", "revision" or "_over_delaunay" (a ratio of two timings), CSV columns of the same
# names, and in text "<number> s" durations, "Nx the Delaunay" ratios, revision hashes and
# whole lines that mention seconds (table rows of timings).
set -u
normalize() {  # normalize FILE -> stdout
  python3 - "$1" <<'PY'
import json, re, sys
p = sys.argv[1]
timing = re.compile(r"seconds|revision|_over_delaunay|git_rev")
def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if not timing.search(k)}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x
raw = open(p, "rb").read()
if p.endswith(".out"):  # stdout, then the "exit N" line the harness appended
    body, _, tail = raw.rstrip(b"\n").rpartition(b"\n")
    if tail.startswith(b"exit "):
        try:
            sys.stdout.write(json.dumps(strip(json.loads(body)), indent=1) + "\n" + tail.decode()); sys.exit(0)
        except Exception:
            pass
if p.endswith(".json"):
    try:
        sys.stdout.write(json.dumps(strip(json.loads(raw)), indent=1)); sys.exit(0)
    except Exception:
        pass
if p.endswith(".csv"):
    lines = raw.decode().splitlines()
    if lines:
        head = lines[0].split(",")
        keep = [i for i, h in enumerate(head) if not timing.search(h)]
        for l in lines:
            f = l.split(",")
            print(",".join(f[i] for i in keep if i < len(f)))
        sys.exit(0)
try:
    t = raw.decode()
except UnicodeDecodeError:
    sys.stdout.buffer.write(raw); sys.exit(0)
t = re.sub(r"[0-9]+(\.[0-9]+)?(e[-+]?[0-9]+)? ?s\b", "<t>s", t)
t = re.sub(r"[0-9.]+x the Delaunay", "<r>x the Delaunay", t)
t = re.sub(r"\b(?=[0-9a-f]*[a-f])(?=[0-9a-f]*[0-9])[0-9a-f]{7,40}(-dirty)?\b", "<rev>", t)  # hashes: a letter and a digit
t = re.sub(r"(?i)(revision:? `?)[0-9a-f]{7,40}(-dirty)?", r"\1<rev>", t)  # named revisions, all digits too
t = "\n".join("<timing line>" if re.search(r"seconds|_over_delaunay", l, re.I) else l for l in t.split("\n"))
sys.stdout.write(t)
PY
}
if [ "${1:-}" = "--compare" ]; then
  a=$2 b=$3 bad=0 n=0
  while IFS= read -r f; do
    n=$((n + 1))
    if [ ! -e "$b/$f" ]; then echo "only in $a: $f"; bad=1; continue; fi
    if ! cmp -s <(normalize "$a/$f") <(normalize "$b/$f"); then
      echo "differs: $f"; diff <(normalize "$a/$f") <(normalize "$b/$f") | head -8; bad=1
    fi
  done < <(cd "$a" && find . -type f | sort)
  while IFS= read -r f; do [ -e "$a/$f" ] || { echo "only in $b: $f"; bad=1; }; done < <(cd "$b" && find . -type f | sort)
  [ $bad -eq 0 ] && echo "identical: $n files (timing and revision aside)"
  exit $bad
fi

sk=$(realpath "$1") dir=$2 full=${3:-}
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir" || exit 2
here=$(cd "$(dirname "$0")/.." 2>/dev/null && pwd)
r() {  # r NAME ARGS...: stdout to NAME.out, stderr to NAME.err (kept for error cases)
  local name=$1; shift
  "$sk" "$@" >"$name.out" 2>"$name.err"; echo "exit $?" >>"$name.out"
  grep -q '^sliverkit: error' "$name.err" || rm -f "$name.err"
}
r points1 points --n 400 --rho0 1 --seed 3 --out p.pts
r points2 points --n 300 --rho0 2 --seed 4 --out r.xyz
r points3 points --n 400 --rho0 0 --seed 7 --generator jittered --out j.xyz
r points4 points --n 200 --rho0 0 --seed 5 --generator bcc --out b.pts
r stats1 stats p.pts --json
r stats2 stats r.xyz
r stats3 stats r.xyz --json --convention folded
r stats4 stats r.xyz --json --rho0 1
r stats5 stats j.xyz --mesh m.mesh
r stats6 stats j.xyz --mesh m.vtu --plot fig3.png
r exude1 exude --points p.pts --quiet --json --weights w1.txt --mesh e1.vtu --report e1.json
r exude2 exude --points p.pts --quiet --criterion zeta --order worst-first --check exact --weights w2.txt
r exude3 exude --points p.pts --quiet --criterion sine --order input --check none --mesh e3.mesh
r exude4 exude --n 150 --rho0 2 --seed 2 --quiet --passes 3 --polish --json
r exude5 exude --points r.xyz --quiet --order worst-cell --json
r exude6 exude --points b.pts --quiet --criterion zeta
r pump1 pump --vertex 3 --points p.pts --json
r pump2 pump --vertex 3 --points p.pts --plot sky.png
r pump3 pump --vertex 1 --n 150 --rho0 2 --seed 2 --criterion zeta --json
r run1 run --quick --quiet --out q
r run2 run --worked-example --out we
sliver=(0,0,1/20 1,0,-1/20 1,1,1/20 0,1,-1/20)
r tet1 tet "${sliver[@]}" --other 1/2,1/2,1 --json
r tet2 tet "${sliver[@]}" --other 1/2,1/2,1 --other 1/2,1/2,-1
printf 'OFF\n8 12 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n' >cube.off
r mesh1 mesh cube.off --out mc --quiet --json
r mesh2 mesh cube.off --out mb --quiet --boundary-aware --criterion sigma
r claims1 claims --all --samples 20 --json
r claims2 claims --claim 4 --samples 50 --seed 7
r claims3 claims --claim 2 --claim 3 --search --iterations 200 --samples 20 --seed 3 --json
r claims4 claims --empirical --table-n 300 --rho0 2 --omega0 0.45 --assignments 2 --seed 3 --plots pl --out emp.md
r const1 constants --rho0 1 --omega0 0.45 --format json
r const2 constants --rho0 1:3:0.5 --omega0 0.05:0.45:0.05 --format csv
r const3 constants --rho0 1 --omega0 0.3
r const4 constants --list --format csv
r sigma1 sigma0 --rho0 2 --omega0 0.45 --n 80 --order random,worst-first --criterion sigma --seeds 2 --quiet --out s0
r sigma2 sigma0 --report-only s0
r err1 exude --points p.pts --omega0 0.7
r err2 run --rho0 0.5 --quiet --out e
r err3 exude --n 50 --rho0 0.5
r err4 sigma0 --omega0 0.5 --quiet --out e
r err5 mesh cube.off --omega0 0 --out e
r err6 exude --points nope.pts
r err7 pump --vertex 100000 --points p.pts
r err8 exude --points p.pts --criterion nope
[ "$full" = "--full" ] && r runfull run --quiet --out full
exit 0
