#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Regenerates committed sigma0 sweeps at this revision from a clean tree (issue 15, "staleness
# cannot land"): each DIR's sweep is re-run with the command its sigma0.csv records (# command),
# into a fresh directory that replaces DIR only when the sweep succeeded.
#   experiments/sigma0/regenerate.sh [--build DIR] [--jobs N] SWEEP_DIR...
# e.g. experiments/sigma0/regenerate.sh experiments/sigma0/main experiments/sigma0/ntrend
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
source "$here/scripts/provenance.sh"
build=$here/build
jobs=0
dirs=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift ;;
    --jobs) jobs=$2; shift ;;
    --*) echo "regenerate.sh: unknown option $1" >&2; exit 2 ;;
    *) dirs+=("$1") ;;
  esac
  shift
done
[ ${#dirs[@]} -gt 0 ] || { echo "usage: experiments/sigma0/regenerate.sh [--build DIR] [--jobs N] SWEEP_DIR..." >&2; exit 2; }
bin=$build/sliverkit
[ -x "$bin" ] || { echo "regenerate.sh: no $bin (run scripts/bootstrap.sh)" >&2; exit 2; }
provenance_require_clean "$0"
code=$(provenance_code "$0")
provenance_require_binary "$bin"
for d in "${dirs[@]}"; do
  d=$(realpath -m "$d")
  cmd=$(sed -n 's/^# command sliverkit //p' "$d/sigma0.csv")
  [ -n "$cmd" ] || { echo "regenerate.sh: $d/sigma0.csv has no '# command' line" >&2; exit 2; }
  rel=$(realpath --relative-to="$here" "$d")
  # The recorded --out names the committed directory; run into a temporary one beside it.
  tmp="$d.regenerating"
  rm -rf "$tmp"
  read -r -a args <<<"$cmd"
  for i in "${!args[@]}"; do [ "${args[$i]}" = "--out" ] && args[$((i + 1))]=$tmp; done
  echo "regenerate.sh: $rel: sliverkit ${args[*]} --jobs $jobs (code revision $code)" >&2
  start=$(date +%s)
  (cd "$here" && "$bin" "${args[@]}" --jobs "$jobs" --quiet)
  # The CSV records the command as committed (--out DIR relative to the checkout).
  sed -i "s|^# command .*|# command sliverkit $cmd|" "$tmp/sigma0.csv"
  "$bin" sigma0 --report-only "$tmp" --quiet
  rm -rf "$d"
  mv "$tmp" "$d"
  echo "regenerate.sh: $rel done in $(( $(date +%s) - start )) s" >&2
done
