#!/bin/bash
# The seed cases (the bend of doc/cases/bend_120.md, the plate of
# doc/cases/plate_impact.md) with a chosen ply softening, and the figures
# those pages quote. SOFTENING=seed (the shipped prm files' choice) or
# SOFTENING="smeared crack" (the default of the code; the pages' sections
# "Smeared crack"); the script writes variants of the prm files with that
# Softening model and their own output folders.
#
# Usage, from the repository root after the build:
#   SOFTENING=seed doc/cases/rerun_seed_cases.sh [plyfrac binary] [output folder]
# Defaults: smeared crack, build/plyfrac, output/seed_cases. About 35 min
# on one core with the smeared crack (its 96-cell implicit bend alone
# takes about 20 min), 15 min with the seed's softening. QUICK=1 skips
# the 96-cell implicit bend; ALL=1 adds the bend with Yc = Zc = 268 MPa
# to 4 mm in 100 steps, stopped after 15 min.
set -euo pipefail
plyfrac=$(realpath "${1:-build/plyfrac}")
out=$(realpath -m "${2:-output/seed_cases}")
softening=${SOFTENING:-smeared crack}
mkdir -p "$out"

# A variant of prm/$1.prm: the chosen softening, its own output folder ($2), and
# the sed expressions $3 ...
variant() {
  local source=$1 name=$2
  shift 2
  sed -e "s/^ *set Softening model = seed/    set Softening model = $softening/" \
      -e "s#^\( *set Directory *=\).*#\1 $out/$name#" "$@" \
      "prm/$source.prm" > "$out/$name.prm"
}

# Peak of -load_y_N over load_point_displacement_mm, and the last row's
# dissipated energy, delaminated and damaged areas.
bend_summary() {
  local csv=$1
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
           { P = -$c["load_y_N"]; d = $c["load_point_displacement_mm"];
             if (P > peak) { peak = P; at = d; dam = $c["damaged_area_mm2"] + $c["delaminated_area_mm2"] }
             last = $0 }
           END { split(last, r, ",");
                 printf "  peak %.1f N at %.3f mm (interface area past onset there %.1f mm^2)\n", peak, at, dam;
                 printf "  last state: %.1f N at %.3f mm, dissipated %.2f mJ of %.1f mJ internal work, delaminated %.1f mm^2, damaged %.1f mm^2\n",
                   -r[c["load_y_N"]], r[c["load_point_displacement_mm"]], r[c["dissipated_energy_mJ"]],
                   r[c["internal_energy_mJ"]], r[c["delaminated_area_mm2"]], r[c["damaged_area_mm2"]] }' "$csv"
}

# Softening ply points of the last fracture map: the share of their crack
# area (times the fracture indicator) in the 90 degree plies 4-7 within 40
# degrees of the base, and the failure modes.
localisation() {
  local map
  map=$(ls "$1"/solution_fracture_*.csv 2> /dev/null | tail -1 || true)
  if [ -z "$map" ]; then
    echo "  no fracture map (none is written before the first field output with a softening point)"
    return 0
  fi
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
           { a = $c["area_mm2"] * $c["fracture_indicator"]; total += a;
             theta = atan2($c["y_mm"], $c["x_mm"]) * 180 / 3.14159265358979;
             if ($c["ply"] >= 4 && $c["ply"] <= 7 && theta < 40) located += a;
             mode[$c["failure_mode"]] += a; if ($c["cracked"] == 1) cracked += $c["area_mm2"] }
           END { printf "  %d softening points; share in plies 4-7 within 40 deg of the base %.2f; cracked area %.2f mm^2; by failure mode (4 = matrix compression):", NR - 1, located / total, cracked;
                 for (m in mode) printf " %s: %.1f", m, mode[m]; printf "\n" }' "$map"
}

run() {
  local name=$1
  echo "== $name"
  (cd "$out" && "$plyfrac" "$name.prm" > "$name.log" 2>&1) || true
  grep -E "the run failed|Quasi-static:|Final time" "$out/$name.log" | sed 's/^/  /' || true
}

variant bend_120 bend_120_48 -e 's/set Cells along arc = 96/set Cells along arc = 48/'
variant bend_120 bend_120_96
variant bend_120_explicit bend_120_explicit
variant plate_impact plate_impact
variant bend_120 bend_120_268 \
  -e 's/^\( *set Softening model = .*\)/\1\n    subsection Strengths\n      set Yc = 268\n      set Zc = 268\n    end/' \
  -e 's/set Load steps              = 60/set Load steps              = 100/' \
  -e 's/set Load point displacement = 1.2 /set Load point displacement = 4 /'
variant plate_impact plate_impact_268 \
  -e 's/^\( *set Softening model = .*\)/\1\n    subsection Strengths\n      set Yc = 268\n      set Zc = 268\n    end/'

run bend_120_48
bend_summary "$out/bend_120_48/statistics.csv"
localisation "$out/bend_120_48"
if [ -z "${QUICK:-}" ]; then
  run bend_120_96
  bend_summary "$out/bend_120_96/statistics.csv"
  localisation "$out/bend_120_96"
fi
if [ -n "${ALL:-}" ]; then
  echo "== bend_120_268 (stopped after 15 min)"
  (cd "$out" && timeout 900 "$plyfrac" bend_120_268.prm > bend_120_268.log 2>&1) || true
  bend_summary "$out/bend_120_268/statistics.csv"
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
           $c["dissipated_energy_mJ"] > 0 && !seen { seen = 1;
             printf "  first dissipation at %.3f mm (%.1f N)\n", $c["load_point_displacement_mm"], -$c["load_y_N"] }
           $c["damaged_area_mm2"] + $c["delaminated_area_mm2"] > 0 && !onset { onset = 1;
             printf "  first interface past onset at %.3f mm (%.1f N)\n", $c["load_point_displacement_mm"], -$c["load_y_N"] }' \
    "$out/bend_120_268/statistics.csv"
  localisation "$out/bend_120_268"
fi
run bend_120_explicit
bend_summary "$out/bend_120_explicit/statistics.csv"
localisation "$out/bend_120_explicit"
for name in plate_impact plate_impact_268; do
  run $name
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
           { e = $c["energy_error_mJ"]; if (e < 0) e = -e; if (e > err) err = e; last = $0 }
           END { split(last, r, ",");
                 printf "  dissipated %.3f mJ of %.2f mJ internal work, delaminated %.2f mm^2, damaged %.2f mm^2, opened crack faces %.2f mm^2 (quarter), largest |energy error| %.4f mJ\n",
                   r[c["dissipated_energy_mJ"]], r[c["internal_energy_mJ"]], r[c["delaminated_area_mm2"]],
                   r[c["damaged_area_mm2"]], r[c["opened_crack_area_mm2"]], err }' "$out/$name/statistics.csv"
done
