#!/usr/bin/env bash
# Benchmark: random-bed packing (FIRE relaxation to phi = 0.62, deepest overlap < 0.5 % d_p)
# at about 1e5 spheres (L = 44 d_p, repeated) and 1.2e6 spheres (L = 100 d_p, the paper's
# scale, once), through `tpms_dem pack`; prints spheres, relaxation steps, median seconds.
# Usage: tools/bench/pack_times.sh [repeats=3] [threads=all]   (run on a quiet machine)
set -euo pipefail
cd "$(dirname "$0")/../.."
repeats=${1:-3}
export OMP_NUM_THREADS=${2:-$(nproc)}
bin=build/tools/tpms_dem
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '%-8s %10s %8s %10s %10s %8s\n' L_over_d spheres steps median_s phi deepest
for case in "44 1.98mm $repeats" "100 4.5mm 1"; do
  read -r L size n <<<"$case"
  sed -e "s|^size = .*|size = \"$size\"|" data/scenes/default.toml > "$work/c.toml"
  times=()
  for ((r = 0; r < n; r++)); do
    out=$("$bin" pack --config "$work/c.toml" --out "$work/s.h5")
    line=$(grep '^bed:' <<<"$out")
    times+=("$(sed -n 's/.*steps, \([0-9.]*\) s$/\1/p' <<<"$line")")
  done
  median=$(printf '%s\n' "${times[@]}" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
  spheres=$(sed -n 's/^bed: \([0-9]*\) spheres.*/\1/p' <<<"$line")
  steps=$(sed -n 's/.* \([0-9]*\) relaxation steps.*/\1/p' <<<"$line")
  phi=$(sed -n 's/.*phi = \([0-9.]*\),.*/\1/p' <<<"$line")
  deepest=$(sed -n 's/.*deepest overlap \([0-9.]*%\).*/\1/p' <<<"$line")
  printf '%-8s %10s %8s %10s %10s %8s\n' "$L" "$spheres" "$steps" "$median" "$phi" "$deepest"
done
echo "threads=$OMP_NUM_THREADS"
