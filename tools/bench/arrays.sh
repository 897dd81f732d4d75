#!/usr/bin/env bash
# Arrays of cells (a benchmark, not a test): how packing and evacuating grow with the number of
# cells. The default scene's Schwarz-P cell (L = 30 d_p, 4 d_p level-set shell, φ = 0.62, frozen
# wall particles, k_c = 0) as arrays of 1, 8 and 27 cells (CELLS, default "1 2 3": N x N x N).
# Each array is packed once here (timed: wall seconds and peak memory of `tpms_dem pack`), then
# evacuated for STEPS steps on 1 and on 2 threads, REPEATS times, the sizes interleaved. Printed:
# packing seconds per sphere of the bed, mobile particle-steps per second of the time loop
# (summary.json), peak memory per sphere (the process's maximum resident set over all spheres of
# the scene, trapped and wall), medians. Written to $BUILD/bench/arrays/.
#
# The last line: per_sphere_rate_27_vs_1=<x> memory_per_sphere_27_vs_1=<y> (one thread: the
# largest array's throughput and memory per sphere over one cell's; 1 is linear growth).
#
# Environment: BUILD (default build), STEPS (default 600), REPEATS (default 3), CELLS.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(realpath -m "${BUILD:-$root/build}")
steps=${STEPS:-600}
repeats=${REPEATS:-3}
cells=(${CELLS:-1 2 3})
bin=$build/tools/tpms_dem
[ -x "$bin" ] || { echo "arrays.sh: no $bin (tools/build.sh first)" >&2; exit 1; }
out=$build/bench/arrays
mkdir -p "$out"
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'); load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "steps $steps, repeats $repeats, arrays ${cells[*]} cells per axis; tpms_dem $("$bin" --version)"

results=$out/results.txt
: > "$results"
for n in "${cells[@]}"; do
  scene=$out/array_$n.h5
  if [ ! -f "$scene" ]; then
    echo "packing $scene (once)"
    /usr/bin/time -f "%e %M" -o "$out/pack_$n.time" "$bin" pack --config "$root/data/scenes/default.toml" \
      --cells "${n}x${n}x${n}" --out "$scene.tmp.h5" > "$out/pack_$n.log" && mv "$scene.tmp.h5" "$scene"
  fi
done

# run L threads: one evacuation; a line "tpms n threads rate bytes_per_sphere trapped spheres".
run() {
  local n=$1 t=$2 d=$out/run_$1_t$2
  rm -rf "$d"
  /usr/bin/time -f "%M" -o "$d.rss" "$bin" evacuate --scene "$out/array_$n.h5" --out "$d" --steps "$steps" \
    --output-every "$steps" --threads "$t" --stop-at-rest false > "$d.log" 2>&1
  /usr/bin/python3 "$here/bench_tables.py" arrays-run "$d" "$n" "$t" | tee -a "$results"
}
for r in $(seq "$repeats"); do
  echo "repeat $r of $repeats"
  for n in "${cells[@]}"; do
    run "$n" 1
    run "$n" 2
  done
done

/usr/bin/python3 "$here/bench_tables.py" arrays-table "$results" "$out" "${cells[@]}"
