#!/usr/bin/env bash
# Where two threads lose time on the dense benchmark bed (docs/BENCHMARKS.md, "Two threads on
# the dense bed"). Builds dem_bench from a copy of this checkout with thread_idle.patch applied
# (timers around the force kernel's block pipeline, left out of the engine itself: a clock read
# in every wait), then runs STEPS steps of vs_liggghts.sh's bed at k_c = 0 on one and on two
# threads, REPEATS times, interleaved. Per two-thread run it prints each thread's share of the
# force pass spent
#   wait: spinning until a feeder block's pairs are done (block_pipeline.hpp),
#   tail: at the end of the pass, done, waiting for the other thread,
# and the run's two-over-one ratio (against the one-thread run just before it). The rest of
# each thread's time is work; if wait and tail are small, what two threads lose against one is
# in the work itself (memory and caches shared between the cores), not in the code's
# parallel structure.
# Environment: BED (default build-dem/bench/bed_45k.data, made by vs_liggghts.sh or
# `dem_bench bed`), STEPS (1000), REPEATS (5), COMMIT (the engine to build, default HEAD),
# WORK (scratch folder, default /tmp/tpms_thread_idle).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bed=$(realpath -m "${BED:-$root/build-dem/bench/bed_45k.data}")
steps=${STEPS:-1000}
repeats=${REPEATS:-5}
commit=${COMMIT:-HEAD}
work=$(realpath -m "${WORK:-/tmp/tpms_thread_idle}")
[[ -f $bed ]] || { echo "thread_idle.sh: no bed $bed (run tools/bench/vs_liggghts.sh once, or dem_bench bed --out $bed)" >&2; exit 1; }

rm -rf "$work/src"
mkdir -p "$work/src"
git -C "$root" archive "$commit" | tar -x -C "$work/src"
git -C "$work/src" apply "$root/tools/bench/thread_idle.patch" 2>/dev/null ||
  (cd "$work/src" && patch -p1 -s <"$root/tools/bench/thread_idle.patch")
export CCACHE_BASEDIR="$work/src" CCACHE_NOHASHDIR=1
if ! { cmake -S "$work/src" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release &&
        cmake --build "$work/build" --target dem_bench; } >"$work/build.log" 2>&1; then
  cat "$work/build.log" >&2
  exit 1
fi
bench=$work/build/tools/dem_bench
[ -x "$bench" ] || bench=$work/build/tests/dem/dem_bench  # engines before 2026-12-23 built it there
export GOMP_SPINCOUNT=${GOMP_SPINCOUNT:-10000}

echo "engine of $(git -C "$root" rev-parse --short "$commit"), bed $bed, $steps steps, $repeats repeats, $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
ratios=()
for ((r = 1; r <= repeats; ++r)); do
  one=$("$bench" run --data "$bed" --threads 1 --steps "$steps" | sed -nE 's/^particles.* seconds ([0-9.]+) .*/\1/p')
  two_out=$("$bench" run --data "$bed" --threads 2 --steps "$steps")
  two=$(echo "$two_out" | sed -nE 's/^particles.* seconds ([0-9.]+) .*/\1/p')
  ratio=$(awk -v a="$one" -v b="$two" 'BEGIN {printf "%.2f", a / b}')
  ratios+=("$ratio")
  echo "$two_out" | awk -v r="$r" -v one="$one" -v two="$two" -v ratio="$ratio" '
    /^thread/ {line = line sprintf("  thread %d: wait %.1f %%, tail %.1f %%", $2, 100 * $6 / ($4 + $8), 100 * $8 / ($4 + $8))}
    END {printf "repeat %d: 1 thread %.3f s, 2 threads %.3f s, two over one %s;%s\n", r, one, two, ratio, line}'
done
echo "two_over_one_median=$(printf '%s\n' "${ratios[@]}" | sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}')"
