#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `mpirun -np 2 sliverkit sigma0` on localhost gives the single-process CSV (issue 8, item 5).
# One small sweep (16 runs: a rho0 = 2 point set per seed whose 8 runs succeed, and a
# rho0 = 0.7 point set per seed whose refinement hits its point cap: 8 failed rows, which must
# be recorded under MPI too) is run three ways: one process with one worker (--jobs 1, no
# launcher), one process with two local workers (--jobs 2), and `mpirun -np 2` (one worker
# per rank).  Each runs in its own directory with the same relative --out, so the comment
# lines (revision, command) are equal too.  The CSVs are compared WHOLE and in order after
# deleting only the three seconds_* columns (wall-clock times: seconds_refinement,
# seconds_exudation, seconds_run); no other column depends on the rank or the worker.  Then a
# CSV with 5 rows deleted is resumed under mpirun: the missing rows are recomputed, the kept
# ones (timings included) are not touched, and the result is again the single-process CSV.
# Skipped (exit 77) when CMake found no MPI (SLIVERKIT_MPIEXEC empty, tests/CMakeLists.txt).
# Usage: test_sigma0_mpi.sh /path/to/sliverkit
source "$(dirname "$0")/../support/cli_lib.sh" "$1"

mpiexec=${SLIVERKIT_MPIEXEC:-}
if [ -z "$mpiexec" ] || ! command -v "$mpiexec" >/dev/null 2>&1; then
  echo "SKIP: no MPI in this build (CMake's find_package(MPI COMPONENTS CXX) found none; scripts/bootstrap.sh installs openmpi-bin libopenmpi-dev)"
  exit 77
fi
launch=("$mpiexec" -np 2)
if "$mpiexec" --version 2>&1 | grep -Eq 'Open MPI|OpenRTE'; then
  # Open MPI refuses root without these; --oversubscribe lets -np 2 start on a 1-core machine;
  # containers often forbid the cross-memory-attach single copy (ptrace), so it is switched off.
  [ "$(id -u)" -eq 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  export OMPI_MCA_btl_vader_single_copy_mechanism=none
  launch+=(--oversubscribe)
fi
echo "# launcher: ${launch[*]} ($("$mpiexec" --version 2>&1 | head -n 1))"

sweep=(sigma0 --rho0 2,0.7 --n 60,12 --pair-n-rho0 --omega0 0.2,0.45 --order random,worst-first --seeds 2 --quiet
       --out sweep)
mkdir -p "$tmp/one" "$tmp/jobs2" "$tmp/mpi" "$tmp/resume"
(cd "$tmp/one" && "$sk" "${sweep[@]}" --jobs 1 >out 2>err)
check "single process (--jobs 1) exits 0" [ $? -eq 0 ]
(cd "$tmp/jobs2" && "$sk" "${sweep[@]}" --jobs 2 >out 2>err)
check "single process, 2 local workers (--jobs 2) exits 0" [ $? -eq 0 ]
(cd "$tmp/mpi" && timeout 120 "${launch[@]}" "$sk" "${sweep[@]}" >out 2>err)
rc=$?
check "mpirun -np 2 exits 0 (rc=$rc; stderr: $(head -c 600 "$tmp/mpi/err" | tr '\n' ' '))" [ $rc -eq 0 ]
check "mpirun: one summary line, from rank 0, on 2 ranks" \
  [ "$(grep -c '^sliverkit sigma0: 16 runs (8 failed, 0 resumed) in .* on 2 ranks' "$tmp/mpi/out")" -eq 1 ]

notime() { awk -F, -v OFS=, '/^#/{print; next} {NF -= 3; print}' "$1"; }
one=$tmp/one/sweep/sigma0.csv
check "16 rows" [ "$(grep -vc '^#' "$one")" -eq 17 ]
check "8 failed rows with their reason (refinement cap), single process" \
  [ "$(grep -c ',failed:refinement: point cap reached,' "$one")" -eq 8 ]
check "8 failed rows with their reason (refinement cap), under mpirun" \
  [ "$(grep -c ',failed:refinement: point cap reached,' "$tmp/mpi/sweep/sigma0.csv")" -eq 8 ]
check "the last three columns are the timings (the ones left out)" \
  [ "$(grep -v "^#" "$one" | head -1 | awk -F, '{print $(NF-2)","$(NF-1)","$NF}')" = "seconds_refinement,seconds_exudation,seconds_run" ]
check "--jobs 2 CSV = --jobs 1 CSV, in order, but for the timings" \
  cmp -s <(notime "$one") <(notime "$tmp/jobs2/sweep/sigma0.csv")
check "mpirun -np 2 CSV = single-process CSV, in order, but for the timings" \
  cmp -s <(notime "$one") <(notime "$tmp/mpi/sweep/sigma0.csv")
check "... and after sorting" cmp -s <(notime "$one" | sort) <(notime "$tmp/mpi/sweep/sigma0.csv" | sort)
check "mpirun: the same summary.json but for the timings" \
  cmp -s <(grep -v seconds "$tmp/one/sweep/summary.json") <(grep -v seconds "$tmp/mpi/sweep/summary.json")

# Resume: rows 2, 7, 8, 12 and 16 deleted (header lines 1-4 kept); the kept rows carry the
# single-process timings, which a recomputation would change.
mkdir -p "$tmp/resume/sweep"
awk 'NR<=4 || !(NR-4 == 2 || NR-4 == 7 || NR-4 == 8 || NR-4 == 12 || NR-4 == 16)' "$one" >"$tmp/resume/sweep/sigma0.csv"
kept=$(grep -vc '^#' "$tmp/resume/sweep/sigma0.csv")
check "the truncated CSV has 11 rows" [ "$kept" -eq 12 ]
(cd "$tmp/resume" && timeout 120 "${launch[@]}" "$sk" "${sweep[@]}" --resume >out 2>err)
check "mpirun --resume exits 0" [ $? -eq 0 ]
check "mpirun --resume ran the 5 missing runs only" grep -q '16 runs (8 failed, 11 resumed)' "$tmp/resume/out"
check "resumed CSV = single-process CSV but for the timings" \
  cmp -s <(notime "$one") <(notime "$tmp/resume/sweep/sigma0.csv")
check "the 11 kept rows are untouched (timings included)" \
  [ "$(grep -Fxc -f <(tail -n +5 "$tmp/resume/sweep/sigma0.csv") <(tail -n +5 "$one"))" -ge 11 ]
exit $fail
