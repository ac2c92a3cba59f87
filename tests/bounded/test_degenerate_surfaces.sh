#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Degenerate bounded surfaces (issue 18, deliverable 3): a cube whose faces are fans about a
# vertex one ulp off the face's plane (vertices at one ulp from a plane, and coplanar
# neighbouring triangles), about a vertex 1e-7 from a corner (needle triangles), and about a
# vertex 1e-7 from an edge's midpoint (cap triangles, an angle within 1e-6 of 180 degrees).
# Each is a valid closed surface; `sliverkit mesh` (default options) must mesh it with every
# stage validated exactly (report.json "ok": true) -- never a crash, an internal error or an
# unvalidated mesh.  Bisection alone refuses the needles and the caps (split cap reached); the
# default's refinement fallback (issue 16) meshes them, and that is asserted here, and so is the
# rule that protected each (report.json B.protection).  `--protection bisection` must still
# refuse them the way bad input is refused: one line, exit 2, no X.mesh.
#   Usage: test_degenerate_surfaces.sh BIN
source "$(dirname "$0")/../support/cli_lib.sh" "$1"

/usr/bin/env python3 - "$tmp" <<'PY'
import math, sys
out = sys.argv[1]
corners = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
# The six faces, counter-clockwise seen from outside, and the point each fan is about, as a
# function of the face (its corners) and its outward normal.
faces = [((0, 3, 2, 1), (0, 0, -1)), ((4, 5, 6, 7), (0, 0, 1)), ((0, 1, 5, 4), (0, -1, 0)),
         ((1, 2, 6, 5), (1, 0, 0)), ((2, 3, 7, 6), (0, 1, 0)), ((3, 0, 4, 7), (-1, 0, 0))]

def write(name, centre):
    pts = [tuple(map(float, c)) for c in corners]
    tris = []
    for quad, normal in faces:
        q = [pts[i] for i in quad]
        pts.append(centre(q, normal))
        c = len(pts) - 1
        tris += [(quad[i], quad[(i + 1) % 4], c) for i in range(4)]
    with open(f"{out}/{name}.off", "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(pts), len(tris)))
        f.writelines("%r %r %r\n" % p for p in pts)
        f.writelines("3 %d %d %d\n" % t for t in tris)

def ulp_off(q, n):  # the face's centre, one ulp outward along the normal
    c = [sum(p[k] for p in q) / 4 for k in range(3)]
    return tuple(math.nextafter(c[k], math.inf * n[k]) if n[k] else c[k] for k in range(3))

def near(q, t):  # a point of the face at parameter t from q[0] towards q[2] (t tiny: a needle fan)
    return tuple(q[0][k] + t * (q[2][k] - q[0][k]) for k in range(3))

def near_edge(q, e):  # the midpoint of q[0]q[1], pushed e into the face (a cap fan)
    m = [(q[0][k] + q[1][k]) / 2 for k in range(3)]
    d = [(q[3][k] - q[0][k]) for k in range(3)]
    return tuple(m[k] + e * d[k] for k in range(3))

write("ulp_from_plane", ulp_off)
write("needles", lambda q, n: near(q, 1e-7))
write("caps", lambda q, n: near_edge(q, 1e-7))
PY

for s in ulp_from_plane:bisection needles:refinement caps:refinement; do
  rule=${s#*:} s=${s%:*}
  "$sk" mesh "$tmp/$s.off" --quiet --no-figure --out "$tmp/$s" >"$tmp/$s.out" 2>"$tmp/$s.err"
  rc=$?
  check "$s: meshed (exit $rc: $(head -c 300 "$tmp/$s.err"))" test $rc -eq 0
  check "$s: every stage validated exactly" grep -q '"ok": true' "$tmp/$s/report.json"
  check "$s: protected by $rule" grep -q "\"protection\": \"$rule\"" "$tmp/$s/report.json"
  check "$s: X.mesh written" test -s "$tmp/$s/X.mesh"
  if [ "$rule" = refinement ]; then
    "$sk" mesh "$tmp/$s.off" --protection bisection --quiet --no-figure --out "$tmp/$s-b" >"$tmp/$s-b.out" 2>"$tmp/$s-b.err"
    rc=$?
    check "$s, bisection alone: refused with exit 2 (not $rc)" test $rc -eq 2
    check "$s, bisection alone: one line naming the cap: $(head -c 200 "$tmp/$s-b.err")" \
      sh -c "[ \$(wc -l <'$tmp/$s-b.err') -eq 1 ] && grep -q 'split cap reached' '$tmp/$s-b.err'"
    check "$s, bisection alone: no X.mesh" test ! -e "$tmp/$s-b/X.mesh"
    check "$s, bisection alone: the error names the alternative, --remesh" grep -q -- '`--remesh`' "$tmp/$s-b.err"
  fi
done
exit $fail
