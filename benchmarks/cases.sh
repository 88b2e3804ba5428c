#!/bin/bash
# Wall time of the shipped explicit cases that README.md quotes:
# prm/plate_impact.prm on 1 and 2 ranks and prm/plate_impact_elastic.prm on
# one, with the phase table of each run.
# Usage: benchmarks/cases.sh [build folder, default build]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${1:-$here/../build}" && pwd)"
prm="$here/../prm"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work="$(mktemp -d)"
cd "$work"
run() {
  local n=$1 file=$2
  echo "== $(basename "$file"), $n rank(s)"
  mpirun -np "$n" "$build/plyfrac" "$file" |
    grep -E "cells|Explicit:|Delaminated|Opened crack faces:|Throughput|bulk plies|DE faces|output  |commit|stable time|Wall time [0-9]"
}
run 1 "$prm/plate_impact.prm"
run 2 "$prm/plate_impact.prm"
run 1 "$prm/plate_impact_elastic.prm"
rm -rf "$work"
