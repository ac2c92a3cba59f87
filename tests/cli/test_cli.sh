#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CLI contract of `sliverkit tet` and `sliverkit run`: the README's worked example answers
# exactly; bad input gives one line on stderr naming the problem, exit code 2, no output
# file; output is deterministic.  Usage: test_cli.sh /path/to/sliverkit
set -u
sk=$(realpath "$1")
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

check() {  # check <description> <condition command...>
  local what=$1; shift
  if "$@"; then echo "ok   - $what"; else echo "FAIL - $what"; fail=1; fi
}

expect_error() {  # expect_error <description> <message regex> <args...>
  local what=$1 pattern=$2; shift 2
  "$sk" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  local lines
  lines=$(wc -l <"$tmp/err")
  if [ "$rc" -eq 2 ] && [ "$lines" -eq 1 ] && grep -Eq "$pattern" "$tmp/err"; then
    echo "ok   - $what: $(cat "$tmp/err")"
  else
    echo "FAIL - $what (rc=$rc, stderr: $(cat "$tmp/err"))"; fail=1
  fi
}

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
(cd "$tmp" && "$sk" run --out r1 >/dev/null && "$sk" run --out r2 >/dev/null)
check "run writes its report" test -s "$tmp/r1/worked-example.json"
check "run is deterministic" cmp -s "$tmp/r1/worked-example.json" "$tmp/r2/worked-example.json"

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
