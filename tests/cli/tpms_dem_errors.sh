#!/usr/bin/env bash
# Bad configs and arguments to tpms_dem: a one-line error naming the problem, exit != 0, and
# no output left behind.
set -u
bin=$(realpath "$1"); good=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/expect_error.sh"
source "$(dirname "$(realpath "$0")")/scratch.sh"
"$bin" pack --config "$good" --out scene.h5 >/dev/null || { echo "FAIL: cannot pack the good config"; exit 1; }

# A config with one line changed: bad <name> <sed expression>
bad() { sed -e "$2" "$good" > "$1.toml"; }
bad missing_key '/^youngs_modulus/d';          expect_error "missing key material.youngs_modulus" pack --config missing_key.toml --out s.h5
bad missing_table '/^\[run\]/,$d';             expect_error "missing table [run]" pack --config missing_table.toml --out s.h5
bad negative 's/^density = .*/density = -7980.0/'; expect_error "density" pack --config negative.toml --out s.h5
bad text 's/^friction = .*/friction = "lots"/'; expect_error "material.friction must be a number" pack --config text.toml --out s.h5
bad type 's/^type = .*/type = "octet"/';       expect_error "octet" pack --config type.toml --out s.h5
bad wall 's/^wall = .*/wall = "glass"/';       expect_error "glass" pack --config wall.toml --out s.h5
bad steps 's/^steps = .*/steps = -5/';         expect_error "run.steps" pack --config steps.toml --out s.h5
bad unknown 's/^seed = 1/seed = 1\nsede = 2/'; expect_error "unknown key bed.sede" pack --config unknown.toml --out s.h5
bad size 's/^size = .*/size = "abc"/';         expect_error "abc" pack --config size.toml --out s.h5
bad thick 's/^thickness = .*/thickness = "1mm"/'; expect_error "too large" pack --config thick.toml --out s.h5
bad syntax 's/^seed = 1/seed = = 1/';          expect_error "syntax.toml:" pack --config syntax.toml --out s.h5
bad cap 's/^cohesion_kJ_per_m3 = .*/&\ncoulomb_cap = "gross"/'; expect_error "unknown Coulomb cap 'gross' (valid: repulsive" pack --config cap.toml --out s.h5
bad cap_type 's/^cohesion_kJ_per_m3 = .*/&\ncoulomb_cap = 1/'; expect_error "material.coulomb_cap must be a string" pack --config cap_type.toml --out s.h5
bad rest 's/^wall = .*/&\nstop_at_rest = "yes"/'; expect_error "run.stop_at_rest must be true or false" pack --config rest.toml --out s.h5
bad switch 's/^wall = .*/&\nlist_frozen_pairs = 1/'; expect_error "run.list_frozen_pairs must be true or false" pack --config switch.toml --out s.h5
bad dt 's/^time_step = .*/time_step = 3e-6/';   expect_error "Rayleigh time" evacuate --scene scene.h5 --config dt.toml --out run
bad other_bed 's/^seed = 1/seed = 2/';          expect_error "different [cell] or [bed]" evacuate --scene scene.h5 --config other_bed.toml --out run
rm -f ./*.toml
expect_error "cannot read scene config" pack --config nowhere.toml --out s.h5
expect_error "does not exist" pack --config "$good" --out nowhere/s.h5
echo "not hdf5" > fake.h5
expect_error "is not a scene file" evacuate --scene fake.h5 --out run
/usr/bin/python3 -c "import h5py; h5py.File('other.h5', 'w').create_dataset('x', data=[1.0])"
expect_error "is not a scene file" evacuate --scene other.h5 --out run
expect_error "scene file 'missing.h5' does not exist" evacuate --scene missing.h5 --out run
expect_error "unknown wall kind 'glass'" evacuate --scene scene.h5 --out run --wall glass
expect_error "run.steps" evacuate --scene scene.h5 --out run --steps 0
expect_error "cohesion" evacuate --scene scene.h5 --out run --kc -3
expect_error "--coulomb-cap: unknown Coulomb cap 'half'" evacuate --scene scene.h5 --out run --coulomb-cap half
expect_error "--coulomb-cap: unknown Coulomb cap 'half'" export --liggghts --scene scene.h5 --out lig --coulomb-cap half
expect_error "--coulomb-cap: unknown Coulomb cap 'half'" sweep --config "$good" --kc 35 --coulomb-cap half --out sweep
expect_error "cannot create run directory '/proc/run'" evacuate --scene scene.h5 --out /proc/run
mkdir full && touch full/x
expect_error "is not empty" evacuate --scene scene.h5 --out full
expect_error "no checkpoint.bin" evacuate --resume full
expect_error "--kc list" contact-curve --kc 10,abc
expect_error "octet" sweep --config "$good" --types p,octet --kc 0 --out sweep
[ "$failures" -eq 0 ] && echo "PASS: every bad input refused cleanly"
exit "$failures"
