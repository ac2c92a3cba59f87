#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Issue 10: reproduces Tables 1-5 of the experimental paper in one command.  Builds the data
# sets (experiments/datasets.sh), runs `sliverkit mesh --boundary-aware` on each (B -> I -> R
# -> X, and X+ beyond the paper, all validated exactly), and writes experiments/TABLES.md
# (our tables beside the paper's, src/studies/tables_paper.json) and the figures
# experiments/tables/NAME.png.  Per-run outputs (meshes, reports) go to BUILD/tables/.
#
#   experiments/tables.sh [BUILD] [--small] [--out FILE] [NAME...]
# Defaults: BUILD=build, all six data sets, FILE=experiments/TABLES.md (figures in
# DIR(FILE)/tables/).  --small: the small variants (NAME_small.off, about 2,000 boundary
# vertices; a quick check of the whole chain, used by the test suite).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=$here/build
case "${1:-}" in ""|--*) ;; *) build=$1; shift ;; esac
build=$(realpath -m "$build")
small=0
out_md=$here/experiments/TABLES.md
names=()
while [ $# -gt 0 ]; do
  case "$1" in
    --small) small=1 ;;
    --out) out_md=$(realpath -m "$2"); shift ;;
    --*) echo "tables.sh: unknown option $1" >&2; exit 2 ;;
    *) names+=("$1") ;;
  esac
  shift
done
[ ${#names[@]} -gt 0 ] || names=(permutahedron wheel toothA toothB head hog)
set -- "${names[@]}"
suffix=""
[ $small = 1 ] && suffix=_small
figs=$(dirname "$out_md")/tables
[ -x "$build/sliverkit" ] || { echo "tables.sh: no $build/sliverkit (run scripts/bootstrap.sh)" >&2; exit 2; }
command -v python3 >/dev/null || { echo "tables.sh: python3 is needed" >&2; exit 2; }
start=$(date +%s.%N)
data=$build/datasets
runs=$build/tables$suffix
rm -rf "$runs"  # no report of an earlier run may stand in for a data set not run now
mkdir -p "$runs" "$figs"
t0=$(date +%s.%N)
"$here/experiments/datasets.sh" "$build" "$data" --only "$(printf "%s$suffix," "$@" | sed 's/,$//')" >"$runs/datasets.log" 2>&1 ||
  { tail -5 "$runs/datasets.log" >&2; exit 1; }
t_data=$(python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.1f}')" "$t0" "$(date +%s.%N)")
echo "tables.sh: $# data sets built in $t_data s" >&2
for name in "$@"; do
  t0=$(date +%s.%N)
  if "$build/sliverkit" mesh "$data/$name$suffix.off" --boundary-aware --out "$runs/$name" --json \
       >"$runs/$name.json.tmp" 2>"$runs/$name.err"; then
    mv "$runs/$name.json.tmp" "$runs/$name.json"
    cp "$runs/$name/slivers.png" "$figs/$name.png"
  else
    # a report with a failed validation is kept (it says what failed); anything else is an error
    if python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$runs/$name.json.tmp" 2>/dev/null; then
      mv "$runs/$name.json.tmp" "$runs/$name.json"
      cp "$runs/$name/slivers.png" "$figs/$name.png" 2>/dev/null || true
    fi
    echo "tables.sh: $name: $(tail -1 "$runs/$name.err")" >&2
  fi
  python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.2f}')" "$t0" "$(date +%s.%N)" >"$runs/$name.wall"
  echo "tables.sh: $name done in $(cat "$runs/$name.wall") s" >&2
done
wall=$(python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.1f}')" "$start" "$(date +%s.%N)")
rev=$(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown)
[ -z "$(git -C "$here" status --porcelain -- src experiments 2>/dev/null | grep -v 'experiments/TABLES.md\|experiments/tables/')" ] || rev="$rev (with local changes)"
python3 "$here/experiments/tables.py" "$runs" "$here/src/studies/tables_paper.json" "$suffix" \
  "experiments/datasets.sh built the $# surfaces in $t_data s ($(grep -c '^file=' "$runs/datasets.log" || true) checked)." \
  "$wall" "$rev" >"$out_md.tmp"
mv "$out_md.tmp" "$out_md"
echo "tables.sh: wrote $out_md ($wall s in all)" >&2
