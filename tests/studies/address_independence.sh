#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Address independence of the exudation pipeline (issue 17, item 6): the same exudation gives
# the same bytes in a fresh process and after unrelated work in one process.  `sliverkit run`
# refines a point set and then exudes it four times in one process (each run after the
# refinement and the runs before it, so with a different heap); each of the four is then
# repeated by `sliverkit exude` in fresh processes, once as is and once with address-space
# randomisation off and glibc's allocator perturbed (MALLOC_PERTURB_, MALLOC_TOP_PAD_,
# MALLOC_MMAP_THRESHOLD_), so heap addresses differ again.  Weights must agree bit for bit
# and the reports byte for byte (timing keys aside).  Input: about 8,000 vertices.
source "$(dirname "$0")/../support/cli_lib.sh" "$1"
seed=${SLIVERKIT_SEED:-20261213}
echo "[seed] address_independence: SLIVERKIT_SEED=$seed"
out=$tmp/run
"$sk" run --n 400 --rho0 1 --seed "$seed" --quiet --out "$out" >"$tmp/run.out" 2>"$tmp/run.err"
check "run --n 400 passes (one process, four exudations)" test $? -eq 0
vertices=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['input']['vertices'])" "$out/report.json")
check "the input is large enough ($vertices vertices >= 5000)" test "$vertices" -ge 5000
strip() {  # the report without timing keys
  python3 - "$1" <<'PY'
import json, re, sys
def s(x):
    if isinstance(x, dict): return {k: s(v) for k, v in x.items() if not re.search("seconds|_over_delaunay", k)}
    if isinstance(x, list): return [s(v) for v in x]
    return x
print(json.dumps(s(json.load(open(sys.argv[1]))), indent=1))
PY
}
arch=$(uname -m)
for run in sigma-random sigma-worst-first zeta-random zeta-worst-first; do
  criterion=${run%%-*} order=${run#*-}
  args=(exude --points "$out/points.pts" --criterion "$criterion" --order "$order" --seed "$seed" --check cross --quiet)
  "$sk" "${args[@]}" --weights "$tmp/$run.a.weights" --report "$tmp/$run.a.json" >/dev/null 2>&1
  check "$run: fresh process exits 0" test $? -eq 0
  if setarch "$arch" -R true 2>/dev/null; then norand=(setarch "$arch" -R); else norand=(); fi
  env MALLOC_PERTURB_=165 MALLOC_TOP_PAD_=$((64 << 20)) MALLOC_MMAP_THRESHOLD_=4096 "${norand[@]}" \
    "$sk" "${args[@]}" --weights "$tmp/$run.b.weights" --report "$tmp/$run.b.json" >/dev/null 2>&1
  check "$run: fresh process, other heap, exits 0" test $? -eq 0
  check "$run: weights after other work in one process = fresh process, bit for bit" cmp -s "$out/runs/$run.weights" "$tmp/$run.a.weights"
  check "$run: weights, fresh process = fresh process with another heap" cmp -s "$tmp/$run.a.weights" "$tmp/$run.b.weights"
  check "$run: report after other work = fresh process (timing aside)" cmp -s <(strip "$out/runs/$run.json") <(strip "$tmp/$run.a.json")
  check "$run: report, fresh = other heap (timing aside)" cmp -s <(strip "$tmp/$run.a.json") <(strip "$tmp/$run.b.json")
done
exit $fail
