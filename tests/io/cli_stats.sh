#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CLI contract of `sliverkit stats`: JSON keys, exact validation (default on, --rho0
# certificate), determinism (same bytes), the same numbers
# from .pts and .xyz, --plot / --mesh outputs; malformed point files rejected with one line
# naming file and line, exit 2, and no output file.  Usage: cli_stats.sh /path/to/sliverkit
source "$(dirname "$0")/../support/cli_lib.sh" "$1"

no_outputs() {  # no file named out.* (nor a temporary) was left in $tmp
  ! ls "$tmp"/out.* >/dev/null 2>&1
}

# A point set: 400 points from the point generator, in both formats (same seed, same points).
"$sk" points --n 400 --rho0 0 --seed 7 --out "$tmp/p.pts" >/dev/null 2>&1
"$sk" points --n 400 --rho0 0 --seed 7 --out "$tmp/p.xyz" >/dev/null 2>&1
check "points wrote p.pts and p.xyz" test -s "$tmp/p.pts" -a -s "$tmp/p.xyz"

"$sk" stats "$tmp/p.xyz" --json >"$tmp/a.json" 2>"$tmp/err"
check "stats --json exits 0" test $? -eq 0
for key in vertices tetrahedra max_radius_edge min_sigma min_dihedral_deg radius_edge_bins \
           dihedral_true_bins dihedral_folded_bins taxonomy slivers validation; do
  check "json has \"$key\"" grep -q "\"$key\":" "$tmp/a.json"
done
check "json: 400 vertices" grep -Eq '"vertices": 400,?$' "$tmp/a.json"
# Exact validation (issue 4's "--self-check") runs by default and is reported.
check "json: exact validation passed" grep -Eq '"delaunay_exact": true' "$tmp/a.json"
check "json: validation ok" sh -c "grep -A40 '\"validation\": {' '$tmp/a.json' | grep -Eq '^    \"ok\": true'"
check "json: volumes sum to 1 exactly" grep -q '"volume_is_one": true' "$tmp/a.json"
check "json: validation reports facets" grep -Eq '"facets": [1-9][0-9]*' "$tmp/a.json"
check "json: validation reports filter failures" grep -Eq '"filter_failures": [0-9]+' "$tmp/a.json"
check "json: no problem" grep -q '"problem": ""' "$tmp/a.json"
"$sk" stats "$tmp/p.xyz" --json --no-self-check >"$tmp/n.json"
check "--no-self-check: validation is null" grep -q '"validation": null' "$tmp/n.json"
"$sk" stats "$tmp/p.xyz" --json --self-check >"$tmp/s.json"
check "--self-check is the default" cmp -s "$tmp/a.json" "$tmp/s.json"
"$sk" stats "$tmp/p.xyz" >"$tmp/v.txt"
check "table: exact validation line" grep -q '^exact validation: periodic Delaunay triangulation proved' "$tmp/v.txt"
# issue 4's "Done when", scaled down: refined to rho0 = 1, then certified exactly.
"$sk" points --n 300 --rho0 1 --seed 3 --out "$tmp/r.xyz" >/dev/null 2>&1
"$sk" stats "$tmp/r.xyz" --json --rho0 1 >"$tmp/r.json"
check "refined set: stats --rho0 1 exits 0" test $? -eq 0
check "refined set: Ratio Property [1] certified" sh -c "grep -A8 '\"ratio_property\": {' '$tmp/r.json' | grep -q '\"ok\": true'"
check "refined set: max_radius_edge <= 1" awk '/"max_radius_edge":/ { v = $2; sub(",", "", v); if (v + 0 > 1) bad = 1; n++ } END { exit (n > 0 && !bad) ? 0 : 1 }' "$tmp/r.json"
expect_error "Ratio Property failure is an error" 'Ratio Property \[0\.7\] fails: [0-9]+ cells' stats "$tmp/r.xyz" --json --rho0 0.7
"$sk" stats "$tmp/p.xyz" --json >"$tmp/b.json"
check "deterministic JSON (same bytes)" cmp -s "$tmp/a.json" "$tmp/b.json"
"$sk" stats "$tmp/p.pts" --json >"$tmp/c.json"
check ".pts and .xyz give the same statistics" cmp -s "$tmp/a.json" "$tmp/c.json"
"$sk" stats "$tmp/p.xyz" >"$tmp/t1" && "$sk" stats "$tmp/p.xyz" >"$tmp/t2"
check "deterministic table" cmp -s "$tmp/t1" "$tmp/t2"
check "table has the r/l row" grep -q '^r/l ' "$tmp/t1"
"$sk" stats "$tmp/p.xyz" --json --convention folded >"$tmp/f.json"
check "--convention folded is reported" grep -q '"dihedral_convention": "folded"' "$tmp/f.json"

# Outputs: plot, .vtu, .mesh.
if command -v gnuplot >/dev/null 2>&1; then
  "$sk" stats "$tmp/p.xyz" --plot "$tmp/fig3.png" >/dev/null
  check "--plot writes a PNG" test "$(head -c 4 "$tmp/fig3.png" | od -An -c | tr -d ' ')" = '211PNG'
fi
"$sk" stats "$tmp/p.xyz" --mesh "$tmp/m.vtu" >/dev/null
check "--mesh .vtu is VTK XML" grep -q '<VTKFile type="UnstructuredGrid"' "$tmp/m.vtu"
check "--mesh .vtu has the zeta field" grep -q 'Name="zeta"' "$tmp/m.vtu"
"$sk" stats "$tmp/p.xyz" --mesh "$tmp/m.mesh" >/dev/null
check "--mesh .mesh is Medit" grep -q '^MeshVersionFormatted 2' "$tmp/m.mesh"
check "no temporary left" test -z "$(ls "$tmp" | grep '\.tmp$')"

# Malformed point files: one line naming file and line, exit 2, no output file.
printf '0.1 0.2 0.3\n0.4 0.5\n' >"$tmp/short.xyz"
expect_error "missing coordinate" 'short\.xyz:2: expected 3 coordinates' stats "$tmp/short.xyz" --mesh "$tmp/out.vtu"
printf '0.1 0.2 0.3\n0.4 0.5x 0.6\n' >"$tmp/text.xyz"
expect_error "text in a number" "text\.xyz:2: not a number: '0\.5x'" stats "$tmp/text.xyz" --plot "$tmp/out.png"
printf '0.1 0.2 0.3\nnan 0.5 0.6\n' >"$tmp/nan.xyz"
expect_error "NaN" 'nan\.xyz:2: NaN' stats "$tmp/nan.xyz" --mesh "$tmp/out.mesh"
printf '0.1 0.2 0.3\n0.4 inf 0.6\n' >"$tmp/inf.xyz"
expect_error "Inf" 'inf\.xyz:2: infinite' stats "$tmp/inf.xyz"
printf '0.1 0.2 0.3\n0.4 0.5 1.0\n' >"$tmp/out_of_cube.xyz"
expect_error "outside [0,1)" 'out_of_cube\.xyz:2: z = .1\.0. lies outside \[0, 1\)' stats "$tmp/out_of_cube.xyz"
printf '0.1 0.2 0.3\n0.4 0.5 0.6\n0.1 0.2 0.3\n' >"$tmp/dup.xyz"
expect_error "duplicate" 'dup\.xyz:3: duplicate point \(same coordinates as line 1\)' stats "$tmp/dup.xyz" --mesh "$tmp/out.vtu"
printf '5\n0.1 0.2 0.3\n0.4 0.5 0.6\n' >"$tmp/count.xyz"
expect_error "bad count (.xyz)" 'count\.xyz:1: the count line announces 5' stats "$tmp/count.xyz"
head -n 100 "$tmp/p.pts" >"$tmp/trunc.pts"
expect_error "bad count (.pts, truncated)" 'trunc\.pts:100: the header announces 400 points, the file ends after 99' \
  stats "$tmp/trunc.pts" --json --mesh "$tmp/out.vtu"
expect_error "missing file" 'nope\.xyz:0: cannot open' stats "$tmp/nope.xyz"
expect_error "unknown extension" 'unknown point file extension' stats "$tmp/p.txt"
check "no output file after any error" no_outputs

# Bad options.
expect_error "--mesh extension" 'unknown mesh file extension' stats "$tmp/p.xyz" --mesh "$tmp/out.obj"
expect_error "--plot extension" 'must end in \.png' stats "$tmp/p.xyz" --plot "$tmp/out.jpg"
expect_error "--convention" "--convention must be 'true' or 'folded'" stats "$tmp/p.xyz" --convention sine
expect_error "--fuzzy range" '--fuzzy must lie in \(0, 1/3\)' stats "$tmp/p.xyz" --fuzzy 0.5
expect_error "--sliver-sigma text" '--sliver-sigma' stats "$tmp/p.xyz" --sliver-sigma abc
# gnuplot missing: a clear error and no PNG.
( PATH=/nonexistent; "$sk" stats "$tmp/p.xyz" --plot "$tmp/out.png" >"$tmp/out_stdout" 2>"$tmp/err" ); rc=$?
check "no gnuplot: exit 2 naming gnuplot" sh -c "[ $rc -eq 2 ] && grep -q 'needs gnuplot' '$tmp/err'"
rm -f "$tmp/out_stdout"
check "no gnuplot: no PNG" no_outputs

exit $fail
