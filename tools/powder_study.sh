#!/usr/bin/env bash
# The size-distribution study of docs/POWDER.md (a study, not a test): the default scene's
# Schwarz-P and Gyroid cells (L = 1.35 mm, 4 d_p level-set shell of 180 um, frozen wall
# particles, the study's material) filled three ways:
#   mono45   45 um spheres (the default scene: L = 30 d_p),
#   mono30   30 um spheres (the powder's D50 by volume: L = 45 d_p),
#   powder   data/scenes/powder_15_45.toml's 15-45 um powder (D10/D50/D90 = 20/30/44 um by
#            volume, truncated log-normal; 0.7 us steps, as many more of them),
# each evacuated at every k_c of KCS to t* = 8.25 or to rest. A run with summary.json is
# skipped, one with a checkpoint resumed, one made with other settings refused
# (tools/study_run.sh). Writes $OUT/powder.csv (one row per run), a
# markdown table on stdout, and $OUT/powder_<type>.png (the retention curves).
# Environment: OUT (default out/powder), THREADS (default 1), TYPES (default "schwarz_p
# gyroid"), KCS (default "0"), BIN (the tpms_dem to run, default build/tools/tpms_dem).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/tools/study_run.sh"
study_paths powder
threads=${THREADS:-1}
for type in ${TYPES:-schwarz_p gyroid}; do
  for bed in mono45 mono30 powder; do
    name=${type}_$bed
    if [ ! -f "$out/$name.h5" ]; then
      case $bed in
        mono45) src=$root/data/scenes/default.toml; edit=() ;;
        mono30) src=$root/data/scenes/default.toml; edit=(--set bed.diameter=30um) ;;
        powder) src=$root/data/scenes/powder_15_45.toml; edit=() ;;
      esac
      echo "$(date +%H:%M:%S) packing $name"
      "$bin" pack --config "$src" --set cell.type="$type" "${edit[@]}" --out "$out/$name.tmp.h5" > "$out/pack_$name.log"
      mv "$out/$name.tmp.h5" "$out/$name.h5"
    fi
    for kc in ${KCS:-0}; do
      evacuate_or_resume "$bin" "$out/$name.h5" "$out/${name}_kc$kc" "$threads" "$name" --kc "$kc"
    done
  done
  runs=() labels=()
  for kc in ${KCS:-0}; do
    for bed in mono45 mono30 powder; do
      runs+=("$out/${type}_${bed}_kc$kc")
      case $bed in
        mono45) labels+=("45 um spheres (L = 30 d_p), k_c $kc") ;;
        mono30) labels+=("30 um spheres (L = 45 d_p), k_c $kc") ;;
        powder) labels+=("15-45 um powder (d_p = 29.8 um), k_c $kc") ;;
      esac
    done
  done
  /usr/bin/python3 "$root/tools/figures.py" retention "${runs[@]}" --labels "${labels[@]}" \
    --title "$type, L = 1.35 mm: one size against a size distribution" --out "$out/powder_$type.png" > /dev/null
done

/usr/bin/python3 "$root/tools/study.py" powder-table "$out"
