#!/usr/bin/env bash
# The packing protocol against the cohesive drain (docs/PAPER_SCALE.md, "The packing protocol at
# half scale"; a study, not a test): the study's half-scale cells (data/scenes/schwarz_p_L50.toml,
# L = 50 d_p, Schwarz-P and Gyroid) packed three ways from the same seeds (PHYSICS.md §5.1):
#   fire         today's bed, FIRE on the overlap energy alone, at rest;
#   law          then relaxed with the run's contact law, cohesion included, to rest
#                (bed.relax = "contact_law", packed with the run's k_c);
#   law_moving   the same relaxation cut off after RELAX_TIME s, its velocities kept
#                (bed.relax_time);
#   gravity      packed taller, settled under gravity with the contact law on a floor of its
#                own spheres and cut to the cell (bed.relax = "gravity", packed with the run's
#                k_c).
# Each bed is run at each k_c to t* = 8.25 or to rest. Each scene is packed once; a run with
# summary.json is skipped and one with a checkpoint is resumed (tools/study_run.sh), so the study
# continues where it was stopped. Writes, through tools/study.py packing-protocol-table, a table
# of the beds' contacts and the retention per protocol (median and range over the seeds) and
# OUT/packing_protocols.csv.
# Environment: OUT (default out/packing_protocols), THREADS (default 1; two runs at a time with
# JOBS=2, the default), SEEDS (default "1 2 3"), TYPES (default "schwarz_p gyroid"), KCS (default
# "0 35"), PROTOCOLS (default "fire law law_moving gravity"), RELAX_TIME (default 0.001 s), BIN.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
REALIZATIONS=1
source "$root/tools/study_run.sh"
study_paths packing_protocols
threads=${THREADS:-1}
jobs=${JOBS:-2}
relax_time=${RELAX_TIME:-0.001}

scene() {  # scene TYPE SEED PROTOCOL KC: the scene's name (one fire bed per seed, a law bed per k_c)
  case $3 in
    fire) echo "${1}_fire_s$2" ;;
    law | law_moving | gravity) echo "${1}_${3}_kc${4}_s$2" ;;
    *) echo "PROTOCOLS: '$3' is not allowed (allowed: fire, law, law_moving, gravity)" >&2; return 1 ;;
  esac
}

pack_one() {  # pack_one TYPE SEED PROTOCOL KC: packs the scene once
  local name sets=()
  name=$(scene "$@")
  [ -f "$out/$name.h5" ] && return 0
  case $3 in
    law | law_moving) sets=(--set bed.relax=contact_law --set material.cohesion_kJ_per_m3="$4") ;;
    gravity) sets=(--set bed.relax=gravity --set material.cohesion_kJ_per_m3="$4") ;;
  esac
  [ "$3" != law_moving ] || sets+=(--set bed.relax_time="$relax_time")
  echo "$(date +%H:%M:%S) packing $name"
  "$bin" pack --config "$root/data/scenes/schwarz_p_L50.toml" --set cell.type="$1" --seed "$2" "${sets[@]}" \
    --out "$out/$name.tmp.h5" > "$out/pack_$name.log"
  mv "$out/$name.tmp.h5" "$out/$name.h5"
}

run_one() {  # run_one TYPE SEED PROTOCOL KC
  local name
  name=$(scene "$@")
  evacuate_or_resume "$bin" "$out/$name.h5" "$out/${1}_${3}_kc${4}_s$2" "$threads" "${1}_${3}_kc${4}_s$2" --kc "$4"
}

protocols=${PROTOCOLS:-fire law law_moving gravity} types=${TYPES:-schwarz_p gyroid} kcs=${KCS:-0 35} seeds=${SEEDS:-1 2 3}
for protocol in $protocols; do scene x 1 "$protocol" 0 > /dev/null || exit 1; done
for protocol in $protocols; do  # the scenes first: a fire bed serves every k_c
  for type in $types; do
    for seed in $seeds; do
      if [ "$protocol" = fire ]; then queue pack_one "$type" "$seed" fire 0; else
        for kc in $kcs; do queue pack_one "$type" "$seed" "$protocol" "$kc"; done
      fi
    done
  done
done
drain || exit $?
for protocol in $protocols; do
  for type in $types; do
    for kc in $kcs; do
      for seed in $seeds; do queue run_one "$type" "$seed" "$protocol" "$kc"; done
    done
  done
done
drain || exit $?
/usr/bin/python3 "$root/tools/study.py" packing-protocol-table "$out"
