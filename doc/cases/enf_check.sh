#!/bin/bash
# The end-notched flexure (ENF) beam of prm/enf.prm under load-point
# control, as shipped, and under crack-opening control (issue 24, item 1;
# the test application/enf checks both against each other and against
# beam theory). It prints each run's peak load (N), the mean load of the
# rows whose failed interface lies within 1.5 mm^2 of 34, 38, 42 and 46
# mm^2 (30 mm^2 is the starter crack; the load saw-tooths as the face
# points fail one by one), the rows that repeat the row before, and the largest
# distance by which a load step ends past its nominal load point
# displacement (0.1 mm per step).
#
# Usage, from the repository root after the build:
#   doc/cases/enf_check.sh [plyfrac binary] [output folder]
# Defaults: build/plyfrac, output/enf_check. About 4 min on one core. Both
# runs end with "Newton-Raphson did not converge" once the crack nears
# the load point (about 51 mm^2).
set -euo pipefail
plyfrac=$(realpath "${1:-build/plyfrac}")
out=$(realpath -m "${2:-output/enf_check}")
mkdir -p "$out"

# prm/enf.prm with its own output folder ($1) and the text $2 appended.
variant() {
  cat prm/enf.prm
  printf 'subsection Output\n  set Directory = %s\n  set Field interval = 0\n  set Progress interval = 0\nend\n' "$out/$1"
  printf '%b' "${2:-}"
}

variant load_point > "$out/load_point.prm"
variant crack_opening 'subsection Solver\n  set End time = 40\n  subsection Static\n    set Load steps = 80\n    set Path following = crack opening\n  end\nend\n' \
  > "$out/crack_opening.prm"

for name in load_point crack_opening; do
  echo "== $name"
  (cd "$out" && "$plyfrac" "$name.prm" > "$name.log" 2>&1) || true
  grep -E "the run failed" "$out/$name.log" | cut -c1-120 | sed 's/^/  /' || true
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; n = split("34 38 42 46", at, " "); next }
           { P = $c["time_s"]; A = $c["delaminated_area_mm2"]; if (P > peak) peak = P;
             for (k = 1; k <= n; ++k) if (A >= at[k] - 1.5 && A <= at[k] + 1.5) { sum[k] += P; rows[k]++ }
             if (P == lastP && A == lastA && NR > 2) ++repeated; lastP = P; lastA = A
             if (("load_point_displacement_mm" in c) && $c["increment"] == 0 && $c["step"] > 0) {
               over = $c["load_point_displacement_mm"] - 0.1 * $c["step"]; if (over > worst) worst = over } }
           END { printf "  peak %.2f N; mean load of the rows within 1.5 mm^2 of", peak;
                 for (k = 1; k <= n; ++k) printf " %s mm^2: %.2f N;", at[k], rows[k] ? sum[k] / rows[k] : 0;
                 printf " rows repeating the one before: %d", repeated;
                 if ("load_point_displacement_mm" in c) printf "; steps end up to %.3f mm past their nominal load point", worst;
                 printf "\n" }' "$out/$name/statistics.csv"
done
