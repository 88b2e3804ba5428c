#!/bin/bash
# The rows "plane stress" and "3-D" of doc/cases/bend_120.md's table
# "Plane stress and 3-D": prm/bend_120.prm with Plane assumption = plane
# stress (96 cells along the arc), and prm/bend_120_3d.prm (ply groups of
# four as one 1 mm element, 24 x 3 x 2 Q2 DG cells), stopped after
# 17 min. Each prints the elastic stiffness of the load point (the first
# step), the peak, and the last state. Both keep the shipped
# Softening model = seed.
#
# Usage, from the repository root after the build:
#   doc/cases/bend_variants.sh [plyfrac binary] [output folder]
# Defaults: build/plyfrac, output/bend_variants. About 21 min on one core.
set -euo pipefail
plyfrac=$(realpath "${1:-build/plyfrac}")
out=$(realpath -m "${2:-output/bend_variants}")
mkdir -p "$out"

summary() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
           { P = -$c["load_y_N"]; d = $c["load_point_displacement_mm"];
             if (!k && d > 0) k = P / d;
             if (P > peak) { peak = P; at = d } last = $0 }
           END { split(last, r, ",");
                 printf "  stiffness of the load point %.0f N/mm; peak %.1f N at %.3f mm\n", k, peak, at;
                 printf "  last state: step %d, %.1f N at %.3f mm, dissipated %.1f mJ of %.1f mJ internal work, delaminated %.1f mm^2, damaged %.1f mm^2\n",
                   r[c["step"]], -r[c["load_y_N"]], r[c["load_point_displacement_mm"]], r[c["dissipated_energy_mJ"]],
                   r[c["internal_energy_mJ"]], r[c["delaminated_area_mm2"]], r[c["damaged_area_mm2"]] }' "$1"
}

sed -e "s#^\( *set Plane assumption *=\).*#\1 plane stress#" \
    -e "s#^\( *set Directory *=\).*#\1 $out/plane_stress#" \
    prm/bend_120.prm > "$out/plane_stress.prm"
sed -e "s#^\( *set Directory *=\).*#\1 $out/bend_3d#" \
    prm/bend_120_3d.prm > "$out/bend_3d.prm"

echo "== plane stress, 96 cells"
(cd "$out" && "$plyfrac" plane_stress.prm > plane_stress.log 2>&1) || true
grep -E "the run failed" "$out/plane_stress.log" | cut -c1-160 | sed 's/^/  /' || true
summary "$out/plane_stress/statistics.csv"
echo "== 3-D (stopped after 17 min)"
(cd "$out" && timeout 1020 "$plyfrac" bend_3d.prm > bend_3d.log 2>&1) || true
grep -E "the run failed" "$out/bend_3d.log" | cut -c1-160 | sed 's/^/  /' || true
summary "$out/bend_3d/statistics.csv"
