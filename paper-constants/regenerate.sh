#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Regenerates every generated file of paper-constants/ from `sliverkit constants`:
#   constants.csv, constants.md           the catalog (name, Claim, formula, dependencies)
#   grid.csv, grid.md                     enclosures on rho0 = 1:3:0.5 x omega0 = 0.05:0.45:0.05
#   rho0_1_omega0_0.45.json               the issue's reference point
#   sigma0.png                            log10(-log10 sigma0) on a fine grid (48 x 49 pairs)
# Usage: paper-constants/regenerate.sh [path/to/sliverkit]   (default: build/sliverkit)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
bin=${1:-$root/build/sliverkit}
if [ ! -x "$bin" ]; then
  echo "regenerate.sh: $bin not found; build it first:" >&2
  echo "  cmake -S $root -B $root/build -DCMAKE_BUILD_TYPE=Release && cmake --build $root/build --target sliverkit" >&2
  exit 1
fi
source "$root/scripts/provenance.sh"
provenance_require_clean "$0"
command -v gnuplot >/dev/null || { echo "regenerate.sh: gnuplot not found (apt-get install gnuplot-nox)" >&2; exit 1; }

"$bin" constants --list --format csv --output "$here/constants.csv"
"$bin" constants --list --format markdown --output "$here/constants.md"
"$bin" constants --rho0 1:3:0.5 --omega0 0.05:0.45:0.05 --digits 20 --format csv --output "$here/grid.csv"
"$bin" constants --rho0 1:3:0.5 --omega0 0.05:0.45:0.05 --format markdown --output "$here/grid.md"
"$bin" constants --rho0 1 --omega0 0.45 --digits 20 --format json --output "$here/rho0_1_omega0_0.45.json"

# Fine grid for the plot: rho0 = 0.65 .. 3 step 0.05 (48 values), omega0 = 0.01 .. 0.49 step 0.01.
fine=$(mktemp)
data=$(mktemp)
trap 'rm -f "$fine" "$data"' EXIT
"$bin" constants --rho0 0.65:3:0.05 --omega0 0.01:0.49:0.01 --digits 12 --format csv >"$fine"

# rho0, omega0, z = lower bound of log10(-log10 sigma0), z - z(rho0, omega0 = 0.01);
# a blank line between rho0 blocks.
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "log10_neg_log10_sigma0_lo") col = i; next }
         { if ($1 != prev) { if (NR > 2) print ""; base = $col }
           prev = $1; printf "%s %s %s %.9f\n", $1, $2, $col, $col - base }' \
  "$fine" >"$data"

gnuplot <<EOF
set terminal pngcairo size 1400,620 font "DejaVu Sans,11" noenhanced
set output "$here/sigma0.png"
set multiplot layout 1,2 title "Sliver Theorem constant: z = log10(-log10 sigma0), i.e. sigma0 = 10^(-10^z) (rigorous MPFR lower bounds of z)"
set xlabel "rho0 (Ratio Property [rho0])"
set ylabel "omega0 (Weight Property [omega0])"
set cblabel "z = log10(-log10 sigma0)"
set palette rgbformulae 33,13,10
set xrange [0.625:3.025]
set yrange [0.005:0.495]
set logscale cb
set title "z over the grid rho0 = 0.65..3 (step 0.05), omega0 = 0.01..0.49 (step 0.01)"
plot "$data" using 1:2:3 with image notitle
unset xrange
unset yrange
set title "omega0 matters little: z(rho0, omega0) - z(rho0, 0.01)"
unset colorbox
set xlabel "omega0 (Weight Property [omega0])"
set ylabel "z - z(rho0, omega0 = 0.01)" offset 4,0
set grid
set key top left
plot "$data" using 2:(\$1 == 0.65 ? \$4 : 1/0) with linespoints pt 7 ps 0.5 title "rho0 = 0.65", \
     "$data" using 2:(\$1 == 1 ? \$4 : 1/0) with linespoints pt 7 ps 0.5 title "rho0 = 1", \
     "$data" using 2:(\$1 == 2 ? \$4 : 1/0) with linespoints pt 7 ps 0.5 title "rho0 = 2", \
     "$data" using 2:(\$1 == 3 ? \$4 : 1/0) with linespoints pt 7 ps 0.5 title "rho0 = 3"
unset multiplot
EOF
# The provenance stamp of the generated files, in README.md (tests/canary/provenance.sh).
stamp="Provenance of the generated files: $(provenance_line "$0")"
sed -i "s|^Provenance of the generated files: .*|$stamp|" "$here/README.md"
grep -qxF "$stamp" "$here/README.md" || { echo "regenerate.sh: README.md lacks its 'Provenance of the generated files:' line" >&2; exit 1; }
echo "regenerate.sh: wrote constants.csv constants.md grid.csv grid.md rho0_1_omega0_0.45.json sigma0.png in $here"
