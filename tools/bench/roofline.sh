#!/usr/bin/env bash
# The force pass at the study's scale against this machine's limits (a benchmark, not a test;
# docs/BENCHMARKS.md "The roofline"). The machine: `dem_bench machine` on 1 and 2 threads
# (memory bandwidth over arrays of 1 GB, peak arithmetic in double and single precision). The
# force pass: the Schwarz-P scenes of scale.sh at each size of SIZES (L in d_p; 100 is the
# study's full scale, 30 the default scene's cell, whose data fit in this machine's caches;
# packed once into $BUILD/bench/scale/ as scale.sh does), each evacuated for WARM steps (its
# contacts formed, a checkpoint left), then continued from that checkpoint for STEPS steps,
# REPEATS times on 1 and 2 threads (`dem_bench checkpoint`, which times the force kernel
# apart). bench_tables.py roofline counts each step's operations and bytes from the pair and
# particle counts and prints the table: the force pass's time per step against the least time
# the machine's peak and bandwidth allow for that work.
# Environment: BUILD (default build), SIZES (default "30 100"), WARM (default 600), STEPS (default
# 600), REPEATS (default 3),
# KC (kJ/m^3 for the evacuation, default 0: the cohesion-free kernel; 35 the SJKR one),
# PRECISION (`[run] precision` of the evacuation, default double; its checkpoint keeps it, so
# the continued force pass runs in it too; docs/DESIGN.md "Precision").
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(realpath -m "${BUILD:-$root/build}")
warm=${WARM:-600} steps=${STEPS:-600} repeats=${REPEATS:-3} kc=${KC:-0} precision=${PRECISION:-double}
tag=kc$kc
[ "$precision" = double ] || tag=${tag}_$precision
bin=$build/tools/tpms_dem bench=$build/tools/dem_bench
for b in "$bin" "$bench"; do [ -x "$b" ] || { echo "roofline.sh: no $b (tools/build.sh first)" >&2; exit 1; }; done
out=$build/bench/roofline
mkdir -p "$out" "$build/bench/scale"
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'); load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
sizes=(${SIZES:-30 100})
for L in "${sizes[@]}"; do
  scene=$build/bench/scale/schwarz_p_L$L.h5
  if [ ! -f "$scene" ]; then
    sed -e "s/^size = .*/size = \"$((L * 45))um\"/" "$root/data/scenes/default.toml" > "$build/bench/scale/schwarz_p_L$L.toml"
    echo "packing $scene (once; about 2.5 minutes at 100 d_p)"
    "$bin" pack --config "$build/bench/scale/schwarz_p_L$L.toml" --out "$scene.tmp.h5" > "$build/bench/scale/pack_L$L.log"
    mv "$scene.tmp.h5" "$scene"
  fi
  run=$out/run_L${L}_$tag
  if [ ! -f "$run/checkpoint.bin" ]; then
    rm -rf "$run"
    echo "evacuating L = $L d_p for $warm steps (the contacts formed, a checkpoint left)"
    "$bin" evacuate --scene "$scene" --out "$run" --kc "$kc" --steps "$warm" --output-every "$warm" \
      --threads 2 --stop-at-rest false --set "run.precision=$precision" > "$run.log" 2>&1
  fi
done
: > "$out/machine.txt"
for t in 1 2; do "$bench" machine --threads "$t" --megabytes 1024 | tee -a "$out/machine.txt"; done
for L in "${sizes[@]}"; do
  : > "$out/forces_L${L}_$tag.txt"
  for r in $(seq "$repeats"); do
    for t in 1 2; do
      "$bench" checkpoint --file "$out/run_L${L}_$tag/checkpoint.bin" --threads "$t" --steps "$steps" |
        tee -a "$out/forces_L${L}_$tag.txt"
    done
  done
done
for L in "${sizes[@]}"; do
  echo
  echo "L = $L d_p, k_c = $kc kJ/m^3, $precision precision:"
  /usr/bin/python3 "$here/bench_tables.py" roofline "$out/machine.txt" "$out/forces_L${L}_$tag.txt"
done
