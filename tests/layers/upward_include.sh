#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The floors of src/ (CMakeLists.txt, src/README.md) are enforced by the build: each floor's
# target has one include root, BUILD/floors/<floor>/, with links to its own and the lower
# floors' folders only.  This test proves the mechanism both ways on every pair of floors:
#  - an include of a lower (or the same) floor's header compiles on a floor's include root;
#  - an include of a higher floor's header fails to compile there, with "No such file";
# and it reads every #include "<floor>/..." in src/ and fails on any upward one, naming it.
# Usage: upward_include.sh CXX FLOOR_ROOT SRC_DIR "geometry constants ..." (lowest first)
set -u
cxx=$1 root=$2 src=$3
read -r -a floors <<<"$4"
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
rank() { local i; for i in "${!floors[@]}"; do [ "${floors[$i]}" = "$1" ] && { echo "$i"; return; }; done; echo -1; }

# One header of each floor to include (the first in name order).
declare -A header
for f in "${floors[@]}"; do
  h=$(cd "$src/$f" && ls *.hpp 2>/dev/null | head -1)
  [ -n "$h" ] || { echo "FAIL - floor $f has no header"; fail=1; continue; }
  header[$f]=$f/$h
done

pairs=0
for lo in "${floors[@]}"; do
  [ -d "$root/$lo" ] || { echo "FAIL - no include root $root/$lo"; fail=1; continue; }
  for hi in "${floors[@]}"; do
    [ -n "${header[$hi]:-}" ] || continue
    printf '#include "%s"\n' "${header[$hi]}" >"$tmp/t.cpp"
    # -E: preprocessing alone decides whether the header is reachable (and it is fast).
    "$cxx" -std=c++17 -E -I"$root/$lo" "$tmp/t.cpp" -o /dev/null 2>"$tmp/err"
    rc=$?
    if [ "$(rank "$hi")" -le "$(rank "$lo")" ]; then
      [ $rc -eq 0 ] || { echo "FAIL - floor $lo cannot include its own or a lower floor's ${header[$hi]}: $(head -1 "$tmp/err")"; fail=1; }
    else
      if [ $rc -ne 0 ] && grep -q "No such file" "$tmp/err"; then :; else
        echo "FAIL - floor $lo can include the higher floor's ${header[$hi]} (rc=$rc)"; fail=1
      fi
    fi
    pairs=$((pairs + 1))
  done
done
echo "ok   - $pairs floor pairs compiled: lower includes reachable, upward includes rejected"

# Every include in src/ goes down (or stays), and every folder of src/ is a floor.
for d in "$src"/*/; do
  f=$(basename "$d")
  [ "$(rank "$f")" -ge 0 ] || { echo "FAIL - src/$f is not a floor (add it to SLIVERKIT_FLOORS)"; fail=1; }
done
while IFS=: read -r file line inc; do
  from=$(basename "$(dirname "$file")")
  to=$(sed -E 's/.*#include "([a-z_0-9]+)\/.*/\1/' <<<"$inc")
  if [ "$(rank "$to")" -gt "$(rank "$from")" ]; then
    echo "FAIL - upward include: ${file#$src/}:$line includes $to/ (floor $from is below $to)"; fail=1
  fi
done < <(grep -rnE '^#include "[a-z_0-9]+/' "$src" --include='*.hpp' --include='*.cpp')
# An include by a relative path ("../studies/x.hpp") would reach src/ around the include roots.
while IFS=: read -r file line inc; do
  echo "FAIL - include by a relative path: ${file#$src/}:$line: $inc"; fail=1
done < <(grep -rnE '^#include +"\.\.?/' "$src" --include='*.hpp' --include='*.cpp')
[ $fail -eq 0 ] && echo "ok   - no upward include in src/, none by a relative path"
exit $fail
