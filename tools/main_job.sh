#!/usr/bin/env bash
# The README's first command: installs what it needs (not the tests' packages), builds the two
# programs (not the tests), and runs the main job on the bundled default scene: a Schwarz-P cell
# of L = 30 d_p (1.35 mm, 4 d_p shell), k_c = 0, frozen wall particles, evacuated for
# t/sqrt(2L/g) = 8.25; then the figures. tools/test.sh afterwards reconfigures build/ with the tests.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install_deps.sh --runtime
tools/build.sh --no-tests tpms_dem_cli tpms_mesh
out=out/main_job
rm -rf "$out"
mkdir -p "$out"
build/tools/tpms_dem pack --config data/scenes/default.toml --out "$out/default.h5"
build/tools/tpms_dem evacuate --scene "$out/default.h5" --out "$out/run"
/usr/bin/python3 tools/figures.py all "$out/run" --out-dir "$out/figures"
# summary.json keeps the exact value; one sphere of the ~12 000 is 0.008 %, so 3 decimals.
final=$(/usr/bin/python3 -c 'import json, sys; s = json.load(open(sys.argv[1]))
print("%.3f %% (%d of %d trapped spheres left)" % (s["final_retention_percent"], s["trapped_final"], s["trapped_initial"]))' \
  "$out/run/summary.json")
echo "main job done: final retention $final; run directory $out/run"
echo "figures: $out/figures/*.png"
