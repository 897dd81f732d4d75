#!/usr/bin/env bash
# ParaView (pvpython, Debian packages paraview and python3-paraview) opens a run's XDMF and
# reads the particle count of the last snapshot, which must be the last retention count.
set -euo pipefail
bin=$(realpath "$1"); config=$(realpath "$2"); reader=$(realpath "$(dirname "$0")/read_xdmf.py")
command -v pvpython >/dev/null || { echo "FAIL: pvpython not found (apt-get install paraview python3-paraview)"; exit 1; }
source "$(dirname "$(realpath "$0")")/scratch.sh"
"$bin" pack --config "$config" --out scene.h5 >/dev/null
"$bin" evacuate --scene scene.h5 --out run --steps 1200 --output-every 400 >/dev/null
read -r snapshots count < <(pvpython "$reader" run/snapshots.xdmf 2>/dev/null | tail -n 1)
expected=$(tail -n 1 run/retention.csv | cut -d, -f4)
echo "pvpython: $snapshots snapshots, last has $count particles; retention.csv: $expected"
[ "$snapshots" -eq 4 ] && [ "$count" -eq "$expected" ] && [ "$count" -gt 0 ] && echo PASS
