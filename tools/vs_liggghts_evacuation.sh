#!/usr/bin/env bash
# Runs the same evacuation scene in tpms_dem (--wall particles and --wall sdf) and in
# LIGGGHTS 3.8.0 (the exported data file and in.evacuate, unmodified) and prints the
# retention curves side by side; the exit status says whether particles and LIGGGHTS stay
# within MAX_PP percentage points at every output time.
#   tools/vs_liggghts_evacuation.sh [scene config] [work dir]
# Environment (all optional):
#   SCENE         an existing scene file to run instead of packing the config's (then the
#                 config argument is not read)
#   KC, CAP, STEPS, OUTPUT_EVERY   k_c (kJ/m^3), Coulomb cap (repulsive | net), steps and
#                 steps between outputs for both codes (default: the scene's)
#   PROTOCOL      de-powdering options for both codes, e.g. "--vibration-frequency 200
#                 --vibration-peak-acceleration 2" (export --liggghts writes what LIGGGHTS can run)
#   NP            LIGGGHTS MPI processes (default 1)
#   SDF           0: no --wall sdf run
#   MESH          1: LIGGGHTS also on the SDF wall as a mesh wall (export --wall sdf: the
#                 wall's contact surface as an STL, fix mesh/surface + wall/gran), printed
#                 beside tpms_dem --wall sdf with their largest difference (needs SDF on)
#   MAX_PP        the exit status is 1 when particles and LIGGGHTS differ by more (default 3)
set -euo pipefail
cd "$(dirname "$0")/.."
config=${1:-data/scenes/default.toml}
work=${2:-out/vs_liggghts}
np=${NP:-1}
bin=build/tools/tpms_dem
[ -x "$bin" ] || tools/build.sh
command -v liggghts >/dev/null || { echo "liggghts not found (apt-get install liggghts)" >&2; exit 1; }
if [[ $np -gt 1 ]]; then
  command -v mpirun >/dev/null || { echo "NP=$np needs mpirun (Debian package 'liggghts' brings it)" >&2; exit 1; }
fi
run_options=()
[[ -n ${KC:-} ]] && run_options+=(--kc "$KC")
[[ -n ${CAP:-} ]] && run_options+=(--coulomb-cap "$CAP")
[[ -n ${STEPS:-} ]] && run_options+=(--steps "$STEPS")
[[ -n ${OUTPUT_EVERY:-} ]] && run_options+=(--output-every "$OUTPUT_EVERY")
# Word-split on purpose: PROTOCOL is a list of options.
[[ -n ${PROTOCOL:-} ]] && read -r -a protocol_options <<< "$PROTOCOL" && run_options+=("${protocol_options[@]}")
scene=$work/scene.h5
if [[ -n ${SCENE:-} ]]; then
  [[ -f $SCENE ]] || { echo "SCENE=$SCENE: no such scene file" >&2; exit 1; }
  case $(realpath "$SCENE") in
    "$(realpath -m "$work")"/*) echo "SCENE=$SCENE lies in the work dir $work, which is cleared first" >&2; exit 1 ;;
  esac
  scene=$SCENE
fi
rm -rf "$work"; mkdir -p "$work"
[[ -n ${SCENE:-} ]] || "$bin" pack --config "$config" --out "$scene"
"$bin" export --liggghts --scene "$scene" --out "$work/liggghts" "${run_options[@]}"
mesh=${MESH:-0}
[[ $mesh != 0 && ${SDF:-1} == 0 ]] && { echo "MESH=1 needs the --wall sdf run (SDF=1)" >&2; exit 1; }
[[ $mesh != 0 ]] && "$bin" export --liggghts --scene "$scene" --out "$work/liggghts_mesh" --wall sdf "${run_options[@]}"
launch=(liggghts)
[[ $np -gt 1 ]] && launch=(mpirun --allow-run-as-root -np "$np" liggghts)
# LIGGGHTS alongside the tpms_dem runs (one thread each), one after the other.
(for case in liggghts liggghts_mesh; do
   [[ -d $work/$case ]] || continue
   (cd "$work/$case" && /usr/bin/time -f "%e" -o wall_seconds "${launch[@]}" -in in.evacuate > log.liggghts 2>&1) || exit 1
 done) &
lig=$!
"$bin" evacuate --scene "$scene" --out "$work/particles" --wall particles --threads 1 "${run_options[@]}" > "$work/particles.log"
if [[ ${SDF:-1} != 0 ]]; then
  "$bin" evacuate --scene "$scene" --out "$work/sdf" --wall sdf --threads 1 "${run_options[@]}" > "$work/sdf.log"
fi
wait "$lig" || { echo "LIGGGHTS failed, see $work/liggghts/log.liggghts" >&2; exit 1; }
/usr/bin/python3 tools/study.py vs-liggghts-table "$work" "${MAX_PP:-3}"
