#!/bin/bash
# An end-notched flexure (ENF) beam under load-point control and under
# crack-opening control (issue 24, item 1): 2-D plane strain, span 100 mm,
# four 0.75 mm IM7/8552 plies (0 degrees), width 1 mm, a starter crack on
# the mid plane from x = 0 to a0 = 30 mm, 0.5 mm Q2 cells, the two mid plies
# DE with the bilinear law (IM7/8552 defaults, friction 0.3 on the crack
# faces), simply supported at the bottom corners (the right one held in x
# too), a point load at the top of mid-span. It prints each run's peak load, the
# load at 34, 40, 45 and 48 mm^2 of failed interface (the first row that
# reaches it; 30 mm^2 is the starter crack), the rows that repeat the row
# before, and the largest distance by which a load step ends past its
# nominal load point displacement (0.1 mm per step).
#
# Usage, from the repository root after the build:
#   doc/cases/enf_check.sh [plyfrac binary] [output folder]
# Defaults: build/plyfrac, output/enf_check. About 3 min on one core. Both
# runs end with "Newton-Raphson did not converge" once the crack reaches
# the load point (about 51 mm^2).
set -euo pipefail
plyfrac=$(realpath "${1:-build/plyfrac}")
out=$(realpath -m "${2:-output/enf_check}")
mkdir -p "$out"

common() {
  cat <<PRM
set Dimension        = 2
set Plane assumption = plane strain
subsection Geometry
  set Type              = laminate
  set Stacking sequence = 0/0/0/0
  set Ply thicknesses   = 0.75, 0.75, 0.75, 0.75   # mm
  set Ply materials     = IM7-8552
  set Cells per ply     = 1, 1, 1, 1
  set Width             = 1                        # mm
  set End faces by ply  = true
  subsection Laminate
    set Length             = 100                   # mm
    set Cells along length = 200
  end
end
subsection Materials
  set Names = IM7-8552
  subsection IM7-8552
    set E11 = 171420
    set E22 = 9080
    set E33 = 9080
    set G12 = 5290
    set G13 = 5290
    set G23 = 2977
    set nu12 = 0.32
    set nu13 = 0.32
    set nu23 = 0.525
    set Density = 1.57e-9
  end
end
subsection Finite elements
  set Degree = 2
end
subsection Discrete elements
  set Region = plies
  set Plies  = 1, 2
  subsection Interlaminar
    set Law               = bilinear
    set Initial crack min = 0, 1.4
    set Initial crack max = 30, 1.6
  end
end
subsection Boundary conditions
  set Pinned points = 0, 0 : y; 100, 0 : xy   # simple supports
end
subsection Loads
  subsection Point load
    set Position = 50, 3
    set Force    = 0, -1     # N per unit of t
    set History  = t
  end
end
subsection Output
  set Directory         = $out/$1
  set Field interval    = 0
  set Progress interval = 0
end
PRM
}

{ common load_point
  cat <<PRM
subsection Solver
  set Type = static
  subsection Static
    set Load steps              = 60
    set Max Newton iterations   = 30
    set Linear solver           = direct
    set Path following          = load point
    set Load point displacement = 6     # mm
  end
end
PRM
} > "$out/load_point.prm"
{ common crack_opening
  cat <<PRM
subsection Solver
  set Type     = static
  set End time = 40                     # the load in N
  subsection Static
    set Load steps            = 80
    set Max Newton iterations = 30
    set Linear solver         = direct
    set Path following        = crack opening
  end
end
PRM
} > "$out/crack_opening.prm"

for name in load_point crack_opening; do
  echo "== $name"
  (cd "$out" && "$plyfrac" "$name.prm" > "$name.log" 2>&1) || true
  grep -E "the run failed" "$out/$name.log" | cut -c1-120 | sed 's/^/  /' || true
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; n = split("34 40 45 48", at, " "); next }
           { P = -$c["load_y_N"]; A = $c["delaminated_area_mm2"]; if (P > peak) peak = P;
             for (k = 1; k <= n; ++k) if (!done[k] && A >= at[k]) { load[k] = P; done[k] = 1 }
             if ($0 ~ /./ && P == lastP && A == lastA && NR > 2) ++repeated; lastP = P; lastA = A
             if (("load_point_displacement_mm" in c) && $c["increment"] == 0 && $c["step"] > 0) {
               over = $c["load_point_displacement_mm"] - 0.1 * $c["step"]; if (over > worst) worst = over } }
           END { printf "  peak %.2f N; at", peak;
                 for (k = 1; k <= n; ++k) printf " %s mm^2: %.2f N;", at[k], load[k];
                 printf " rows repeating the one before: %d", repeated;
                 if ("load_point_displacement_mm" in c) printf "; steps end up to %.3f mm past their nominal load point", worst;
                 printf "\n" }' "$out/$name/statistics.csv"
done
