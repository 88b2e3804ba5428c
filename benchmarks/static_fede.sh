#!/bin/bash
# Quasi-static FE/DE solver figures (issue 6, item 6; issue 20) on the seed's bend
# (prm/bend_120.prm: 1152 Q2 DG cells, 20 736 DoFs, whole bend DE):
# Newton iterations per load step, us per DoF per Krylov (GMRES + ML AMG)
# iteration or per direct (KLU) solve, and assembly us per cell and Newton
# iteration (tangent, residual and the bordering's tangent action).
#  - elastic part: load-point control to 0.4 mm in 20 steps (below the peak);
#  - through the peak: the prm to 0.5 mm in 25 steps (the peak is at 0.497
#    mm; the whole prm ends where Newton gives up in the delamination that
#    follows, and prints no summary), direct solver only.
# Usage: [DCB=1] benchmarks/static_fede.sh [build folder, default build]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${1:-$here/../build}" && pwd)"
prm="$here/../prm/bend_120.prm"
work="$(mktemp -d)"
cd "$work"
figures() {
  # $1: plyfrac's terminal output
  awk -v cells=1152 '
    /^Static:/ { for (i = 1; i <= NF; ++i) {
                   if ($(i+1) ~ /^load/) steps = $i;
                   if ($(i+1) ~ /^Newton/) newton = $i } }
    /^Linear solver:/ { us = $3; for (i = 1; i <= NF; ++i) if ($i == "assembly") assembly = $(i+1) }
    /^Wall time/ { wall = $3 }
    END { printf "  %d load steps, %.2f Newton iterations per step, %s us per DoF per linear iteration, assembly %.0f us per cell per Newton iteration, wall %s s\n",
                 steps, newton / steps, us, assembly / (newton * cells) * 1e6, wall }' "$1"
}
# $1: solver (direct, GMRES) or the Amesos package of the direct solver
# (Amesos_Klu, Amesos_Mumps); prints "Linear solver = ..." or
# "Direct solver package = ..." lines for sed.
solver_lines() {
  case $1 in
    Amesos_*) echo "Linear solver           = direct\n    set Direct solver package = $1" ;;
    *) echo "Linear solver           = $1" ;;
  esac
}
for solver in Amesos_Klu Amesos_Mumps GMRES; do
  sed -e "s#output/bend_120#$work/out_$solver#" \
      -e "s#Load steps              = 60#Load steps              = 20#" \
      -e "s#Load point displacement = 1.2#Load point displacement = 0.4#" \
      -e "s#Linear solver           = direct#$(solver_lines $solver)#" \
      "$prm" > elastic_$solver.prm
  echo "== bend, elastic part (0.4 mm, 20 steps), linear solver $solver"
  "$build/plyfrac" elastic_$solver.prm > log_$solver.txt
  grep -E "^Static|^Linear|^Direct" log_$solver.txt | sed 's/^/  /'
  figures log_$solver.txt
done
# The direct solvers on two more tangents: the 3-D bend (prm/bend_120_3d.prm,
# 144 Q2 DG cells, 11 664 DoFs) to 0.2 mm in 10 steps, and the first 18
# (elastic) load steps of prm/dcb_im7_8552.prm (3 840 Q2 cells, 53 780
# DoFs): one symbolic factorisation each, then one numeric per step.
for package in Amesos_Klu Amesos_Mumps; do
  sed -e "s#output/bend_120_3d#$work/out3d_$package#" \
      -e "s#Load steps              = 60#Load steps              = 10#" \
      -e "s#Load point displacement = 1.2#Load point displacement = 0.2#" \
      -e "s#Linear solver           = direct#$(solver_lines $package)#" \
      "$here/../prm/bend_120_3d.prm" > bend3d_$package.prm
  echo "== 3-D bend, elastic part (0.2 mm, 10 steps), $package"
  "$build/plyfrac" bend3d_$package.prm > log3d_$package.txt
  grep -E "DoFs|^Static|^Direct" log3d_$package.txt | sed 's/^/  /'
  sed -e "s#output/dcb#$work/outdcb_$package#" \
      -e "s#set Load steps            = 450#set Load steps            = 18#" \
      -e "s#^  set Type = static#  set Type = static\n  set End time = 0.04#" \
      -e "s#set Direct solver package = Amesos_Mumps#set Direct solver package = $package#" \
      -e "s#set Factorisation reuse   = 12#set Factorisation reuse   = 0#" \
      "$here/../prm/dcb_im7_8552.prm" > dcb_$package.prm
  echo "== DCB (prm/dcb_im7_8552.prm), first 18 load steps, $package"
  "$build/plyfrac" dcb_$package.prm > logdcb_$package.txt
  grep -E "DoFs|^Static|^Direct" logdcb_$package.txt | sed 's/^/  /'
done
echo "== bend, through the peak (0.5 mm, 25 steps), direct"
sed -e "s#output/bend_120#$work/out_full#" \
    -e "s#Load steps              = 60#Load steps              = 25#" \
    -e "s#Load point displacement = 1.2#Load point displacement = 0.5#" \
    "$prm" > full.prm
"$build/plyfrac" full.prm > log_full.txt
grep -E "^Static|^Linear|^Tangent|collapse" log_full.txt | sed 's/^/  /'
figures log_full.txt
# The same with MUMPS, factorising every tangent and with Factorisation
# reuse (the last factorisation preconditions GMRES on the later tangents).
for reuse in 0 8 20; do
  sed -e "s#$work/out_full#$work/out_reuse_$reuse#" \
      -e "s#Linear solver           = direct#Linear solver           = direct\n    set Direct solver package = Amesos_Mumps\n    set Factorisation reuse = $reuse#" \
      full.prm > reuse_$reuse.prm
  echo "== bend, through the peak (0.5 mm, 25 steps), MUMPS, Factorisation reuse = $reuse"
  "$build/plyfrac" reuse_$reuse.prm > log_reuse_$reuse.txt
  grep -E "^Static|^Direct|^Factorisation|^Tangent" log_reuse_$reuse.txt | sed 's/^/  /'
  figures log_reuse_$reuse.txt
done
# The 3-D bend with its twelve plies one cell each (576 Q2 DG cells, 46 656
# DoFs; prm/bend_120_3d.prm with [0_4/90_4/0_4] of 0.25 mm), 4 elastic
# steps to 0.1 mm with Linear solver = auto (MUMPS at this size) and
# Factorisation reuse = 8: the symbolic and numeric factorisation times.
sed -e "s#output/bend_120_3d#$work/out3d_plies#" \
    -e "s#\[0/90/0\]#[0_4/90_4/0_4]#" \
    -e "s#Ply thicknesses   = 1 #Ply thicknesses   = 0.25 #" \
    -e "s#Load steps              = 60#Load steps              = 4#" \
    -e "s#Load point displacement = 1.2#Load point displacement = 0.1#" \
    -e "s#Linear solver           = direct#Linear solver           = auto\n    set Factorisation reuse = 8#" \
    "$here/../prm/bend_120_3d.prm" > bend3d_plies.prm
echo "== 3-D bend, twelve plies of one cell (0.1 mm, 4 steps), auto"
"$build/plyfrac" bend3d_plies.prm > log3d_plies.txt
grep -E "DoFs|^Static|^Direct|^Factorisation" log3d_plies.txt | sed 's/^/  /'
# Linear solver = auto's 3-D limit: the FE plate of benchmarks/run.sh
# (85 731 Q1 DoFs, 16 cells through 2 mm) by CG with AMG and by MUMPS.
for solver in CG Amesos_Mumps; do
  sed -e "s#output/benchmark_static#$work/plate_$solver#" \
      "$here/plate_static.prm" > plate_$solver.prm
  printf 'subsection Solver\n  subsection Static\n    set %b\n  end\nend\n' \
    "$(solver_lines $solver)" >> plate_$solver.prm
  echo "== 3-D FE plate (benchmarks/plate_static.prm), $solver"
  "$build/plyfrac" plate_$solver.prm > logplate_$solver.txt
  grep -E "DoFs|^Static|^Direct|^Wall time [0-9]" logplate_$solver.txt | sed 's/^/  /'
done
# DCB=1: the whole prm/dcb_im7_8552.prm (450 load steps to 4.5 mm; MUMPS
# with Factorisation reuse = 12, as shipped), without and with Target
# Newton iterations = 4 (about 32 and 20 min on one core).
if [ "${DCB:-0}" = 1 ]; then
  for target in 0 4; do
    sed -e "s#output/dcb#$work/dcb_target_$target#" \
        -e "s#Linear solver         = direct#Linear solver         = direct\n    set Target Newton iterations = $target#" \
        "$here/../prm/dcb_im7_8552.prm" > dcb_target_$target.prm
    echo "== DCB (prm/dcb_im7_8552.prm, 450 load steps), Target Newton iterations = $target"
    "$build/plyfrac" dcb_target_$target.prm > logdcb_target_$target.txt
    grep -E "^Static|^Direct|^Factorisation|^Tangent|^Peak|^Energy dissipated|^Wall time" logdcb_target_$target.txt | sed 's/^/  /'
    # The load: reaction_14_y_N + reaction_16_y_N (columns 26 and 30, the
    # upper arm's two plies); the opening is 4.5 t mm.
    awk -F, 'NR > 1 { last = $0; P = $26 + $30; if (P > peak) { peak = P; at = 4.5 * $3 } }
             END { split(last, f, ","); printf "  peak %.4g N at %.4g mm; last %.4g N at %.4g mm; delaminated %.4g mm^2\n", peak, at, f[26] + f[30], 4.5 * f[3], f[12] }' \
      "$work/dcb_target_$target/statistics.csv"
  done
fi
rm -rf "$work"
