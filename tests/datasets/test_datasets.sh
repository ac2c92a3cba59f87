#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The data sets' programs (experiments/DATASETS.md): make_datasets builds the test shapes
# (cube, sphere, torus) and one remeshed libcgal-demo surface (hog_small, from pig.off: repair,
# hole filling, isotropic remeshing), each verified by the program itself; the written files
# pass `make_datasets check` with the same report, a second build gives the same bytes; bad
# surfaces are rejected (one line naming the defect, exit 2); bench_cgal_mesh (CGAL Mesh_3
# peer) runs on the sphere and prints JSON with positive minimum dihedral angles.
# Also: the interior dihedral angles of `check` (a cube, a 2-degree wedge); bench_cgal_mesh
# --from-mesh on sliverkit's R (the identical input of issue 16's comparison) and --features.
# Usage: test_datasets.sh /path/to/sliverkit  (make_datasets, bench_cgal_mesh beside it)
source "$(dirname "$0")/../support/cli_lib.sh" "$1"
bin=$(dirname "$sk")
md=$bin/make_datasets
bench=$bin/bench_cgal_mesh
check "make_datasets is built" test -x "$md"
check "bench_cgal_mesh is built" test -x "$bench"
[ -x "$md" ] && [ -x "$bench" ] || exit 1
# expect_error (cli_lib.sh) runs "$sk"; run it on another program
expect_error_of() { local saved=$sk; sk=$1; shift; expect_error "$@"; sk=$saved; }

tarball=/usr/share/doc/libcgal-dev/data.tar.gz
check "libcgal-demo's data.tar.gz is installed (scripts/bootstrap.sh)" test -f "$tarball"
mkdir -p "$tmp/data" "$tmp/a" "$tmp/b"
tar xzf "$tarball" -C "$tmp/data" data/meshes/pig.off 2>/dev/null
data=$tmp/data/data/meshes

"$md" build --out "$tmp/a" --cgal-data "$data" --only cube,sphere,torus,hog_small >"$tmp/a.txt" 2>"$tmp/a.err"
check "make_datasets build exits 0" test $? -eq 0
check "four report lines" test "$(grep -c '^file=' "$tmp/a.txt")" -eq 4
field() { sed -n "s|^file=[^ ]*/$1\.off.* $2=\([^ ]*\).*|\1|p" "$tmp/a.txt"; }
for s in cube sphere torus hog_small; do
  check "$s.off written" test -s "$tmp/a/$s.off"
  check "$s: one component" test "$(field "$s" components)" = 1
  check "$s: Delaunay of its vertices unique (no cospherical five)" test "$(field "$s" cospherical)" = 0
  check "$s: triangles = 2 (vertices + 2 genus - 2)" \
    test "$(field "$s" triangles)" -eq $((2 * ($(field "$s" vertices) + 2 * $(field "$s" genus) - 2)))
  check "$s: r/l max below 2 ($(field "$s" rl_max))" awk -v x="$(field "$s" rl_max)" 'BEGIN { exit !(x > 0.577 && x < 2) }'
done
for s in cube sphere torus; do
  n=$(field "$s" vertices)
  check "$s: 200-2000 vertices ($n)" test "$n" -ge 200 -a "$n" -le 2000
done
check "cube, sphere: genus 0; torus: genus 1" \
  test "$(field cube genus)$(field sphere genus)$(field torus genus)" = 001
check "hog_small: 1-3k vertices ($(field hog_small vertices))" test "$(field hog_small vertices)" -ge 1000 -a "$(field hog_small vertices)" -le 3000
check "cube volume 1" test "$(field cube volume)" = 1

# the written files pass the strict reader with the same report
for s in cube sphere torus hog_small; do
  "$md" check "$tmp/a/$s.off" >"$tmp/c.txt" 2>/dev/null
  check "check $s.off: exit 0, same report as the build" \
    test "$(cat "$tmp/c.txt")" = "$(grep "^file=$tmp/a/$s.off " "$tmp/a.txt" | sed 's/ seconds=.*//')"
done

# deterministic: same bytes from a second build
"$md" build --out "$tmp/b" --cgal-data "$data" --only cube,sphere,torus,hog_small >/dev/null 2>&1
for s in cube sphere torus hog_small; do
  check "$s.off: same bytes twice" cmp -s "$tmp/a/$s.off" "$tmp/b/$s.off"
done

# bad surfaces
off() { printf 'OFF\n'; printf '%s\n' "$@"; }
cube_v='0 0 0
1 0 0
0 1 0
1 1 0
0 0 1
1 0 1
0 1 1
1 1 1'
cube_f='3 0 2 3
3 0 3 1
3 4 5 7
3 4 7 6
3 0 1 5
3 0 5 4
3 2 6 7
3 2 7 3
3 0 4 6
3 0 6 2
3 1 3 7
3 1 7 5'
off "8 12 0" "$cube_v" "$cube_f" >"$tmp/cube12.off"
"$md" check "$tmp/cube12.off" >/dev/null 2>&1
check "the 12-triangle cube itself is accepted" test $? -eq 0
off "8 11 0" "$cube_v" "$(echo "$cube_f" | sed 1d)" >"$tmp/open.off"
off "8 12 0" "$cube_v" "$(echo "$cube_f" | awk '{ print $1, $2, $4, $3 }')" >"$tmp/inverted.off"
off "8 6 0" "$cube_v" '4 0 2 3 1
4 4 5 7 6
4 0 1 5 4
4 2 6 7 3
4 0 4 6 2
4 1 3 7 5' >"$tmp/quads.off"
off "5 3 0" '0 0 0
1 0 0
0 1 0
0 -1 0
0 0 1' '3 0 1 2
3 1 0 3
3 0 1 4' >"$tmp/book.off"
# two interpenetrating tetrahedra: closed, 2-manifold, but self-intersecting
off "8 8 0" '0 0 0
1 0 0
0 1 0
0 0 1
0.2 0.2 0.2
1.2 0.2 0.2
0.2 1.2 0.2
0.2 0.2 1.2' '3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
3 4 6 5
3 4 5 7
3 4 7 6
3 5 6 7' >"$tmp/si.off"
for prog in "$md check" "$bench"; do
  p=${prog%% *}; args=${prog#"$p"}
  name=$(basename "$p")
  # shellcheck disable=SC2086
  expect_error_of "$p" "$name: missing file" 'cannot open' $args "$tmp/nope.off"
  # shellcheck disable=SC2086
  expect_error_of "$p" "$name: open surface" 'not closed \(3 border edges\)' $args "$tmp/open.off"
  # shellcheck disable=SC2086
  expect_error_of "$p" "$name: quads" 'not a triangle mesh' $args "$tmp/quads.off"
  # shellcheck disable=SC2086
  expect_error_of "$p" "$name: non-manifold edge" 'not a 2-manifold' $args "$tmp/book.off"
  # shellcheck disable=SC2086
  expect_error_of "$p" "$name: self-intersecting" 'pairs of self-intersecting faces \(e\.g\. faces [0-9]+ and [0-9]+\)' $args "$tmp/si.off"
  # shellcheck disable=SC2086
  expect_error_of "$p" "$name: inverted" 'not oriented outward' $args "$tmp/inverted.off"
done
expect_error_of "$md" "make_datasets: unknown data set" "unknown data set 'nope'" build --out "$tmp" --only nope

# the CGAL Mesh_3 peer on the small sphere
"$bench" "$tmp/a/sphere.off" >"$tmp/bench.json" 2>"$tmp/bench.err"
check "bench_cgal_mesh on sphere.off exits 0" test $? -eq 0
python3 - "$tmp/bench.json" "$(field sphere vertices)" <<'EOF' || fail=1
import json, sys
j = json.load(open(sys.argv[1]))
ok = True
def need(what, cond):
    global ok
    print(("ok   - " if cond else "FAIL - ") + "bench_cgal_mesh: " + what)
    ok = ok and cond
need("surface vertices as in the report", j["surface_vertices"] == int(sys.argv[2]))
need("more vertices than the surface (%d)" % j["vertices"], j["vertices"] > j["surface_vertices"])
need("cells in the complex (%d)" % j["cells"], j["cells"] > 0 and j["cells"] == j["after"]["cells"])
need("cells split into next-to-boundary + interior",
     all(j[w]["cells"] == j[w]["next_to_boundary"]["cells"] + j[w]["interior"]["cells"] for w in ("before", "after")))
need("positive min dihedral before (%g) and after (%g)" % (j["before"]["min_dihedral"], j["after"]["min_dihedral"]),
     0 < j["before"]["min_dihedral"] <= 70.53 and 0 < j["after"]["min_dihedral"] <= 70.53)
need("exudation does not lower the min dihedral", j["after"]["min_dihedral"] >= j["before"]["min_dihedral"])
need("no more cells below 5 deg after than before",
     j["after"]["cells_below_5"] <= j["before"]["cells_below_5"])
need("times measured", j["seconds_make_mesh_3"] > 0 and j["seconds_exude"] > 0)
need("CGAL defaults for the exuder (time limit 0, sliver bound 0)",
     j["exude"]["time_limit"] == 0 and j["exude"]["sliver_bound"] == 0)
sys.exit(0 if ok else 1)
EOF

# the interior dihedral angles at the edges (issue 16's crease exception): 90 at a cube's
# edges, 180 at its face diagonals; a 2-degree wedge (a thin triangular prism) has 2 at its tip
check "cube: min dihedral 90, max 180, no sharp edge" \
  grep -q 'min_dihedral=90 max_dihedral=180 sharp_edges=0 ' <("$md" check "$tmp/cube12.off")
python3 - >"$tmp/wedge.off" <<'PY'
import math
a = math.radians(2); L = 1.0
pts = [(0, 0, 0), (L, 0, 0), (L * math.cos(a), L * math.sin(a), 0)]
pts += [(x, y, 1) for (x, y, _) in pts]
# prism over the triangle 0 1 2 (counter-clockwise seen from +z), outward faces
tris = [(0, 2, 1), (3, 4, 5), (0, 1, 4), (0, 4, 3), (1, 2, 5), (1, 5, 4), (2, 0, 3), (2, 3, 5)]
print("OFF"); print(len(pts), len(tris), 0)
for p in pts: print("%.17g %.17g %.17g" % p)
for t in tris: print(3, *t)
PY
wl=$("$md" check "$tmp/wedge.off")
check "2-degree wedge: min dihedral 2 ($wl)" awk -v l="$wl" 'BEGIN { match(l, /min_dihedral=[0-9.]+/); v = substr(l, RSTART + 13, RLENGTH - 13); exit !(v > 1.999 && v < 2.001) }'
check "2-degree wedge: one sharp edge" grep -q 'sharp_edges=1 ' <<<"$wl"

# --from-mesh: CGAL's exude_mesh_3 on the very mesh sliverkit's X starts from.  The R mesh of
# `sliverkit mesh` must be CGAL's own triangulation of R's points restricted to the domain
# (every tetrahedron found as a cell), with the same number of cells and the same minimum
# dihedral angle as sliverkit reports for R: the comparison is on identical input.
"$sk" mesh "$tmp/a/sphere.off" --out "$tmp/sk" --quiet --no-figure --json >"$tmp/sk.json" 2>"$tmp/sk.err"
check "sliverkit mesh on sphere.off exits 0" test $? -eq 0
"$bench" "$tmp/sk/boundary.off" --from-mesh "$tmp/sk/R.mesh" >"$tmp/fm.json" 2>"$tmp/fm.err"
check "bench_cgal_mesh --from-mesh exits 0" test $? -eq 0
python3 - "$tmp/sk.json" "$tmp/fm.json" <<'EOF' || fail=1
import json, sys
o, c = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
ok = True
def need(what, cond):
    global ok
    print(("ok   - " if cond else "FAIL - ") + "--from-mesh: " + what)
    ok = ok and cond
need("every tetrahedron of R is a cell of CGAL's triangulation", c["cells_not_found"] == 0)
need("the complex has R's cells (%d = %d)" % (c["before"]["cells"], o["R"]["all"]["tetrahedra"]),
     c["before"]["cells"] == o["R"]["all"]["tetrahedra"])
need("the same vertices (%d = %d)" % (c["vertices"], o["R"]["vertices"]), c["vertices"] == o["R"]["vertices"])
need("the same min dihedral before (%.12g = %.12g)" % (c["before"]["min_dihedral"], o["R"]["all"]["min_dihedral_deg"]),
     abs(c["before"]["min_dihedral"] - o["R"]["all"]["min_dihedral_deg"]) < 1e-9)
need("the same next-to-boundary split (%d = %d)" % (c["before"]["next_to_boundary"]["cells"], o["R"]["next_to_boundary"]["tetrahedra"]),
     c["before"]["next_to_boundary"]["cells"] == o["R"]["next_to_boundary"]["tetrahedra"])
need("exudation does not lower the min dihedral", c["after"]["min_dihedral"] >= c["before"]["min_dihedral"])
sys.exit(0 if ok else 1)
EOF
expect_error_of "$bench" "bench_cgal_mesh: --from-mesh with --size" 'excludes' "$tmp/a/sphere.off" --from-mesh "$tmp/sk/R.mesh" --size 1
printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 1\nTetrahedra\n1\n1 1 1 5 0\nEnd\n' >"$tmp/bad.mesh"
expect_error_of "$bench" "bench_cgal_mesh: --from-mesh with a bad tetrahedron" 'bad tetrahedron' "$tmp/a/sphere.off" --from-mesh "$tmp/bad.mesh"

# --features: Mesh_3 with sharp-feature protection on the cube (edges at 90 degrees)
"$bench" "$tmp/cube12.off" --features 60 >"$tmp/feat.json" 2>"$tmp/feat.err"
check "bench_cgal_mesh --features 60 on the cube exits 0" test $? -eq 0
check "--features recorded with edge_size" python3 -c "
import json, sys; j = json.load(open(sys.argv[1])); sys.exit(not (j['features'] == 60 and j['criteria']['edge_size'] > 0 and j['cells'] > 0))" "$tmp/feat.json"
exit $fail
