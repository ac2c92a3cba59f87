#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# The seed inputs of the fuzz targets (tests/fuzz/README.md): the repository's own files
# (the sigma0 sweeps' CSVs, cut to their first rows; src/studies/tables_paper.json), the
# malformed inputs of the unit tests and CLI scripts (tests/io/test_point_file.cpp,
# tests/bounded/cli_mesh.sh, tests/cli/test_cli.sh), the kit's own outputs (`sliverkit points`,
# `exude --weights`, when a sliverkit binary is given) and a few generated files (the cube and
# other closed surfaces in each surface format, ASCII and binary).  Writes OUT/<target>/<name>.
# scripts/fuzz.sh merges them with the committed corpus; only what adds coverage is kept.
#   tests/fuzz/make_seeds.py OUT [SLIVERKIT]
import os, struct, subprocess, sys, tempfile

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
out = sys.argv[1]
sk = sys.argv[2] if len(sys.argv) > 2 else None


def put(target, name, data):
    d = os.path.join(out, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


# ---- points (.xyz, .pts) ----
xyz = {
    "ok": "0.1 0.2 0.3\n0.4 0.5 0.6\n",
    "count_comments_crlf": "2\r\n# comment\r\n0.1 0.2 0.3\r\n\r\n0.4 0.5 0.6\r\n",
    "two_coords": "0.1 0.2 0.3\n0.4 0.5\n",
    "text": "0.1 0.2 0.3\n0.4 0.5x 0.6\n",
    "nan_inf": "0.1 0.2 0.3\n\n0.4 nan 0.6\ninf 0.2 0.3\n",
    "outside": "0.1 0.2 1\n0.1 -0.2 0.5\n",
    "duplicate_two_ways": "0.1 0.2 0.3\n0x1.999999999999ap-4 0.2 0.3\n",
    "bad_count": "3\n0.1 0.2 0.3\n0.4 0.5 0.6\n",
    "extremes": "0 0.99999999999999989 4.9406564584124654e-324\n2.2250738585072014e-308 2.2250738585072009e-308 0.1\n",
    "zeros": "0 0 0\n-0 0 0\n",
}
for k, v in xyz.items():
    put("xyz", k, v)
pts = {
    "ok": "sliverkit-points 1 2\n0x1p-1 0x1p-2 0x1p-3\n0x1.8p-1 0x1p-4 0x1p-1074\n",
    "empty": "sliverkit-points 1 0\n",
    "bad_header": "sliverkit-points 2 1\n0x1p-1 0x1p-2 0x1p-3\n",
    "short": "sliverkit-points 1 3\n0x1p-1 0x1p-2 0x1p-3\n0x1p-2 0x1p-2 0x1p-3\n",
    "long": "sliverkit-points 1 1\n0x1p-1 0x1p-2 0x1p-3\n0x1p-2 0x1p-2 0x1p-3\n",
    "blank_inside": "sliverkit-points 1 2\n0x1p-1 0x1p-2 0x1p-3\n\n0x1p-2 0x1p-2 0x1p-3\n",
    "text": "sliverkit-points 1 1\n0x1p-1 0x1q-2 0x1p-3\n",
    "outside": "sliverkit-points 1 1\n0x1p+0 0x1p-2 0x1p-3\n",
    "duplicate": "sliverkit-points 1 2\n0x1p-1 0x1p-2 0x1p-3\n0x1p-1 0x1p-2 0x1p-3\n",
    "nan": "sliverkit-points 1 1\n-nan 0x1p-2 0x1p-3\n",
    "huge_count": "sliverkit-points 1 999999999999\n0x1p-1 0x1p-2 0x1p-3\n",
}
for k, v in pts.items():
    put("pts", k, v)

# ---- weights ----
weights = {
    "ok": "sliverkit-weights 1 4\n0x0p+0\n-0x1.8p-3\n0x1.fffffffffffffp+1023\n0x1p-1074\n",
    "empty": "sliverkit-weights 1 0\n",
    "decimal_crlf": "sliverkit-weights 1 2\r\n0.1\r\n-1e-3\r\n\n",
    "short": "sliverkit-weights 1 3\n0x1p-1\n0x1p-2\n",
    "long": "sliverkit-weights 1 1\n0x1p-1\n0x1p-2\n",
    "two_fields": "sliverkit-weights 1 1\n0x1p-1 0x1p-2\n",
    "nan_inf": "sliverkit-weights 1 3\n-nan\ninf\n1e999\n",
    "huge_count": "sliverkit-weights 1 999999999999\n0x1p-1\n",
    "overflow_hex": "sliverkit-weights 1 1\n0x1p+1024\n",
}
for k, v in weights.items():
    put("weights", k, v)

# ---- exact numbers (sliverkit tet) ----
numbers = ["1/3", "-7/8", "0.1", "-2.5e-3", "+.5", "5.", "1e10000", "1e-10000", "1e10001", "1e0000007",
           "1/0", "nan", "-inf", "abc", "0,0,0", "1/3,0.5,-2e-3,0.01", "1,2", "0x1p3", "1e", "1.2.3",
           "123456789012345678901234567890/987654321", "0.000000000000000000000001e-300"]
for i, v in enumerate(numbers):
    put("rational", "n%02d" % i, v)

# ---- surfaces ----
cube_pts = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
cube_tri = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4), (1, 2, 6), (1, 6, 5), (2, 3, 7),
            (2, 7, 6), (3, 0, 4), (3, 4, 7)]
tet_pts = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
tet_tri = [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)]
oct_pts = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
oct_tri = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
surfaces = {
    "cube": (cube_pts, cube_tri),
    "tet": (tet_pts, tet_tri),
    "octahedron_tenths": ([(x * 0.1, y * 0.1, z * 0.1) for x, y, z in oct_pts], oct_tri),
    "cube_inward": (cube_pts, [(a, c, b) for a, b, c in cube_tri]),
    "cube_open": (cube_pts, cube_tri[:-1]),
    "cube_flipped_one": (cube_pts, [(0, 1, 2)] + cube_tri[1:]),
    "cube_degenerate": (cube_pts + [(0.5, 0, 0)], cube_tri + [(0, 1, 8)]),
    "two_cubes": (cube_pts + [(x + .5, y + .5, z + .5) for x, y, z in cube_pts],
                  cube_tri + [(a + 8, b + 8, c + 8) for a, b, c in cube_tri]),
}


def off(p, t, quad=False):
    s = "OFF\n# a comment\n%d %d 0\n" % (len(p), len(t))
    s += "".join("%r %r %r\n" % tuple(map(float, q)) for q in p)
    s += "".join("3 %d %d %d\n" % f for f in t)
    return s


def ply_ascii(p, t):
    s = "ply\nformat ascii 1.0\nelement vertex %d\nproperty double x\nproperty double y\nproperty double z\n" % len(p)
    s += "element face %d\nproperty list uchar int vertex_indices\nend_header\n" % len(t)
    s += "".join("%r %r %r\n" % tuple(map(float, q)) for q in p)
    s += "".join("3 %d %d %d\n" % f for f in t)
    return s


def ply_binary(p, t, endian="<", name="binary_little_endian"):
    s = ("ply\nformat %s 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
         "element face %d\nproperty list uchar int vertex_indices\nend_header\n" % (name, len(p), len(t))).encode()
    s += b"".join(struct.pack(endian + "fff", *q) for q in p)
    s += b"".join(struct.pack(endian + "Biii", 3, *f) for f in t)
    return s


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def stl_ascii(p, t):
    s = "solid fuzz\n"
    for f in t:
        a, b, c = (p[i] for i in f)
        s += " facet normal %r %r %r\n  outer loop\n" % tuple(map(float, normal(a, b, c)))
        s += "".join("   vertex %r %r %r\n" % tuple(map(float, q)) for q in (a, b, c))
        s += "  endloop\n endfacet\n"
    return s + "endsolid fuzz\n"


def stl_binary(p, t):
    s = b"binary STL from tests/fuzz/make_seeds.py".ljust(80, b" ") + struct.pack("<I", len(t))
    for f in t:
        a, b, c = (p[i] for i in f)
        s += struct.pack("<12fH", *normal(a, b, c), *a, *b, *c, 0)
    return s


def obj(p, t, style=0):
    s = "# fuzz seed\no cube\n" + "".join("v %r %r %r\n" % tuple(map(float, q)) for q in p)
    if style == 0:
        s += "".join("f %d %d %d\n" % tuple(i + 1 for i in f) for f in t)
    elif style == 1:
        s += "vn 0 0 1\nvt 0 0\n" + "".join("f %d/1/1 %d/1/1 %d/1/1\n" % tuple(i + 1 for i in f) for f in t)
    else:  # negative (relative) indices
        s += "".join("f %d %d %d\n" % tuple(i - len(p) for i in f) for f in t)
    return s


for name, (p, t) in surfaces.items():
    put("surface_off", name, off(p, t))
    put("surface_ply", name, ply_ascii(p, t))
    put("surface_stl", name, stl_ascii(p, t))
    put("surface_obj", name, obj(p, t))
put("surface_ply", "cube_binary_le", ply_binary(cube_pts, cube_tri))
put("surface_ply", "cube_binary_be", ply_binary(cube_pts, cube_tri, ">", "binary_big_endian"))
put("surface_stl", "cube_binary", stl_binary(cube_pts, cube_tri))
put("surface_stl", "tet_binary", stl_binary(tet_pts, tet_tri))
put("surface_obj", "cube_slashes", obj(cube_pts, cube_tri, 1))
put("surface_obj", "cube_relative", obj(cube_pts, cube_tri, 2))
put("surface_off", "cube_quads", "OFF\n8 6 0\n" + "".join("%d %d %d\n" % q for q in cube_pts) +
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n")
put("surface_off", "coff", "COFF\n4 4 0\n" + "".join("%d %d %d 255 0 0 255\n" % q for q in tet_pts) +
    "".join("3 %d %d %d\n" % f for f in tet_tri))
put("surface_off", "noff", "NOFF\n4 4 0\n" + "".join("%d %d %d 0 0 1\n" % q for q in tet_pts) +
    "".join("3 %d %d %d\n" % f for f in tet_tri))
put("surface_off", "homogeneous", "4OFF\n4 4 0\n" + "".join("%d %d %d 2\n" % q for q in tet_pts) +
    "".join("3 %d %d %d\n" % f for f in tet_tri))
put("surface_off", "nan", off([(float("nan"), 0, 0)] + cube_pts[1:], cube_tri).replace("nan", "nan"))
put("surface_off", "garbage", "not a surface\n")
put("surface_off", "huge_counts", "OFF\n1000000000 1000000000 0\n0 0 0\n")

# ---- sigma0.csv ----
for sweep in ("main", "ntrend", "power"):
    with open(os.path.join(root, "experiments/sigma0", sweep, "sigma0.csv")) as f:
        lines = f.read().splitlines(True)
    put("sigma0_csv", sweep + "_head", "".join(lines[:12]))
with open(os.path.join(root, "experiments/sigma0/main/sigma0.csv")) as f:
    lines = f.read().splitlines(True)
put("sigma0_csv", "no_header", "".join(l for l in lines[:3]))
put("sigma0_csv", "short_row", "".join(lines[:4]) + lines[5].rsplit(",", 3)[0] + "\n")
put("sigma0_csv", "failed_row", "".join(lines[:4]) + "1.5,,,0.1,5000,uniform,,1,random,sigma,failed:refinement: cap;x,,,,,,,,,,,,,,,,,,,,,\n")

# ---- the paper's tables (JSON) ----
with open(os.path.join(root, "src/studies/tables_paper.json")) as f:
    paper = f.read()
put("paper_tables", "tables_paper", paper)
put("paper_tables", "empty_tables", '{"tables": []}')
put("paper_tables", "no_tables", '{"source": "x"}')
put("paper_tables", "missing_key", '{"tables": [{"table": 1, "name": "a", "title": "A", "rows": {}}]}')
put("paper_tables", "truncated", paper[:700])

# ---- the kit's own outputs ----
if sk:
    with tempfile.TemporaryDirectory() as tmp:
        for ext in ("xyz", "pts"):
            f = os.path.join(tmp, "p." + ext)
            subprocess.run([sk, "points", "--n", "60", "--rho0", "2", "--out", f], check=True, stdout=subprocess.DEVNULL)
            put(ext, "sliverkit_points", open(f, "rb").read())
        w = os.path.join(tmp, "w.weights")
        subprocess.run([sk, "exude", "--points", os.path.join(tmp, "p.pts"), "--weights", w, "--criterion", "sigma"],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        put("weights", "sliverkit_exude", open(w, "rb").read())
