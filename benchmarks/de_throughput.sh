#!/bin/bash
# Explicit throughput of the DE layer (issue 4, item 11): the 3-D [0/90]s
# plate of plate_explicit.prm without its global refinement (40 x 40 x 8 =
# 12 800 Q1 cells, 36 160 interior faces), run for 2e-5 s
#  - as FE (continuous FE_Q),
#  - with the whole plate as DE (FE_DGQ, every face with interior penalty),
#  - the same with the bilinear interlaminar law (onset checks on the
#    interlaminar faces, all bonded under this load),
# on 1 rank. Prints the cell-steps per second of each, the DE / FE ratio
# and the cost of the face loop per face-step ((t_DE - t_FE) / (faces x
# steps)).
# Usage: benchmarks/de_throughput.sh [build folder, default build]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${1:-$here/../build}" && pwd)"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work="$(mktemp -d)"
cd "$work"
faces=36160
base() {
  sed -e 's/  set Global refinements = 1/  set Global refinements = 0/' \
      -e 's/  set End time = 1e-6/  set End time = 2e-5/' \
      -e "s|output/benchmark_explicit|$work/out|" "$here/plate_explicit.prm"
}
base > fe.prm
base | sed 's/^subsection Solver/subsection Discrete elements\n  set Region = all\nend\nsubsection Solver/' > de.prm
base | sed 's/^subsection Solver/subsection Discrete elements\n  set Region = all\n  subsection Interlaminar\n    set Law = bilinear\n  end\nend\nsubsection Solver/' > de_law.prm
declare -A seconds steps rate
for case in fe de de_law; do
  log=$("$build/plyfrac" $case.prm)
  echo "== $case: $(echo "$log" | grep -E 'DoFs')"
  echo "$log" | grep -E "Explicit:|Throughput|Kernel data"
  seconds[$case]=$(echo "$log" | sed -n 's/.*(\([0-9.e+-]*\) s stepping.*/\1/p')
  steps[$case]=$(echo "$log" | sed -n 's/^Explicit: \([0-9]*\) steps.*/\1/p')
  rate[$case]=$(echo "$log" | sed -n 's/^Throughput per core: \([0-9.e+-]*\) cell-steps.*/\1/p')
done
python3 - "${rate[fe]}" "${rate[de]}" "${rate[de_law]}" \
  "${seconds[fe]}" "${steps[fe]}" "${seconds[de]}" "${steps[de]}" \
  "${seconds[de_law]}" "${steps[de_law]}" $faces <<'PY'
import sys
r_fe, r_de, r_law, t_fe, n_fe, t_de, n_de, t_law, n_law, faces = map(float, sys.argv[1:])
print("DE / FE cell-steps per second: %.3f (interlaminar law: %.3f)" % (r_de / r_fe, r_law / r_fe))
per_fe = t_fe / n_fe
print("face loop per face-step: %.0f ns intact, %.0f ns with the law's onset checks"
      % ((t_de / n_de - per_fe) / faces * 1e9, (t_law / n_law - per_fe) / faces * 1e9))
PY
rm -rf "$work"
