#!/bin/bash
# Prints plyfrac's performance figures (design.md section 5):
#  explicit cell-, DoF-, quadrature-point- and vertex-steps per second per
#  core on a 3-D Q1 plate of 102 400 cells, on 1 and 2 ranks, with the
#  1 -> 2 rank efficiency; implicit us per DoF per CG iteration; ns per
#  material-point update.
# Usage: benchmarks/run.sh [build folder, default build]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${1:-$here/../build}" && pwd)"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work="$(mktemp -d)"
cd "$work"
for n in 1 2; do
  echo "== explicit plate, $n rank(s)"
  mpirun -np $n "$build/plyfrac" "$here/plate_explicit.prm" | grep -E "cells|Explicit|Throughput|kernel"
done
for n in 1 2; do
  echo "== static plate, $n rank(s)"
  mpirun -np $n "$build/plyfrac" "$here/plate_static.prm" | grep -E "cells|Static|Linear|Wall"
done
if [ -x "$build/benchmark_material_point" ]; then
  echo "== material point updates"
  "$build/benchmark_material_point"
fi
rm -rf "$work"
