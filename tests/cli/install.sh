#!/usr/bin/env bash
# cmake --install into a fresh prefix: tpms_dem, tpms_mesh and tpms_figures work from PATH,
# with the installed scenes: --version on both programs, a sweep (which starts tpms_dem again
# for each run) finishes, and tpms_figures draws its runs with the study's curves.
set -u
build=$(realpath "$1")
here=$(dirname "$(realpath "$0")")
source "$here/scratch.sh"
fail() { echo "FAIL: $*"; exit 1; }
cmake --install "$build" --prefix "$work/prefix" > install.log 2>&1 || fail "cmake --install: $(tail -3 install.log)"
export PATH="$work/prefix/bin:/usr/bin:/bin"
share=$work/prefix/share/tpms_evacuation
[ -f "$share/data/scenes/default.toml" ] || fail "no installed scenes in $share/data/scenes"
want=$(sed -n 's/^project(tpms_evacuation LANGUAGES C CXX VERSION \([0-9.]*\)).*/\1/p' "$here/../../CMakeLists.txt")
[ "$(tpms_dem --version)" = "tpms_dem $want" ] || fail "tpms_dem --version: '$(tpms_dem --version)', expected 'tpms_dem $want'"
[ "$(tpms_mesh --version)" = "tpms_mesh $want" ] || fail "tpms_mesh --version: '$(tpms_mesh --version)'"
# The test config with a few steps; `cd` away so nothing is found relative to a source tree.
mkdir run && cd run
sed -e 's/^steps = .*/steps = 200/' -e 's/^output_every = .*/output_every = 100/' "$share/data/scenes/test_small.toml" > small.toml
tpms_dem sweep --config small.toml --types p --kc 0,35 --coulomb-cap net --out sweep > sweep.log 2>&1 ||
  fail "sweep from PATH: $(tail -3 sweep.log)"
[ "$(grep -c '^schwarz_p' sweep/sweep.csv)" = 2 ] || fail "sweep.csv: $(cat sweep/sweep.csv)"
grep -q '"coulomb_cap": "net"' sweep/schwarz_p_kc35/summary.json || fail "sweep did not forward --coulomb-cap"
tpms_figures retention sweep/schwarz_p_kc0 sweep/schwarz_p_kc35 --paper --out r.png > fig.log 2>&1 ||
  fail "tpms_figures: $(cat fig.log)"
[ -s r.png ] || fail "no r.png"
echo "PASS: installed tools run from PATH"
