#!/usr/bin/env bash
# Benchmark: `tpms_mesh build` for every type and shell kind at the default resolution,
# repeated; prints the median wall time, the triangle count and admesh's verdict.
# Usage: tools/bench/mesh_times.sh [repeats=3]   (run on a quiet machine)
set -euo pipefail
cd "$(dirname "$0")/../.."
repeats=${1:-3}
bin=build/tools/tpms_mesh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '%-10s %-9s %10s %6s %12s %14s\n' type shell triangles parts median_s disconnected
for type in schwarz_p gyroid diamond iwp frd i2y; do
  for shell in levelset distance; do
    times=()
    for ((r = 0; r < repeats; r++)); do
      out=$("$bin" build --type "$type" --shell "$shell" --out "$work/m.stl" 2>/dev/null)
      times+=("$(awk '/^time/ {print $2}' <<<"$out")")
    done
    median=$(printf '%s\n' "${times[@]}" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
    tris=$(sed -n 's/.*: \([0-9]*\) triangles.*/\1/p' <<<"$out")
    parts=$(sed -n 's/.* \([0-9]*\) part(s).*/\1/p' <<<"$out")
    disconnected=$(admesh "$work/m.stl" | awk '/Total disconnected facets/ {print $5}')
    printf '%-10s %-9s %10s %6s %12s %14s\n' "$type" "$shell" "$tris" "$parts" "$median" "$disconnected"
  done
done
