#!/usr/bin/env bash
# The drain map at part scale (a benchmark, not a test; docs/DRAIN_MAP.md): a lattice block of
# N × N × N Gyroid cells of SIZE (default 4 cells of 4.5 mm: an 18 mm cube; cells come whole, so
# the issue's 20 mm cube of 4.5 mm cells is measured as 5 cells of 4 mm, CELLS=5 SIZE=4mm) with
# the default scene's 180 um shell and 45 um powder at k_c = 20, at the default voxel (0.5 d_p)
# unless VOXEL is set: one build direction, then ORIENTATIONS directions (default 26; 0: none),
# REPEATS times each (default 1). Prints each run's wall time and peak resident memory
# (/usr/bin/time -v) and the voxel grid.
# Environment: BUILD (default build), CELLS (default 4), SIZE (default 4.5mm), VOXEL,
# ORIENTATIONS, REPEATS, OUT (default $BUILD/bench/drain_map, overwritten).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(realpath -m "${BUILD:-$root/build}")
bin=$build/tools/tpms_dem
out=$(realpath -m "${OUT:-$build/bench/drain_map}")
n=${CELLS:-4}
[ -x "$bin" ] || { echo "drain_map.sh: no $bin (tools/build.sh first)" >&2; exit 1; }
mkdir -p "$out"
one() {  # label, extra options...
  local label=$1; shift
  rm -rf "$out/$label"
  /usr/bin/time -v "$bin" drain-map --config "$root/data/scenes/default.toml" --set cell.type=gyroid \
    --set cell.size="${SIZE:-4.5mm}" --cells "${n}x${n}x${n}" --kc 20 ${VOXEL:+--voxel "$VOXEL"} --out "$out/$label" "$@" \
    > "$out/$label.log" 2> "$out/$label.time"
  local wall rss grid
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$out/$label.time")
  rss=$(awk -F': ' '/Maximum resident set size/ {printf "%.2f", $2 / 1048576}' "$out/$label.time")
  grid=$(grep -o '[0-9]*x[0-9]*x[0-9]* voxels of [^,]*' "$out/$label.log" | head -1)
  echo "$label: wall $wall, peak $rss GB, $grid; $(grep -E '^up|^best' "$out/$label.log" | tr '\n' ' ')"
}
for r in $(seq 1 "${REPEATS:-1}"); do
  one "one_direction_$r"
  [ "${ORIENTATIONS:-26}" = 0 ] || one "orientations_$r" --orientations "${ORIENTATIONS:-26}"
done
