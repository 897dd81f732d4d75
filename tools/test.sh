#!/usr/bin/env bash
# The README's second command: installs the dependencies, builds, and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install_deps.sh
tools/build.sh
cd build
# ctest runs nproc tests side by side: each runs on one thread unless it names its threads (the
# tests that compare thread counts do), so that two tests never share a core four ways.
OMP_NUM_THREADS=1 ctest -j "$(nproc)" --output-on-failure --timeout 1200
