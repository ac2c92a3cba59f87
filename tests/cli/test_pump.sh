#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CLI contract of `sliverkit pump --vertex I`: the exact trajectory (absorbed cells, skyline
# intervals covering W(p) = [0, omega0^2 N(p)^2] end to end, the chosen weight strictly inside
# a highest interval), the same weight `exude --order input --check exact` gives the first
# vertex, deterministic output, --plot PNG; bad input is one line, exit 2, no output file.
# Usage: test_pump.sh /path/to/sliverkit
source "$(dirname "$0")/../support/cli_lib.sh" "$1"

"$sk" points --n 200 --rho0 2 --seed 4 --out "$tmp/p.pts" >/dev/null 2>&1
check "points wrote p.pts" test -s "$tmp/p.pts"

"$sk" pump --vertex 3 --points "$tmp/p.pts" >"$tmp/t.txt" 2>"$tmp/err"
check "pump exits 0" test $? -eq 0
check "table: skyline" grep -q '^skyline (' "$tmp/t.txt"
check "table: exact interval end points" grep -q 'exact: \[0, ' "$tmp/t.txt"
check "table: an absorbed cell" grep -Eq '  cell [0-9]+' "$tmp/t.txt"
check "table: the chosen interval" grep -q '<- chosen' "$tmp/t.txt"
check "table: chosen weight inside, exactly" grep -q 'exactly inside its interval: yes; within omega0^2 N(p)^2: yes' "$tmp/t.txt"

"$sk" pump --vertex 3 --points "$tmp/p.pts" --json >"$tmp/a.json"
for key in vertex t_max steps skyline best weight weight_hex weight_inside_exact double_path; do
  check "json has \"$key\"" grep -q "\"$key\":" "$tmp/a.json"
done
"$sk" pump --vertex 3 --points "$tmp/p.pts" --json >"$tmp/b.json"
check "deterministic JSON (same bytes)" cmp -s "$tmp/a.json" "$tmp/b.json"
if command -v jq >/dev/null 2>&1; then
  check "skyline starts at 0" test "$(jq -r '.skyline[0].lo' "$tmp/a.json")" = 0
  check "skyline ends at omega0^2 N(p)^2" test "$(jq -r '.skyline[-1].hi' "$tmp/a.json")" = "$(jq -r '.t_max' "$tmp/a.json")"
  check "skyline intervals are contiguous (exact end points)" \
    test "$(jq '[range(1; .skyline | length) as $i | .skyline[$i].lo == .skyline[$i - 1].hi] | all' "$tmp/a.json")" = true
  check "one interval per absorbed cell (+1), no ties here" \
    test "$(jq '(.skyline | length) == (.steps | length) + 1' "$tmp/a.json")" = true
  check "the chosen interval is a highest one" \
    test "$(jq '.skyline[.best].quality == ([.skyline[].quality] | max)' "$tmp/a.json")" = true
  check "several intervals (a real sweep)" test "$(jq '.skyline | length' "$tmp/a.json")" -gt 2
  check "double path agrees" test "$(jq '.double_path.same_pops and .double_path.same_best' "$tmp/a.json")" = true
  # The same decision as the exuder: vertex 0 is pumped first in input order, on the Delaunay
  # triangulation, so its weight is the first line of exude's weight file.
  "$sk" exude --points "$tmp/p.pts" --order input --check exact --weights "$tmp/w.txt" --quiet >/dev/null 2>&1
  "$sk" pump --vertex 0 --points "$tmp/p.pts" --json >"$tmp/v0.json"
  check "pump --vertex 0 gives exude's first weight bit for bit" \
    test "$(jq -r '.weight_hex' "$tmp/v0.json")" = "$(sed -n 2p "$tmp/w.txt")"
  for c in zeta sine; do
    "$sk" pump --vertex 3 --points "$tmp/p.pts" --criterion $c --json >"$tmp/$c.json"
    check "--criterion $c: heights in degrees (0, 90]" \
      test "$(jq '[.skyline[].quality | (. > 0 and . <= 90)] | all' "$tmp/$c.json")" = true
  done
fi
"$sk" pump --vertex 1 --n 150 --rho0 2 --seed 2 --json >"$tmp/g.json"
check "--n N --rho0 R --seed S works" grep -q '"skyline":' "$tmp/g.json"

if command -v gnuplot >/dev/null 2>&1; then
  "$sk" pump --vertex 3 --points "$tmp/p.pts" --plot "$tmp/sky.png" >/dev/null
  check "--plot writes a PNG" test "$(head -c 4 "$tmp/sky.png" | od -An -c | tr -d ' ')" = '211PNG'
  check "no temporary left" test -z "$(ls "$tmp" | grep '\.tmp$')"
fi

expect_error "vertex out of range" '--vertex 100000 is out of range: the point set has [0-9]+ vertices' pump --vertex 100000 --points "$tmp/p.pts" --plot "$tmp/out.png"
expect_error "negative vertex" '--vertex I is required' pump --vertex -1 --points "$tmp/p.pts"
expect_error "no points" 'give --points FILE or --n N' pump --vertex 0
expect_error "both --points and --n" 'either --points FILE or --n N' pump --vertex 0 --points "$tmp/p.pts" --n 100
expect_error "bad criterion" 'criterion' pump --vertex 0 --points "$tmp/p.pts" --criterion volume
expect_error "bad omega0" 'omega0 must lie in \(0, 1/2\)' pump --vertex 0 --points "$tmp/p.pts" --omega0 0.5
expect_error "plot extension" 'must end in \.png' pump --vertex 0 --points "$tmp/p.pts" --plot "$tmp/out.jpg"
expect_error "missing file" 'nope\.pts' pump --vertex 0 --points "$tmp/nope.pts"
check "no output file after any error" test -z "$(ls "$tmp" | grep '^out\.')"

exit $fail
