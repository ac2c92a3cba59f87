#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Fuzzes the kit's readers and parsers with libFuzzer (issue 18; tests/fuzz/README.md).
#   scripts/fuzz.sh [--budget SECONDS] [--targets "xyz pts ..."] [--no-merge | --merge-only]
# Configures and builds a clang tree with -DSLIVERKIT_FUZZ=ON ($SLIVERKIT_FUZZ_DIR, default
# ../build-fuzz beside the checkout; the library with AddressSanitizer + UBSan, no recovery;
# -O1 -g; assert() on, CGAL's assertions off as in a release build, so that what an assertion
# would catch in CGAL's code is the undefined behaviour a release build runs into),
# then, one target at a time, niced: runs it for the budget (default 600 s) from the committed
# corpus (tests/fuzz/corpus/<t>/) and the seeds (tests/fuzz/make_seeds.py), -timeout=10 (a
# hang over 10 s is a finding), -rss_limit_mb=2048, -malloc_limit_mb=512 (an allocation of
# 512 MB for an input of a few KB is a finding), -max_len per format; merges the committed
# corpus, the seeds and the new inputs into a fresh directory (-set_cover_merge=1
# -use_counters=0: the fewest inputs covering every edge the whole set covers) and makes the
# result the committed corpus; --merge-only does only that, without fuzzing; copies every crasher (crash-,
# timeout-, oom-, leak-) to tests/fuzz/crashers/<t>/, which the normal build's
# "fuzz: <t> corpus replay" tests replay.  Prints per target: executions, corpus size,
# crashers; appends the same to $LOG_DIR/summary.tsv.  Logs: $SLIVERKIT_FUZZ_LOGS (default
# $SLIVERKIT_FUZZ_DIR/logs)/<t>.log.  Exit 1 if any target found a crasher.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
budget=600
targets="xyz pts weights rational surface_off surface_ply surface_stl surface_obj sigma0_csv paper_tables"
merge=1
while [ $# -gt 0 ]; do
  case "$1" in
    --budget) budget=$2; shift 2 ;;
    --targets) targets=$2; shift 2 ;;
    --no-merge) merge=0; shift ;;
    --merge-only) budget=0; shift ;;
    -h|--help) sed -n '3,19p' "$0"; exit 0 ;;
    *) echo "fuzz.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done

build=${SLIVERKIT_FUZZ_DIR:-$(dirname "$root")/build-fuzz}
logs=${SLIVERKIT_FUZZ_LOGS:-$build/logs}
mkdir -p "$build" "$logs"

max_len() {
  case "$1" in
    rational) echo 128 ;;
    weights|xyz|pts) echo 1024 ;;
    surface_stl) echo 4096 ;;   # binary STL: 50 bytes a triangle
    surface_*) echo 2048 ;;
    sigma0_csv) echo 4096 ;;    # the header alone is 600 bytes, a row 300
    paper_tables) echo 8192 ;;  # src/studies/tables_paper.json is 5.9 KB
    *) echo 2048 ;;
  esac
}

if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DSLIVERKIT_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g -DCGAL_NDEBUG" >"$logs/configure.log"
fi
for t in $targets; do
  nice -n 5 cmake --build "$build" -j1 --target "fuzz_$t" >>"$logs/build.log" 2>&1 ||
    { echo "fuzz.sh: building fuzz_$t failed (see $logs/build.log)" >&2; exit 2; }
done

seeds="$build/seeds"
rm -rf "$seeds"
python3 "$root/tests/fuzz/make_seeds.py" "$seeds" ${SLIVERKIT:+"$SLIVERKIT"}

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
revision=$(git -C "$root" rev-parse --short HEAD)
# The code fuzzed: HEAD, "+dirty" when src/ or tests/fuzz/ (the targets) differ from it.
[ -z "$(git -C "$root" status --porcelain -- src tests/fuzz/*.cpp tests/fuzz/*.hpp CMakeLists.txt)" ] || revision="$revision+dirty"
found=0
printf '%-13s %7s %11s %8s %8s %9s %9s\n' target budget executions exec/s corpus "KB" crashers
for t in $targets; do
  work="$build/work/$t"
  committed="$root/tests/fuzz/corpus/$t"
  crashers="$root/tests/fuzz/crashers/$t"
  rm -rf "$work"
  mkdir -p "$work/new" "$work/artifacts" "$committed"
  log="$logs/$t.log"
  start=$(date +%s)
  rc=0
  if [ "$budget" != 0 ]; then
    set +e
    nice -n 5 "$build/tests/fuzz/fuzz_$t" -max_total_time="$budget" -timeout=10 -rss_limit_mb=2048 \
      -malloc_limit_mb=512 -max_len="$(max_len "$t")" -print_final_stats=1 -artifact_prefix="$work/artifacts/" \
      "$work/new" "$committed" "$seeds/$t" >"$log" 2>&1
    rc=$?
    set -e
  else
    : >"$log"
  fi
  seconds=$(( $(date +%s) - start ))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  execs=${execs:-0}
  new_crashers=0
  for f in "$work"/artifacts/crash-* "$work"/artifacts/timeout-* "$work"/artifacts/oom-* "$work"/artifacts/leak-*; do
    [ -f "$f" ] || continue
    mkdir -p "$crashers"
    cp "$f" "$crashers/"
    new_crashers=$((new_crashers + 1))
  done
  [ "$new_crashers" -eq 0 ] || found=1
  if [ "$merge" = 1 ]; then
    mkdir -p "$work/merged"
    nice -n 5 "$build/tests/fuzz/fuzz_$t" -set_cover_merge=1 -use_counters=0 -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=512 \
      -artifact_prefix="$work/artifacts/merge-" \
      -max_len="$(max_len "$t")" "$work/merged" "$committed" "$seeds/$t" "$work/new" >"$logs/$t.merge.log" 2>&1 ||
      { echo "fuzz.sh: merging $t failed (see $logs/$t.merge.log)" >&2; exit 2; }
    find "$committed" -type f -delete
    cp "$work"/merged/* "$committed/" 2>/dev/null || true
  fi
  files=$(find "$committed" -type f | wc -l)
  kb=$(( ($(find "$committed" -type f -printf '%s\n' | awk '{s+=$1} END {print s+0}') + 1023) / 1024 ))
  rate=$(( execs / (seconds > 0 ? seconds : 1) ))
  printf '%-13s %6ss %11s %8s %8s %9s %9s%s\n' "$t" "$budget" "$execs" "$rate" "$files" "$kb" "$new_crashers" \
    "$([ $rc -eq 0 ] || echo "  (stopped after ${seconds} s, exit $rc: $log)")"
  [ "$budget" = 0 ] ||  # a --merge-only pass is no fuzzing run
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(date -u +%FT%TZ)" "$revision" "$t" "$budget" "$seconds" \
      "$execs" "$files" "$kb" "$new_crashers" "$rc" >>"$logs/summary.tsv"
done
exit $found
