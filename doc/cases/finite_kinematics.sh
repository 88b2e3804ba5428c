#!/bin/bash
# The seed cases with small-strain and with finite kinematics (issue 21):
# the 48-cell bend of doc/cases/bend_120.md and the plate of
# doc/cases/plate_impact.md (Yc = 26.8 and 268 MPa), each run twice from
# the shipped prm file, once as shipped and once with
# "set Kinematics = finite" (the plate also with "set Inverted cells =
# erode": its top ply crushes under the load). Prints the figures the
# pages' sections "Finite kinematics" quote.
#
# Usage, from the repository root after the build:
#   doc/cases/finite_kinematics.sh [plyfrac binary] [output folder]
# Defaults: build/plyfrac, output/finite_kinematics. About 15 min on one
# core (the two bends take most of it); ALL=1 adds the 96-cell bend (as
# shipped) with finite kinematics and the 48-cell bend with the smeared
# crack (Softening model = smeared crack) in both kinematics, about 20 min
# more.
set -euo pipefail
plyfrac=$(realpath "${1:-build/plyfrac}")
out=$(realpath -m "${2:-output/finite_kinematics}")
mkdir -p "$out"

# A variant of prm/$1.prm in its own output folder ($2), with the top-level
# lines $3 added after "set Dimension" and the sed expressions $4 ...
variant() {
  local source=$1 name=$2 top=$3
  shift 3
  sed -e "s#^\( *set Directory *=\).*#\1 $out/$name#" \
      -e "0,/^set Dimension/s#^\(set Dimension.*\)\$#\1$top#" "$@" \
      "prm/$source.prm" > "$out/$name.prm"
}

run() {
  local name=$1
  echo "== $name"
  local start=$SECONDS
  (cd "$out" && "$plyfrac" "$name.prm" > "$name.log" 2>&1) || true
  echo "  $((SECONDS - start)) s"
  grep -E "the run failed:|Eroded cells|Final time|^Explicit:" "$out/$name.log" |
    sed -e 's/^/  /' -e 's/\(the run failed: .\{0,300\}\).*/\1 .../' || true
}

# Peak of -load_y_N over load_point_displacement_mm; the last row's load,
# displacement, delaminated and cracked areas.
bend_summary() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
           { P = -$c["load_y_N"]; d = $c["load_point_displacement_mm"];
             if (P > peak) { peak = P; at = d }
             last = $0 }
           END { split(last, r, ",");
                 printf "  peak %.1f N at %.3f mm; last state %.1f N at %.3f mm, delaminated %.1f mm^2, damaged %.1f mm^2, dissipated %.2f mJ\n",
                   peak, at, -r[c["load_y_N"]], r[c["load_point_displacement_mm"]],
                   r[c["delaminated_area_mm2"]], r[c["damaged_area_mm2"]], r[c["dissipated_energy_mJ"]] }' "$1"
}

# Largest downward displacement of the top and bottom centre probes, and the
# last row's areas and energies.
plate_summary() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
           { top = $c["probe0_uz_mm"]; bottom = $c["probe1_uz_mm"];
             if (-top > dtop) dtop = -top; if (-bottom > dbottom) dbottom = -bottom;
             e = $c["energy_error_mJ"]; if (e < 0) e = -e; if (e > err) err = e; last = $0 }
           END { split(last, r, ",");
                 printf "  largest deflection: top centre %.3f mm, bottom centre %.4f mm; dissipated %.3f mJ of %.2f mJ internal work; delaminated %.2f mm^2, damaged %.2f mm^2, opened crack faces %.2f mm^2; largest |energy error| %.4f mJ\n",
                   dtop, dbottom, r[c["dissipated_energy_mJ"]], r[c["internal_energy_mJ"]],
                   r[c["delaminated_area_mm2"]], r[c["damaged_area_mm2"]],
                   r[c["opened_crack_area_mm2"]], err }' "$1"
}

strong='s/^\( *set Softening model = .*\)/\1\n    subsection Strengths\n      set Yc = 268\n      set Zc = 268\n    end/'
finite='\nset Kinematics = finite'
erode='\nset Kinematics = finite\nset Inverted cells = erode'
variant bend_120 bend_48_small "" -e 's/set Cells along arc = 96/set Cells along arc = 48/'
variant bend_120 bend_48_finite "$finite" -e 's/set Cells along arc = 96/set Cells along arc = 48/'
variant plate_impact plate_small ""
variant plate_impact plate_finite "$erode"
variant plate_impact plate_268_small "" -e "$strong"
variant plate_impact plate_268_finite "$erode" -e "$strong"

for name in plate_small plate_finite plate_268_small plate_268_finite; do
  run $name
  plate_summary "$out/$name/statistics.csv"
  grep -m1 "Warning: a cell rotates" "$out/$name.log" | sed 's/^/  first /' || true
done
bends="bend_48_small bend_48_finite"
if [ -n "${ALL:-}" ]; then
  variant bend_120 bend_96_finite "$finite"
  smeared='s/set Softening model = seed/set Softening model = smeared crack/'
  variant bend_120 bend_48_smeared_small "" \
    -e 's/set Cells along arc = 96/set Cells along arc = 48/' -e "$smeared"
  variant bend_120 bend_48_smeared_finite "$finite" \
    -e 's/set Cells along arc = 96/set Cells along arc = 48/' -e "$smeared"
  bends="$bends bend_96_finite bend_48_smeared_small bend_48_smeared_finite"
fi
for name in $bends; do
  run $name
  bend_summary "$out/$name/statistics.csv"
done
