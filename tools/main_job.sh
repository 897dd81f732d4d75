#!/usr/bin/env bash
# The README's first command: installs the dependencies, builds, and runs the main job on the
# bundled default scene: a Schwarz-P cell of L = 30 d_p (1.35 mm, 4 d_p shell), k_c = 0,
# frozen wall particles, evacuated for t/sqrt(2L/g) = 8.25; then the figures.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install_deps.sh
tools/build.sh
out=out/main_job
rm -rf "$out"
mkdir -p "$out"
build/tools/tpms_dem pack --config data/scenes/default.toml --out "$out/default.h5"
build/tools/tpms_dem evacuate --scene "$out/default.h5" --out "$out/run"
/usr/bin/python3 tools/figures.py all "$out/run" --out-dir "$out/figures"
final=$(sed -n 's/.*"final_retention_percent": \([0-9.eE+-]*\).*/\1/p' "$out/run/summary.json")
echo "main job done: final retention ${final} % (run directory $out/run)"
echo "figures: $out/figures/*.png"
