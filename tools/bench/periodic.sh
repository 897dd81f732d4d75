#!/usr/bin/env bash
# What periodic boundaries cost (a benchmark, not a test; docs/BENCHMARKS.md "Periodic
# boundaries"): the default scene's Schwarz-P cell (L = 30 d_p, k_c = 0, frozen wall particles)
# as a column of 1 x 1 x K cells (K, default 2), packed twice from the same seed, once with open
# faces and once periodic in x and y (the same spheres: only [cell] periodic differs), then the
# first STEPS steps of each evacuation on 1 and on 2 threads, REPEATS times, the two scenes
# interleaved. Over the first steps both runs move the same spheres in the same contacts (later
# the open cell's spheres at its side necks fall out of it while the column's stay in contact),
# so the ratio of their mobile particle-steps per second is the cost of the periodic kernel, grid
# and storage order alone. Written to $BUILD/bench/periodic/.
#
# The last line: periodic_vs_open_1thread=<x> periodic_vs_open_2threads=<y> (medians; 1 is free).
#
# Environment: BUILD (default build), K (default 2), STEPS (default 400), REPEATS (default 5).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(realpath -m "${BUILD:-$root/build}")
k=${K:-2}
steps=${STEPS:-400}
repeats=${REPEATS:-5}
bin=$build/tools/tpms_dem
[ -x "$bin" ] || { echo "periodic.sh: no $bin (tools/build.sh first)" >&2; exit 1; }
out=$build/bench/periodic
mkdir -p "$out"
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'); load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "1x1x$k column, steps $steps, repeats $repeats; tpms_dem $("$bin" --version)"
for kind in open periodic; do
  scene=$out/${kind}_$k.h5
  [ -f "$scene" ] && continue
  extra=()
  [ "$kind" = periodic ] && extra=(--periodic xy)
  "$bin" pack --config "$root/data/scenes/default.toml" --cells "1x1x$k" "${extra[@]}" --out "$scene.tmp.h5" \
    > "$out/pack_${kind}_$k.log" && mv "$scene.tmp.h5" "$scene"
done
results=$out/results.txt
: > "$results"
for r in $(seq "$repeats"); do
  echo "repeat $r of $repeats"
  for t in 1 2; do
    for kind in open periodic; do
      d=$out/run_${kind}_t$t
      rm -rf "$d"
      "$bin" evacuate --scene "$out/${kind}_$k.h5" --out "$d" --steps "$steps" --output-every "$steps" --threads "$t" \
        --stop-at-rest false > "$d.log" 2>&1
      /usr/bin/python3 -c 'import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
print(sys.argv[2], sys.argv[3], "%.4e" % s["particle_steps_per_s"], s["trapped_initial"], s["trapped_final"], s["kernel"].replace(" ", "_"))' \
        "$d" "$kind" "$t" | tee -a "$results"
    done
  done
done
/usr/bin/python3 - "$results" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
med = lambda kind, t: statistics.median(float(r[2]) for r in rows if r[0] == kind and r[1] == t)
for t in ("1", "2"):
    print(f"| {t} | {med('open', t):.3e} | {med('periodic', t):.3e} | {med('periodic', t) / med('open', t):.3f} |")
print(f"periodic_vs_open_1thread={med('periodic', '1') / med('open', '1'):.3f} "
      f"periodic_vs_open_2threads={med('periodic', '2') / med('open', '2'):.3f}")
PY
