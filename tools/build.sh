#!/usr/bin/env bash
# Configures and builds the project (Release) into build/.
#   tools/build.sh                          everything, the tests included (tools/test.sh)
#   tools/build.sh TARGET...                only those targets and what they link
#   tools/build.sh --no-tests [TARGET...]   configured without the tests (GoogleTest not needed)
# Every call sets TPMS_BUILD_TESTS explicitly, so build/ can go from one kind to the other.
set -euo pipefail
cd "$(dirname "$0")/.."
tests=ON
if [ "${1:-}" = "--no-tests" ]; then
  tests=OFF
  shift
fi
targets=()
[ $# -eq 0 ] || targets=(--target "$@")
# Paths relative to the checkout in the compiler cache: a second clone reuses the first one's objects.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DTPMS_BUILD_TESTS=$tests >/dev/null
cmake --build build -j "$(nproc)" "${targets[@]}"
