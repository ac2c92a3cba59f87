#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every committed report names the code that produced it (issue 15, "staleness cannot land"):
# a stamp `Code revision `HASH`` (Markdown; scripts/provenance.sh writes it) or
# `# code_revision HASH` (a sigma0 CSV; the kit writes it), where HASH
#  - is a commit of this repository, not "-dirty" (the report was made from a clean tree), and
#  - is the code as of the commit that last changed the report: no commit between HASH and it
#    touches src/, CMakeLists.txt or cmake/ (a report committed after a code change without
#    being regenerated fails here; whether later code still gives its numbers is
#    tests/canary/published_rows.py's question).
# A report not regenerated yet must say so at its top: a line starting "**STALE**" naming
# what it predates; it is listed below as stale, and the check fails if it has neither.
#   tests/canary/provenance.sh [SLIVERKIT]   (the binary is not used)
set -u
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
fail=0
if ! git rev-parse --git-dir >/dev/null 2>&1; then
  echo "FAIL - provenance needs the git repository (the reports' stamps are commits)"
  exit 1
fi
# A shallow clone lacks the history the commit checks need: try to deepen it; failing that, the
# checks that need no history still run (a stamp, not dirty) and the rest are said to be skipped.
history=1
if [ "$(git rev-parse --is-shallow-repository)" = true ]; then
  git fetch --quiet --unshallow >/dev/null 2>&1 || true
  if [ "$(git rev-parse --is-shallow-repository)" = true ]; then
    history=0
    echo "# shallow clone: only stamp presence and cleanliness are checked, not the commits they name"
  fi
fi
reports=(experiments/sigma0/*/sigma0.csv experiments/sigma0/*/report.md experiments/SIGMA0.md experiments/sigma0/POWER.md experiments/TABLES.md
         experiments/EXUDE_VS_CGAL.md experiments/MESH_VS_CGAL.md experiments/CORPUS.md experiments/REMESH.md experiments/MEMORY.md experiments/SOAK.md proofs/EMPIRICAL.md proofs/TIGHTNESS.md paper-constants/README.md
         paper-constants/ERRATA.md)
stale=0
stamped=0
for r in "${reports[@]}"; do
  [ -e "$r" ] || { echo "FAIL - $r: listed but missing"; fail=1; continue; }
  if [[ $r == *.csv ]]; then
    stamp=$(sed -n 's/^# code_revision //p' "$r" | head -1)
  else
    stamp=$(grep -oi 'code revision `[^`]*`' "$r" | head -1 | sed 's/^[Cc]ode revision `//; s/`$//')
  fi
  if [ -z "$stamp" ]; then
    if head -5 "$r" | grep -q '^\*\*STALE\*\*'; then
      echo "stale - $r: $(head -5 "$r" | grep '^\*\*STALE\*\*' | head -1 | cut -c1-160)"
      stale=$((stale + 1))
    else
      echo "FAIL - $r: no provenance stamp and no **STALE** banner"
      fail=1
    fi
    continue
  fi
  if [[ $stamp == *-dirty ]]; then
    echo "FAIL - $r: made from a dirty tree ($stamp)"; fail=1; continue
  fi
  if [ "$history" = 0 ]; then
    echo "ok   - $r: code revision $stamp (commit checks skipped: shallow clone)"
    stamped=$((stamped + 1))
    continue
  fi
  if ! git cat-file -e "$stamp^{commit}" 2>/dev/null; then
    echo "FAIL - $r: $stamp is not a commit of this repository"; fail=1; continue
  fi
  last=$(git log -1 --format=%H -- "$r")
  if [ -z "$last" ] || [ -n "$(git status --porcelain -- "$r")" ]; then
    last=$(git rev-parse HEAD)  # not committed as it is (a working tree under test): judge it against HEAD
  fi
  if ! git merge-base --is-ancestor "$stamp" "$last"; then
    echo "FAIL - $r: its stamp $stamp is not an ancestor of the commit that made it"; fail=1; continue
  fi
  between=$(git log --format=%h "$stamp..$last" -- src CMakeLists.txt cmake | paste -sd' ' -)
  if [ -n "$between" ]; then
    echo "FAIL - $r: committed at $(git rev-parse --short "$last") with code changed since its stamp $stamp ($between): regenerate it"
    fail=1; continue
  fi
  echo "ok   - $r: code revision $stamp"
  stamped=$((stamped + 1))
done
echo "# ${#reports[@]} reports: $stamped stamped and consistent, $stale marked stale"
exit $fail
