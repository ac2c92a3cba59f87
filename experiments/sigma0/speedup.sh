#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Speed-up of `sliverkit sigma0` from 1 to 2 ranks (issue 8, "Measure"), back to back on this
# machine: the same sweep as one process with one worker (--jobs 1), as `mpirun -np 2` (one
# worker per rank) and as one process with two local workers (--jobs 2), REPEATS times in
# turn, so that a change of the machine's load hits all three alike.  Prints nproc and the load
# average before each run, a markdown table of the wall times and speed-ups, and whether every
# CSV equals the first one but for the three seconds_* columns.  Also the CPU time (user + sys
# of the process and all its workers) of each process, per rank under mpirun: on a busy machine
# the wall times say little, while total CPU / CPU of the busiest rank is the speed-up that two
# otherwise idle cores would give (the work split and the overhead of the second rank).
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
declare -A total cputot cpumax
# cpu.RANK: bash's `times`, whose second line "XmY.YYYs XmY.YYYs" is the user and sys time of
# the command and of everything it waited for (its workers and their per-run children).
cpu=(bash -c '"$0" "$@"; rc=$?; times >"cpu.${OMPI_COMM_WORLD_RANK:-0}"; exit $rc')
seconds() { for f in "$@"; do sed -n 2p "$f"; done | sed 's/m/ /g; s/s//g' | awk '{print $1 * 60 + $2 + $3 * 60 + $4}'; }
notime() { awk -F, -v OFS=, '/^#/{print; next} {NF -= 3; print}' "$1"; }
same=yes
echo "# $("$sk" --version), nproc $(nproc), sweep: sigma0 ${args[*]}"
for r in $(seq 1 "$repeats"); do
  for mode in one mpi2 jobs2; do
    case $mode in
      one) cmd=("${cpu[@]}" "$sk" sigma0 "${args[@]}" --jobs 1) ;;
      mpi2) cmd=(mpirun -np 2 "${cpu[@]}" "$sk" sigma0 "${args[@]}") ;;
      jobs2) cmd=("${cpu[@]}" "$sk" sigma0 "${args[@]}" --jobs 2) ;;
    esac
    mkdir -p "$work/$mode-$r"
    load=$(cut -d' ' -f1-3 /proc/loadavg)
    t0=$(date +%s.%N)
    (cd "$work/$mode-$r" && "${cmd[@]}" --quiet --out sweep >out 2>err)
    t=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN{print b - a}')
    total[$mode]=$(awk -v a="${total[$mode]:-0}" -v b="$t" 'BEGIN{print a + b}')
    c=$(seconds "$work/$mode-$r"/cpu.* | awk '{s += $1; if ($1 > m) m = $1} END{print s, m}')
    cputot[$mode]=$(awk -v a="${cputot[$mode]:-0}" -v b="${c% *}" 'BEGIN{print a + b}')
    cpumax[$mode]=$(awk -v a="${cpumax[$mode]:-0}" -v b="${c#* }" 'BEGIN{print a + b}')
    echo "# round $r $mode: $(printf '%.1f' "$t") s wall, CPU $(seconds "$work/$mode-$r"/cpu.* | tr '\n' ' ')s (load average before: $load)"
    cmp -s <(notime "$work/one-1/sweep/sigma0.csv") <(notime "$work/$mode-$r/sweep/sigma0.csv") || same=no
  done
done
one=${total[one]}
echo
echo "| mode | wall time, mean of $repeats (s) | speed-up over 1 process, 1 worker | CPU time, all processes (s) | CPU time, busiest rank (s) | CPU speed-up (1-process CPU / busiest rank) |"
echo "| --- | ---: | ---: | ---: | ---: | ---: |"
for mode in one mpi2 jobs2; do
  case $mode in one) name="1 process, --jobs 1" ;; mpi2) name="mpirun -np 2 (1 worker per rank)" ;; jobs2) name="1 process, --jobs 2" ;; esac
  awk -v n="$name" -v t="${total[$mode]}" -v r="$repeats" -v o="$one" -v ct="${cputot[$mode]}" -v cm="${cpumax[$mode]}" \
      -v c1="${cputot[one]}" 'BEGIN{printf "| %s | %.1f | %.2fx | %.1f | %.1f | %s |\n", n, t / r, o / t, ct / r, cm / r,
      (n ~ /mpirun/ ? sprintf("%.2fx", c1 / cm) : "-")}'
done
echo
echo "every CSV equal to the first but for the seconds_* columns: $same"
[ "$same" = yes ]
