#!/usr/bin/env bash
# The orifice discharge study (docs/POWDER.md "Orifice discharge"; a study, not a test): the
# engine against Beverloo's law and against clogging, `tpms_dem calibrate --test orifice`
# (PHYSICS.md §9) with the default scene's material and bed, one call per packing seed, each
# writing OUT/<name>_s<seed>.csv and its fit, and skipped when they are there (the study resumes
# a seed at a time).
# - Beverloo: orifices BEVERLOO (d_p, default 6,8,10,12,14) at k_c = KC, from each bed seed in
#   SEEDS (default "1 2"), in the default container and fill: W and a Beverloo fit per packing.
# - Clogging: orifices CLOG (default 3,3.25,3.5,3.75,4,4.25) at k_c = KC from each seed in
#   CLOG_SEEDS (default 1 to 8), in a container 14 d_p wide, for at most CLOG_TIME s (default
#   0.25); then `study.py clog-table`: the share of runs that clog in that time and the mean
#   number of spheres between clogs.
# - Hall: the ASTM B213 funnel (`--test hall`) at orifices HALL (default 8,11,14) from each
#   seed in HALL_SEEDS (default 1), its Beverloo fit and the Hall time it gives.
# - Checks: W at 8 d_p in containers 14 and 28 d_p wide (20 in the Beverloo stage) and at a fill
#   of 0.75 container diameters (1.5 there), seed 1.
# Then `study.py discharge-figures`. Environment: OUT (default out/discharge), BIN (default
# build/tools/tpms_dem), THREADS (default 2), KC (kJ/m^3, default 0), FIGURES (a folder for the
# PNGs), STAGES (default "beverloo clog hall checks"), OPTIONS (more calibrate options for every
# run, e.g. "--set material.youngs_modulus=2.11e8 --set run.time_step=1e-7" with its own OUT).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/tools/study_run.sh"
study_paths discharge
kc=${KC:-0} threads=${THREADS:-2}
one() {  # name, then the calibrate options
  local name=$1; shift
  [ -f "$out/$name.csv" ] && return 0
  echo "$(date +%H:%M:%S) $name"
  rm -f "$out/${name}_fit.csv"
  "$bin" calibrate --config "$root/data/scenes/default.toml" --kc "$kc" --threads "$threads" \
    --out "$out/$name.csv" ${OPTIONS:-} "$@" > "$out/$name.log" 2>&1 || { echo "$name failed (see $out/$name.log)"; exit 1; }
}
for stage in ${STAGES:-beverloo clog hall checks}; do
  case $stage in
    beverloo) for s in ${SEEDS:-1 2}; do one "beverloo_kc${kc}_s$s" --test orifice --orifice "${BEVERLOO:-6,8,10,12,14}" --seeds "$s"; done ;;
    clog) for s in ${CLOG_SEEDS:-1 2 3 4 5 6 7 8}; do
        one "clog_kc${kc}_s$s" --test orifice --orifice "${CLOG:-3,3.25,3.5,3.75,4,4.25}" --seeds "$s" \
          --container 14 --max-time "${CLOG_TIME:-0.25}"
      done ;;
    hall) for s in ${HALL_SEEDS:-1}; do one "hall_kc${kc}_s$s" --test hall --orifice "${HALL:-8,11,14}" --seeds "$s"; done ;;
    checks) for w in 14 28; do one "check_container${w}_kc$kc" --test orifice --orifice 8 --seeds 1 --container "$w"; done
      one "check_fill0.75_kc$kc" --test orifice --orifice 8 --seeds 1 --fill-height 0.75 ;;
    *) echo "discharge_study.sh: stage '$stage' is not allowed (allowed: beverloo, clog, hall, checks)" >&2; exit 1 ;;
  esac
done
/usr/bin/python3 "$root/tools/study.py" discharge-figures "$out" ${FIGURES:+--figures "$FIGURES"}
