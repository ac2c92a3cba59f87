#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the boundary surfaces of the experimental paper's data sets (experiments/DATASETS.md)
# with the kit's own program, make_datasets, from CGAL (Skin_surface_3, Debian's libcgal-demo
# meshes, analytic shapes); nothing third-party is committed.
#
#   experiments/datasets.sh [BUILD] [OUTDIR] [--small] [--only NAME,...] [--twice]
#     BUILD   the CMake build directory (default build); make_datasets is built there if absent
#     OUTDIR  where the surfaces go (default build/datasets): OUTDIR/NAME.off, the validity
#             report OUTDIR/report.txt (one line per surface), OUTDIR/MD5SUMS
#     --small only the test shapes (cube, sphere, torus) and the small variants (~2-3k vertices)
#     --only  the listed data sets (make_datasets list)
#     --twice build everything a second time into OUTDIR/.again and require the same bytes
#
# Needs the package libcgal-demo (scripts/bootstrap.sh installs it): its
# /usr/share/doc/libcgal-dev/data.tar.gz holds the source meshes; the four used are extracted
# into OUTDIR/.cgal-data.  Exit 2 with one line on stderr if something needed is missing.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
pos=()
flags=()
twice=0
while [ $# -gt 0 ]; do
  case "$1" in
    --small) flags+=(--small) ;;
    --only) flags+=(--only "$2"); shift ;;
    --twice) twice=1 ;;
    -*) echo "datasets.sh: unknown option $1" >&2; exit 2 ;;
    *) pos+=("$1") ;;
  esac
  shift
done
build=$(realpath -m "${pos[0]:-$here/build}")
out=$(realpath -m "${pos[1]:-$here/build/datasets}")
bin=$build/make_datasets
if [ ! -x "$bin" ]; then
  [ -f "$build/CMakeCache.txt" ] || { echo "datasets.sh: $build is not a CMake build directory" >&2; exit 2; }
  cmake --build "$build" -j2 --target make_datasets >&2
fi
tarball=/usr/share/doc/libcgal-dev/data.tar.gz
[ -f "$tarball" ] || { echo "datasets.sh: $tarball not found: install libcgal-demo (scripts/bootstrap.sh)" >&2; exit 2; }
mkdir -p "$out/.cgal-data"
sources=(pinion.off pig.off head.off blobby.off)
tar xzf "$tarball" -C "$out/.cgal-data" "${sources[@]/#/data/meshes/}"
data=$out/.cgal-data/data/meshes

start=$(date +%s.%N)
"$bin" build --out "$out" --cgal-data "$data" "${flags[@]}" >"$out/report.txt"
end=$(date +%s.%N)
cat "$out/report.txt"
names=$(sed -n 's|^file=[^ ]*/\([^/ ]*\.off\) .*|\1|p' "$out/report.txt")
(cd "$out" && md5sum $names >MD5SUMS)
echo "datasets.sh: $(echo "$names" | wc -w) surfaces in $out ($(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }') s)" >&2

if [ "$twice" -eq 1 ]; then
  rm -rf "$out/.again"
  mkdir -p "$out/.again"
  "$bin" build --out "$out/.again" --cgal-data "$data" "${flags[@]}" >/dev/null 2>&1
  (cd "$out/.again" && md5sum -c --quiet ../MD5SUMS) || { echo "datasets.sh: the second build differs (not deterministic)" >&2; exit 1; }
  echo "datasets.sh: second build identical (md5)" >&2
  rm -rf "$out/.again"
fi
