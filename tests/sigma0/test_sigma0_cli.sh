#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CLI contract of `sliverkit sigma0` on a tiny sweep (seconds): the CSV header lines and
# columns, one row per run, determinism (two sweeps give the same bytes once the comment
# lines and the three trailing seconds_* columns are stripped), --report-only regenerates
# summary.json and report.md from the CSV alone, --resume of a finished sweep runs nothing
# and keeps its rows, and bad input is one line, exit 2.
# Usage: test_sigma0_cli.sh /path/to/sliverkit
source "$(dirname "$0")/../support/cli_lib.sh" "$1"

sweep=(sigma0 --rho0 2 --omega0 0.45 --n 80 --order random,worst-first --criterion sigma --seeds 2 --quiet)
"$sk" "${sweep[@]}" --out "$tmp/a" >"$tmp/a.out" 2>"$tmp/a.err"
check "sweep a exits 0" [ $? -eq 0 ]
"$sk" "${sweep[@]}" --out "$tmp/b" >/dev/null 2>&1
check "sweep b exits 0" [ $? -eq 0 ]

csv=$tmp/a/sigma0.csv
check "first line: # git_revision" grep -q '^# git_revision ' <(sed -n 1p "$csv")
check "second line: # command sliverkit sigma0" grep -q '^# command sliverkit sigma0 .*--rho0 2' <(sed -n 2p "$csv")
check "third line: # code_revision of a commit" grep -Eq '^# code_revision [0-9a-f]{7,}(-dirty)?$' <(sed -n 3p "$csv")
header=$(sed -n 4p "$csv")
for col in rho0_target rho0_achieved omega0 n vertices seed order criterion status min_sigma_before min_sigma_after \
           min_zeta_before_deg min_zeta_after_deg slivers_zeta5_before slivers_zeta5_after slivers_sigma001_before \
           slivers_sigma001_after fraction_weights_changed decisions mismatches; do
  check "column $col" grep -q "\(^\|,\)$col\(,\|$\)" <<<"$header"
done
check "the last three columns are the timings" \
  [ "$(awk -F, '{print $(NF-2)","$(NF-1)","$NF}' <<<"$header")" = "seconds_refinement,seconds_exudation,seconds_run" ]
check "one row per run (2 seeds x 2 orders)" [ "$(tail -n +5 "$csv" | wc -l)" -eq 4 ]
check "every row has as many fields as the header" \
  [ "$(awk -F, 'NR>=4{print NF}' "$csv" | sort -u | wc -l)" -eq 1 ]
check "every run ok" [ "$(tail -n +5 "$csv" | grep -c ',ok,')" -eq 4 ]
check "exudation does not lower sigma0" \
  awk -F, 'NR==4{for(i=1;i<=NF;i++)c[$i]=i} NR>4{if ($c["min_sigma_after"] < $c["min_sigma_before"]) exit 1}' "$csv"
strip() { grep -v '^#' "$1" | awk -F, -v OFS=, '{NF-=3; print}'; }
check "deterministic except the timing columns" cmp -s <(strip "$tmp/a/sigma0.csv") <(strip "$tmp/b/sigma0.csv")
check "summary.json written" [ -s "$tmp/a/summary.json" ]
check "report.md has the cell and ordering tables" grep -q '## Orderings, paired by seed' "$tmp/a/report.md"
check "summary.json has the ordering comparison" grep -q '"p_two_sided"' "$tmp/a/summary.json"
cp "$tmp/a/summary.json" "$tmp/summary.before"
"$sk" sigma0 --report-only "$tmp/a" >/dev/null 2>&1
check "--report-only exits 0" [ $? -eq 0 ]
check "--report-only regenerates the same summary.json" cmp -s "$tmp/summary.before" "$tmp/a/summary.json"
check "no temporary point files left" [ -z "$(ls "$tmp/a" | grep tmp-points)" ]
cp "$csv" "$tmp/csv.before"
"$sk" "${sweep[@]}" --out "$tmp/a" --resume >"$tmp/r.out" 2>/dev/null
check "--resume of a finished sweep runs nothing" grep -q ' 4 runs (0 failed, 4 resumed)' "$tmp/r.out"
check "--resume keeps the finished rows, timings included" cmp -s "$tmp/csv.before" "$csv"
if command -v gnuplot >/dev/null 2>&1; then
  check "sigma0-vs-omega0.png is a PNG" grep -q PNG <(head -c 8 "$tmp/a/sigma0-vs-omega0.png")
  check "ordering.png is a PNG" grep -q PNG <(head -c 8 "$tmp/a/ordering.png")
fi

expect_error "omega0 out of range" "omega0" sigma0 --omega0 0.6 --out "$tmp/e"
expect_error "rho0 below sqrt(6)/4" "rho0" sigma0 --rho0 0.5 --out "$tmp/e"
expect_error "unknown order" "order" sigma0 --order sideways --out "$tmp/e"
expect_error "n too small" "--n" sigma0 --n 3 --out "$tmp/e"
expect_error "n not a number" "--n" sigma0 --n abc --out "$tmp/e"
expect_error "empty list item" "empty item" sigma0 --omega0 0.2,,0.3 --out "$tmp/e"
expect_error "pair-n-rho0 length mismatch" "pair-n-rho0" sigma0 --rho0 1,2 --n 50 --pair-n-rho0 --out "$tmp/e"
expect_error "report-only without a CSV" "cannot open" sigma0 --report-only "$tmp/nowhere"
expect_error "--resume of another sweep's CSV" "written by another sweep" \
  sigma0 --rho0 1.5 --omega0 0.45 --n 80 --seeds 2 --quiet --resume --out "$tmp/a"
mkdir -p "$tmp/stale"
sed -e 's/^# code_revision .*/# code_revision 0000000/' -e "s|--out $tmp/a$|--out $tmp/stale|" "$csv" >"$tmp/stale/sigma0.csv"
expect_error "--resume of rows written by other code" "written by code revision '0000000'" \
  "${sweep[@]}" --resume --out "$tmp/stale"
expect_error "--jobs out of range" "--jobs" sigma0 --jobs 5000 --out "$tmp/e"
check "bad input runs nothing" [ ! -e "$tmp/e" ]
exit $fail
