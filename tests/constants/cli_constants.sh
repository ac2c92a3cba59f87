#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `sliverkit constants`: JSON keys, grids, determinism, --output, and one-line errors with
# exit code 2 for every malformed or out-of-range parameter.
# Usage: bash cli_constants.sh /path/to/sliverkit
set -u
bin=${1:?usage: cli_constants.sh /path/to/sliverkit}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

# ---- the issue's "done when" command ----
"$bin" constants --rho0 1 --omega0 0.45 --format json >"$tmp/a.json" 2>"$tmp/a.err" || fail "json run exited $?"
for key in rho0 omega0 c2 C2 c3 C3 c4 C4 c5 C5 tau M c_exp log10_cT log10_rho1 log10_eta0 c9 \
           log10_m log10_log10_nu0 log10_log10_delta0 log10_c12 log10_c14 log10_neg_log10_sigma0 \
           log10_c8 log10_C8 C9; do
  grep -q "^  \"$key\": " "$tmp/a.json" || fail "json lacks key $key"
done
grep -q '^  "rho0": "1",$' "$tmp/a.json" || fail "rho0 not echoed as the exact decimal"
grep -q '^  "omega0": "0.45",$' "$tmp/a.json" || fail "omega0 not echoed as the exact decimal"
# every enclosure has lo and hi strings
n_lo=$(grep -c '"lo": "' "$tmp/a.json"); n_hi=$(grep -c '"hi": "' "$tmp/a.json")
[ "$n_lo" -ge 24 ] && [ "$n_lo" = "$n_hi" ] || fail "expected >= 24 lo/hi pairs, got $n_lo/$n_hi"
# known leading digits (independently: tau = pi/12 at rho0 = 1; log10(-log10 sigma0) ~ 1672.51)
grep -A1 '"tau": {' "$tmp/a.json" | grep -q '"lo": "2.6179938779914943653e-1"' || fail "tau lo"
grep -A1 '"log10_neg_log10_sigma0": {' "$tmp/a.json" | grep -q '"lo": "1.67251' || fail "sigma0 lo"
[ -s "$tmp/a.err" ] && fail "json run wrote to stderr: $(cat "$tmp/a.err")"

# ---- determinism: same input, same bytes ----
"$bin" constants --rho0 1 --omega0 0.45 --format json >"$tmp/b.json"
cmp -s "$tmp/a.json" "$tmp/b.json" || fail "json output not deterministic"

# ---- grids ----
"$bin" constants --rho0 1:3:0.5 --omega0 0.05:0.45:0.05 --format csv >"$tmp/g.csv" || fail "grid csv exited $?"
lines=$(wc -l <"$tmp/g.csv")
[ "$lines" = 46 ] || fail "grid csv should have 1 + 5*9 lines, has $lines"
head -1 "$tmp/g.csv" | grep -q '^rho0,omega0,digits,c2_lo,c2_hi,' || fail "csv header"
grep -q '^3,0.45,20,' "$tmp/g.csv" || fail "csv lacks the (3, 0.45) row"
"$bin" constants --rho0 1:2:1 --omega0 0.1 --format json >"$tmp/g.json" || fail "grid json exited $?"
head -c 1 "$tmp/g.json" | grep -q '\[' || fail "grid json should be an array"
[ "$(grep -c '^    "rho0": ' "$tmp/g.json")" = 2 ] || fail "grid json should hold 2 objects"
"$bin" constants --rho0 1:1.5:0.5 --omega0 0.2 --format markdown >"$tmp/g.md" || fail "markdown exited $?"
[ "$(grep -c '^| 1' "$tmp/g.md")" = 2 ] || fail "markdown rows"
"$bin" constants --rho0 1 --omega0 0.3 >"$tmp/t.txt" || fail "table exited $?"
grep -q '^log10_neg_log10_sigma0' "$tmp/t.txt" || fail "table lacks sigma0 row"

# ---- --output writes the same bytes atomically ----
"$bin" constants --rho0 1 --omega0 0.45 --format json --output "$tmp/out/c.json" || fail "--output exited $?"
cmp -s "$tmp/a.json" "$tmp/out/c.json" || fail "--output differs from stdout"
[ -e "$tmp/out/c.json.tmp" ] && fail "--output left a temporary file"

# ---- catalog ----
"$bin" constants --list --format csv >"$tmp/cat.csv" || fail "--list exited $?"
head -1 "$tmp/cat.csv" | grep -q '^name,symbol,claim,formula_as_printed,formula_evaluated,depends_on,notes$' || fail "catalog header"
[ "$(wc -l <"$tmp/cat.csv")" = 25 ] || fail "catalog should list 24 constants"

# ---- errors: exit 2, one line, naming the constraint ----
expect_error() {  # expect_error <pattern> args...
  local pattern=$1; shift
  "$bin" constants "$@" >"$tmp/e.out" 2>"$tmp/e.err"
  local rc=$?
  [ "$rc" = 2 ] || fail "'$*' exited $rc, expected 2"
  [ "$(wc -l <"$tmp/e.err")" = 1 ] || fail "'$*' error is not one line: $(cat "$tmp/e.err")"
  grep -q '^sliverkit: error: ' "$tmp/e.err" || fail "'$*' error prefix: $(cat "$tmp/e.err")"
  grep -qF -- "$pattern" "$tmp/e.err" || fail "'$*' error should mention '$pattern': $(cat "$tmp/e.err")"
  [ -s "$tmp/e.out" ] && fail "'$*' wrote to stdout on error"
}
expect_error "(0, 1/2)" --rho0 1 --omega0 0.5
expect_error "(0, 1/2)" --rho0 1 --omega0 0
expect_error "(0, 1/2)" --rho0 1 --omega0 -0.1
expect_error "(0, 1/2)" --rho0 1 --omega0 0.3:0.6:0.1
expect_error "sqrt(6)/4" --rho0 0.6 --omega0 0.3
expect_error "sqrt(6)/4" --rho0 0.4 --omega0 0.3
expect_error "arcsin(1/(2 rho0))" --rho0 0.3 --omega0 0.3
expect_error "not a number" --rho0 nan --omega0 0.3
expect_error "not a number" --rho0 inf --omega0 0.3
expect_error "not a number" --rho0 1 --omega0 NaN
expect_error "not a number" --rho0 1 --omega0 0x1p-2
expect_error "not a number" --rho0 1abc --omega0 0.3
expect_error "exponent" --rho0 1e999999 --omega0 0.3
expect_error "malformed grid" --rho0 1:2 --omega0 0.3
expect_error "malformed grid" --rho0 1:2:3:4 --omega0 0.3
expect_error "step must be positive" --rho0 1:2:0 --omega0 0.3
expect_error "step must be positive" --rho0 1:2:-0.5 --omega0 0.3
expect_error "stop must not be below" --rho0 2:1:0.5 --omega0 0.3
expect_error "more than" --rho0 1:2:1e-9 --omega0 0.3
expect_error "digits" --rho0 1 --omega0 0.3 --digits 3
expect_error "--rho0 is required" --omega0 0.3
expect_error "--omega0 is required" --rho0 1
expect_error "format" --rho0 1 --omega0 0.3 --format xml

if [ "$fails" -ne 0 ]; then
  echo "$fails failure(s)" >&2
  exit 1
fi
echo "cli_constants: all checks passed"
