#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Weights at the Weight Property's edge (issue 18, deliverable 3): `sliverkit stats --weights`
# on weight files at exactly omega0^2 N(p)^2 (omega0 the double; the largest double not above it
# where it is not a double) passes, the regular triangulation validated exactly; one ulp above
# at one point, or one ulp below 0, fails with one line naming the point, exit 2, no output
# (points numbered from 1, as the kit's other messages do).
# N(p)^2 is computed here independently (exact fractions, brute force over the torus), on
# points with dyadic coordinates.  Usage: test_weights_at_limit.sh BIN
source "$(dirname "$0")/../support/cli_lib.sh" "$1"

/usr/bin/env python3 - "$tmp" <<'PY'
import math, random, sys
from fractions import Fraction as F
out = sys.argv[1]

def torus_nn2(pts):
    """N(p)^2 of every point of S0 + Z^3, exactly, by brute force (each coordinate difference
    taken to its nearest image)."""
    res = []
    for i, p in enumerate(pts):
        best = None
        for j, q in enumerate(pts):
            if i == j:
                continue
            d2 = F(0)
            for a, b in zip(p, q):
                d = abs(F(a) - F(b))
                d = min(d, 1 - d)
                d2 += d * d
            best = d2 if best is None or d2 < best else best
        res.append(best)
    return res

def at_most(x):
    """The largest double not above the fraction x."""
    d = float(x)
    return d if F(d) <= x else math.nextafter(d, -math.inf)

def write(name, pts, ws):
    with open(f"{out}/{name}.xyz", "w") as f:
        f.writelines("%.17g %.17g %.17g\n" % p for p in pts)
    with open(f"{out}/{name}.w", "w") as f:
        f.write("sliverkit-weights 1 %d\n" % len(ws))
        f.writelines(float.hex(w) + "\n" for w in ws)

# BCC on a 4^3 grid: N(p)^2 = 3/64 everywhere; with omega0 = 1/4 the limit 3/1024 is a double.
bcc = [((i + s) / 4, (j + s) / 4, (k + s) / 4) for i in range(4) for j in range(4) for k in range(4)
       for s in (0, 0.5)]
lim = [F(1, 16) * n2 for n2 in torus_nn2(bcc)]
assert all(F(at_most(l)) == l for l in lim)
write("bcc_at", bcc, [at_most(l) for l in lim])
write("bcc_above", bcc, [at_most(l) if i != 5 else math.nextafter(at_most(l), math.inf) for i, l in enumerate(lim)])
# Random points on the grid 1/1024 (seeded), omega0 = 0.45 (the double): the limit is not a
# double; the largest double below it, and at point 17 the next one.
rng = random.Random(20261218)
pts = sorted({(rng.randrange(1024) / 1024, rng.randrange(1024) / 1024, rng.randrange(1024) / 1024)
              for _ in range(300)})
om2 = F(0.45) ** 2
lim = [om2 * n2 for n2 in torus_nn2(pts)]
at = [at_most(l) for l in lim]
assert sum(F(a) != l for a, l in zip(at, lim)) > 0
write("random_at", pts, at)
write("random_above", pts, [a if i != 17 else math.nextafter(a, math.inf) for i, a in enumerate(at)])
write("random_negative", pts, [a if i != 3 else -math.ulp(0.0) for i, a in enumerate(at)])
write("random_short", pts, at[:-1])
PY
check "the sets were written" test -s "$tmp/random_at.w"

"$sk" stats "$tmp/bcc_at.xyz" --weights "$tmp/bcc_at.w" --omega0 0.25 --json >"$tmp/bcc.json" 2>"$tmp/err"
check "BCC at omega0^2 N^2 exactly: exit 0" test $? -eq 0
check "BCC: the regular triangulation proved" grep -q '"regular_exact": true' "$tmp/bcc.json"
check "BCC: the Weight Property holds, used exactly to 1" grep -q '"max_usage_exact": "1"' "$tmp/bcc.json"
expect_error "BCC one ulp above at point 6" "bcc_above.w:7: Weight Property \[0.25\] fails at 1 points, the first point 6 \(weight 0x1.8000000000001p-9, above" \
  stats "$tmp/bcc_above.xyz" --weights "$tmp/bcc_above.w" --omega0 0.25

"$sk" stats "$tmp/random_at.xyz" --weights "$tmp/random_at.w" --omega0 0.45 --json --mesh "$tmp/r.mesh" >"$tmp/r.json" 2>"$tmp/err"
check "random at the largest double below omega0^2 N^2: exit 0" test $? -eq 0
check "random: the regular triangulation proved" grep -q '"regular_exact": true' "$tmp/r.json"
check "random: the Weight Property holds" grep -q '"ok": true' "$tmp/r.json"
check "random: the mesh written" test -s "$tmp/r.mesh"
/usr/bin/env python3 -c '
import json, sys
w = json.load(open(sys.argv[1]))["validation"]["weight_property"]
sys.exit(0 if 0.999999 < w["max_usage"] <= 1 and w["violations"] == 0 else 1)' "$tmp/r.json"
check "random: max usage just under 1" test $? -eq 0
expect_error "random one ulp above at point 18" "random_above.w:19: Weight Property \[0.45\] fails at 1 points, the first point 18 .*above omega0\^2 N\(p\)\^2" \
  stats "$tmp/random_above.xyz" --weights "$tmp/random_above.w" --omega0 0.45 --mesh "$tmp/above.mesh"
check "no mesh from a failed Weight Property" test ! -e "$tmp/above.mesh"
expect_error "one ulp below 0 (refused before the triangulation)" "random_negative.w: weight of point 4 is outside \[0, 1/64\)" \
  stats "$tmp/random_negative.xyz" --weights "$tmp/random_negative.w" --omega0 0.45
expect_error "a weights file one short" "random_short.w:.*(299 weights for the 300 points|count)" \
  stats "$tmp/random_at.xyz" --weights "$tmp/random_short.w" --omega0 0.45
expect_error "omega0 out of range" "omega0" stats "$tmp/random_at.xyz" --weights "$tmp/random_at.w" --omega0 0.5
exit $fail
