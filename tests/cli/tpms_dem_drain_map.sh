#!/usr/bin/env bash
# tpms_dem drain-map end to end (docs/DRAIN_MAP.md): a block with a straight vertical channel 8
# d_p wide drains whole at k_c = 0 (w_c 3.75 d_p) and one 2 d_p wide holds all behind its
# throat; with --band and a rule whose band spans 8 d_p, the wide channel is all a coin toss
# (0 % where every packing clogs, 100 % where every one flows, 25 % expected); the ASCII and
# binary STL of one part give the same map; 1 and 2 threads the same map;
# an orientation search ranks and writes its CSV; the default scene's map names its files; a size
# distribution is told the rules are of one size; bad input is one line, exit != 0 and nothing
# written; a lattice too large for a DEM bed is mapped; --extract writes a region that reads back
# as a part.
set -u
bin=$(realpath "$1")
here=$(dirname "$(realpath "$0")")
source "$here/scratch.sh"
source "$here/expect_error.sh"
retained() { /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['retained_percent'])" "$1/summary.json"; }
/usr/bin/python3 "$here/voxel_stl.py" wide 12 4 0.09
/usr/bin/python3 "$here/voxel_stl.py" narrow 12 1 0.09
"$bin" drain-map --stl wide.stl --out wide >/dev/null 2>&1 || fail "drain-map on wide.stl failed"
"$bin" drain-map --stl narrow.stl --out narrow >/dev/null 2>&1 || fail "drain-map on narrow.stl failed"
[ "$(retained wide)" = "0.0" ] || fail "the 8 d_p channel keeps $(retained wide) %, expected 0"
[ "$(retained narrow)" = "100.0" ] || fail "the 2 d_p channel keeps $(retained narrow) %, expected 100"
grep -q '"throat"' narrow/summary.json || fail "no throat class in narrow/summary.json"
printf '%s\n' "kc_kJ_per_m3,clog_width_dp,critical_width_dp,flow_width_dp,repose_deg,width_source,repose_source" \
  "0,4,6,12,30,a made-up band,a made-up angle" > band_rules.csv
"$bin" drain-map --stl wide.stl --band --rules band_rules.csv --out band > band.txt 2>&1 || fail "--band failed: $(cat band.txt)"
band=$(/usr/bin/python3 -c "import json; b = json.load(open('band/summary.json'))['band']
print(b['retained_percent_at_clog_width'], b['retained_percent_at_flow_width'], b['expected_retained_percent'],
      b['uncertain_percent_of_void'])")
[ "$band" = "0.0 100.0 25.0 100.0" ] || fail "the band of the 8 d_p channel is '$band', expected '0.0 100.0 25.0 100.0'"
grep -q 'Name="stays"' band/drain_map.vti || fail "band/drain_map.vti has no 'stays' array"
grep -q "of the powder is a coin toss" band.txt || fail "--band does not print the band: $(cat band.txt)"
"$bin" drain-map --stl wide_ascii.stl --out wide_ascii >/dev/null 2>&1 || fail "drain-map on the ASCII STL failed"
cmp -s wide/drain_map.vti wide_ascii/drain_map.vti || fail "the ASCII and binary STL give different maps"
"$bin" drain-map --out one --threads 1 --kc 15 --explain > one.txt 2>&1 || fail "drain-map on the default scene failed"
"$bin" drain-map --out two --threads 2 --kc 15 >/dev/null 2>&1 || fail "drain-map --threads 2 failed"
cmp -s one/drain_map.vti two/drain_map.vti || fail "1 and 2 threads give different maps"
grep -q "interpolated linearly in k_c" one.txt || fail "--explain at k_c 15 does not say it interpolated: $(cat one.txt)"
for f in summary.json drain_map.vti drain_map.vdb; do [ -s "one/$f" ] || fail "one/$f missing"; done
# A powder of one size is mapped by the one-size rules without a note; a spread of sizes is told
# that they are of one size and which bundled rules are of a spread, which it then takes quietly.
! grep -q "^note:" one.txt || fail "a one-size powder got a note: $(cat one.txt)"
data=$here/../../data
"$bin" drain-map --config "$data/scenes/powder_15_45.toml" --out sizes > sizes.txt 2>&1 || fail "drain-map on a size distribution failed: $(cat sizes.txt)"
grep -q "^note: the rules were measured with a powder of one size, this is a powder with a spread of sizes (sigma of ln d 0.31), its widths in d_p in its volume median (29.[0-9] um); .* --rules .*drain_rules_spread_15_45.csv$" sizes.txt ||
  fail "no note of the rules' one size: $(cat sizes.txt)"
"$bin" drain-map --config "$data/scenes/powder_15_45.toml" --rules "$data/drain_rules_spread_15_45.csv" --kc 20 --out spread > spread.txt 2>&1 ||
  fail "drain-map with the rules of a spread failed: $(cat spread.txt)"
! grep -q "^note:" spread.txt || fail "the powder of the rules' spread got a note: $(cat spread.txt)"
grep -q "^rule: k_c 20 kJ/m^3: w_c = 7.75 d_p" spread.txt || fail "not the spread's rule: $(cat spread.txt)"
"$bin" drain-map --out search --orientations "[001],[100],[00-1]" > search.txt 2>&1 || fail "--orientations failed"
[ "$(($(wc -l < search/orientations.csv) - 1))" -eq 3 ] || fail "orientations.csv has not 3 rows"
grep -q "^best of 3 directions" search.txt || fail "the best direction is not printed: $(cat search.txt)"
# A lattice beyond a DEM bed's 10^8 spheres (16^3 cells of 1.35 mm, 21.6 mm): the map takes it,
# pack refuses it before packing.
"$bin" drain-map --cells 16x16x16 --voxel 4 --out big >/dev/null 2>&1 || fail "drain-map refused a 16x16x16 lattice"
[ -s big/summary.json ] || fail "no big/summary.json"
expect_error "million spheres (allowed: up to 100 million for a bed" pack --config "$here/../../data/scenes/default.toml" \
  --cells 16x16x16 --out big.h5
expect_error "--voxel 0.1 d_p is not allowed (allowed: 0.125 to 4" drain-map --out x --voxel 0.1
expect_error "--voxel 5 d_p is not allowed" drain-map --out x --voxel 5
expect_error "--orientations" drain-map --out x --orientations "[000]"
expect_error "has an empty item" drain-map --out x --orientations "[001],,[100]"
expect_error "--orientations 0 is not allowed" drain-map --out x --orientations 0
expect_error "k_c = 50 kJ/m^3 is outside the drain rules" drain-map --out x --kc 50
expect_error "is open" drain-map --out x --stl wide_open.stl
expect_error "cannot open STL" drain-map --out x --stl missing.stl
expect_error "drain rules" drain-map --out x --rules missing.csv
# --extract: a region of the part as a closed STL that pack takes; a bad box is refused.
"$bin" drain-map --stl wide.stl --extract "-0.3,-0.3,-0.3,0.3,0.3,0.3" --out region.stl >/dev/null 2>&1 ||
  fail "--extract failed"
"$bin" drain-map --stl region.stl --out region_map >/dev/null 2>&1 || fail "the extracted region does not read back"
expect_error "is not a box" drain-map --stl wide.stl --extract "1,2,3" --out x.stl
expect_error "does not overlap the part's box" drain-map --stl wide.stl --extract "5,5,5,6,6,6" --out x.stl
expect_error "(allowed: a file name ending in .stl)" drain-map --stl wide.stl --extract "0,0,0,0.1,0.1,0.1" --out x.vti
expect_error "--orientations does not apply with --extract" drain-map --extract "0,0,0,0.1,0.1,0.1" --out x.stl \
  --orientations 3
[ "$failures" -eq 0 ] || exit 1
echo "PASS: drain-map classes the channels, reads ASCII as binary, is thread-independent and refuses bad input"
