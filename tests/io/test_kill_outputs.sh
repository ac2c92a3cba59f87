#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Crash-safe outputs (issue 18, deliverable 5): `sliverkit exude --weights
# --mesh` and `sliverkit mesh --out` are killed with SIGKILL at moments spread uniformly over an
# uninterrupted run's duration (seeded: SLIVERKIT_SEED).  After every kill, each file under an
# output's own name must be the uninterrupted run's (the outputs are deterministic and written to
# NAME.tmp, then renamed): the same bytes, or for the JSON/CSV reports, which carry run times,
# the same values but the times (table.md too).  Never a partial or corrupt file under the output name.  A NAME.tmp left behind shows the kill landed during a write; such kills are
# counted, as are kills after the run had finished; more kills are aimed at the writes (the
# moment each NAME.tmp appears), and some must land there.  Then `sliverkit sigma0` is killed the same way
# and resumed (below).  Usage: test_kill_outputs.sh /path/to/sliverkit
source "$(dirname "$0")/../support/cli_lib.sh" "$1"

seed=${SLIVERKIT_SEED:-20261218}
echo "[seed] kill outputs: SLIVERKIT_SEED=$seed"
kills=${SLIVERKIT_KILLS:-16}  # per command

# A jittered icosphere-like surface (an octahedron subdivided 4 times, projected to the unit
# sphere, radii 1 +- 0.01 from a fixed hash): about 500 vertices, about a second of `mesh`.
awk 'function key(a, b) { return a < b ? a "," b : b "," a }
function mid(a, b,   k, x, y, z, r) {
  k = key(a, b); if (k in M) return M[k]
  x = X[a] + X[b]; y = Y[a] + Y[b]; z = Z[a] + Z[b]; r = sqrt(x * x + y * y + z * z)
  X[n] = x / r; Y[n] = y / r; Z[n] = z / r; M[k] = n; return n++
}
BEGIN {
  n = 6; split("1 -1 0 0 0 0", xs, " "); split("0 0 1 -1 0 0", ys, " "); split("0 0 0 0 1 -1", zs, " ")
  for (i = 0; i < 6; ++i) { X[i] = xs[i + 1]; Y[i] = ys[i + 1]; Z[i] = zs[i + 1] }
  split("0 2 4 2 1 4 1 3 4 3 0 4 2 0 5 1 2 5 3 1 5 0 3 5", f, " ")
  m = 8; for (i = 0; i < 24; ++i) F[i] = f[i + 1]
  for (level = 0; level < 4; ++level) {
    k = 0
    for (t = 0; t < m; ++t) {
      a = F[3 * t]; b = F[3 * t + 1]; c = F[3 * t + 2]
      ab = mid(a, b); bc = mid(b, c); ca = mid(c, a)
      G[k++] = a; G[k++] = ab; G[k++] = ca; G[k++] = ab; G[k++] = b; G[k++] = bc
      G[k++] = ca; G[k++] = bc; G[k++] = c; G[k++] = ab; G[k++] = bc; G[k++] = ca
    }
    m = k / 3; for (i = 0; i < k; ++i) F[i] = G[i]
  }
  printf "OFF\n%d %d 0\n", n, m
  for (i = 0; i < n; ++i) { r = 1 + 0.01 * (((i * 7919) % 101) / 50 - 1); printf "%.17g %.17g %.17g\n", r * X[i], r * Y[i], r * Z[i] }
  for (t = 0; t < m; ++t) printf "3 %d %d %d\n", F[3 * t], F[3 * t + 1], F[3 * t + 2]
}' >"$tmp/ball.off"
"$sk" points --n 3000 --rho0 2 --seed 7 --out "$tmp/p.pts" >/dev/null 2>&1
check "points for the exude runs" test -s "$tmp/p.pts"
check "a surface for the mesh runs" test -s "$tmp/ball.off"

now_ms() { echo $(( $(date +%s%N) / 1000000 )); }

# same_output A B [DIR_A DIR_B]: B is the uninterrupted run's file A: the same bytes; for the
# reports, which carry run times (and, given the directories, name them: sigma0's --out), the
# same JSON with every "seconds..." value dropped, a CSV with the same comment lines and rows
# but the "seconds" columns, a Markdown table the same but its "N.N s" times.
same_output() {
  case $1 in
    *.json | *.csv)
      python3 - "$@" <<'PYCMP'
import csv, json, sys
a, b = sys.argv[1], sys.argv[2]
dirs = sys.argv[3:5]  # optional: the directories A and B lie in, each written as OUT (--out in a report)
def untimed(x):
    if isinstance(x, dict):
        return {k: untimed(v) for k, v in x.items() if "second" not in k}
    if isinstance(x, list):
        return [untimed(v) for v in x]
    return x
def load(path, d):
    text = open(path).read()
    if d:
        text = text.replace(d, "OUT")
    if path.endswith(".json"):
        return untimed(json.loads(text))
    lines = text.split("\n")
    comments = [l for l in lines if l.startswith("#")]  # sigma0.csv's provenance lines
    rows = list(csv.reader([l for l in lines if l and not l.startswith("#")]))
    timed = {i for i, h in enumerate(rows[0] if rows else []) if "second" in h}
    return comments, [[v for i, v in enumerate(r) if i not in timed] for r in rows]
try:
    same = load(a, dirs[0] if dirs else None) == load(b, dirs[1] if dirs else None)
except Exception:
    same = False
sys.exit(0 if same else 1)
PYCMP
      ;;
    *.md) cmp -s <(sed -E 's/[0-9]+(\.[0-9]+)? s /T s /g' "$1") <(sed -E 's/[0-9]+(\.[0-9]+)? s /T s /g' "$2") ;;  # run-time column
    *) cmp -s "$1" "$2" ;;
  esac
}

# same_tree A B: every file of A is in B and same_output, and B has no other file.
same_tree() {
  [ "$(cd "$1" && find . -type f | sort)" = "$(cd "$2" && find . -type f | sort)" ] || return 1
  local o
  for o in $(cd "$1" && find . -type f); do same_output "$1/$o" "$2/$o" || return 1; done
}

# run_one NAME OUTDIR: the command NAME writing into OUTDIR, in the foreground.
run_one() {
  case $1 in
    exude) "$sk" exude --points "$tmp/p.pts" --quiet --weights "$2/w.txt" --mesh "$2/final.vtu" >/dev/null 2>&1 ;;
    mesh) "$sk" mesh "$tmp/ball.off" --out "$2/out" --no-figure --quiet >/dev/null 2>&1 ;;
  esac
}

# Delays: `kills` fractions in (0, 1), uniform, from the seed.
fractions=$(awk -v s="$seed" -v n="$kills" 'BEGIN { srand(s); for (i = 0; i < n; ++i) printf "%.6f\n", rand() }')

total_during_write=0
for cmd in exude mesh; do
  ref="$tmp/ref_$cmd"
  mkdir -p "$ref"
  t0=$(now_ms)
  run_one "$cmd" "$ref"
  rc=$?
  duration=$(( $(now_ms) - t0 ))
  check "$cmd: the uninterrupted run succeeds (${duration} ms)" test "$rc" -eq 0
  mkdir -p "$tmp/again_$cmd"
  run_one "$cmd" "$tmp/again_$cmd"
  check "$cmd: two uninterrupted runs write the same outputs (bytes; reports up to run times)" same_tree "$ref" "$tmp/again_$cmd"
  outputs=$(cd "$ref" && find . -type f | sort)
  check "$cmd: the run writes outputs" test -n "$outputs"
  bad=0 during_write=0 finished=0 partial_runs=0 i=0
  for f in $fractions; do
    i=$((i + 1))
    d="$tmp/kill_${cmd}_$i"
    mkdir -p "$d"
    delay=$(awk -v f="$f" -v t="$duration" 'BEGIN { printf "%.3f", f * t / 1000 }')
    run_one "$cmd" "$d" &
    pid=$!
    sleep "$delay"
    # run_one is a subshell function: kill the sliverkit process it runs, then the subshell.
    pkill -KILL -P "$pid" 2>/dev/null
    kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    if [ -n "$(find "$d" -name '*.tmp')" ]; then during_write=$((during_write + 1)); fi
    present=0
    for o in $outputs; do
      if [ -e "$d/$o" ]; then
        present=$((present + 1))
        if ! same_output "$d/$o" "$ref/$o"; then
          echo "  kill $i of $cmd after ${delay} s: $o differs from the uninterrupted run's"
          bad=$((bad + 1))
        fi
      fi
    done
    # Any file under another final name (not NAME.tmp) would be unexplained.
    for o in $(cd "$d" && find . -type f ! -name '*.tmp' | sort); do
      if ! echo "$outputs" | grep -qxF "$o"; then
        echo "  kill $i of $cmd: unexpected file $o"
        bad=$((bad + 1))
      fi
    done
    if [ "$present" -eq "$(echo "$outputs" | wc -l)" ]; then finished=$((finished + 1)); elif [ "$present" -gt 0 ]; then partial_runs=$((partial_runs + 1)); fi
  done
  echo "  $cmd: $kills kills over ${duration} ms: $during_write during a write (NAME.tmp left), $partial_runs with some outputs complete, $finished after every output was written"
  # Aimed kills: the moments above rarely fall inside a write (the outputs are written in the
  # last few milliseconds), so the run is also killed the moment the j-th NAME.tmp appears
  # (a watcher polling the output directories), for every output j in turn, a few times each.
  n_outputs=$(echo "$outputs" | wc -l)
  aimed=0 aimed_during=0
  repeats=$(( n_outputs < 4 ? 4 : 2 ))  # a watcher can miss a small file's write: each output several times
  for j in $(for r in $(seq 1 "$repeats"); do seq 1 "$n_outputs"; done); do
    d="$tmp/aim_${cmd}_$aimed"
    mkdir -p "$d"
    case $cmd in
      exude) watch=("$d") argv=(exude --points "$tmp/p.pts" --quiet --weights "$d/w.txt" --mesh "$d/final.vtu") ;;
      mesh) mkdir -p "$d/out"; watch=("$d/out") argv=(mesh "$tmp/ball.off" --out "$d/out" --no-figure --quiet) ;;
    esac
    landed=$(/usr/bin/env python3 - "$j" "${watch[@]}" -- "$sk" "${argv[@]}" <<'PYKILL'
import os, signal, subprocess, sys
j = int(sys.argv[1]); k = sys.argv.index("--")
dirs, cmd = sys.argv[2:k], sys.argv[k + 1:]
p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
seen = set()
while p.poll() is None:
    for d in dirs:
        try:
            names = os.listdir(d)
        except OSError:
            continue
        seen.update(n for n in names if n.endswith(".tmp"))
    if len(seen) >= j:
        p.send_signal(signal.SIGKILL)
        p.wait()
        break
print("during-write" if len(seen) >= j else "finished")
PYKILL
)
    aimed=$((aimed + 1))
    if [ "$landed" = during-write ] && [ -n "$(find "$d" -name '*.tmp')" ]; then aimed_during=$((aimed_during + 1)); fi
    for o in $outputs; do
      if [ -e "$d/$o" ] && ! same_output "$d/$o" "$ref/$o"; then
        echo "  aimed kill $j of $cmd: $o differs from the uninterrupted run's"
        bad=$((bad + 1))
      fi
    done
  done
  echo "  $cmd: $aimed aimed kills, $aimed_during of them during a write (NAME.tmp left)"
  during_write=$((during_write + aimed_during))
  total_during_write=$((total_during_write + during_write))
  check "$cmd: after every kill, each file under an output name is the uninterrupted run's" test "$bad" -eq 0
  check "$cmd: kills landed during a write ($during_write)" test "$during_write" -gt 0
done
echo "  kills that landed during a write, in all: $total_during_write"

# sigma0: a small sweep (8 runs, each a forked child) killed with SIGKILL at `kills / 4` seeded
# moments; after each kill, `--resume` in the same directory must complete the sweep with the
# uninterrupted sweep's sigma0.csv and summary.json (their run times aside), and a sigma0.csv
# left by the kill must already hold only rows of the uninterrupted sweep (none corrupt).
sweep=(sigma0 --rho0 2 --omega0 0.45 --n 80 --order random,worst-first --criterion sigma --seeds 4 --quiet)
t0=$(now_ms)
"$sk" "${sweep[@]}" --out "$tmp/s_ref" >/dev/null 2>&1
rc=$?
duration=$(( $(now_ms) - t0 ))
check "sigma0: the uninterrupted sweep succeeds (${duration} ms)" test "$rc" -eq 0
# rows_of_ref CSV: every data row of CSV (times aside) is a row of the uninterrupted sweep's.
rows_of_ref() {
  python3 - "$1" "$tmp/s_ref/sigma0.csv" <<'PYROWS'
import csv, sys
def rows(path):
    lines = [l for l in open(path).read().split("\n") if l and not l.startswith("#")]
    r = list(csv.reader(lines))
    timed = {i for i, h in enumerate(r[0]) if "second" in h}
    return r[0], [tuple(v for i, v in enumerate(x) if i not in timed) for x in r[1:]]
try:
    ha, ra = rows(sys.argv[1])
    hb, rb = rows(sys.argv[2])
    ok = ha == hb and all(x in rb for x in ra)
except Exception:
    ok = False
sys.exit(0 if ok else 1)
PYROWS
}
bad=0 resumed_partial=0 i=0
for f in $(echo "$fractions" | head -n $(( (kills + 3) / 4 ))); do
  i=$((i + 1))
  d="$tmp/s_kill_$i"
  delay=$(awk -v f="$f" -v t="$duration" 'BEGIN { printf "%.3f", f * t / 1000 }')
  "$sk" "${sweep[@]}" --out "$d" >/dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  if [ -e "$d/sigma0.csv" ]; then
    resumed_partial=$((resumed_partial + 1))
    if ! rows_of_ref "$d/sigma0.csv"; then echo "  sigma0 kill $i after ${delay} s: sigma0.csv holds a row not of the sweep"; bad=$((bad + 1)); fi
  fi
  "$sk" "${sweep[@]}" --out "$d" --resume >/dev/null 2>&1
  rc=$?
  for o in sigma0.csv summary.json; do
    if [ "$rc" -ne 0 ] || ! same_output "$d/$o" "$tmp/s_ref/$o" "$d" "$tmp/s_ref"; then
      echo "  sigma0 kill $i after ${delay} s, then --resume (exit $rc): $o is not the uninterrupted sweep's"
      bad=$((bad + 1))
    fi
  done
done
echo "  sigma0: $i kills over ${duration} ms, $resumed_partial left a sigma0.csv that --resume continued"
check "sigma0: after every kill, --resume completes the sweep with the uninterrupted sweep's CSV and summary" test "$bad" -eq 0

exit $fail
