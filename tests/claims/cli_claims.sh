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

# JSON: every claim of issue 6 with the five keys; the statuses of issue 15.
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
# The verdict vocabulary (issue 15, src/claims/status.hpp), its threshold stated.
words = {"violated", "undecided", "not_exercised", "vacuous", "bound_only", "held_tight", "held_loose",
         "identity_verified"}
for n, c in claims.items():
    if c["status"] not in words or any(s["status"] not in words for s in c["steps"]):
        print("FAIL: claim", n, "has a status outside the vocabulary:", c["status"]); sys.exit(1)
if d.get("tight_ratio") != 0.999:
    print("FAIL: tight_ratio not stated:", d.get("tight_ratio")); sys.exit(1)
want = {2: "held_tight", 9: "not_exercised", 10: "bound_only", 11: "bound_only", 15: "vacuous"}
for n, w in want.items():
    if claims[n]["status"] != w:
        print("FAIL: claim", n, "status", claims[n]["status"], "expected", w); sys.exit(1)
# Not exercised: no ratio (no sentinel 0 or 1).
if claims[9]["sup_ratio"] is not None or claims[9]["steps"][1]["sup_ratio"] is not None:
    print("FAIL: claim 9 prints a ratio although not exercised"); sys.exit(1)
if not claims[10]["status_detail"].startswith("lower bound: G ⊂ K"):
    print("FAIL: claim 10 does not say which way the bound goes:", claims[10]["status_detail"]); sys.exit(1)
b = claims[15].get("baseline", {})
if "unweighted Delaunay" not in b.get("name", "") or b.get("violations") != 0 or b.get("held", 0) <= 0:
    print("FAIL: the Sliver Theorem's baseline is not reported:", b); sys.exit(1)
if "also met by the unweighted Delaunay triangulation" not in claims[15]["status_detail"]:
    print("FAIL: vacuous does not name the baseline:", claims[15]["status_detail"]); sys.exit(1)
EOF
grep -q "^statuses: held_tight if sup LHS/RHS >= 0.999" <("$bin" claims --claim 2 --samples 10) ||
  { echo "FAIL: the text output does not state the tightness threshold"; fail=1; }

# Issue 15: a step's sup LHS/RHS over the grid is printed with the (rho0, omega0) attaining it.
"$bin" claims --claim 4 --samples 50 --seed 7 >"$tmp/sup"
[ "$(grep -c '^      sup at rho0=[0-9.]* omega0=[0-9.]*$' "$tmp/sup")" -eq "$(grep -Ec '^  [A-Za-z_0-9]+ +(conclusion|step|repair E[0-9]+) .* [0-9][0-9.e-]* +[a-z_]+$' "$tmp/sup")" ] ||
  { echo "FAIL: a step's sup LHS/RHS is printed without the (rho0, omega0) attaining it"; fail=1; }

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

# --empirical (issue 7): bad sizes are errors; a small report is a function of the options
# (same bytes twice, PNGs included), has the table, the growth of G, the distributions, and
# links every PNG it writes.
expect_error "empirical table-n too small" --empirical --table-n 5
expect_error "empirical malformed trend" --empirical --table-n 300 --trend abc
expect_error "empirical non-integer trend" --empirical --table-n 300 --trend 300.5
expect_error "empirical assignments 0" --empirical --table-n 300 --assignments 0
for k in 1 2; do
  "$bin" claims --empirical --table-n 300 --rho0 2 --omega0 0.45 --assignments 2 --seed 3 --plots "$tmp/pl" \
    --out "$tmp/emp$k.md" >"$tmp/emp$k.stdout" || { echo "FAIL: --empirical exit $?"; fail=1; }
  mkdir -p "$tmp/pl$k" && cp "$tmp"/pl/*.png "$tmp/pl$k/" 2>/dev/null
done
cmp -s "$tmp/emp1.md" "$tmp/emp2.md" || { echo "FAIL: --empirical, same seed, different markdown"; fail=1; }
cmp -s "$tmp/emp1.md" "$tmp/emp1.stdout" || { echo "FAIL: --empirical --out differs from stdout"; fail=1; }
for png in nu-cdf-rho2-omega0.45.png degree-rho2-omega0.45.png growth-rho2-omega0.45.png; do
  [ "$(head -c 4 "$tmp/pl1/$png" | od -An -c | tr -d ' ')" = "211PNG" ] || { echo "FAIL: $png is not a PNG"; fail=1; }
  cmp -s "$tmp/pl1/$png" "$tmp/pl2/$png" || { echo "FAIL: $png differs between runs"; fail=1; }
  grep -qF "(pl/$png)" "$tmp/emp1.md" || { echo "FAIL: $png not linked from the markdown"; fail=1; }
done
for want in '^| claim .* | status |$' '^| 9 pairs with angle qpu < eta0 .* | - | not_exercised' '| vacuous (also met by' \
            '| bound_only (lower bound: G ⊂ K' '^| 6 max N(z)/N(x)' '^| 11 max degree' '^### How good is G' '^| nu(p, G), full G' \
            '^| +random-2 ' '^| +trajectories '; do
  grep -q -- "$want" "$tmp/emp1.md" || { echo "FAIL: --empirical output lacks $want"; fail=1; }
done

# --errata (issue 15): the repairs of paper-constants/ERRATA.md as checked steps; the repair E3 as
# first argued is false (a shrunk counterexample), the corrected one holds; same seed, same bytes.
expect_error "--errata with --search" --errata --search
"$bin" claims --errata --claim 4 --claim 5 --samples 300 --seed 1 --rho0 1,2 --omega0 0.3 >"$tmp/err1.txt" 2>&1 || { echo "FAIL: --errata exit $?"; fail=1; }
"$bin" claims --errata --claim 4 --claim 5 --samples 300 --seed 1 --rho0 1,2 --omega0 0.3 --json >"$tmp/err1.json" 2>&1 || { echo "FAIL: --errata --json exit $?"; fail=1; }
"$bin" claims --errata --claim 4 --claim 5 --samples 300 --seed 1 --rho0 1,2 --omega0 0.3 >"$tmp/err2.txt" 2>&1
cmp -s "$tmp/err1.txt" "$tmp/err2.txt" || { echo "FAIL: --errata, same seed, different output"; fail=1; }
grep -A1 '^  E3 E3_parallelogram_as_stated:' "$tmp/err1.txt" | grep -q '^    violated (' || { echo "FAIL: --errata: E3 as stated is not violated"; cat "$tmp/err1.txt"; fail=1; }
grep -A1 '^  E3 E3_parallelogram:' "$tmp/err1.txt" | grep -q '^    held_tight' || { echo "FAIL: --errata: corrected E3 not held_tight"; fail=1; }
grep -q '^  E4 E4_section:' "$tmp/err1.txt" || { echo "FAIL: --errata: no E4"; fail=1; }
python3 - "$tmp/err1.json" <<'PY' || fail=1
import json, sys
j = json.load(open(sys.argv[1]))
rows = {r["id"]: r for r in j["repairs"]}
assert set(r["erratum"] for r in j["repairs"]) == {"E3", "E4"}, rows.keys()
assert all(r["role"] == "repair" and r["claim"] in (4, 5) for r in j["repairs"])
bad = rows["E3_parallelogram_as_stated"]
assert bad["status"] == "violated" and bad["violations"] > 0 and "counterexample" in bad, bad
assert rows["E3_parallelogram"]["violations"] == 0
PY
"$bin" claims --claim 4 --samples 50 --seed 1 --json | python3 -c '
import json, sys
steps = json.load(sys.stdin)["claims"][0]["steps"]
assert [s["erratum"] for s in steps if s["role"] == "repair"] == ["E3"] * 5, steps' || { echo "FAIL: claims --json repair rows"; fail=1; }

[ "$fail" -eq 0 ] && echo "cli_claims: all checks passed"
exit "$fail"
