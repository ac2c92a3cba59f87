#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Speed-up of `sliverkit sigma0` from 1 to 2 ranks (issue 8, "Measure"), back to back on this
# machine: the same sweep as one process with one worker (--jobs 1), as `mpirun -np 2` (one
# worker per rank) and as one process with two local workers (--jobs 2), REPEATS times in
# turn, so that a change of the machine's load hits all three alike.  Prints nproc and the load
# average before each run, a markdown table of the wall times and speed-ups, and whether every
# CSV equals the first one but for the three seconds_* columns.
# Usage: experiments/sigma0/speedup.sh [BUILD_DIR] [REPEATS] [sweep arguments ...]
#   default sweep: --rho0 2,3 --n 5000 --omega0 0.2,0.45 --order random,worst-first --seeds 2 (16 runs)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build}
repeats=${2:-2}
shift $(( $# >= 2 ? 2 : $# ))
sk=$(realpath "$build/sliverkit")
args=("$@")
[ ${#args[@]} -gt 0 ] || args=(--rho0 2,3 --n 5000 --omega0 0.2,0.45 --order random,worst-first --seeds 2)
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
declare -A total
notime() { awk -F, -v OFS=, '/^#/{print; next} {NF -= 3; print}' "$1"; }
same=yes
echo "# $("$sk" --version), nproc $(nproc), sweep: sigma0 ${args[*]}"
for r in $(seq 1 "$repeats"); do
  for mode in one mpi2 jobs2; do
    case $mode in
      one) cmd=("$sk" sigma0 "${args[@]}" --jobs 1) ;;
      mpi2) cmd=(mpirun -np 2 "$sk" sigma0 "${args[@]}") ;;
      jobs2) cmd=("$sk" sigma0 "${args[@]}" --jobs 2) ;;
    esac
    mkdir -p "$work/$mode-$r"
    load=$(cut -d' ' -f1-3 /proc/loadavg)
    t0=$(date +%s.%N)
    (cd "$work/$mode-$r" && "${cmd[@]}" --quiet --out sweep >out 2>err)
    t=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN{print b - a}')
    total[$mode]=$(awk -v a="${total[$mode]:-0}" -v b="$t" 'BEGIN{print a + b}')
    echo "# round $r $mode: $(printf '%.1f' "$t") s (load average before: $load)"
    cmp -s <(notime "$work/one-1/sweep/sigma0.csv") <(notime "$work/$mode-$r/sweep/sigma0.csv") || same=no
  done
done
one=${total[one]}
echo
echo "| mode | wall time, mean of $repeats (s) | speed-up over 1 process, 1 worker |"
echo "| --- | ---: | ---: |"
for mode in one mpi2 jobs2; do
  case $mode in one) name="1 process, --jobs 1" ;; mpi2) name="mpirun -np 2 (1 worker per rank)" ;; jobs2) name="1 process, --jobs 2" ;; esac
  awk -v n="$name" -v t="${total[$mode]}" -v r="$repeats" -v o="$one" 'BEGIN{printf "| %s | %.1f | %.2fx |\n", n, t / r, o / t}'
done
echo
echo "every CSV equal to the first but for the seconds_* columns: $same"
[ "$same" = yes ]
