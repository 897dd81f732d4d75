#!/usr/bin/env bash
# The engine at the study's scale (a benchmark, not a test): the real workload, an
# evacuation's first steps on the study's scene kind, at three sizes.
#
# Scenes: Schwarz-P cells with the study's 4 d_p level-set shell, φ = 0.62, frozen wall
# particles, k_c = 0, of L = 44, 69 and 100 d_p: about 5·10⁴, 2·10⁵ and 6·10⁵ spheres in all
# (trapped plus wall). Each is packed once and kept in $BUILD/bench/scale/ (packing the largest
# takes about 2.5 minutes the first time). For each size, tpms_dem evacuates the scene for STEPS
# steps on 1 and on 2 threads, REPEATS times, the two thread counts back to back; LIGGGHTS 3.8.0
# runs the exported case (`tpms_dem export --liggghts`, unmodified but for the run length and
# without its dumps for import-run) on 1 and on 2 MPI processes (LIG_PROCS) at the smallest and
# the largest size, interleaved with them. Printed per run and
# as medians: mobile particle-steps per second of the time loop (tpms_dem: summary.json; LIGGGHTS:
# trapped spheres × steps / "Loop time"), neighbour rebuilds per 1 000 steps (the set-up build
# not counted), and peak memory
# per sphere (the process's maximum resident set over all spheres of the scene; not given for
# LIGGGHTS on several processes, whose resident sets time does not add up).
#
# The last line: per_thread_large_vs_small=<x> large_vs_liggghts_1thread=<y>, x the one-thread
# throughput at the largest size over that at the smallest, y tpms_dem over LIGGGHTS at the
# largest on one thread.
#
# Each tpms_dem run is made in each of PRECISIONS (`[run] precision`, docs/DESIGN.md
# "Precision"), back to back.
#
# Environment: BUILD (default build), STEPS (default 600), REPEATS (default 3), SIZES (default
# "44 69 100", in d_p), LIG_PROCS (default "1 2": LIGGGHTS' MPI process counts), PRECISIONS
# (default "double mixed").
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(realpath -m "${BUILD:-$root/build}")
steps=${STEPS:-600}
repeats=${REPEATS:-3}
sizes=(${SIZES:-44 69 100})
lig_procs=(${LIG_PROCS:-1 2})
precisions=(${PRECISIONS:-double mixed})
bin=$build/tools/tpms_dem
[ -x "$bin" ] || { echo "scale.sh: no $bin (tools/build.sh first)" >&2; exit 1; }
command -v liggghts >/dev/null || { echo "scale.sh: liggghts not found (Debian package 'liggghts')" >&2; exit 1; }
out=$build/bench/scale
mkdir -p "$out"
small=${sizes[0]} large=${sizes[${#sizes[@]}-1]}

echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'); load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "steps $steps, repeats $repeats, sizes ${sizes[*]} d_p; tpms_dem $("$bin" --version)"

for L in "${sizes[@]}"; do
  scene=$out/schwarz_p_L$L.h5
  if [ ! -f "$scene" ]; then
    sed -e "s/^size = .*/size = \"$((L * 45))um\"/" -e "s/^steps = .*/steps = $steps/" \
        -e "s/^output_every = .*/output_every = $steps/" "$root/data/scenes/default.toml" > "$out/schwarz_p_L$L.toml"
    echo "packing $scene (once)"
    "$bin" pack --config "$out/schwarz_p_L$L.toml" --out "$scene.tmp.h5" > "$out/pack_L$L.log" && mv "$scene.tmp.h5" "$scene"
  fi
  if [ "$L" = "$small" ] || [ "$L" = "$large" ]; then
    rm -rf "$out/lig_L$L"
    "$bin" export --liggghts --scene "$scene" --out "$out/lig_L$L" --steps "$steps" --output-every "$steps" > /dev/null
    # The dumps for import-run would time the writing of the powder (80 MB at 100 d_p) too.
    sed -i -e '/^dump/d' -e '/^compute pairs/d' -e '/^compute wall_pairs/d' "$out/lig_L$L/in.evacuate"
  fi
done

results=$out/results.txt
: > "$results"
# run_tpms L threads precision: one evacuation; a line "tpms L threads rate rebuilds_per_1000
# bytes_per_sphere" ("tpms-mixed" in mixed precision).
run_tpms() {
  local L=$1 t=$2 p=$3 d=$out/run_L$1_t$2_$3
  rm -rf "$d"
  /usr/bin/time -f "%M" -o "$d.rss" "$bin" evacuate --scene "$out/schwarz_p_L$L.h5" --out "$d" --steps "$steps" \
    --output-every "$steps" --threads "$t" --stop-at-rest false --set "run.precision=$p" > "$d.log" 2>&1
  /usr/bin/python3 "$here/bench_tables.py" scale-tpms "$d" "$L" "$t" "$steps" "$p" | tee -a "$results"
}
# run_lig L NP: LIGGGHTS on NP processes; the same line with "lig" (bytes per sphere 0 for NP > 1).
run_lig() {
  local L=$1 np=$2 d=$out/lig_L$1
  local launch=(liggghts)
  [ "$np" -gt 1 ] && launch=(mpirun --allow-run-as-root -np "$np" liggghts)
  (cd "$d" && /usr/bin/time -f "%M" -o rss "${launch[@]}" -in in.evacuate > log.liggghts 2>&1)
  /usr/bin/python3 "$here/bench_tables.py" scale-lig "$d" "$L" "$steps" "$out/schwarz_p_L$L.h5" "$np" | tee -a "$results"
}

for r in $(seq "$repeats"); do
  echo "repeat $r of $repeats"
  for L in "${sizes[@]}"; do
    for p in "${precisions[@]}"; do
      run_tpms "$L" 1 "$p"
      run_tpms "$L" 2 "$p"
    done
    if [ "$L" = "$small" ] || [ "$L" = "$large" ]; then
      for np in "${lig_procs[@]}"; do run_lig "$L" "$np"; done
    fi
  done
done

/usr/bin/python3 "$here/bench_tables.py" scale-table "$results" "$small" "$large"
