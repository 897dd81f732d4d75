#!/usr/bin/env bash
# [bed] packing_fraction = "poured" (PHYSICS.md §10): pack pours the config's powder first, as
# calibrate --test apparent-density does (its default container and cloud, the bed's seed and the
# config's k_c), and packs the bed at the packing fraction measured: the φ of
# docs/poured_default.csv's bed of that seed and k_c. The scene's config holds that number, and
# evacuate --config with the poured config runs it as the same bed. Bad input is refused in one
# line leaving nothing behind.
set -euo pipefail
bin=$(realpath "$1"); config=$(realpath "$2"); table=$(realpath "$3")
source "$(dirname "$(realpath "$0")")/expect_error.sh"
source "$(dirname "$(realpath "$0")")/scratch.sh"
sed 's/^packing_fraction = .*/packing_fraction = "poured"/' "$config" > poured.toml
grep -q '^packing_fraction = "poured"$' poured.toml || fail "the test scene has no packing_fraction line"
"$bin" pack --config poured.toml --out poured.h5 > pack.log 2>/dev/null || fail "pack: $(cat pack.log)"
/usr/bin/python3 - "$table" <<'PY' || fail "the poured bed is not the poured test's"
import csv, re, sys
row = next(r for r in csv.DictReader(open(sys.argv[1])) if r["kc_kJ_per_m3"] == "0" and r["seed"] == "1")
log = open("pack.log").read()
poured = re.search(r'bed.packing_fraction = "poured": phi = ([0-9.]+)', log)
bed = re.search(r"bed: [0-9]+ spheres, phi = ([0-9.]+)", log)
assert poured and poured[1] == row["packing_fraction"], f"{poured and poured[0]}, the poured test's {row['packing_fraction']}"
# The random bed holds the φ it was asked for, to the spheres' granularity.
assert bed and abs(float(bed[1]) - float(row["packing_fraction"])) < 0.002, bed and bed[0]
print(poured[0], "|", bed[0])
PY
"$bin" evacuate --scene poured.h5 --config poured.toml --steps 20 --out run > run.log 2>&1 || fail "evacuate --config poured.toml: $(tail -1 run.log)"
grep -q '^packing_fraction = 0\.597' run/config.toml || fail "the run's config.toml does not hold the poured phi: $(grep packing_fraction run/config.toml)"
grep -q "its bed is poured; the scene's phi = 0.5975 is taken as that bed" run.log || fail "evacuate --config poured.toml: $(head -1 run.log)"
set +e  # expect_error runs commands that fail
expect_error 'bed.packing_fraction="pored" is not allowed (allowed: > 0 and <= 0.63 or "poured")' pack --config "$config" --set bed.packing_fraction=pored --out x.h5
sed 's/^packing_fraction = .*/packing_fraction = [0.6]/' "$config" > array.toml
expect_error 'array.toml: bed.packing_fraction must be a number or "poured"' pack --config array.toml --out x.h5
expect_error "a poured bed (bed.packing_fraction = \"poured\") is poured at one k_c (allowed: one k_c per sweep)" sweep --config poured.toml --kc 0,10 --out sweep
[ "$failures" -eq 0 ] || exit 1
echo "PASS"
