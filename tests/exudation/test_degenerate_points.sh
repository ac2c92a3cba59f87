#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Degenerate periodic point sets through `sliverkit exude` (issue 18, deliverable 3, the
# periodic part): perfect cubic and FCC lattices (Delaunay triangulations degenerate
# everywhere), BCC (not degenerate: the control), points one ulp from another point, points one
# ulp from the unit cube's faces (the periodic wrap) and coordinates over many binades.  Each
# must end with the exact validation passed (regular, Weight Property, equal to CGAL's rebuild)
# under --check cross and --check exact; under --check cross the double proposals' mismatches are
# counted and the exact answer wins (the ulp pairs make double wrong: before this test, a cell
# flat in double stopped the run with "internal error: pump: a flat cell").
# Usage: test_degenerate_points.sh /path/to/sliverkit
source "$(dirname "$0")/../support/cli_lib.sh" "$1"

seed=${SLIVERKIT_SEED:-20261218}
echo "[seed] degenerate points: SLIVERKIT_SEED=$seed"
python3 "$(dirname "$0")/../support/degenerate_sets.py" "$tmp" "$seed"

# valid FILE.json: the exact validation passed; prints the mismatch count.
valid() {
  python3 - "$1" <<'PYCHK'
import json, sys
d = json.load(open(sys.argv[1]))
v = d["validation"]
ok = v["regular_exact"] and v["weight_property_exact"] and v["equals_cgal_rebuild"] and not v["problem"] \
     and d["decision_counters"]["exact_invariant_violations"] == 0
print(d["mismatches"])
sys.exit(0 if ok else 1)
PYCHK
}

for set in cubic fcc bcc ulp_pairs ulp_faces binades; do
  for check in cross exact; do
    "$sk" exude --points "$tmp/$set.xyz" --check "$check" --seed "$seed" --quiet --json --weights "$tmp/$set.$check.w" \
      >"$tmp/$set.$check.json" 2>"$tmp/err"
    rc=$?
    check "$set, --check $check: exit 0 ($(head -c 160 "$tmp/err"))" test "$rc" -eq 0
    m=$(valid "$tmp/$set.$check.json")
    check "$set, --check $check: validated exactly ($m mismatches)" test $? -eq 0
    [ "$set" = ulp_pairs ] && [ "$check" = cross ] && mismatches=$m
  done
  # Exact decisions are the truth: both modes end with the same weights.
  check "$set: --check cross and --check exact give the same weights" cmp -s "$tmp/$set.cross.w" "$tmp/$set.exact.w"
done
# Double trusted (--check none) on the ulp pairs: wrong double decisions may break the
# triangulation, but the run must end with a result or a one-line error (exit 2), never a crash
# (a NaN score once corrupted the sweep's multiset: 'free of a non-malloc'ed address', exit 139)
# nor an 'internal error' (exit 3).
for crit in sigma zeta sine; do
  "$sk" exude --points "$tmp/ulp_pairs.xyz" --check none --criterion "$crit" --order input --quiet --json \
    >"$tmp/none.json" 2>"$tmp/err"
  rc=$?
  check "ulp pairs, --check none --criterion $crit: exit 0 or 2 with one line (exit $rc: $(head -c 160 "$tmp/err"))" \
    test \( "$rc" -eq 0 -o \( "$rc" -eq 2 -a "$(wc -l <"$tmp/err")" -eq 1 \) \)
done
check "ulp pairs: double proposals were wrong and counted (${mismatches:-none} mismatches)" test "${mismatches:-0}" -gt 0

exit $fail
