#!/usr/bin/env bash
# The README's second command: installs the dependencies, builds, and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install_deps.sh
tools/build.sh
cd build
ctest -j "$(nproc)" --output-on-failure --timeout 1200
