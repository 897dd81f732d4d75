#!/usr/bin/env bash
# The README's first command: installs the dependencies, builds, and runs the main job on the
# bundled default scene (for now: the paper's I-WP cell, 4.5 mm, 4 d_p shell, as STL + SDF).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install_deps.sh
tools/build.sh
mkdir -p out
build/tools/tpms_mesh build --type iwp --out out/iwp.stl --vdb
echo "main job done: out/iwp.stl (print it) and out/iwp.vdb (the SDF wall)"
