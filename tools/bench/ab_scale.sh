#!/usr/bin/env bash
# Two or more tpms_dem binaries side by side on the scenes of scale.sh (a benchmark, not a test):
#   tools/bench/ab_scale.sh OLD_BINARY NEW_BINARY ...
# For each repeat, each binary evacuates each size's scene for STEPS steps on THREADS threads
# (binaries and sizes interleaved, so a slow spell of the machine falls on all of them); prints
# every run and, per binary, the median mobile particle-steps per second of each size and the
# ratio of the largest size's median to the smallest's. The scenes are those scale.sh packs in
# $BUILD/bench/scale/ (run it once first).
# Environment: BUILD (default build), STEPS (600), REPEATS (5), THREADS (1), SIZES ("44 100").
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(realpath -m "${BUILD:-$root/build}")
steps=${STEPS:-600} repeats=${REPEATS:-5} threads=${THREADS:-1}
sizes=(${SIZES:-44 100})
[ $# -ge 2 ] || { echo "usage: ab_scale.sh BINARY BINARY [BINARY...]" >&2; exit 1; }
for b in "$@"; do [ -x "$b" ] || { echo "ab_scale.sh: '$b' is not an executable" >&2; exit 1; }; done
for L in "${sizes[@]}"; do
  [ -f "$build/bench/scale/schwarz_p_L$L.h5" ] || { echo "ab_scale.sh: no scene for $L d_p (run tools/bench/scale.sh once)" >&2; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "machine: $(nproc) cores; load average at start: $(cut -d' ' -f1-3 /proc/loadavg); steps $steps, repeats $repeats, threads $threads"
for r in $(seq "$repeats"); do
  for k in $(seq $#); do
    b=${!k}
    for L in "${sizes[@]}"; do
      d=$work/run_${k}_$L
      rm -rf "$d"
      "$b" evacuate --scene "$build/bench/scale/schwarz_p_L$L.h5" --out "$d" --steps "$steps" --output-every "$steps" \
        --threads "$threads" --stop-at-rest false > "$d.log" 2>&1
      echo "$k $L $(/usr/bin/python3 "$here/bench_tables.py" ab-rate "$d/summary.json")" | tee -a "$work/results"
    done
  done
done
/usr/bin/python3 "$here/bench_tables.py" ab-medians "$work/results" "$@"
