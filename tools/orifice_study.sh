#!/usr/bin/env bash
# The orifice drains that measure the drain-map's critical width w_c (docs/DRAIN_MAP.md; a study,
# not a test), through one of two parts that OpenSCAD makes for each opening D:
# - PART=hopper (default, data/parts/hopper.scad): a column 14 d_p wide, or D + 2 d_p, on a
#   30-degree cone that ends in a round orifice of diameter D at the bottom face;
# - PART=saddle (data/parts/saddle.scad): a closed chamber 24 d_p wide above a neck D wide whose
#   wall curves both ways, as a TPMS cell's neck does, opening at the bottom face.
# Each is packed as a part (`pack --stl`, the bed and material of CONFIG, by default the default
# scene's, wall particles 2 d_p thick) and drained under gravity at each k_c from each bed SEED
# until at rest or STEPS steps (0.6 s at the default time step).
# A part that discharges more than half its powder flows; w_c(k_c) is the opening at which half
# the seeds flow (study.py orifice-table, which writes OUT/orifice.csv and OUT/critical_width.csv).
# A run with summary.json is skipped, one with a checkpoint resumed (tools/study_run.sh).
# Environment: PART, CONFIG (default data/scenes/default.toml; data/scenes/powder_d50_45.toml is
# a size distribution of the same d_p), STEPS (default 600000), OUT (default out/orifice for the
# hopper, out/saddle for the saddle, with _<CONFIG's name> where CONFIG is given; an OUT holds
# the packings of one CONFIG),
# ORIFICES (in d_p, default "2 3 4 5 6 8 10 12"), KCS (kJ/m^3, default "0 20 35"), SEEDS
# (default "1 2 3"), JOBS (runs at a time, one thread each, default 2), FIGURE (a PNG of the
# flowing share and w_c), BIN (default build/tools/tpms_dem).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/tools/study_run.sh"
part=${PART:-hopper}
case $part in
  hopper) name=orifice ;;
  saddle) name=saddle ;;
  *) echo "orifice_study.sh: PART=$part is not allowed (allowed: hopper, saddle)" >&2; exit 1 ;;
esac
# The packings in OUT are reused, so another CONFIG's default OUT is its own.
[ -z "${CONFIG:-}" ] || name=${name}_$(basename "$CONFIG" .toml)
study_paths "$name"
command -v openscad >/dev/null || { echo "orifice_study.sh: no openscad (apt-get install openscad)" >&2; exit 1; }
jobs=${JOBS:-2}
config=$(realpath -m "${CONFIG:-$root/data/scenes/default.toml}")
[ -f "$config" ] || { echo "orifice_study.sh: no CONFIG '$config'" >&2; exit 1; }
case ${STEPS:-600000} in *[!0-9]* | 0*) echo "orifice_study.sh: STEPS=$STEPS is not allowed (allowed: a whole number from 1)" >&2; exit 1 ;; esac
one() {  # D_over_d kc seed
  local name=D$1_kc$2_s$3 scene=$out/D$1_s$3.h5
  evacuate_or_resume "$bin" "$scene" "$out/$name" 1 "$name" --kc "$2" --steps "${STEPS:-600000}"
}
for D in ${ORIFICES:-2 3 4 5 6 8 10 12}; do
  stl=$out/${part}_D$D.stl
  [ -f "$stl" ] || openscad --export-format binstl -D "D=$(awk -v D="$D" 'BEGIN { print D * 0.045 }')" \
    -o "$stl" "$root/data/parts/$part.scad" > "$out/${part}_D$D.log" 2>&1
  for seed in ${SEEDS:-1 2 3}; do
    [ -f "$out/D${D}_s$seed.h5" ] || "$bin" pack --config "$config" --stl "$stl" \
      --set cell.thickness=90um --seed "$seed" --out "$out/D${D}_s$seed.h5" > "$out/D${D}_s$seed.pack.log"
  done
done
for D in ${ORIFICES:-2 3 4 5 6 8 10 12}; do
  for kc in ${KCS:-0 20 35}; do
    for seed in ${SEEDS:-1 2 3}; do
      queue one "$D" "$kc" "$seed"
    done
  done
done
drain || exit $?
/usr/bin/python3 "$root/tools/study.py" orifice-table "$out" ${FIGURE:+--figure "$FIGURE"}
