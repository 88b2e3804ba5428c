#!/bin/bash
# The 48-cell bend of doc/cases/bend_120.md with the smeared crack, by the
# static and by the explicit solver, each with the whole bend discrete
# elements (Discrete elements/Region = all, the shipped prm files: Q2 DG
# cells coupled by interior penalty) and as continuous finite elements
# (Region = none, no DE faces; the interlaminar law then has no faces to
# act on). It prints the ply dissipation and the load at load point
# displacements of 0.50, 0.55 and 0.60 mm (linear interpolation between
# the rows of statistics.csv), and how each run ended; last, the explicit
# DE run with a 4 times larger interior penalty. Then the plate of
# prm/plate_impact.prm with the seed's softening (as shipped) and with the
# smeared crack, each with its DE box at the default penalty, at 4 times
# it, and as FE only: its dissipation, internal and external work. The
# figures of doc/cases/bend_120.md, section "Smeared crack", and of
# doc/cases/plate_impact.md, "DE faces next to softening cells".
#
# Usage, from the repository root after the build:
#   [INTACT=1] doc/cases/de_face_check.sh [plyfrac binary] [output folder]
# Defaults: build/plyfrac, output/de_face_check. About 10 min on one
# core; INTACT=1 adds the static and the explicit DE bend with the
# interfaces intact (Interlaminar/Law = intact; 8 min more) and prints
# their peaks.
set -euo pipefail
plyfrac=$(realpath "${1:-build/plyfrac}")
out=$(realpath -m "${2:-output/de_face_check}")
mkdir -p "$out"

# A variant of prm/$1.prm with the smeared crack, 48 cells along the arc,
# its own output folder ($2), and the sed expressions $3 ...
variant() {
  local source=$1 name=$2
  shift 2
  sed -e "s/^ *set Softening model = seed/    set Softening model = smeared crack/" \
      -e "s/set Cells along arc = 96/set Cells along arc = 48/" \
      -e "s#^\( *set Directory *=\).*#\1 $out/$name#" "$@" \
      "prm/$source.prm" > "$out/$name.prm"
}

static_to_08=(-e 's/set Load steps              = 60/set Load steps              = 40/'
              -e 's/set Load point displacement = 1.2 /set Load point displacement = 0.8 /')
variant bend_120 static_de "${static_to_08[@]}"
variant bend_120 static_fe "${static_to_08[@]}" -e 's/set Region = all/set Region = none/'
variant bend_120_explicit explicit_de
variant bend_120_explicit explicit_fe -e 's/set Region = all/set Region = none/'
# The explicit DE run with 4 times the default interior penalty (Q2:
# 2 p (p + 1) = 12); the stable time step halves.
variant bend_120_explicit explicit_de_penalty48 \
  -e 's/^\( *\)set Region = all/\1set Region = all\n\1set Penalty factor = 48/'

# INTACT=1: the same static and explicit DE runs with the interfaces held
# intact (Interlaminar/Law = intact): the interfaces are not the cause.
runs="static_de static_fe explicit_de explicit_fe explicit_de_penalty48"
if [ -n "${INTACT:-}" ]; then
  variant bend_120 static_intact "${static_to_08[@]}" -e 's/set Law = bilinear/set Law = intact/'
  variant bend_120_explicit explicit_intact -e 's/set Law = bilinear/set Law = intact/'
  runs="$runs static_intact explicit_intact"
fi

for name in $runs; do
  echo "== $name"
  (cd "$out" && "$plyfrac" "$name.prm" > "$name.log" 2>&1) || true
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; n = split("0.50 0.55 0.60", at, " "); next }
           $c["increment"] == 0 || $c["increment"] == "" {
             d = $c["load_point_displacement_mm"]; D = $c["dissipated_energy_mJ"]; P = -$c["load_y_N"];
             for (k = 1; k <= n; ++k)
               if (!done[k] && d >= at[k] && seen) {
                 s = (at[k] - d0) / (d - d0);
                 printf "  at %s mm: load %.1f N, ply dissipation %.3f mJ\n", at[k], P0 + s * (P - P0), D0 + s * (D - D0);
                 done[k] = 1 }
             d0 = d; D0 = D; P0 = P; seen = 1 }' "$out/$name/statistics.csv"
  grep -E "the run failed|Quasi-static:|Energy dissipated" "$out/$name.log" | sed 's/^/  /' || true
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
           { P = -$c["load_y_N"]; if (P > peak) { peak = P; at = $c["load_point_displacement_mm"] } }
           END { printf "  largest load in statistics.csv %.1f N at %.3f mm\n", peak, at }' "$out/$name/statistics.csv"
done

# The plate: Q1, default penalty 2 p (p + 1) = 4.
for softening in seed "smeared crack"; do
  tag=${softening// /_}
  sed -e "s/^ *set Softening model = seed/    set Softening model = $softening/" \
      -e "s#^\( *set Directory *=\).*#\1 $out/plate_${tag}_de#" \
      prm/plate_impact.prm > "$out/plate_${tag}_de.prm"
  sed -e "s#plate_${tag}_de\$#plate_${tag}_de_penalty16#" \
      -e "s/^\( *\)set Region *= *box/\1set Region = box\n\1set Penalty factor = 16/" \
      "$out/plate_${tag}_de.prm" > "$out/plate_${tag}_de_penalty16.prm"
  sed -e "s#plate_${tag}_de\$#plate_${tag}_fe#" \
      -e "s/^\( *\)set Region *= *box/\1set Region = none/" \
      "$out/plate_${tag}_de.prm" > "$out/plate_${tag}_fe.prm"
  for name in plate_${tag}_de plate_${tag}_de_penalty16 plate_${tag}_fe; do
    echo "== $name"
    (cd "$out" && "$plyfrac" "$name.prm" > "$name.log" 2>&1) || true
    grep -E "the run failed|Energy dissipated|Energy balance" "$out/$name.log" | sed 's/^/  /' || true
  done
done
