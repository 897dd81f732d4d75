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
expect_error "cells '2x0x1': 0 cells along an axis is not allowed (allowed: 1 to 16)" pack --config "$good" --cells 2x0x1 --out s.h5
expect_error "cells 'two' is malformed (expected NxMxK" pack --config "$good" --cells two --out s.h5
bad text 's/^friction = .*/friction = "lots"/'; expect_error "material.friction must be a number" pack --config text.toml --out s.h5
bad type 's/^type = .*/type = "octet"/';       expect_error "octet" pack --config type.toml --out s.h5
bad wall 's/^wall = .*/wall = "glass"/';       expect_error "glass" pack --config wall.toml --out s.h5
bad steps 's/^steps = .*/steps = -5/';         expect_error "run.steps" pack --config steps.toml --out s.h5
bad unknown 's/^seed = 1/seed = 1\nsede = 2/'; expect_error "unknown key bed.sede" pack --config unknown.toml --out s.h5
bad size 's/^size = .*/size = "abc"/';         expect_error "abc" pack --config size.toml --out s.h5
bad thick 's/^thickness = .*/thickness = "1mm"/'; expect_error "too large" pack --config thick.toml --out s.h5
bad d10 's/^diameter = .*/d10 = "50um"\nd50 = "30um"\nd90 = "44um"/'; expect_error "bed.d10 = 50 um is not allowed (allowed: below bed.d50 = 30 um)" pack --config d10.toml --out s.h5
bad dneg 's/^diameter = .*/sizes = ["-15um", "30um"]\nfractions = [0.5, 0.5]/'; expect_error "bed.sizes[0] = -15 um is not allowed" pack --config dneg.toml --out s.h5
bad fsum 's/^diameter = .*/sizes = ["15um", "30um"]\nfractions = [0.5, 0.4]/'; expect_error "bed.fractions sum to 0.9 (allowed: volume fractions that sum to 1)" pack --config fsum.toml --out s.h5
bad twoways 's/^diameter = .*/&\nd50 = "30um"/'; expect_error "[bed] must give the size one way" pack --config twoways.toml --out s.h5
bad syntax 's/^seed = 1/seed = = 1/';          expect_error "syntax.toml:" pack --config syntax.toml --out s.h5
bad cap 's/^cohesion_kJ_per_m3 = .*/&\ncoulomb_cap = "gross"/'; expect_error "unknown Coulomb cap 'gross' (valid: repulsive" pack --config cap.toml --out s.h5
bad cap_type 's/^cohesion_kJ_per_m3 = .*/&\ncoulomb_cap = 1/'; expect_error "material.coulomb_cap must be a string" pack --config cap_type.toml --out s.h5
bad rest 's/^wall = .*/&\nstop_at_rest = "yes"/'; expect_error "run.stop_at_rest must be true or false" pack --config rest.toml --out s.h5
bad switch 's/^wall = .*/&\nlist_frozen_pairs = 1/'; expect_error "run.list_frozen_pairs must be true or false" pack --config switch.toml --out s.h5
bad precision 's/^wall = .*/&\nprecision = "half"/'; expect_error "unknown precision 'half' (valid: double" pack --config precision.toml --out s.h5
bad relax 's/^seed = 1/&\nrelax = "shaken"/'; expect_error "unknown bed relaxation 'shaken' (valid: fire" pack --config relax.toml --out s.h5
{ sed -e 's/^seed = 1/&\nrelax = "gravity"/' "$good"; printf '\n[protocol]\nup = "[1, 0, 1]"\n'; } > gtilt.toml
expect_error 'bed.relax = "gravity" with protocol.up = ' pack --config gtilt.toml --out s.h5
bad gtime 's/^seed = 1/&\nrelax = "gravity"\nrelax_time = 0.001/'; expect_error 'bed.relax_time = 0.001 s is not allowed with bed.relax = "gravity"' pack --config gtime.toml --out s.h5
bad rtime 's/^seed = 1/&\nrelax = "contact_law"\nrelax_time = -1/'; expect_error "bed.relax_time = -1 s is not allowed (allowed: > 0)" pack --config rtime.toml --out s.h5
bad rfire 's/^seed = 1/&\nrelax_time = 0.001/'; expect_error 'bed.relax_time = 0.001 s is not allowed with bed.relax = "fire"' pack --config rfire.toml --out s.h5
bad dt 's/^time_step = .*/time_step = 3e-6/';   expect_error "Rayleigh time" evacuate --scene scene.h5 --config dt.toml --out run
bad other_bed 's/^seed = 1/seed = 2/';          expect_error "different [cell] or [bed]" evacuate --scene scene.h5 --config other_bed.toml --out run
# A [protocol] table appended to the good config: proto <name> <its lines>
proto() { { cat "$good"; printf '\n[protocol]\n%s\n' "$2"; } > "$1.toml"; }
proto up_text 'up = "[12]"';                   expect_error 'protocol.up = "[12]" is not a direction' pack --config up_text.toml --out s.h5
proto up_zero 'up = [0, 0, 0]';                expect_error 'is not a direction' pack --config up_zero.toml --out s.h5
proto up_type 'up = 5';                        expect_error 'protocol.up must be a direction' pack --config up_type.toml --out s.h5
proto typo 'vibration_freq = 50';              expect_error 'unknown key protocol.vibration_freq' pack --config typo.toml --out s.h5
proto no_f 'vibration_amplitude = "50um"';     expect_error 'need protocol.vibration_frequency' pack --config no_f.toml --out s.h5
proto both $'vibration_frequency = 50\nvibration_amplitude = "5um"\nvibration_peak_acceleration = 2'
expect_error 'exactly one of protocol.vibration_amplitude and protocol.vibration_peak_acceleration' pack --config both.toml --out s.h5
proto neither 'vibration_frequency = 50';      expect_error 'exactly one of protocol.vibration_amplitude' pack --config neither.toml --out s.h5
proto f_neg $'vibration_frequency = -5\nvibration_peak_acceleration = 2'; expect_error 'protocol.vibration_frequency = -5 Hz' pack --config f_neg.toml --out s.h5
proto a_neg $'vibration_frequency = 50\nvibration_peak_acceleration = -2'; expect_error 'vibration_peak_acceleration = -2 g: exactly one must be given, and > 0' pack --config a_neg.toml --out s.h5
proto a_text $'vibration_frequency = 50\nvibration_amplitude = "lots"'; expect_error 'protocol.vibration_amplitude' pack --config a_text.toml --out s.h5
proto dir $'vibration_frequency = 50\nvibration_peak_acceleration = 2\nvibration_direction = "[1x0]"'
expect_error 'protocol.vibration_direction = "[1x0]" is not a direction' pack --config dir.toml --out s.h5
proto start $'vibration_frequency = 50\nvibration_peak_acceleration = 2\nvibration_start = -1'; expect_error 'protocol.vibration_start = -1 s' pack --config start.toml --out s.h5
proto stop $'vibration_frequency = 50\nvibration_peak_acceleration = 2\nvibration_start = 0.5\nvibration_stop = 0.1'
expect_error 'protocol.vibration_stop = 0.1 s is not allowed' pack --config stop.toml --out s.h5
proto stop0 $'vibration_frequency = 50\nvibration_peak_acceleration = 2\nvibration_stop = 0'; expect_error 'protocol.vibration_stop = 0 s' pack --config stop0.toml --out s.h5
proto sweep $'vibration_frequency = 50\nvibration_peak_acceleration = 2\nvibration_sweep_to = 0'; expect_error 'protocol.vibration_sweep_to = 0 Hz' pack --config sweep.toml --out s.h5
proto fast $'vibration_frequency = 20000\nvibration_peak_acceleration = 1'; expect_error 'per cycle; at least 100 are needed' evacuate --scene scene.h5 --config fast.toml --out run
{ cat "$good"; printf '\n[protocl]\n'; } > table.toml; expect_error 'unknown table [protocl]' pack --config table.toml --out s.h5
rm -f ./*.toml
expect_error '--up = "[1x1]" is not a direction' evacuate --scene scene.h5 --out run --up '[1x1]'
expect_error '--vibration-frequency -5 Hz' evacuate --scene scene.h5 --out run --vibration-frequency -5 --vibration-peak-acceleration 2
expect_error 'need --vibration-frequency' evacuate --scene scene.h5 --out run --vibration-amplitude 50um
expect_error 'not both' evacuate --scene scene.h5 --out run --vibration-frequency 50 --vibration-amplitude 5um --vibration-peak-acceleration 2
expect_error 'exactly one must be given' evacuate --scene scene.h5 --out run --vibration-frequency 50
expect_error '--vibration-amplitude' evacuate --scene scene.h5 --out run --vibration-frequency 50 --vibration-amplitude abc
expect_error '--vibration-direction = "[000]" is not a direction' evacuate --scene scene.h5 --out run --vibration-frequency 50 --vibration-peak-acceleration 2 --vibration-direction '[000]'
expect_error 'protocol.vibration_start = -1 s' evacuate --scene scene.h5 --out run --vibration-frequency 50 --vibration-peak-acceleration 2 --vibration-start -1
expect_error '--vibration-stop 0 s' evacuate --scene scene.h5 --out run --vibration-frequency 50 --vibration-peak-acceleration 2 --vibration-stop 0
expect_error '--vibration-sweep-to 0 Hz' evacuate --scene scene.h5 --out run --vibration-frequency 50 --vibration-peak-acceleration 2 --vibration-sweep-to 0
expect_error 'per cycle; at least 100 are needed' evacuate --scene scene.h5 --out run --vibration-frequency 20000 --vibration-peak-acceleration 1
proto rate 'rotation_rate = "fast"';          expect_error 'protocol.rotation_rate must be a number' pack --config rate.toml --out s.h5
proto raxis $'rotation_rate = 10\nrotation_axis = "[0x1]"'; expect_error 'protocol.rotation_axis = "[0x1]" is not a direction' pack --config raxis.toml --out s.h5
proto taxis $'tilt = [[0.001, 10]]\ntilt_axis = [0, 0, 0]'; expect_error 'protocol.tilt_axis' pack --config taxis.toml --out s.h5
proto tilt_form 'tilt = [0.001, 10]';          expect_error 'protocol.tilt must be a list of [time (s), angle (degrees)] pairs' pack --config tilt_form.toml --out s.h5
proto tilt_order 'tilt = [[0.002, 10], [0.001, 20]]'; expect_error 'protocol.tilt key 2 at 0.001 s is not allowed' pack --config tilt_order.toml --out s.h5
proto tilt_late 'tilt = [[100, 10]]';          expect_error 'protocol.tilt key 1 at 100 s is not allowed' pack --config tilt_late.toml --out s.h5
proto tilt_angle 'tilt = [[0.001, 1e9]]';      expect_error 'protocol.tilt key 1 angle 1e+09 degrees' pack --config tilt_angle.toml --out s.h5
proto ramp 'tilt = [[0.00005, 10]]';           expect_error 'a tilt ramp of 5e-05 s spans' evacuate --scene scene.h5 --config ramp.toml --out run
expect_error '--rotation-rate nan rpm' evacuate --scene scene.h5 --out run --rotation-rate nan
expect_error '--rotation-axis = "[1]" is not a direction' evacuate --scene scene.h5 --out run --rotation-rate 10 --rotation-axis '[1]'
expect_error '--tilt-axis = "[abc]" is not a direction' evacuate --scene scene.h5 --out run --tilt 0.001:10 --tilt-axis '[abc]'
expect_error '--tilt = "0.001" is not a tilt schedule' evacuate --scene scene.h5 --out run --tilt 0.001
expect_error 'need --rotation-rate or --tilt' evacuate --scene scene.h5 --out run --rotation-axis '[001]'
expect_error 'impacts at' evacuate --scene scene.h5 --out run --rotation-rate 1e7
expect_error 'export --liggghts does not write a rotating part' export --liggghts --scene scene.h5 --out lig --rotation-rate 10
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
expect_error "--precision: unknown precision 'single' (valid: double" evacuate --scene scene.h5 --out run --precision single
expect_error "--coulomb-cap: unknown Coulomb cap 'half'" export --liggghts --scene scene.h5 --out lig --coulomb-cap half
expect_error "--coulomb-cap: unknown Coulomb cap 'half'" sweep --config "$good" --kc 35 --coulomb-cap half --out sweep
expect_error "cannot create run directory '/proc/run'" evacuate --scene scene.h5 --out /proc/run
mkdir full && touch full/x
expect_error "is not empty" evacuate --scene scene.h5 --out full
expect_error "no checkpoint.bin" evacuate --resume full
expect_error "--kc list" contact-curve --kc 10,abc
# --set: any key, checked as in a file; a scene's [cell] and [bed] are fixed once packed.
expect_error "--set run.stepz: unknown key (allowed: cell.stl" evacuate --scene scene.h5 --out run --set run.stepz=5
expect_error "--set 'steps' is not a setting" evacuate --scene scene.h5 --out run --set steps
expect_error "--set run.steps=0 is not allowed (allowed: >= 1)" evacuate --scene scene.h5 --out run --set run.steps=0
expect_error "--set run.steps must be an integer" evacuate --scene scene.h5 --out run --set run.steps=many
expect_error "--set run.reorder_every=-1 is not allowed" evacuate --scene scene.h5 --out run --set run.reorder_every=-1
expect_error "--set bed.seed: the scene's [cell] and [bed] are fixed" evacuate --scene scene.h5 --out run --set bed.seed=2
expect_error "--set cell.thickness: the scene's [cell] and [bed] are fixed" export --liggghts --scene scene.h5 --out lig --set cell.thickness=80um
expect_error "--set cell.type: unknown TPMS type 'octet'" pack --config "$good" --set cell.type=octet --out s.h5
expect_error "with --set run.skin=1m: run.skin = 1 m is not allowed" pack --config "$good" --set run.skin=1m --out s.h5
expect_error "octet" sweep --config "$good" --types p,octet --kc 0 --out sweep
expect_error "--voxel 0.75 is not allowed (allowed: 0 < voxel <= 0.5 d_p)" openings --scene scene.h5 --voxel 0.75 --out widths.csv
expect_error "--widths list: 'wide' is not a width in particle diameters" openings --scene scene.h5 --widths 1,wide --out widths.csv
expect_error "is not a scene file" openings --scene fake.h5 --out widths.csv
[ "$failures" -eq 0 ] && echo "PASS: every bad input refused cleanly"
exit "$failures"
