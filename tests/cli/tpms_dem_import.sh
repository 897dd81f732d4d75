#!/usr/bin/env bash
# tpms_dem import --liggghts: export -> import -> export writes the same files; an
# imported data file evacuates; bad files and options give a one-line error naming the line,
# exit != 0, and no output left behind.
set -u
bin=$(realpath "$1"); good=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/expect_error.sh"
source "$(dirname "$(realpath "$0")")/scratch.sh"

# The round trip through the CLI: a packed scene exported, imported with the default types
# (1 frozen, the others mobile) and exported again gives the same data file and script.
"$bin" pack --config "$good" --out scene.h5 >/dev/null || { echo "FAIL: cannot pack the good config"; exit 1; }
"$bin" export --liggghts --scene scene.h5 --out lig >/dev/null || fail "export"
"$bin" import --liggghts lig/data.liggghts --config "$good" --out back.h5 >out.txt 2>&1 || fail "import: $(cat out.txt)"
grep -q "wrote back.h5" out.txt || fail "import did not say what it wrote: $(cat out.txt)"
"$bin" export --liggghts --scene back.h5 --out lig2 >/dev/null || fail "export of the imported scene"
cmp -s lig/data.liggghts lig2/data.liggghts || fail "export -> import -> export changed data.liggghts"
cmp -s lig/in.evacuate lig2/in.evacuate || fail "export -> import -> export changed in.evacuate"
rm -rf lig lig2 back.h5 scene.h5 out.txt

# A small hand-written file of the test config's cell (L = 0.72 mm), line numbers as shown.
cat > good.data <<'EOF'
LIGGGHTS data file: tpms_dem import test
# a comment line, then a blank one

3 atoms
2 atom types
-0.00036 0.00036 xlo xhi
-0.00036 0.00036 ylo yhi
-0.00036 0.00036 zlo zhi

Atoms # granular

1 1 4.5e-05 7980 0 0 0.0003
2 2 4.5e-05 7980 0 0 0      # a comment after an atom
3 2 4.5e-05 7980 0.0001 0 0 0 0 0

Velocities

1 0 0 0 0 0 0
2 0 0 -0.1 0 0 0
3 0 0 0 0 0 0
EOF
"$bin" import --liggghts good.data --config "$good" --out s.h5 >out.txt 2>&1 || fail "the good file: $(cat out.txt)"
grep -q "2 trapped (types 2), 1 wall (types 1), trapped spheres moving" out.txt || fail "import summary: $(cat out.txt)"
"$bin" evacuate --scene s.h5 --out run --steps 20 --output-every 10 >/dev/null 2>&1 || fail "the imported scene does not evacuate"
[ -f run/summary.json ] || fail "no run/summary.json from the imported scene"
rm -rf s.h5 run out.txt

# bad <needle> <sed expression> [import options...]: the good file with one change.
bad() {
  local needle="$1" edit="$2"; shift 2
  sed -e "$edit" good.data > bad.data
  expect_error "$needle" import --liggghts bad.data --out s.h5 --config "$good" "$@"
}
bad "bad.data' line 9: the header has no 'N atoms' line" '/ atoms$/d'
bad "bad.data' line 9: the header has no 'N atom types' line" '/atom types/d'
bad "line 9: the header has no 'lo hi zlo zhi' line" '/zlo zhi/d'
bad "line 13: expected 7 columns 'id type diameter density x y z' (10 with image flags), found 6" '13s/ 7980//'
bad "line 14: expected 7 columns" '14s/ 0 0 0$/ 0 0/'
bad "line 16: unknown section 'Velocitys' (expected Atoms or Velocities)" 's/^Velocities/Velocitys/'
bad "line 16: section 'Masses' is not read" 's/^Velocities/Masses/'
bad "line 10: 'Atoms # full': the atom style must be granular" 's/^Atoms # granular/Atoms # full/'
bad "line 4: unknown header line '3 atomz'" 's/^3 atoms/3 atomz/'
bad "line 9: a triclinic box" '8a 0 0 0 xy xz yz'
bad "line 14: atom 3 at (0.0004, 0, 0) lies outside the box (x in [-0.00036, 0.00036])" '14s/0.0001 0 0/0.0004 0 0/'
bad "line 12: atom 1 at (0, 0, -0.00037) lies outside the box" '12s/0.0003$/-0.00037/'
bad "line 14: atom type 3 is neither frozen (types 1) nor mobile (types 2)" 's/^2 atom types/3 atom types/; 14s/^3 2/3 3/' --mobile-types 2
bad "line 14: atom type 5 is not one of the header's 2 atom types" '14s/^3 2/3 5/'
bad "line 16: the Atoms section holds 3 atoms, the header announces 4" 's/^3 atoms/4 atoms/'
bad "line 14: more lines in the Atoms section than the 2 atoms" 's/^3 atoms/2 atoms/'
bad "line 19: the Velocities section holds 2 lines, the header announces 3 atoms" '20d'
bad "line 20: a velocity for atom id 9, which the Atoms section does not hold" '20s/^3 /9 /'
bad "line 14: atom id 2 appears twice (first on line 13)" '14s/^3 /2 /'
bad "line 13: column 4 (density) '79z0' is not a number" '13s/7980/79z0/'
bad "line 13: atom id '2a' is not an integer >= 1" '13s/^2 /2a /'
bad "line 13: density 7000 differs from the first atom's 7980" '13s/7980/7000/'
bad "line 14: diameter 50 um differs from 45 um on line 13" '14s/4.5e-05/5e-05/'
bad "the box is 0.72 mm x 0.72 mm x 0.82 mm, but the config's cells (1x1x1 of 0.72 mm) are 0.72 mm x 0.72 mm x 0.72 mm" '8s/^-0.00036 0.00036/-0.00036 0.00046/'
bad "then import it with --units si" 's/^3 atoms/3 atoms/' --units micro

sed -e '8s/^-0.00036 0.00036/-0.00036 0.00046/' good.data > bad.data
expect_error "not a cube" import --liggghts bad.data --out s.h5
expect_error "study's defaults do not fit this file" import --liggghts good.data --out s.h5
expect_error "cannot open the data file 'nowhere.data'" import --liggghts nowhere.data --out s.h5
expect_error "--units: units 'cgs' are not supported (allowed: si, micro)" import --liggghts good.data --out s.h5 --units cgs
expect_error "--frozen-types: 'x' is not an atom type" import --liggghts good.data --out s.h5 --frozen-types 1,x
expect_error "atom type 1 cannot be both frozen and mobile" import --liggghts good.data --out s.h5 --mobile-types 1,2
expect_error "no atom is of a mobile type" import --liggghts good.data --out s.h5 --config "$good" --frozen-types 1,2
expect_error "does not exist" import --liggghts good.data --out nowhere/s.h5 --config "$good"
[ "$failures" -eq 0 ] && echo "PASS: import round trip, and every bad file refused cleanly"
exit "$failures"
