#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `sliverkit mesh`: the four-row table, the meshes and the figure on a small surface, exact
# validation passed; bad surfaces and parameters rejected the way bad input must be.
source "$(dirname "$0")/../support/cli_lib.sh" "$1"

cube="$tmp/cube.off"
cat >"$cube" <<'END'
OFF
8 12 0
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
3 0 2 1
3 0 3 2
3 4 5 6
3 4 6 7
3 0 1 5
3 0 5 4
3 1 2 6
3 1 6 5
3 2 3 7
3 2 7 6
3 3 0 4
3 3 4 7
END
out="$tmp/mesh-out"
"$sk" mesh "$cube" --out "$out" --quiet >"$tmp/stdout" 2>"$tmp/stderr"
check "mesh on the unit cube exits 0" [ $? -eq 0 ]
for row in "| B |" "| I |" "| R |" "| X |" "| X, int |" "| X, bd |"; do
  check "table has row '$row'" grep -qF -- "$row" "$out/table.md"
done
for f in I.mesh I.vtu R.mesh R.vtu X.mesh X.vtu X.weights boundary.off table.csv report.json; do
  check "wrote $f" [ -s "$out/$f" ]
done
if command -v gnuplot >/dev/null; then check "drew slivers.png" [ -s "$out/slivers.png" ]; fi
check "report says ok" grep -q '"ok": true' "$out/report.json"
check "X.vtu has the sliver and next-to-boundary fields" \
  bash -c "grep -q 'Name=\"sliver\"' '$out/X.vtu' && grep -q 'Name=\"next_to_boundary\"' '$out/X.vtu'"
check "table.csv has the B, I, R, X rows" bash -c "[ \$(grep -cE '^(B|I|R|X),' '$out/table.csv') -eq 10 ]"
# the same input twice: the same bytes
"$sk" mesh "$cube" --out "$tmp/again" --quiet --no-figure >/dev/null 2>&1
check "deterministic weights" cmp -s "$out/X.weights" "$tmp/again/X.weights"
check "deterministic mesh" cmp -s "$out/X.vtu" "$tmp/again/X.vtu"

# bad input: one line, exit 2, nothing on stdout, no output directory
head -n 21 "$cube" >"$tmp/open.off"
sed -i '2s/.*/8 11 0/' "$tmp/open.off"
expect_error "open surface" "not closed" mesh "$tmp/open.off" --out "$tmp/bad1"
check "no output directory after an error" [ ! -e "$tmp/bad1" ]
sed '11s/.*/3 0 1 2/' "$cube" >"$tmp/flip.off"
expect_error "inconsistent orientation" "inconsistently oriented" mesh "$tmp/flip.off" --out "$tmp/bad2"
sed '3s/.*/nan 0 0/' "$cube" >"$tmp/nan.off"
expect_error "NaN coordinate" "non-finite|malformed|cannot read|:3: not a decimal number: 'nan'" mesh "$tmp/nan.off" --out "$tmp/bad3"
echo "not a surface" >"$tmp/garbage.off"
expect_error "malformed file" "cannot read|malformed|:1: expected 'OFF', found 'not'" mesh "$tmp/garbage.off" --out "$tmp/bad4"
expect_error "missing file" "cannot open" mesh "$tmp/none.off" --out "$tmp/bad5"
expect_error "unsupported format" "unsupported surface format" mesh "$tmp/x.xyz" --out "$tmp/bad6"
expect_error "omega0 out of range" "omega0" mesh "$cube" --omega0 0.5 --out "$tmp/bad7"
expect_error "ratio out of range" "ratio" mesh "$cube" --ratio 0.5 --out "$tmp/bad8"
expect_error "unknown criterion" "criterion" mesh "$cube" --criterion foo --out "$tmp/bad9"
expect_error "unknown protection rule" "protection must be auto, bisection or refinement" mesh "$cube" --protection foo --out "$tmp/bad10"
# each protection rule on the cube: validated, and report.json names the rule that protected
for rule in auto bisection refinement; do
  "$sk" mesh "$cube" --protection "$rule" --out "$tmp/rule-$rule" --quiet --no-figure >/dev/null 2>&1
  check "--protection $rule: exit 0" [ $? -eq 0 ]
  want=$rule; [ "$rule" = auto ] && want=bisection  # the cube needs no fallback
  check "--protection $rule: validated, protected by $want" python3 -c "
import json, sys
d = json.load(open('$tmp/rule-$rule/report.json'))
sys.exit(0 if d['ok'] and d['B']['protection'] == '$want' else 1)"
done
expect_error "unknown sliver refinement" "sliver-refinement: unknown value 'maybe'" mesh "$cube" --sliver-refinement maybe --out "$tmp/bad11"
# --sliver-refinement: the parameter is reported, and off is the paper's pipeline (one pass)
for v in on off; do
  "$sk" mesh "$cube" --sliver-refinement "$v" --out "$tmp/sr-$v" --quiet --no-figure >/dev/null 2>&1
  check "--sliver-refinement $v: exit 0" [ $? -eq 0 ]
  check "--sliver-refinement $v: validated, reported" python3 -c "
import json, sys
d = json.load(open('$tmp/sr-$v/report.json'))
ok = d['ok'] and d['parameters']['sliver_refinement'] == ('$v' == 'on') and d['sliver_refinement']['passes'] >= 1
if '$v' == 'off': ok = ok and d['sliver_refinement']['passes'] == 1
sys.exit(0 if ok else 1)"
done
# --remesh: reported as not the surface as given, the cube's 12 edges kept as sharp edges
"$sk" mesh "$cube" --remesh --remesh-edge-length 0.25 --out "$tmp/remesh" --quiet --no-figure >/dev/null 2>&1
check "--remesh: exit 0" [ $? -eq 0 ]
check "--remesh: validated, reported with the input's and the remeshed counts" python3 -c "
import json, sys
d = json.load(open('$tmp/remesh/report.json'))
r = d['remesh']
ok = d['ok'] and r['input_vertices'] == 8 and r['sharp_edges'] == 12 and r['corners'] == 8
ok = ok and r['vertices'] == d['B']['input_vertices'] and r['vertices'] > 8 and r['edge_length'] == 0.25
ok = ok and abs(r['volume_change']) < 1e-12 and r['max_distance'] < 1e-12
ok = ok and r['iterations'] == 10 and r['relaxation_steps'] == 3 and r['edge_factor'] == 0
sys.exit(0 if ok else 1)"
check "--remesh: the report says the surface is not the one given" grep -q "not the surface as given" "$tmp/remesh/table.md"
check "without --remesh: remesh is null" python3 -c "
import json, sys
sys.exit(0 if json.load(open('$tmp/sr-on/report.json'))['remesh'] is None else 1)"
expect_error "--remesh-edge-length without --remesh" "remesh" mesh "$cube" --remesh-edge-length 0.1 --out "$tmp/bad12"
expect_error "negative remeshing edge length" "edge length must be" mesh "$cube" --remesh --remesh-edge-length -1 --out "$tmp/bad13"
expect_error "remeshing sharp angle out of range" "sharp angle must be in" mesh "$cube" --remesh --remesh-sharp-angle 180 --out "$tmp/bad14"
expect_error "remeshing edge factor not positive" "edge factor must be" mesh "$cube" --remesh --remesh-edge-factor 0 --out "$tmp/bad15"
"$sk" mesh "$cube" --remesh --remesh-edge-length 1e-7 --memory-budget 1G --out "$tmp/bad16" >"$tmp/out" 2>"$tmp/err"
rc=$?
check "a remeshing too fine for the memory budget: exit 4 before it runs (not $rc), one line naming it" \
  sh -c "[ $rc -eq 4 ] && [ \$(wc -l <'$tmp/err') -eq 1 ] && grep -q 'the remeshed surface, estimated from its area' '$tmp/err'"
check "no output directory after a remeshing error" [ ! -e "$tmp/bad13" ]
exit $fail
