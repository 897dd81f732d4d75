#!/usr/bin/env bash
# Real tools accept the STL: admesh finds no disconnected facets, and PrusaSlicer slices the
# I-WP and Gyroid shells headless to G-code.
set -eu
bin=$(realpath "$1")
source "$(dirname "$(realpath "$0")")/scratch.sh"
for type in iwp gyroid; do
  "$bin" build --type "$type" --out "$type.stl" >/dev/null 2>&1
  report=$(admesh "$type.stl")
  disconnected=$(awk '/Total disconnected facets/ {print $5}' <<<"$report")
  if [ "$disconnected" != "0" ]; then
    echo "FAIL: admesh reports $disconnected disconnected facets in $type.stl"; exit 1
  fi
  prusa-slicer --export-gcode --output "$type.gcode" "$type.stl" >"$type.slice.log" 2>&1 || {
    echo "FAIL: prusa-slicer could not slice $type.stl:"; tail -5 "$type.slice.log"; exit 1; }
  layers=$(grep -c '^;LAYER_CHANGE' "$type.gcode" || true)
  if [ "$layers" -lt 10 ]; then echo "FAIL: $type.gcode has only $layers layers"; exit 1; fi
  echo "$type: admesh 0 disconnected facets; prusa-slicer $layers layers"
done
