#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CLI contract of `sliverkit tet` and `sliverkit run`: the README's worked example answers
# exactly; the main job (`run --quick`, a small study) writes its report with the keys,
# validated runs, figures, and the same content twice (timings aside); bad input gives one
# line on stderr naming the problem, exit code 2, no output file; output is deterministic.  Usage: test_cli.sh /path/to/sliverkit
source "$(dirname "$0")/../support/cli_lib.sh" "$1"

# --help lists the subcommands
"$sk" --help >"$tmp/help" 2>&1
check "--help lists tet" grep -q "tet" "$tmp/help"
check "--help lists run" grep -q "run" "$tmp/help"

# The README's worked example, exactly.
sliver=(0,0,1/20 1,0,-1/20 1,1,1/20 0,1,-1/20)
"$sk" tet "${sliver[@]}" --other 1/2,1/2,1 --other 1/2,1/2,-1 >"$tmp/ex" 2>&1
check "worked example exits 0" test $? -eq 0
check "volume -1/30" grep -q "volume V            = -1/30" "$tmp/ex"
check "sigma^2 = 10000/9272709" grep -q "sigma^2 = V^2/L^6   = 10000/9272709" "$tmp/ex"
check "X^2 = 201/400" grep -q "X^2 = 201/400" "$tmp/ex"
check "H(0) D = 1/102" grep -q "H(0) D = 1/102" "$tmp/ex"
check "W_qrs = [0, 199/1900]" grep -q "W_qrs = \[0, 199/1900" "$tmp/ex"
check "min dihedral 11.36 deg" grep -q "min dihedral: true 11.364876967 deg" "$tmp/ex"
"$sk" tet "${sliver[@]}" --other 1/2,1/2,1 --json >"$tmp/ex.json"
check "json has exact sigma2" grep -q '"exact": "10000/9272709"' "$tmp/ex.json"
check "json has existence_interval" grep -q '"existence_interval"' "$tmp/ex.json"

# Determinism: same input, same bytes.
"$sk" tet "${sliver[@]}" --other 1/2,1/2,1 --json >"$tmp/ex2.json"
check "deterministic json" cmp -s "$tmp/ex.json" "$tmp/ex2.json"
(cd "$tmp" && "$sk" run --worked-example --out r1 >/dev/null && "$sk" run --worked-example --out r2 >/dev/null)
check "run --worked-example writes its report" test -s "$tmp/r1/worked-example.json"
check "run --worked-example is deterministic" cmp -s "$tmp/r1/worked-example.json" "$tmp/r2/worked-example.json"

# The main job (`sliverkit run`), small (--quick): the same study twice, in two directories.
mkdir -p "$tmp/a" "$tmp/b"
(cd "$tmp/a" && "$sk" run --quick --quiet >"$tmp/run.txt" 2>"$tmp/run.err")
check "run --quick exits 0" test $? -eq 0
(cd "$tmp/b" && "$sk" run --quick --quiet >/dev/null 2>&1)
check "run writes out/report.json" test -s "$tmp/a/out/report.json"
check "run writes out/report.md" test -s "$tmp/a/out/report.md"
check "run writes the point file" test -s "$tmp/a/out/points.pts"
for key in command git_revision seeds input before runs tetrahedra min_sigma min_dihedral_deg \
           dihedral_folded dihedral_below_5_deg_true sigma_below_threshold decisions mismatches decision_counters \
           validation seconds_exudation seconds_total; do
  check "report.json has \"$key\"" grep -q "\"$key\":" "$tmp/a/out/report.json"
done
check "report.json: four runs" test "$(grep -c '"name": "\(sigma\|zeta\)-\(random\|worst-first\)"' "$tmp/a/out/report.json")" -eq 4
check "report.json: every run validated exactly" test "$(grep -c '"passed": true' "$tmp/a/out/report.json")" -eq 4
check "report.json: decisions counted" grep -Eq '"decisions": [1-9][0-9]*' "$tmp/a/out/report.json"
check "table: exact validation passed" grep -Eq '^  exact validation +- +passed +passed +passed +passed$' "$tmp/run.txt"
check "table: min sigma row" grep -q '^  min sigma = V/L^3 ' "$tmp/run.txt"
check "table: mismatches row" grep -q '^  mismatches (exact used) ' "$tmp/run.txt"
check "report.md has the table" grep -q '^| min dihedral, true (deg) |' "$tmp/a/out/report.md"
check "report.md names the command" grep -q 'Command: `sliverkit run --n 100 ' "$tmp/a/out/report.md"
check "report.md names the revision" grep -q '^Revision: `' "$tmp/a/out/report.md"
check "deterministic report.json (timings aside)" \
  cmp -s <(grep -v '"seconds' "$tmp/a/out/report.json") <(grep -v '"seconds' "$tmp/b/out/report.json")
check "deterministic report.md (timings aside)" \
  cmp -s <(grep -v 'seconds\|Total time' "$tmp/a/out/report.md") <(grep -v 'seconds\|Total time' "$tmp/b/out/report.md")
check "deterministic point file" cmp -s "$tmp/a/out/points.pts" "$tmp/b/out/points.pts"
check "deterministic weights (bit for bit)" cmp -s "$tmp/a/out/runs/zeta-worst-first.weights" "$tmp/b/out/runs/zeta-worst-first.weights"
if command -v gnuplot >/dev/null 2>&1; then
  for f in sigma-distribution dihedral-distribution fig3-before fig3-after; do
    check "run writes $f.png" test "$(head -c 4 "$tmp/a/out/$f.png" | od -An -c | tr -d ' ')" = '211PNG'
  done
fi
check "run leaves no temporary" test -z "$(find "$tmp/a/out" -name '*.tmp')"
expect_error "run: rho0 too small" "rho0 must be at least" run --quick --rho0 0.5 --out "$tmp/bad"
expect_error "run: omega0 = 1/2" "omega0 must lie in \(0, 1/2\)" run --quick --omega0 0.5 --out "$tmp/bad"
check "run: no report after an error" test ! -e "$tmp/bad"

# Bad input: one line, exit 2, no output file.
expect_error "three points" "exactly 4 weighted points" tet 0,0,0 1,0,0 0,1,0
expect_error "unparsable number" "point 2: not a number: 'abc'" tet 0,0,0 abc,0,0 0,1,0 0,0,1
expect_error "NaN" "NaN is not allowed" tet 0,0,0 nan,0,0 0,1,0 0,0,1
expect_error "Inf" "infinity is not allowed" tet 0,0,0 1,0,0 0,inf,0 0,0,1
expect_error "zero denominator" "zero denominator" tet 0,0,0 1/0,0,0 0,1,0 0,0,1
expect_error "too many coordinates" "must be x,y,z or x,y,z,weight" tet 0,0,0,0,0 1,0,0 0,1,0 0,0,1
expect_error "coplanar" "degenerate tetrahedron" tet 0,0,0 1,0,0 0,1,0 1,1,0
expect_error "coincident points" "coincide" tet 0,0,0 0,0,0 0,1,0 0,0,1
expect_error "negative weight" "weight of point 1 is negative" tet 0,0,0,-1/100 1,0,0 0,1,0 0,0,1
expect_error "weight above omega0^2 N^2" "exceeds omega0\^2 N\(p\)\^2" tet 0,0,0,1/4 1,0,0 0,1,0 0,0,1
expect_error "omega0 = 1/2" "omega0 must lie in \(0, 1/2\)" tet 0,0,0 1,0,0 0,1,0 0,0,1 --omega0 1/2
expect_error "omega0 = 0" "omega0 must lie in \(0, 1/2\)" tet 0,0,0 1,0,0 0,1,0 0,0,1 --omega0 0
expect_error "unknown option" "" tet 0,0,0 1,0,0 0,1,0 0,0,1 --bogus
"$sk" tet 0,0,0 1,0,0 0,1,0 1,1,0 --out "$tmp/bad.txt" 2>/dev/null
check "no output file on error" test ! -e "$tmp/bad.txt" -a ! -e "$tmp/bad.txt.tmp"
"$sk" tet 0,0,0 1,0,0 0,1,0 0,0,1 --out "$tmp/good.txt" >/dev/null
check "output file written on success" test -s "$tmp/good.txt"

exit $fail
