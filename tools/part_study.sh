#!/usr/bin/env bash
# The STL-part check of docs/LATTICES.md (a study, not a test): the default scene's cell
# (L = 1.35 mm = 30 d_p, 4 d_p level-set shell of 180 um, 45 um spheres, the study's
# material, k_c = 0), meshed by tpms_mesh build and packed back as a part (`pack --stl`),
# against the built-in cell packed with kept_side A and with B (the part keeps the powder on
# both sides of its wall; the two sides never touch, so together they are the built-in
# answer). Each TYPE at each bed SEED: pack the three, evacuate them to t* = 8.25 or rest,
# and print a markdown table of trapped spheres, R(1), R(2), the final retention, and the
# largest difference between the part's curve and the two sides' together (over the outputs all
# three reached; a run that ended at rest holds its value). A run with summary.json is skipped,
# one with a checkpoint resumed, one made with other settings refused (tools/study_run.sh).
# Environment: OUT (default out/part), THREADS (default 2), TYPES (default "schwarz_p
# gyroid"), SEEDS (default "1 2 3"), BIN / MESH (default build/tools/tpms_dem, tpms_mesh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/tools/study_run.sh"
study_paths part
mesh=${MESH:-$root/build/tools/tpms_mesh}
threads=${THREADS:-2}
[ -x "$mesh" ] || { echo "part_study.sh: no $mesh (tools/build.sh first)" >&2; exit 1; }
for type in ${TYPES:-schwarz_p gyroid}; do
  [ -f "$out/$type.stl" ] || "$mesh" build --type "$type" --cell-size 1.35mm --thickness 180um --out "$out/$type.stl" \
    > "$out/$type.mesh.log"
  for seed in ${SEEDS:-1 2 3}; do
    for kind in part A B; do
      name=${type}_s${seed}_$kind
      if [ ! -f "$out/$name.h5" ]; then
        # The part: the STL is the cell (its [cell] type does not apply); A and B: the built-in cell.
        cell=(--set cell.type="$type"); [ "$kind" = part ] && cell=(--stl "$out/$type.stl")
        "$bin" pack --config "$root/data/scenes/default.toml" "${cell[@]}" --set bed.kept_side="${kind/part/A}" \
          --seed "$seed" --out "$out/$name.h5" > "$out/$name.pack.log"
      fi
      evacuate_or_resume "$bin" "$out/$name.h5" "$out/$name" "$threads" "$name" --kc 0
    done
  done
done
/usr/bin/python3 "$root/tools/study.py" part-table "$out" --types ${TYPES:-schwarz_p gyroid} --seeds ${SEEDS:-1 2 3}
