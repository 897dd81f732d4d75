#!/usr/bin/env bash
# The SDF wall against LIGGGHTS mesh walls (docs/SCALING.md, a study, not a test): the default
# scene (Schwarz-P, L = 30 d_p) and a Gyroid of the same kind, k_c = 0 and 20 kJ/m³, each run
# to its configured end (t* = 8.25) by
#   - tpms_dem with --wall sdf (one thread, --stop-at-rest false, so both curves cover the
#     same times), and
#   - LIGGGHTS 3.8.0 on the case `export --liggghts --wall sdf` writes: the SDF wall's contact
#     surface as an STL under fix mesh/surface + fix wall/gran, read back with import-run.
# The tpms_dem run follows the studies' rule (tools/study_run.sh: skipped when finished,
# resumed from its checkpoint, refused when made with other settings); the LIGGGHTS run is
# skipped once read back (mesh/summary.json), else it starts again from its beginning.
# Writes $OUT/sdf_vs_mesh.csv (every output of every case: t*, both retentions, their
# difference), $OUT/sdf_vs_mesh_<scene>.png (both k_c, both walls), and prints one markdown row
# per case: final retention of each, the largest difference over the whole run and while the
# cell drains freely (the outputs before the slower of the two curves comes within 1 pp of
# its final value), and both wall times.
# Environment: OUT (default out/sdf_vs_mesh), NP (LIGGGHTS MPI processes, default 1),
# SCENES (default "schwarz_p gyroid"), KCS (default "0 20"), BIN (the tpms_dem to run,
# default build/tools/tpms_dem).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/tools/study_run.sh"
study_paths sdf_vs_mesh
np=${NP:-1}
command -v liggghts >/dev/null || { echo "sdf_vs_mesh_study.sh: liggghts not found (apt-get install liggghts)" >&2; exit 1; }
for type in ${SCENES:-schwarz_p gyroid}; do
  scene=$out/$type.h5
  if [ ! -f "$scene" ]; then
    echo "$(date +%H:%M:%S) packing $type"
    "$bin" pack --config "$root/data/scenes/default.toml" --set cell.type="$type" --out "$out/$type.tmp.h5" \
      > "$out/pack_$type.log"
    mv "$out/$type.tmp.h5" "$scene"
  fi
  for kc in ${KCS:-0 20}; do
    case_dir=$out/${type}_kc$kc
    mkdir -p "$case_dir"
    evacuate_or_resume "$bin" "$scene" "$case_dir/sdf" 1 "$type k_c = $kc, tpms_dem --wall sdf" \
      --wall sdf --kc "$kc" --stop-at-rest false
    if [ ! -f "$case_dir/mesh/summary.json" ]; then
      echo "$(date +%H:%M:%S) $type k_c = $kc: LIGGGHTS on the mesh wall, $np process(es)"
      rm -rf "$case_dir/liggghts_mesh" "$case_dir/mesh"
      "$bin" export --liggghts --scene "$scene" --out "$case_dir/liggghts_mesh" --wall sdf --kc "$kc" > "$case_dir/export.log"
      (cd "$case_dir/liggghts_mesh" && /usr/bin/time -f "%e" -o wall_seconds ./run.sh "$np" > run.log 2>&1)
      "$bin" import-run --liggghts "$case_dir/liggghts_mesh" --out "$case_dir/mesh" > "$case_dir/import.log"
    fi
  done
  runs=() labels=()
  for kc in ${KCS:-0 20}; do
    runs+=("$out/${type}_kc$kc/sdf" "$out/${type}_kc$kc/mesh")
    labels+=("tpms_dem SDF wall, k_c $kc" "LIGGGHTS mesh wall, k_c $kc")
  done
  /usr/bin/python3 "$root/tools/figures.py" retention "${runs[@]}" --labels "${labels[@]}" \
    --title "$type, L = 30 d_p: SDF wall against LIGGGHTS mesh wall" --out "$out/sdf_vs_mesh_$type.png" > /dev/null
done

/usr/bin/python3 "$root/tools/study.py" sdf-vs-mesh-table "$out"
