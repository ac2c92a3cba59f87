#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# One-shot set-up on a fresh Debian machine (run as root): install the kit's
# Debian dependencies, configure and build into ./build.  Idempotent.
#   scripts/bootstrap.sh [--sanitized]
# --sanitized (the README's test command): also build the unit tests with AddressSanitizer +
# UndefinedBehaviorSanitizer into ./build-sanitized (-DSLIVERKIT_SANITIZE=ON: -O1 -g, no
# recovery) and tell ./build's ctest to run them (SLIVERKIT_SANITIZED_DIR; issue 18).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
sanitized=0
for a in "$@"; do
  case "$a" in
    --sanitized) sanitized=1 ;;
    *) echo "bootstrap.sh: unknown argument '$a' (expected --sanitized)" >&2; exit 2 ;;
  esac
done
pkgs=(g++ cmake make ccache libcgal-dev libgmp-dev libmpfr-dev libboost-dev catch2
      librapidcheck-dev gnuplot-nox nlohmann-json3-dev libcli11-dev libeigen3-dev openmpi-bin libopenmpi-dev libcgal-demo)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "bootstrap: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
build=${SLIVERKIT_BUILD_DIR:-$here/build}
sbuild=
[ "$sanitized" = 1 ] && sbuild=${SLIVERKIT_SANITIZED_BUILD_DIR:-$here/build-sanitized}
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSLIVERKIT_SANITIZED_DIR="$sbuild" >/dev/null
cmake --build "$build" -j"$(nproc)"
if [ -n "$sbuild" ]; then
  cmake -S "$here" -B "$sbuild" -DCMAKE_BUILD_TYPE=Release -DSLIVERKIT_SANITIZE=ON >/dev/null
  cmake --build "$sbuild" -j"$(nproc)" --target sliverkit_unit_tests
fi
