#!/usr/bin/env bash
# The thickness report of every type and shell kind (tpms_mesh info), as a Markdown table:
# levels, local thickness min/mean/max over f = 0, surface area, volume fractions.
# Usage: tools/shell_report.sh [extra tpms_mesh info options, e.g. --cell-size 4.5mm]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/tools/tpms_mesh
echo "| type | shell | C2 | C3 | t min (µm) | t mean (µm) | t max (µm) | area f=0 (mm²) | wall | side A (f<0) | side B (f>0) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for type in schwarz_p gyroid diamond iwp frd i2y; do
  for shell in levelset distance; do
    out=$("$bin" info --type "$type" --shell "$shell" "$@")
    get() { awk -v k="$1" 'index($0, k) == 1 {print $NF == "um" || $NF == "mm^2" ? $(NF-1) : $NF}' <<<"$out" | head -1; }
    c2=$(get "C2 ="); c3=$(get "C3 =")
    printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$type" "$shell" \
      "${c2:-–}" "${c3:-–}" "$(get 'thickness min')" "$(get 'thickness mean')" \
      "$(get 'thickness max')" "$(get 'surface area')" "$(get 'volume fraction wall')" \
      "$(get 'volume fraction side A')" "$(get 'volume fraction side B')"
  done
done
