#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Where the slivers of a `sliverkit mesh` run are (issue 16, a diagnostic): reads OUT/X.mesh and
# OUT/boundary.off of `sliverkit mesh SURFACE --out OUT` and counts X's cells with a true minimum
# dihedral angle below 5 degrees by (boundary vertices, boundary facets, flat), where flat means
# |det| / l^3 < 1e-12 (l the longest edge): four nearly coplanar points, rounding's work.
# Doubles only (a diagnostic; the kit's statistics decide slivers exactly).
#   experiments/sliver_kinds.py OUT
import math, sys
from collections import Counter


def read_mesh(path):
    lines = open(path).read().split("\n")
    i = lines.index("Vertices")
    n = int(lines[i + 1])
    points = [tuple(float(x) for x in lines[i + 2 + k].split()[:3]) for k in range(n)]
    i = lines.index("Tetrahedra")
    m = int(lines[i + 1])
    cells = [tuple(int(x) - 1 for x in lines[i + 2 + k].split()[:4]) for k in range(m)]
    return points, cells


def read_off(path):
    w = open(path).read().split()
    if w[0] != "OFF":
        sys.exit(f"sliver_kinds.py: {path}: not an OFF file")
    nv, nf = int(w[1]), int(w[2])
    pts = [tuple(float(w[4 + 3 * k + j]) for j in range(3)) for k in range(nv)]
    o = 4 + 3 * nv
    tris = [tuple(int(w[o + 4 * k + j]) for j in range(1, 4)) for k in range(nf)]
    return pts, tris


def sub(a, b): return (a[0] - b[0], a[1] - b[1], a[2] - b[2])
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
def norm(a): return math.sqrt(dot(a, a))


def min_dihedral(v):
    best = 180.0
    for i, j in [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]:
        k, l = [x for x in range(4) if x not in (i, j)]
        e = sub(v[j], v[i])
        n1, n2 = cross(e, sub(v[k], v[i])), cross(e, sub(v[l], v[i]))
        d = norm(n1) * norm(n2)
        if d == 0:
            return 0.0
        best = min(best, math.degrees(math.acos(max(-1.0, min(1.0, dot(n1, n2) / d)))))
    return best


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: experiments/sliver_kinds.py OUT  (the --out directory of sliverkit mesh)")
    out = sys.argv[1]
    points, cells = read_mesh(out + "/X.mesh")
    bpts, btris = read_off(out + "/boundary.off")
    index = {p: k for k, p in enumerate(points)}
    try:
        bmap = [index[p] for p in bpts]
    except KeyError:
        sys.exit("sliver_kinds.py: a boundary vertex is not a vertex of X.mesh")
    on_boundary = set(bmap)
    faces = {tuple(sorted(bmap[v] for v in t)) for t in btris}
    kinds = Counter()
    for c in cells:
        v = [points[k] for k in c]
        if min_dihedral(v) >= 5:
            continue
        nb = sum(1 for k in c if k in on_boundary)
        nf = sum(1 for i in range(4) if tuple(sorted(c[:i] + c[i + 1:])) in faces)
        l = max(norm(sub(v[a], v[b])) for a in range(4) for b in range(a + 1, 4))
        flat = abs(dot(cross(sub(v[1], v[0]), sub(v[2], v[0])), sub(v[3], v[0]))) / l ** 3 < 1e-12
        kinds[(nb, nf, flat)] += 1
    print(f"{out}: {sum(kinds.values())} cells of X below 5 degrees (doubles)")
    print("boundary vertices | boundary facets | flat | cells")
    for (nb, nf, flat), n in sorted(kinds.items()):
        print(f"{nb} | {nf} | {'yes' if flat else 'no'} | {n}")


main()
