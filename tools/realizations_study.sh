#!/usr/bin/env bash
# How many realizations are enough (docs/ACCURACY.md "How many realizations"; a study, not a
# test): the default scene (data/scenes/default.toml, or CONFIG) evacuated as one ensemble of N
# (default 16) realizations at each k_c in KCS (default "0 20 35"), OUT/kc<k_c>; then
# `study.py realizations`, the spread of the final retention, R(1), R(2) and R(4) against the
# number of realizations n = 1..N (the first n of each ensemble), into OUT/spread.csv. A stopped
# ensemble is resumed when the script runs again. Environment: OUT (default out/realizations),
# BIN (default build/tools/tpms_dem), THREADS (default 2; the realizations run THREADS at once).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/tools/study_run.sh"
study_paths realizations
n=${N:-16}
threads=${THREADS:-2}
scene=$out/scene.h5
[ -f "$scene" ] || "$bin" pack --config "${CONFIG:-$root/data/scenes/default.toml}" --out "$scene" > "$out/pack.log"
for kc in ${KCS:-0 20 35}; do
  evacuate_or_resume "$bin" "$scene" "$out/kc$kc" "$threads" "k_c = $kc, $n realizations" --kc "$kc" --realizations "$n"
done
/usr/bin/python3 "$root/tools/study.py" realizations "$out"/kc* --out "$out/spread.csv"
