#!/bin/bash
# Iterative solvers on DG laminates (issue 20, item 3): GMRES iterations and
# linear-solve wall time for plain ML AMG and for the two-level
# preconditioner (Solver/Static/Preconditioner = two-level) on 3-D
# cantilevers of 4, 8 and 16 [0/90]_n T300/1034-C plies of 0.25 mm, one Q2
# DG cell per ply (every cell a DE, bilinear interlaminar law, intact),
# 16 x 2 cells of in-plane size 0.25 mm times the aspect ratio (5, 10, 20),
# clamped at x = 0, 1 N across the plies at the free end, one load step,
# linear tolerance 1e-8 of the residual. "-" marks a solve that did not
# converge in Max linear iterations (2000; no cut-backs). One core.
# Usage: [AMG=0] benchmarks/laminate_solvers.sh [build folder, default build]
# (AMG=0 leaves out the AMG runs, which take some minutes.)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${1:-$here/../build}" && pwd)"
work="$(mktemp -d)"
cd "$work"
# $1 plies, $2 aspect ratio, $3 preconditioner: writes and runs the prm,
# prints "iterations seconds" (or "- -").
run() {
  local sequence length width
  sequence=$(awk -v n="$1" 'BEGIN { for (i = 0; i < n; ++i) printf "%s%s", (i ? "/" : ""), (i % 2 ? 90 : 0) }')
  length=$(awk -v a="$2" 'BEGIN { print 16 * a * 0.25 }')
  width=$(awk -v a="$2" 'BEGIN { print 2 * a * 0.25 }')
  cat > lam_$1_$2_$3.prm <<PRM
set Dimension = 3
subsection Geometry
  set Stacking sequence = $sequence
  set Ply thicknesses   = 0.25
  set Cells per ply     = 1
  set Width             = $width
  set Cells along width = 2
  subsection Laminate
    set Length             = $length
    set Cells along length = 16
  end
end
subsection Finite elements
  set Degree = 2
end
subsection Discrete elements
  set Region = all
  subsection Interlaminar
    set Law = bilinear
  end
end
subsection Boundary conditions
  set Clamped = 0
end
subsection Loads
  subsection Patch load
    set Boundary id = 1
    set Total force = 0, 0, -1
  end
end
subsection Solver
  set Type = static
  subsection Static
    set Load steps              = 1
    set Linear solver           = GMRES
    set Preconditioner          = $3
    set Linear solver tolerance = 1e-8
    set Max cut-backs           = 0
  end
end
subsection Output
  set Directory    = $work/out_$1_$2_$3
  set Write fields = false
end
PRM
  if "$build/plyfrac" lam_$1_$2_$3.prm > log_$1_$2_$3.txt 2>&1; then
    awk '/^Static:/ { for (i = 1; i <= NF; ++i) if ($(i+1) == "GMRES") its = $i }
         /^\| linear solve/ { gsub("s", "", $7); t = $7 }
         END { print its, t }' log_$1_$2_$3.txt
  else
    echo "- -"
  fi
}
echo "GMRES iterations (linear-solve seconds, setup included) to 1e-8"
printf "%-10s %-7s %-18s %-18s %s\n" plies aspect AMG two-level DoFs
for plies in 4 8 16; do
  for aspect in 5 10 20; do
    amg_its=skipped amg_s=-
    if [ "${AMG:-1}" != 0 ]; then
      read -r amg_its amg_s < <(run $plies $aspect AMG)
    fi
    read -r tl_its tl_s < <(run $plies $aspect two-level)
    dofs=$(awk '/DoFs/ { for (i = 1; i <= NF; ++i) if ($(i+1) ~ /^DoFs/) print $i; exit }' log_${plies}_${aspect}_two-level.txt)
    printf "%-10s %-7s %-18s %-18s %s\n" $plies $aspect "$amg_its ($amg_s s)" "$tl_its ($tl_s s)" "$dofs"
  done
done
