#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# One-shot set-up on a fresh Debian machine (run as root): install the kit's
# Debian dependencies, configure and build into ./build.  Idempotent.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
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
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)"
