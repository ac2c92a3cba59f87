#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The powered sigma0 study (issue 15, deliverable 6; theory paper, Section 8, "Experiments":
# how sigma0 depends on rho0 and omega0, and whether some orderings perform better): one
# sweep into experiments/sigma0/power/, resumable in parts, then its report (the Holm-corrected
# family of paired comparisons over the endpoints min sigma, 1st percentile of sigma, cells
# with sigma < 0.01, cells with zeta < 5 deg; src/studies/sigma0_comparisons.hpp).
#   experiments/sigma0/power.sh [--build DIR] [--jobs N] [--minutes M] [--out DIR]
# --minutes M stops the sweep after M minutes (the CSV keeps its finished rows; commit it);
# running the script again resumes (--resume) while the producing code is unchanged (the
# CSV's code_revision must be this checkout's: resumable_rows refuses rows of other code).
#
# Design, sizing and what it answers: experiments/sigma0/POWER.md.
# The grid (20 seeds per cell; rho0 = 1 in it; omega0 up to 0.49; the three orders):
#   rho0 1, 1.5, 2 with n 75, 600, 900 zipped (--pair-n-rho0): median vertex counts over the
#   20 seeds 1365, 1398, 1398 (2.4% apart) (measured with `sliverkit points`, seeds 1..20: within 5% of
#   one another; the sweep's report prints the achieved medians beside every rho0 test and
#   refuses a pair that is not within 5%).  Caveat: at rho0 = 1 refinement's count varies
#   between seeds from 620 to 4168 (n = 75), so the match is of the medians, not per seed.
#   omega0 0.1, 0.2, 0.3, 0.4, 0.49; orders random, worst-first, worst-cell; criterion sigma;
#   --check cross (every pumping decision double-proposed, exact-decided, counted).
#   60 point sets x 5 omega0 x 3 orders = 900 runs.
# Predicted time on this machine (2 cores, shared): the first minute of this script itself
# (30 runs, rho0 = 1, seeds 1-2, 1843 vertices) took per run 1.57 s (random), 1.56 s
# (worst-first), 7.09 s (worst-cell: its dynamic queue pumps vertices many times); earlier
# short runs at 1200-2400 vertices: 1.4-4.5 s, 1.3-5.7 s, 10-31 s; refinement ~2 s per point
# set.  300 (point set, omega0) pairs x 10.2 s + 60 x 2 s = ~3200 core-seconds: ~27 minutes
# with --jobs 2 on two free cores.  Throughput measured on the shared machine (two 1-minute
# parts of this script, the second resumed while other tests ran): 23 and 15 rows a minute,
# i.e. 40-60 minutes for the 900 rows.  If the machine is shared, run it in parts:
# power.sh --minutes 30, commit the CSV, run again (parts resume).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
source "$here/scripts/provenance.sh"
build=$here/build
jobs=2
minutes=0
out=experiments/sigma0/power
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift ;;
    --jobs) jobs=$2; shift ;;
    --minutes) minutes=$2; shift ;;
    --out) out=$2; shift ;;
    *) echo "power.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
bin=$build/sliverkit
[ -x "$bin" ] || { echo "power.sh: no $bin (run scripts/bootstrap.sh)" >&2; exit 2; }
provenance_require_clean "$0"
provenance_require_binary "$bin"
grid=(sigma0 --rho0 1,1.5,2 --n 75,600,900 --pair-n-rho0 --omega0 0.1,0.2,0.3,0.4,0.49
      --order random,worst-first,worst-cell --criterion sigma --seeds 20 --check cross --out "$out")
cd "$here"
resume=()
[ -f "$out/sigma0.csv" ] && resume=(--resume)
echo "power.sh: sliverkit ${grid[*]} ${resume[*]} --jobs $jobs (code revision $(provenance_code "$0"))" >&2
start=$(date +%s)
if [ "$minutes" -gt 0 ]; then
  set +e
  timeout --signal=TERM "${minutes}m" "$bin" "${grid[@]}" "${resume[@]}" --jobs "$jobs" --quiet
  rc=$?
  set -e
  if [ $rc -eq 124 ]; then
    echo "power.sh: stopped after $minutes minutes; $out/sigma0.csv keeps the finished rows: commit it, run again to resume" >&2
    exit 0
  fi
  [ $rc -eq 0 ] || exit $rc
else
  "$bin" "${grid[@]}" "${resume[@]}" --jobs "$jobs" --quiet
fi
"$bin" sigma0 --report-only "$out" --quiet
echo "power.sh: $out done in $(( $(date +%s) - start )) s; report $out/report.md" >&2
