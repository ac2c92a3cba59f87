#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Issue 10: reproduces Tables 1-5 of the experimental paper in one command.  Builds the data
# sets (experiments/datasets.sh), then `sliverkit tables` (src/studies/tables.hpp) runs the
# pipeline of `sliverkit mesh --boundary-aware --sliver-refinement off` on each (B -> I -> R -> X, and X+ beyond the
# paper, all validated exactly) and writes experiments/TABLES.md (our tables beside the
# paper's, src/studies/tables_paper.json) and the figures experiments/tables/NAME.png.
# Per-run outputs (meshes, reports) go to BUILD/tables/.
#
#   experiments/tables.sh [BUILD] [--small] [--out FILE] [NAME...]
# Defaults: BUILD=build, all six data sets, FILE=experiments/TABLES.md (figures in
# DIR(FILE)/tables/).  --small: the small variants (NAME_small.off, about 2,000 boundary
# vertices; a quick check of the whole chain).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=$here/build
case "${1:-}" in ""|--*) ;; *) build=$1; shift ;; esac
build=$(realpath -m "$build")
small=()
suffix=""
out_md=$here/experiments/TABLES.md
names=()
while [ $# -gt 0 ]; do
  case "$1" in
    --small) small=(--small); suffix=_small ;;
    --out) out_md=$(realpath -m "$2"); shift ;;
    --*) echo "tables.sh: unknown option $1" >&2; exit 2 ;;
    *) names+=("$1") ;;
  esac
  shift
done
[ ${#names[@]} -gt 0 ] || names=(permutahedron wheel toothA toothB head hog)
[ -x "$build/sliverkit" ] || { echo "tables.sh: no $build/sliverkit (run scripts/bootstrap.sh)" >&2; exit 2; }
source "$here/scripts/provenance.sh"
if [ "$out_md" = "$here/experiments/TABLES.md" ]; then  # the committed report: from a clean tree only
  provenance_require_clean "$0" "$here/experiments/datasets.sh" "$here/experiments/make_datasets.cpp"
  provenance_require_binary "$build/sliverkit"
fi
since() { awk -v a="$1" -v b="$(date +%s.%N)" -v f="$2" 'BEGIN { printf f, b - a }'; }
start=$(date +%s.%N)
data=$build/datasets
runs=$build/tables$suffix
rm -rf "$runs"  # no report of an earlier run may stand in for a data set not run now
mkdir -p "$runs"
"$here/experiments/datasets.sh" "$build" "$data" --only "$(printf "%s$suffix," "${names[@]}" | sed 's/,$//')" >"$runs/datasets.log" 2>&1 ||
  { tail -5 "$runs/datasets.log" >&2; exit 1; }
t_data=$(since "$start" %.1f)
echo "tables.sh: ${#names[@]} data sets built in $t_data s" >&2
# The provenance stamp (tests/canary/provenance.sh): the commit, and the last commit of the code.
rev="$(git -C "$here" rev-parse --short HEAD) ($(provenance_line "$0" "$here/experiments/datasets.sh" "$here/experiments/make_datasets.cpp"))"
"$build/sliverkit" tables "${names[@]}" "${small[@]}" --data "$data" --paper "$here/src/studies/tables_paper.json" \
  --runs "$runs" --out "$out_md" --figures "$(dirname "$out_md")/tables" --revision "$rev" \
  --datasets-note "experiments/datasets.sh built the ${#names[@]} surfaces in $t_data s ($(grep -c '^file=' "$runs/datasets.log" || true) checked)." \
  --seconds-before "$(since "$start" %.3f)"
echo "tables.sh: wrote $out_md ($(since "$start" %.1f) s in all)" >&2
