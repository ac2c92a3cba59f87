#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `sliverkit tables --small` end to end on five data sets (no experiments/ script): make_datasets
# builds their small variants from libcgal-demo's meshes, `sliverkit tables` runs the pipeline of
# `mesh --boundary-aware` on each, and the generated TABLES.md has their tables beside the
# paper's, every run validated exactly (X and X+), the comparison lines, the summary, and a
# figure per data set; the sixth table (Hog, left out: protection of the coarse hog_small
# cascades, experiments/DATASETS.md) says it was not reproduced.
# Usage: tables_small.sh /path/to/sliverkit  (make_datasets beside it)
source "$(dirname "$0")/../support/cli_lib.sh" "$1"
here=$(cd "$(dirname "$0")/../.." && pwd)
names=(permutahedron wheel toothA toothB head)
tarball=/usr/share/doc/libcgal-dev/data.tar.gz
check "libcgal-demo's data.tar.gz is installed (scripts/bootstrap.sh)" test -f "$tarball"
mkdir -p "$tmp/cgal" "$tmp/data"
tar xzf "$tarball" -C "$tmp/cgal" data/meshes/pinion.off data/meshes/head.off data/meshes/blobby.off 2>/dev/null
"$(dirname "$sk")/make_datasets" build --out "$tmp/data" --cgal-data "$tmp/cgal/data/meshes" \
  --only "$(printf '%s_small,' "${names[@]}" | sed 's/,$//')" >"$tmp/datasets.txt" 2>"$tmp/datasets.err"
check "make_datasets builds the five small surfaces" test "$(grep -c '^file=' "$tmp/datasets.txt")" -eq 5
"$sk" tables "${names[@]}" --small --data "$tmp/data" --paper "$here/src/studies/tables_paper.json" \
  --runs "$tmp/runs" --out "$tmp/TABLES.md" >"$tmp/log" 2>&1
rc=$?
check "sliverkit tables --small exits 0 ($(tail -1 "$tmp/log"))" test $rc -eq 0
md=$tmp/TABLES.md
check "TABLES.md written" test -s "$md"
check "six tables (1, 2, 3 twice, 4, 5)" test "$(grep -c '^## Table [1-5]: ' "$md")" -eq 6
check "only the Hog (not run) is not reproduced" test "$(grep -c 'Not reproduced' "$md")" -eq 1
check "the paper's table beside each of ours" test "$(grep -c "^The paper's Table" "$md")" -eq 5
check "every run validated exactly" test "$(grep -c 'validation I/R/X ok' "$md")" -eq 5
check "X+ validated for every data set" test "$(grep -c 'X+\*\* (beyond the paper).*validation ok' "$md")" -eq 5
check "an X+ row in each of our tables" test "$(grep -c '^| X+ | ' "$md")" -eq 5
check "the paper's numbers are there (Table 1, X row)" grep -q '^| X | 43,569 | – | 223,936 | 9 min | 0.62 | 0.83 | 2.14 | 3.376 | 46.49 | 69.90 |' "$md"
check "summary table" grep -q '^## Summary' "$md"
for n in "${names[@]}"; do
  check "figure $n.png" test -s "$tmp/tables/$n.png"
  check "report $n.json parses and is ok" python3 -c "import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d['ok'] and d['X_plus']['ok'] else 1)" "$tmp/runs/$n.json"
done
# The generated numbers are the reports' (an independent recount from the JSON, not from the renderer).
expect=$(python3 - "$tmp/runs/wheel.json" <<'PY'
import json, sys
o = json.load(open(sys.argv[1]))
s = [o[k]["all"]["slivers"]["dihedral_below_5_deg_true"] for k in ("I", "R", "X")]
tR, tX = o["R"]["all"]["tetrahedra"], o["X"]["all"]["tetrahedra"]
print(f"ours {s[0]:,} → {s[1]:,} → {s[2]:,}|ours {100.0 * (tX - tR) / tR:+.1f}%, paper -2.4%")
PY
)
check "Wheel's sliver counts are the report's ($(echo "$expect" | cut -d'|' -f1))" grep -qF "$(echo "$expect" | cut -d'|' -f1) (R removes" "$md"
check "Wheel's #tet change is the report's and the paper's" grep -qF "#tet change by X: $(echo "$expect" | cut -d'|' -f2)." "$md"
exit $fail
