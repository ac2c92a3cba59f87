#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The memory budget (issue 18, deliverable 6; src/resources/memory_budget.hpp): every command
# takes --memory-budget; a run that would exceed it stops while it grows with one line naming
# the stage, the size and the budget, exit 4, and no output file; a bad budget is bad input
# (exit 2); the same runs under a sufficient budget succeed; sigma0's workers share the budget.
# Usage: test_memory_budget.sh BIN
source "$(dirname "$0")/../support/cli_lib.sh" "$1"

# expect_budget <description> <args...>: exit 4, one line on stderr naming the budget.
expect_budget() {
  local what=$1; shift
  "$sk" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  if [ "$rc" -eq 4 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] &&
     grep -Eq '^sliverkit: error: memory budget: at [0-9]+ vertices \(.*\), .*over the budget of' "$tmp/err"; then
    echo "ok   - $what: $(cat "$tmp/err")"
  else
    echo "FAIL - $what (rc=$rc, stderr: $(head -c 400 "$tmp/err"))"; fail=1
  fi
}

# Bad budgets: one line, exit 2, before any work.
expect_error "a budget that is not a size" "--memory-budget 'lots': not a size" points --n 10 --out "$tmp/p.pts" --memory-budget lots
expect_error "an unknown unit" "unknown unit 'X'" exude --n 10 --memory-budget 12X
expect_error "a percentage over 100" "percentage must be in" mesh "$tmp/none.off" --memory-budget 150%
expect_error "under the process's own size" "under 16 MiB" constants --memory-budget 1M
check "no point file from a refused budget" test ! -e "$tmp/p.pts"

# points: 2000 points refine to about 41,000 (experiments/MEMORY.md): ~180 MiB predicted.
expect_budget "points stops while refining" points --n 2000 --rho0 1 --seed 1 --out "$tmp/p.pts" --memory-budget 64M
grep -q "vertices (the refinement to Ratio Property), the run would need" "$tmp/err"
check "points: the stage named" test $? -eq 0
check "points: no output file" test ! -e "$tmp/p.pts"
check "points: no temporary left" test ! -e "$tmp/p.pts.tmp"
"$sk" points --n 300 --rho0 1 --seed 1 --out "$tmp/small.pts" --memory-budget 1G >/dev/null 2>"$tmp/err"
check "points under a sufficient budget succeeds" test $? -eq 0 -a -s "$tmp/small.pts"

# exude: the same growth, and a point file too large for the budget refused as it is read.
expect_budget "exude --n stops while refining" exude --n 2000 --seed 1 --memory-budget 64M --weights "$tmp/w" --mesh "$tmp/X.mesh"
check "exude: no weights file" test ! -e "$tmp/w"
check "exude: no mesh file" test ! -e "$tmp/X.mesh"
"$sk" points --n 3000 --rho0 0 --seed 2 --out "$tmp/big.pts" --memory-budget none >/dev/null 2>&1
expect_budget "exude --points: a file over the budget" exude --points "$tmp/big.pts" --memory-budget 16M
grep -Eq "at 3000 vertices \(the point file\)" "$tmp/err"
check "exude --points: the file named" test $? -eq 0
"$sk" exude --points "$tmp/small.pts" --quiet --memory-budget 1G >/dev/null 2>"$tmp/err"
check "exude under a sufficient budget succeeds" test $? -eq 0

# mesh: an icosphere of 2,562 vertices, whose mesh has 5,861: 44M passes the surface (42 MiB
# predicted) and stops in the sink insertion.
/usr/bin/env python3 - "$tmp/ico.off" <<'PY'
import math, sys
t = (1 + 5 ** 0.5) / 2
v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
     (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
v = [tuple(c / math.sqrt(sum(x * x for x in p)) for c in p) for p in v]
f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
     (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
     (8, 6, 7), (9, 8, 1)]
for _ in range(4):
    mid = {}
    def m(a, b):
        k = (min(a, b), max(a, b))
        if k not in mid:
            p = [(x + y) / 2 for x, y in zip(v[a], v[b])]
            r = math.sqrt(sum(x * x for x in p))
            v.append(tuple(x / r for x in p))
            mid[k] = len(v) - 1
        return mid[k]
    f = [g for a, b, c in f for g in ((a, m(a, b), m(c, a)), (b, m(b, c), m(a, b)), (c, m(c, a), m(b, c)),
                                      (m(a, b), m(b, c), m(c, a)))]
with open(sys.argv[1], "w") as out:
    out.write("OFF\n%d %d 0\n" % (len(v), len(f)))
    out.writelines("%.17g %.17g %.17g\n" % p for p in v)
    out.writelines("3 %d %d %d\n" % t for t in f)
PY
expect_budget "mesh stops as the mesh grows" mesh "$tmp/ico.off" --quiet --no-figure --out "$tmp/m" --memory-budget 44M
grep -q "(the sink insertion (R))" "$tmp/err"
check "mesh: stopped in the sink insertion" test $? -eq 0
check "mesh: no X.mesh" test ! -e "$tmp/m/X.mesh"
"$sk" mesh "$tmp/ico.off" --quiet --no-figure --out "$tmp/m2" --memory-budget 2G >/dev/null 2>"$tmp/err"
check "mesh under a sufficient budget succeeds" test $? -eq 0 -a -s "$tmp/m2/X.mesh"
# sigma0: the budget is shared by the worker processes; a run over its share is recorded as
# failed (the sweep goes on), and the same sweep in one job, with the whole budget, runs.
sweep=(sigma0 --rho0 1 --omega0 0.45 --n 500 --order random --criterion sigma --seeds 2 --quiet --memory-budget 120M)
"$sk" "${sweep[@]}" --jobs 2 --out "$tmp/s2" >/dev/null 2>&1
check "sigma0 --jobs 2 under a shared budget finishes" test $? -eq 0
check "sigma0 --jobs 2: each run over its share recorded as failed" \
  test "$(grep -c 'failed:refinement: memory budget: at [0-9]* vertices.*over the budget of 60.0 MiB (--memory-budget 120M; shared by 2 jobs)' "$tmp/s2/sigma0.csv")" -eq 2
"$sk" "${sweep[@]}" --jobs 1 --out "$tmp/s1" >/dev/null 2>&1
check "sigma0 --jobs 1: the whole budget suffices" test "$(grep -c ',ok,' "$tmp/s1/sigma0.csv")" -eq 2
exit $fail
