#!/usr/bin/env bash
# The lattice study of docs/LATTICES.md (a study, not a test): Schwarz-P and Gyroid cells of
# the default scene's kind (L = 30 d_p, 4 d_p level-set shell, frozen wall particles, φ = 0.62,
# the study's material), as one cell and as 2 x 2 x 2 and 3 x 3 x 3 arrays, at k_c = 0 and 20
# kJ/m³, each run to t* = 8.25 or to rest. Runs in order of cost: the single cells, the 2 x 2 x 2
# arrays, then the 3 x 3 x 3 ones. Each scene is packed once; a run with summary.json is
# skipped and one with a checkpoint is resumed, so the study continues where it was stopped
# (SIGTERM writes a checkpoint). Writes $OUT/lattices.csv (one row per finished run: final
# retention, R(1), wall time, and the final retention of each layer of cells) and, per run,
# the cells figure (figures.py cells).
# A run made with other settings than these is refused (tools/study_run.sh).
# Environment: OUT (default out/lattices), THREADS (default 2), CELLS (default "1 2 3": N x N x N
# arrays), ARRAYS (instead of CELLS, any arrays, e.g. "1x1x1 1x1x2"), PERIODIC (periodic axes of
# every array, e.g. xy: the lattice-interior columns of docs/LATTICES.md; the names then end in
# _p<axes>), TYPES (default "schwarz_p gyroid"), KCS (default "0 20"), BIN (the tpms_dem to run,
# default build/tools/tpms_dem), REALIZATIONS (each cohesive run an ensemble of
# that many realizations, default 4; 1: one run; docs/ACCURACY.md "How many realizations").
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/tools/study_run.sh"
study_paths lattices
threads=${THREADS:-2}
arrays=${ARRAYS:-}
[ -n "$arrays" ] || for n in ${CELLS:-1 2 3}; do arrays+=" ${n}x${n}x${n}"; done
periodic=()
[ -z "${PERIODIC:-}" ] || periodic=(--periodic "$PERIODIC")
for array in $arrays; do
  for type in ${TYPES:-schwarz_p gyroid}; do
    name=${type}_${array}${PERIODIC:+_p$PERIODIC}
    if [ ! -f "$out/$name.h5" ]; then
      echo "$(date +%H:%M:%S) packing $name"
      "$bin" pack --config "$root/data/scenes/default.toml" --set cell.type="$type" --cells "$array" "${periodic[@]}" \
        --out "$out/$name.tmp.h5" > "$out/pack_$name.log"
      mv "$out/$name.tmp.h5" "$out/$name.h5"
    fi
    for kc in ${KCS:-0 20}; do
      run=$out/${name}_kc$kc
      # shellcheck disable=SC2046  # realizations' options are words
      evacuate_or_resume "$bin" "$out/$name.h5" "$run" "$threads" "$name" --kc "$kc" $(realizations "$kc")
      [ -f "$run/cells.png" ] || /usr/bin/python3 "$root/tools/figures.py" cells "$run" --out "$run/cells.png" > /dev/null || true
    done
  done
done

/usr/bin/python3 "$root/tools/study.py" lattice-table "$out"
