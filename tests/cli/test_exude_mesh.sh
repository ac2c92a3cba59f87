#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CLI contract of `sliverkit exude --mesh`: the final weighted triangulation written as VTK
# .vtu / Medit .mesh with per-cell fields, one cell per tetrahedron of the report, the same
# bytes on a second run; a bad extension is rejected before any work (one line, exit 2, no
# file).  Usage: test_exude_mesh.sh /path/to/sliverkit
source "$(dirname "$0")/../support/cli_lib.sh" "$1"

args=(exude --n 200 --rho0 2 --seed 4 --quiet)
"$sk" "${args[@]}" --json --mesh "$tmp/a.vtu" >"$tmp/a.json" 2>"$tmp/err"
check "exude --mesh .vtu exits 0" test $? -eq 0
check ".vtu is VTK XML" grep -q '<VTKFile type="UnstructuredGrid"' "$tmp/a.vtu"
for f in sigma zeta zeta_folded radius_edge shape_class point_index; do
  check ".vtu has the $f field" grep -q "Name=\"$f\"" "$tmp/a.vtu"
done
cells=$(grep -o 'NumberOfCells="[0-9]*"' "$tmp/a.vtu" | tr -dc 0-9)
after=$(awk '/"after": \{/ { in_after = 1 } in_after && /"tetrahedra":/ { v = $2; sub(",", "", v); print v; exit }' "$tmp/a.json")
check "one .vtu cell per tetrahedron after exudation ($cells = $after)" test -n "$cells" -a "$cells" = "$after"
# Same bytes from the same point file.  (With --n, the refinement's CGAL triangulation in the
# same process leaves the final cell order varying from run to run; the report is identical.)
"$sk" points --n 200 --rho0 2 --seed 4 --out "$tmp/p.pts" >/dev/null 2>&1
"$sk" exude --points "$tmp/p.pts" --quiet --mesh "$tmp/c.vtu" >/dev/null 2>&1
"$sk" exude --points "$tmp/p.pts" --quiet --mesh "$tmp/d.vtu" >/dev/null 2>&1
check "deterministic .vtu from a point file (same bytes)" cmp -s "$tmp/c.vtu" "$tmp/d.vtu"
"$sk" "${args[@]}" --mesh "$tmp/a.mesh" >/dev/null 2>&1
check ".mesh is Medit" grep -q '^MeshVersionFormatted 2' "$tmp/a.mesh"
check ".mesh has tetrahedra" grep -q '^Tetrahedra' "$tmp/a.mesh"
check "no temporary left" test -z "$(ls "$tmp" | grep '\.tmp$')"

"$sk" "${args[@]}" --mesh "$tmp/out.obj" >"$tmp/out" 2>"$tmp/err"
rc=$?
check "bad --mesh extension: exit 2, one line" sh -c "[ $rc -eq 2 ] && [ \$(wc -l <'$tmp/err') -eq 1 ] && grep -q 'unknown mesh file extension' '$tmp/err'"
check "bad --mesh extension: no file" test ! -e "$tmp/out.obj"

exit $fail
