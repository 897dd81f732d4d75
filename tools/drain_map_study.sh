#!/usr/bin/env bash
# The drain map against DEM on the design chart (docs/DRAIN_MAP.md; a study, not a test): the 18
# cells of docs/DESIGN_CHART.md (six types at L = 20, 30, 50 d_p, 45 um spheres, the chart's
# shells: 4 d_p, 3.33 d_p at 20 d_p) at k_c = 0, 20 and 35, each through `tpms_dem drain-map
# --band` with the bundled rules, then the table beside the chart's DEM final retention (the
# median of its realizations where it has them): the rank correlation, the mean absolute error
# and the share of jammed cases predicted jammed, of the map and of the band's expected value
# (study.py drain-map-table; OUT/drain_map_vs_dem.csv and, with FIGURE, that figure).
# Environment: OUT (default out/drain_map), VOXEL (d_p, default 0.5), RULES (a rules CSV, default
# the bundled data/drain_rules.csv), FIGURE (a PNG path), BIN (default build/tools/tpms_dem).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/tools/study_run.sh"
study_paths drain_map
for type in schwarz_p gyroid diamond iwp frd i2y; do
  for L in 20 30 50; do
    thickness=180um; [ "$L" = 20 ] && thickness=150um
    for kc in 0 20 35; do
      name=${type}_L${L}_kc$kc
      [ -f "$out/$name/summary.json" ] && continue
      "$bin" drain-map --band --set cell.type="$type" --set cell.size="$(awk -v L="$L" 'BEGIN { print L * 0.045 }')mm" \
        --set cell.thickness="$thickness" --kc "$kc" --voxel "${VOXEL:-0.5}" ${RULES:+--rules "$RULES"} --out "$out/$name" > "$out/$name.log" 2>&1
      echo "$name: $(grep '^up' "$out/$name.log")"
    done
  done
done
/usr/bin/python3 "$root/tools/study.py" drain-map-table "$out" --chart "$root/docs/DESIGN_CHART.md" \
  ${FIGURE:+--figure "$FIGURE"}
