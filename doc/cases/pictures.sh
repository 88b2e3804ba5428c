#!/bin/bash
# The pictures of the user guide's section "Pictures (plyfrac-pictures)":
# runs prm/plate_impact.prm (the quarter plate under the 1 kN pulse, about
# 10 s on one core) into its own folder and draws it with
# build/plyfrac-pictures into doc/figures/pictures/.
#
# Usage, from the repository root after the build:
#   doc/cases/pictures.sh [plyfrac binary] [output folder]
# Needs pvpython (Debian: python3-paraview) and, without a display,
# xvfb-run (Debian: xvfb).
set -euo pipefail
plyfrac=$(realpath "${1:-build/plyfrac}")
out=$(realpath -m "${2:-output/pictures}")
pictures=$(dirname "$plyfrac")/plyfrac-pictures
mkdir -p "$out"
sed -e "s#^\( *set Directory *=\).*#\1 $out/plate_impact#" \
  prm/plate_impact.prm > "$out/plate_impact.prm"
"$plyfrac" "$out/plate_impact.prm" > "$out/plate_impact.log"
"$pictures" "$out/plate_impact" --out doc/figures/pictures
