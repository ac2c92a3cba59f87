#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# The degenerate periodic point sets of issue 18 (deliverable 3), one home for the test
# (tests/exudation/test_degenerate_points.sh) and the soak (experiments/soak.sh):
#   cubic, fcc   perfect lattices (k^3 cells): Delaunay triangulations degenerate everywhere
#   bcc          the body-centred lattice, not degenerate: the control
#   ulp_pairs    300 uniform points, and 20 more each one ulp (in x) from one of them
#   ulp_faces    the 300, and points at one ulp from the unit cube's faces (the periodic wrap)
#   binades      the 300 with some coordinates scaled by 1e-6 and 1e-3 (many binades)
# Each set is written as OUT/NAME.xyz (17 significant digits: every double exactly).
#   degenerate_sets.py OUT SEED [K]
import itertools
import math
import random
import sys


def sets(seed, k=6):
    cells = list(itertools.product(range(k), repeat=3))

    def lattice(basis):
        return [((i + a) / k, (j + b) / k, (l + c) / k) for i, j, l in cells for a, b, c in basis]

    rng = random.Random(seed)
    u = [(rng.random(), rng.random(), rng.random()) for _ in range(300)]
    top = math.nextafter(1.0, 0)
    return {
        "cubic": lattice([(0, 0, 0)]),
        "fcc": lattice([(0, 0, 0), (0.5, 0.5, 0), (0.5, 0, 0.5), (0, 0.5, 0.5)]),
        "bcc": lattice([(0, 0, 0), (0.5, 0.5, 0.5)]),
        "ulp_pairs": u + [(math.nextafter(p[0], 2), p[1], p[2]) for p in u[:20]],
        "ulp_faces": u + [(top, 0.5, 0.5), (0.0, 0.25, 0.75), (5e-324, 0.3, 0.3), (0.7, top, 0.1), (0.2, 0.6, top)],
        "binades": [(p[0] * 1e-6 if i % 3 == 0 else p[0], p[1] * 1e-3 if i % 5 == 0 else p[1], p[2])
                    for i, p in enumerate(u)],
    }


def write_sets(out, seed, k=6):
    for name, pts in sets(seed, k).items():
        with open(f"{out}/{name}.xyz", "w") as f:
            for p in pts:
                f.write("%.17g %.17g %.17g\n" % p)


def main():
    write_sets(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]) if len(sys.argv) > 3 else 6)


if __name__ == "__main__":
    main()
