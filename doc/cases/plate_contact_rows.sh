#!/bin/bash
# The rows of doc/cases/plate_impact.md that depend on the Contact
# settings: prm/plate_impactor.prm as shipped, and prm/plate_impact.prm
# with Contact/Opened DE faces = true. Prints, per run, the summary lines
# the table quotes (steps and time step, wall time, probe displacements,
# areas, dissipated energy and internal work, energy balance).
#
# Usage, from the repository root after the build:
#   doc/cases/plate_contact_rows.sh [plyfrac binary] [output folder]
# Defaults: build/plyfrac, output/plate_contact_rows. About 1 min on one
# core.
set -euo pipefail
plyfrac=$(realpath "${1:-build/plyfrac}")
out=$(realpath -m "${2:-output/plate_contact_rows}")
mkdir -p "$out"

sed -e "s#^\( *set Directory *=\).*#\1 $out/plate_impactor#" \
  prm/plate_impactor.prm > "$out/plate_impactor.prm"
sed -e "s#^\( *set Directory *=\).*#\1 $out/plate_impact_opened#" \
  -e 's/^subsection Solver/subsection Contact\n  set Opened DE faces = true\nend\nsubsection Solver/' \
  prm/plate_impact.prm > "$out/plate_impact_opened.prm"

for name in plate_impactor plate_impact_opened; do
  echo "== $name"
  start=$(date +%s.%N)
  (cd "$out" && "$plyfrac" "$name.prm" > "$name.log" 2>&1)
  end=$(date +%s.%N)
  grep -E "^Explicit:|^Final time|^Delaminated area|^Opened crack|^Contact:|^Energy dissipated|^Energy balance" \
    "$out/$name.log" | sed 's/^/  /'
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
           { last = $0; e = $c["energy_error_mJ"]; if (e < 0) e = -e; if (e > emax) emax = e }
           END { split(last, r, ",");
                 printf "  last row: opened crack area %s mm^2, contact searches %s, contact pairs %s, contact points %s\n",
                   r[c["opened_crack_area_mm2"]], r[c["contact_searches"]], r[c["contact_pairs"]], r[c["contact_points"]];
                 printf "  largest |energy_error_mJ| over the run: %.3g mJ\n", emax }' \
    "$out/$name/statistics.csv"
  echo "  wall $(echo "$end - $start" | bc) s"
done
