#!/bin/bash
# The example gallery, doc/examples.md: runs every shipped prm/*.prm on one
# rank into its own folder, measures its wall time, draws it with
# plyfrac-pictures and copies the one picture the page shows to
# doc/figures/examples/<case>.png. Prints one line per case: the wall time
# of the run (s, the whole process, start-up and output included), the
# steps run (load steps of a static run, time steps of an explicit one),
# the run's status and figures of its summary.json (peak load, dissipated
# energy, delaminated / damaged / opened crack area, the first probe's
# last displacement component).
#
# Usage, from the repository root after the build:
#   doc/cases/gallery.sh [plyfrac binary] [output folder]
# Defaults: build/plyfrac (plyfrac-pictures beside it), output/gallery.
# The cases that took more than about 3 minutes here run only their first
# steps by default (plyfrac --steps N, status "stopped at the step limit";
# the picture then shows the state at step N):
#   prm/bend_120.prm      25 of 60 load steps (the peak; the full run
#                         fails to converge in step 26)
#   prm/bend_120_3d.prm   25 of 60 load steps
#   prm/dcb_im7_8552.prm  50 of 450 load steps
#   prm/mmb.prm           36 of 60 load steps
# LONG=1 runs them to the end (the DCB took 2 h 15 min on one core, its
# prm says; the 3-D bend more than 17 min for 28 of its 60 steps).
# CASES="default enf" runs only those cases. The default took about
# 13 min on a shared 2-vCPU machine, one rank (2026-12-24).
# Needs jq, pvpython (Debian: python3-paraview) and, without a display,
# xvfb-run (Debian: xvfb).
set -euo pipefail
plyfrac=$(realpath "${1:-build/plyfrac}")
out=$(realpath -m "${2:-output/gallery}")
pictures=$(dirname "$plyfrac")/plyfrac-pictures
figures=doc/figures/examples
long=${LONG:-0}
mkdir -p "$out" "$figures"

# case, the picture the page shows, the step limit of the default run
# (- for none).
all_cases=(
  "default deformed -"
  "bar_hoffman deformed -"
  "bend_120_elastic deformed -"
  "bend_120 deformed 25"
  "bend_120_explicit deformed -"
  "bend_120_3d deformed 25"
  "dcb_im7_8552 deformed 50"
  "enf deformed -"
  "mmb deformed 36"
  "plate_impact_elastic deformed -"
  "plate_impact interface_damage -"
  "plate_impactor deformed -"
)
selected=${CASES:-}

printf '%-21s %9s %6s  %s\n' case "wall (s)" steps "status; figures of summary.json"
for entry in "${all_cases[@]}"; do
  read -r name picture limit <<< "$entry"
  if [ -n "$selected" ] && ! [[ " $selected " == *" $name "* ]]; then
    continue
  fi
  sed -e "s#^\( *set Directory *=\).*#\1 $out/$name#" \
    "prm/$name.prm" > "$out/$name.prm"
  steps=()
  if [ "$limit" != - ] && [ "$long" != 1 ]; then
    steps=(--steps "$limit")
  fi
  start=$(date +%s.%N)
  status=0
  (cd "$out" && "$plyfrac" "${steps[@]}" "$name.prm" > "$name.log" 2>&1) ||
    status=$?
  end=$(date +%s.%N)
  wall=$(echo "$end - $start" | bc)
  summary=$out/$name/summary.json
  if [ ! -f "$summary" ]; then
    printf '%-21s %9.1f %6s  exit code %d, no summary.json (%s)\n' \
      "$name" "$wall" - "$status" "$out/$name.log"
    continue
  fi
  IFS=$'\t' read -r run_status step peak what peak_step peak_t dissipated \
    delaminated damaged opened probe < <(jq -r '
    [ .status + (if .failure then ": " + (.failure | split(" (")[0])
                 else "" end),
      .state.step, .peak.load_N, .peak.what, .peak.step, .peak.time_s,
      .energy_mJ.dissipated, .areas_mm2.delaminated, .areas_mm2.damaged,
      .areas_mm2.opened_crack, (.probe_displacements_mm.probe0[-1] // "-") ]
    | @tsv' "$summary")
  if [ "$status" != 0 ]; then
    run_status="$run_status (exit code $status)"
  fi
  probe_text=
  if [ "$probe" != - ]; then
    probe_text=$(printf '; probe0 %.4g mm' "$probe")
  fi
  printf '%-21s %9.1f %6s  %s; peak %.4g N (%s, step %s, t = %.4g);' \
    "$name" "$wall" "$step" "$run_status" "$peak" "$what" "$peak_step" \
    "$peak_t"
  printf ' dissipated %.4g mJ; delaminated %.4g mm^2; damaged %.4g mm^2;' \
    "$dissipated" "$delaminated" "$damaged"
  printf ' opened crack %.4g mm^2%s\n' "$opened" "$probe_text"
  # The explicit quasi-static runs: the peak of the filtered load.
  grep -E '^Quasi-static:' "$out/$name.log" | sed 's/^/  /' || true
  # The last field output written (plyfrac-pictures' default).
  if "$pictures" "$out/$name" --out "$out/$name/pictures" \
       > "$out/$name.pictures.log" 2>&1 &&
     [ -f "$out/$name/pictures/$picture.png" ]; then
    cp "$out/$name/pictures/$picture.png" "$figures/$name.png"
  else
    echo "  no $picture.png for $name ($out/$name.pictures.log)"
  fi
done
