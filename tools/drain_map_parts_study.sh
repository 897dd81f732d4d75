#!/usr/bin/env bash
# The drain map against DEM on parts with internal channels (docs/DRAIN_MAP.md; a study, not a
# test): the blocks of data/parts/channels.scad (a straight vertical channel, a horizontal one, a
# bend, a blind hole, a chamber behind a neck of 3 d_p and one of 5 d_p), made by OpenSCAD, each
# at each k_c mapped by `tpms_dem drain-map --band` and run in DEM (`pack --stl` with the default
# scene's bed and material, `evacuate` until at rest or 0.4 s), then the table of both
# (study.py drain-map-parts-table, OUT/drain_map_parts.csv). A finished run is skipped.
# Environment: OUT (default out/drain_map_parts), KCS (default "0 20"), SEEDS (bed seeds, default
# "1"), JOBS (runs at a time, one thread each, default 2), BIN (default build/tools/tpms_dem).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/tools/study_run.sh"
study_paths drain_map_parts
command -v openscad >/dev/null || { echo "drain_map_parts_study.sh: no openscad (apt-get install openscad)" >&2; exit 1; }
jobs=${JOBS:-2}
parts="vertical horizontal bend blind neck3 neck5"
for p in $parts; do
  stl=$out/$p.stl
  shape=${p%[0-9]}; width=${p#neck}; [ "$width" = "$p" ] && width=3
  [ -f "$stl" ] || openscad --export-format binstl -D "part=\"$shape\"" \
    -D "w=$(awk -v w="$width" 'BEGIN { print w * 0.045 }')" -o "$stl" "$root/data/parts/channels.scad" > "$out/$p.scad.log" 2>&1
  for seed in ${SEEDS:-1}; do
    [ -f "$out/${p}_s$seed.h5" ] || "$bin" pack --config "$root/data/scenes/default.toml" --stl "$stl" --seed "$seed" \
      --out "$out/${p}_s$seed.h5" > "$out/${p}_s$seed.pack.log"
  done
  for kc in ${KCS:-0 20}; do
    [ -f "$out/${p}_kc$kc.map/summary.json" ] ||
      "$bin" drain-map --stl "$stl" --kc "$kc" --band --out "$out/${p}_kc$kc.map" > "$out/${p}_kc$kc.map.log" 2>&1
  done
done
for p in $parts; do
  for kc in ${KCS:-0 20}; do
    for seed in ${SEEDS:-1}; do
      queue evacuate_or_resume "$bin" "$out/${p}_s$seed.h5" "$out/${p}_kc${kc}_s$seed" 1 "${p}_kc${kc}_s$seed" \
        --kc "$kc" --steps 400000
    done
  done
done
drain || exit $?
/usr/bin/python3 "$root/tools/study.py" drain-map-parts-table "$out"
