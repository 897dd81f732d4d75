#!/usr/bin/env bash
# The study's cohesive curves against the spread of packings (docs/PAPER_SCALE.md, "The spread
# of packings at full scale"; a study, not a test): the study's scenes (data/scenes/paper_*.toml,
# L = 100 d_p, 5.2–5.5·10⁵ trapped spheres) packed again with other seeds, each run at k_c = 35
# with both Coulomb caps (PHYSICS.md §2.5) and at k_c = 0 once, to t* = 8.25 or to rest. Every
# run writes its paper-time contact histograms (paper_times/), which tools/study.py
# paper-contacts sets beside the study's Figs. 10 and 11. Runs in this order: the k_c = 0 runs
# of the first seed, then the cohesive runs seed by seed. Each scene is packed once; a run with
# summary.json is skipped and one with a checkpoint is resumed, so the study continues where it
# was stopped (SIGTERM or Ctrl-C writes a checkpoint; 1–3 h a run on two threads).
# A run made with other settings than these is refused (tools/study_run.sh).
# Environment: OUT (default out/paper_spread), THREADS (default 2), SEEDS (default "2 3"),
# TYPES (default "gyroid schwarz_p"), CAPS (default "repulsive net"), KC0_SEEDS (the seeds also
# run at k_c = 0, default "2"), BIN (the tpms_dem to run, default build/tools/tpms_dem).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
REALIZATIONS=1
source "$root/tools/study_run.sh"
study_paths paper_spread
threads=${THREADS:-2}

scene() {  # scene TYPE SEED: packs $out/TYPE_sSEED.h5 once
  local name=${1}_s$2
  if [ ! -f "$out/$name.h5" ]; then
    echo "$(date +%H:%M:%S) packing $name"
    "$bin" pack --config "$root/data/scenes/paper_$1.toml" --seed "$2" --out "$out/$name.tmp.h5" > "$out/pack_$name.log"
    mv "$out/$name.tmp.h5" "$out/$name.h5"
  fi
}

for seed in ${KC0_SEEDS-2}; do
  for type in ${TYPES:-gyroid schwarz_p}; do
    scene "$type" "$seed"
    evacuate_or_resume "$bin" "$out/${type}_s$seed.h5" "$out/${type}_s${seed}_kc0" "$threads" "${type}_s${seed}_kc0" --kc 0
  done
done
for seed in ${SEEDS:-2 3}; do
  for type in ${TYPES:-gyroid schwarz_p}; do
    scene "$type" "$seed"
    for cap in ${CAPS:-repulsive net}; do
      run=$out/${type}_s${seed}_kc35_$cap
      evacuate_or_resume "$bin" "$out/${type}_s$seed.h5" "$run" "$threads" "${type}_s${seed}_kc35_$cap" \
        --kc 35 --coulomb-cap "$cap"
    done
  done
done
echo "$(date +%H:%M:%S) paper spread study done: $out"
