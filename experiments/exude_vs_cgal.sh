#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Head-to-head of issue 5 ("Measure: versus CGAL"): one periodic point set, exuded by CGAL's
# periodic exuder (bench_cgal_exude: exude_periodic_3_mesh_3, sequential, sliver_bound 0) and
# by sliverkit (sliverkit exude --criterion sine --order worst-first (or --order O, --polish), --check none and
# --check cross), one after the other in one run on the identical file; prints a markdown
# table with the exudation times, min sine dihedral (CGAL's convention) before/after, cells
# below 5 deg after, and the speed ratios CGAL/sliverkit.
#
# Usage: experiments/exude_vs_cgal.sh [--n N] [--rho0 R] [--seed S] [--build DIR]
#                                     [--work DIR] [--omega0 W] [--order O] [--polish] [--no-cgal]
#   --build DIR  build directory holding `sliverkit` and `bench_cgal_exude` (default: build)
#   --work DIR   where the point file and the JSON outputs go (default: a fresh temp dir,
#                kept and printed at the end)
#   --omega0 W   passed to sliverkit exude (default: sliverkit's own default)
#   --order O    sliverkit's vertex order (default worst-first; random uses --seed S)
#   --polish     also pass --polish (beyond the papers: monotone ascent on the global minimum)
#   --no-cgal    skip the CGAL run (e.g. to re-time sliverkit alone)
# Needs only bash, awk, sed, grep (no python, no jq): the JSON numbers are read with a small
# awk scanner that looks at top-level keys only.
set -u -o pipefail

n=1000 rho0=2 seed=1 build="" work="" omega0="" order=worst-first polish=0 run_cgal=1
usage() { sed -n '2,/^$/s/^# \{0,1\}//p' "$0" | sed -n '/^Usage/,$p' >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --n) n="${2:?}"; shift 2 ;;
    --rho0) rho0="${2:?}"; shift 2 ;;
    --seed) seed="${2:?}"; shift 2 ;;
    --build) build="${2:?}"; shift 2 ;;
    --work) work="${2:?}"; shift 2 ;;
    --omega0) omega0="${2:?}"; shift 2 ;;
    --order) order="${2:?}"; shift 2 ;;
    --polish) polish=1; shift ;;
    --no-cgal) run_cgal=0; shift ;;
    -h|--help) usage ;;
    *) echo "exude_vs_cgal.sh: unknown argument '$1'" >&2; usage ;;
  esac
done

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ -n "$build" ] || build="$repo/build"
build="$(cd "$build" 2>/dev/null && pwd)" || { echo "exude_vs_cgal.sh: no build directory '$build'" >&2; exit 2; }
sk="$build/sliverkit" cg="$build/bench_cgal_exude"
[ -x "$sk" ] || { echo "exude_vs_cgal.sh: $sk not found (cmake --build $build --target sliverkit)" >&2; exit 2; }
if [ "$run_cgal" = 1 ] && [ ! -x "$cg" ]; then
  echo "exude_vs_cgal.sh: $cg not found (cmake --build $build --target bench_cgal_exude)" >&2; exit 2
fi
[ -n "$work" ] || work="$(mktemp -d "${TMPDIR:-/tmp}/exude_vs_cgal.XXXXXX")"
mkdir -p "$work" || exit 2

# json_get FILE PATH: the value at PATH ("key" at top level, "a.b" inside object "a") in the
# JSON object of FILE (numbers, true/false/null, strings without their quotes); empty if
# absent.  Skips anything before the first '{' (progress lines); understands nested objects,
# arrays (their elements are not addressable) and escaped characters in strings.
json_get() {
  awk -v want="$2" '
    function path(   p, d) { p = key[1]; for (d = 2; d <= depth; d++) p = p "." key[d]; return p }
    { text = text $0 "\n" }
    END {
      n = length(text); depth = 0; instr = 0; esc = 0; started = 0
      for (i = 1; i <= n; i++) {
        c = substr(text, i, 1)
        if (!started) { if (c != "{") continue; started = 1 }
        if (instr) {
          if (esc) { esc = 0; tok = tok c; continue }
          if (c == "\\") { esc = 1; continue }
          if (c != "\"") { tok = tok c; continue }
          instr = 0
          if (expect[depth]) {
            if (path() == want) { print tok; exit }
            expect[depth] = isarr[depth]
          } else key[depth] = tok
          continue
        }
        if (c == "\"") { instr = 1; tok = ""; continue }
        if (c == "{") { depth++; expect[depth] = 0; isarr[depth] = 0; key[depth] = ""; continue }
        if (c == "[") { depth++; expect[depth] = 1; isarr[depth] = 1; key[depth] = "[]"; continue }
        if (c == "}" || c == "]") { depth--; if (depth == 0) exit; expect[depth] = isarr[depth]; continue }
        if (c == ":") { expect[depth] = 1; continue }
        if (c == ",") { expect[depth] = isarr[depth]; continue }
        if (expect[depth] && c ~ /[-0-9.eE+a-z]/) {
          v = ""
          while (i <= n && substr(text, i, 1) ~ /[-0-9.eE+a-z]/) { v = v substr(text, i, 1); i++ }
          i--
          if (path() == want) { print v; exit }
          expect[depth] = isarr[depth]
        }
      }
    }' "$1"
}
# ratio A B: A/B with 2 decimals, "n/a" if either is missing or B is 0.
ratio() { awk -v a="${1:-}" -v b="${2:-}" 'BEGIN { if (a == "" || b == "" || b + 0 == 0) print "n/a"; else printf "%.2f\n", a / b }'; }
# ge A B: "yes" if A >= B (numbers), "no" otherwise, "n/a" if missing.
ge() { awk -v a="${1:-}" -v b="${2:-}" 'BEGIN { if (a == "" || b == "") print "n/a"; else print (a + 0 >= b + 0 ? "yes" : "no") }'; }
# ge_angle A B: like ge, for angles in degrees computed by two programs: a difference below
# 1e-9 deg (last-bit differences in the periodic offset arithmetic) is "yes (equal)".
ge_angle() {
  awk -v a="${1:-}" -v b="${2:-}" 'BEGIN {
    if (a == "" || b == "") print "n/a"
    else if (a - b < 1e-9 && b - a < 1e-9) print "yes (equal)"
    else print (a + 0 >= b + 0 ? "yes" : "no") }'
}
# sk_below5 FILE: cells below 5 deg (sine convention) after exudation in sliverkit exude's
# report (after.slivers.dihedral_below_5_deg_folded, the statistics schema of quality::to_json).
sk_below5() { json_get "$1" after.slivers.dihedral_below_5_deg_folded; }
or_na() { if [ -n "${1:-}" ]; then printf '%s' "$1"; else printf 'n/a'; fi; }
fmt() { if [ -n "${1:-}" ]; then awk -v x="$1" -v d="${2:-3}" 'BEGIN { printf "%.*f", d, x }'; else printf 'n/a'; fi; }

pts="$work/points_n${n}_rho${rho0}_s${seed}.pts"
echo "# exude_vs_cgal: n=$n rho0=$rho0 seed=$seed build=$build work=$work" >&2
echo "# generating $pts" >&2
if ! "$sk" points --n "$n" --rho0 "$rho0" --seed "$seed" --out "$pts" --json >"$work/points.json" 2>"$work/points.err"; then
  echo "exude_vs_cgal.sh: sliverkit points failed:" >&2; cat "$work/points.err" >&2; exit 1
fi
npts="$(head -1 "$pts" | awk '{ print $3 }')"
echo "# $npts points" >&2

cgal_ok=0
if [ "$run_cgal" = 1 ]; then
  echo "# CGAL: $cg --points $pts --json" >&2
  if "$cg" --points "$pts" --json >"$work/cgal.json" 2>"$work/cgal.err"; then cgal_ok=1
  else echo "exude_vs_cgal.sh: bench_cgal_exude failed:" >&2; cat "$work/cgal.err" >&2; fi
fi

# sliverkit exude is optional (it may not be built yet): is it among the subcommands listed
# by `sliverkit --help`?  (`sliverkit exude --help` exits 0 even without it: CLI11 answers
# --help before it rejects the unknown subcommand.)
sk_available=0
if "$sk" --help 2>/dev/null | grep -qE "^[[:space:]]+exude([[:space:]]|\$)"; then sk_available=1; fi
declare -A sk_ok=()
modes=(none cross)
if [ "$sk_available" = 1 ]; then
  for mode in "${modes[@]}"; do
    args=(exude --points "$pts" --criterion sine --order "$order" --seed "$seed" --check "$mode" --json)
    [ -n "$omega0" ] && args+=(--omega0 "$omega0")
    [ "$polish" = 1 ] && args+=(--polish)
    echo "# sliverkit: $sk ${args[*]}" >&2
    if "$sk" "${args[@]}" >"$work/sliverkit_$mode.json" 2>"$work/sliverkit_$mode.err"; then sk_ok[$mode]=1
    else sk_ok[$mode]=0; echo "exude_vs_cgal.sh: sliverkit exude --check $mode failed:" >&2; tail -5 "$work/sliverkit_$mode.err" >&2; fi
  done
fi

# ---- the table ----
rev="$(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown)"
dirty="$(git -C "$repo" status --porcelain -- src 2>/dev/null | wc -l)"
skver="$("$sk" --version 2>/dev/null | head -1)"
cpu="$(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | sed 's/.*: //')"
echo
echo "Head-to-head, identical input: \`sliverkit points --n $n --rho0 $rho0 --seed $seed\` ($npts points);"
echo "git HEAD $rev (uncommitted changes in src/: $dirty); binary: ${skver:-unknown}; $(nproc 2>/dev/null || echo '?') cores ${cpu:+($cpu)}; $(date -u +%Y-%m-%dT%H:%MZ)."
echo
echo "| tool | mode | vertices | exudation s | min sine dihedral before (deg) | after (deg) | cells < 5 deg after | speed CGAL/this |"
echo "|---|---|---:|---:|---:|---:|---:|---:|"
cg_s="" cg_after=""
if [ "$cgal_ok" = 1 ]; then
  f="$work/cgal.json"
  cg_s="$(json_get "$f" seconds)"; cg_after="$(json_get "$f" min_sine_dihedral_after_deg)"
  echo "| CGAL $(json_get "$f" cgal_version) exude_periodic_3_mesh_3 | sequential, sliver_bound 0 | $(or_na "$(json_get "$f" vertices)") | $(fmt "$cg_s") | $(fmt "$(json_get "$f" min_sine_dihedral_before_deg)") | $(fmt "$cg_after") | $(or_na "$(json_get "$f" below5_after)") | 1.00 |"
elif [ "$run_cgal" = 1 ]; then
  echo "| CGAL | failed (see $work/cgal.err) | | | | | | |"
fi
declare -A sk_s=() sk_after=()
if [ "$sk_available" = 1 ]; then
  for mode in "${modes[@]}"; do
    f="$work/sliverkit_$mode.json"
    if [ "${sk_ok[$mode]}" = 1 ]; then
      sk_s[$mode]="$(json_get "$f" seconds)"; sk_after[$mode]="$(json_get "$f" min_sine_dihedral_after_deg)"
      echo "| sliverkit exude | sine, $order$([ "$polish" = 1 ] && echo ' + polish'), --check $mode | $(or_na "$(json_get "$f" vertices)") | $(fmt "${sk_s[$mode]}") | $(fmt "$(json_get "$f" min_sine_dihedral_before_deg)") | $(fmt "${sk_after[$mode]}") | $(or_na "$(sk_below5 "$f")") | $(ratio "$cg_s" "${sk_s[$mode]}") |"
    else
      echo "| sliverkit exude | --check $mode: failed (see $work/sliverkit_$mode.err) | | | | | | |"
    fi
  done
else
  echo "| sliverkit exude | not available (\`$sk exude\` missing in this build) | | | | | | |"
fi
echo
if [ "$sk_available" = 1 ]; then
  for mode in "${modes[@]}"; do
    [ "${sk_ok[$mode]}" = 1 ] || continue
    f="$work/sliverkit_$mode.json"
    echo "- sliverkit --check $mode: decisions $(or_na "$(json_get "$f" decisions)"), mismatches $(or_na "$(json_get "$f" mismatches)"), total $(fmt "$(json_get "$f" seconds_total)") s, Delaunay $(fmt "$(json_get "$f" seconds_delaunay)") s, exudation/Delaunay $(fmt "$(json_get "$f" exudation_over_delaunay)" 2), tetrahedra $(json_get "$f" before.tetrahedra) -> $(json_get "$f" after.tetrahedra), cells < 5 deg $(json_get "$f" before.slivers.dihedral_below_5_deg_folded) -> $(sk_below5 "$f")"
  done
  if [ "$cgal_ok" = 1 ] && [ -n "${sk_s[none]:-}${sk_s[cross]:-}" ]; then
    none_r="$(ratio "$cg_s" "${sk_s[none]:-}")" cross_r="$(ratio "$cg_s" "${sk_s[cross]:-}")"
    echo "- requirement --check none at least 3x faster than CGAL: $(ge "$none_r" 3) ($none_r x; goal 10x: $(ge "$none_r" 10))"
    echo "- requirement --check cross no slower than CGAL: $(ge "$cross_r" 1) ($cross_r x; goal 3x: $(ge "$cross_r" 3))"
    echo "- requirement final min sine dihedral at least CGAL's: none $(ge_angle "${sk_after[none]:-}" "$cg_after"), cross $(ge_angle "${sk_after[cross]:-}" "$cg_after")"
  fi
fi
if [ "$cgal_ok" = 1 ]; then
  f="$work/cgal.json"
  echo "- CGAL: cells $(json_get "$f" cells_before) -> $(json_get "$f" cells_after), cells < 5 deg $(json_get "$f" below5_before) -> $(json_get "$f" below5_after), return code $(json_get "$f" return_code), exudation CPU $(fmt "$(json_get "$f" seconds_cpu)") s, triangulation $(fmt "$(json_get "$f" seconds_triangulation)") s, total $(fmt "$(json_get "$f" seconds_total)") s"
  echo "- CGAL's final weights against the Weight Property [0.45] that sliverkit keeps: max P^2/(0.45^2 N(p)^2) = $(fmt "$(json_get "$f" max_weight_usage_omega045)" 2), $(or_na "$(json_get "$f" weights_above_omega045)") vertices above 1 (sliverkit: at most 1, checked exactly)"
fi
echo "- files: $work"
[ "$run_cgal" = 0 ] || [ "$cgal_ok" = 1 ] || exit 1
