# SPDX-License-Identifier: MIT
# Contract of `sliverkit claims`: bad parameters are one-line errors with exit code 2; the
# JSON reports every claim with claim/samples/violations/sup_ratio/status; the output is a
# function of the options (same seed, same bytes), for the checks and for --search.
# Usage: bash cli_claims.sh /path/to/sliverkit
set -u
bin="$1"
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

expect_error() {  # expect_error <description> <args...>
  local what="$1"; shift
  "$bin" claims "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  if [ "$rc" -ne 2 ]; then echo "FAIL ($what): exit $rc, expected 2"; fail=1; return; fi
  if [ "$(wc -l <"$tmp/err")" -ne 1 ]; then echo "FAIL ($what): error is not one line:"; cat "$tmp/err"; fail=1; fi
  if [ -s "$tmp/out" ]; then echo "FAIL ($what): wrote to stdout"; fail=1; fi
}

expect_error "omega0 = 1/2" --claim 2 --omega0 0.5
expect_error "omega0 = 0" --claim 2 --omega0 0
expect_error "omega0 negative" --claim 2 --omega0=-0.1
expect_error "rho0 below sqrt(6)/4" --claim 3 --rho0 0.6
expect_error "samples 0" --claim 2 --samples 0
expect_error "samples negative" --claim 2 --samples=-5
expect_error "unknown claim" --claim 99
expect_error "no claim" --samples 10
expect_error "both --claim and --all" --claim 2 --all
expect_error "malformed rho0" --claim 2 --rho0 abc
expect_error "iterations 0" --claim 2 --search --iterations 0

# JSON: every claim of issue 6 with the five keys.
"$bin" claims --all --samples 20 --json >"$tmp/all.json" || { echo "FAIL: --all --json exit $?"; fail=1; }
python3 - "$tmp/all.json" <<'EOF' || fail=1
import json, sys
d = json.load(open(sys.argv[1]))
claims = {c["claim"]: c for c in d["claims"]}
missing = {1, 2, 3, 4, 5, 12, 13, 14} - set(claims)
if missing:
    print("FAIL: claims missing from --all --json:", sorted(missing)); sys.exit(1)
for n, c in claims.items():
    for k in ("claim", "samples", "violations", "sup_ratio", "status"):
        if k not in c:
            print("FAIL: claim", n, "lacks key", k); sys.exit(1)
    if c["samples"] <= 0:
        print("FAIL: claim", n, "evaluated no configuration"); sys.exit(1)
    if not c["steps"]:
        print("FAIL: claim", n, "has no steps"); sys.exit(1)
for n in (1, 13):
    if claims[n]["status"] != "identity_verified":
        print("FAIL: claim", n, "status", claims[n]["status"]); sys.exit(1)
EOF

# Determinism: checks and search, text and JSON.
"$bin" claims --claim 4 --samples 50 --seed 7 >"$tmp/a" && "$bin" claims --claim 4 --samples 50 --seed 7 >"$tmp/b"
cmp -s "$tmp/a" "$tmp/b" || { echo "FAIL: same seed, different text output"; fail=1; }
"$bin" claims --claim 2 --claim 3 --search --iterations 200 --samples 20 --seed 3 --json >"$tmp/a" &&
  "$bin" claims --claim 2 --claim 3 --search --iterations 200 --samples 20 --seed 3 --json >"$tmp/b"
cmp -s "$tmp/a" "$tmp/b" || { echo "FAIL: same seed, different --search output"; fail=1; }
"$bin" claims --claim 4 --samples 50 --seed 8 >"$tmp/c"
cmp -s "$tmp/a" "$tmp/c" && { echo "FAIL: different seeds, same output"; fail=1; }

# --out writes the same bytes as stdout.
"$bin" claims --claim 2 --samples 10 --out "$tmp/file" >"$tmp/stdout"
cmp -s "$tmp/file" "$tmp/stdout" || { echo "FAIL: --out differs from stdout"; fail=1; }

[ "$fail" -eq 0 ] && echo "cli_claims: all checks passed"
exit "$fail"
