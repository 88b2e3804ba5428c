#!/bin/bash
# Prints plyfrac's performance figures (design.md section 5):
#  explicit cell-, DoF-, quadrature-point- and vertex-steps per second per
#  core on a 3-D Q1 plate of 102 400 cells, on 1 and 2 ranks, with the
#  1 -> 2 rank efficiency, the memory of the kernel data per cell, and the
#  same plate with Hoffman plies and with Q2 cells; implicit us per DoF per CG iteration; ns per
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
  mpirun -np $n "$build/plyfrac" "$here/plate_explicit.prm" | grep -E "cells|Explicit|Throughput|Kernel"
done
# The same plate with Hoffman plies (elastic range: the patch load reaches
# 40 % of its peak by the end), and with Q2 cells on the unrefined mesh
# (about the same DoFs), one rank each.
sed 's/^subsection Finite elements/subsection Materials\n  subsection T300-1034C\n    set Model = Hoffman\n  end\nend\nsubsection Finite elements/' \
  "$here/plate_explicit.prm" > hoffman.prm
sed -e 's/set Degree             = 1/set Degree             = 2/' \
  -e 's/set Global refinements = 1/set Global refinements = 0/' \
  "$here/plate_explicit.prm" > q2.prm
for case in hoffman q2; do
  echo "== explicit plate, $case, 1 rank"
  "$build/plyfrac" $case.prm | grep -E "cells|Explicit|Throughput|Kernel"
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
