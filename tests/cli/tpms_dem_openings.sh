#!/usr/bin/env bash
# tpms_dem openings on two 20 d_p cells of the design chart (docs/OPENINGS.md): the F-RD's
# centre chamber is sealed at this size (about half of its powder, the half that stays in
# every run), the Schwarz-P has no sealed pocket; the CSV has one row per trapped sphere.
set -u
bin=$(realpath "$1"); small=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/scratch.sh"
fail() { echo "FAIL: $*"; exit 1; }
cell() {  # cell <type>: the chart's 20 d_p cell with its 150 um shell
  sed -e "s/^type = .*/type = \"$1\"/" -e 's/^size = .*/size = "0.9mm"/' -e 's/^thickness = .*/thickness = "150um"/' \
    "$small" > "$1.toml"
  "$bin" pack --config "$1.toml" --out "$1.h5" >/dev/null || fail "cannot pack $1"
}
sealed() { awk -F': ' '/^sealed/ {print $2+0}' "$1"; }
cell frd
"$bin" openings --scene frd.h5 --out frd.csv > frd.txt 2>progress.txt || fail "openings failed: $(cat frd.txt progress.txt)"
cat frd.txt
grep -q 'openings: widest ways out' progress.txt || fail "no progress lines"
trapped=$(/usr/bin/python3 -c "import h5py; print(h5py.File('frd.h5').attrs['count_trapped'])")
[ "$(($(wc -l < frd.csv) - 1))" -eq "$trapped" ] || fail "frd.csv has not one row per trapped sphere ($trapped)"
awk "BEGIN {exit !($(sealed frd.txt) > 40 && $(sealed frd.txt) < 56)}" || fail "F-RD at 20 d_p: sealed $(sealed frd.txt) %, expected 40-56"
cell schwarz_p
"$bin" openings --scene schwarz_p.h5 > p.txt 2>/dev/null || fail "openings failed on the Schwarz-P"
cat p.txt
awk "BEGIN {exit !($(sealed p.txt) < 1)}" || fail "Schwarz-P at 20 d_p: sealed $(sealed p.txt) %, expected < 1"
echo "PASS: the F-RD's sealed chamber found, none in the Schwarz-P"
