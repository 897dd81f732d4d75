#!/usr/bin/env bash
# The de-powdering protocol study of docs/PROTOCOLS.md (a study, not a test): on the default
# scene (Schwarz-P, L = 30 d_p, particle walls),
#   1. build orientation: up = [001], [011], [111] at k_c = 0 and 35 kJ/m³;
#   2. vibration map of the jammed cohesive cell (k_c = 35): peak acceleration 0.5, 1, 2, 5,
#      10 g × 50, 200, 1000 Hz along up = [001], shaken from t = 0 to VIB_STOP (default 0.05 s,
#      t* ≈ 3.0), then left to rest (the run ends at rest, or at t* = 8.25);
#   3. rotation programmes of the jammed cohesive cell (k_c = 35) over ROT_STEPS steps (default
#      400 000, 0.4 s): a slow flip about [100] to 180° by 0.3 s; a two-axis programme (tilted
#      to 90° about [100] by 0.1 s, held, while the part spins at 150 rpm about its up); the
#      same with a 2 g, 200 Hz vibration along up; the 2 g vibration alone over 0.4 s; and a
#      spin about [100] (across gravity) at 1000 and 3000 rpm, whose centrifugal acceleration
#      at the cube's faces and edges is 0.75–1.07 g and 6.8–9.6 g;
#   4. build orientation of the 50 d_p Gyroid (data/scenes/gyroid_L50.toml, packed once):
#      up = [001], [011], [111] at k_c = 0 and 35 (runs g50_up*);
#   5. vibration maps of the 50 d_p cells at k_c = 35 (data/scenes/schwarz_p_L50.toml and
#      gyroid_L50.toml, runs p50_vib* and g50_vib*): peak acceleration 2, 5, 10 g × 50, 200,
#      1000 Hz, and 1 g at 1000 Hz, shaken as in part 2. Left out, as each of these runs costs
#      minutes to a quarter of an hour: 0.5 g, and 1 g at 50 and 200 Hz, where the 30 d_p map
#      (and the lift-off test) show the powder moving with the part. The 50 d_p Schwarz-P at
#      k_c = 35 under gravity alone is run p50_gravity_kc35 (the Gyroid's is g50_up001_kc35).
# A run with summary.json is skipped, one with a checkpoint resumed, one made with other
# settings refused (tools/study_run.sh), so the study continues where it stopped.
# Writes $OUT/protocols.csv (one row per run), $OUT/orientation.png (retention curves) and
# $OUT/vibration_map.png (final retention over acceleration × frequency, one panel per cell).
# Environment: OUT (default out/protocols), THREADS (default 2), VIB_STOP (s), ROT_STEPS, BIN
# (the tpms_dem to run, default build/tools/tpms_dem), REALIZATIONS (each cohesive run an ensemble of
# that many realizations, default 4; 1: one run; docs/ACCURACY.md "How many realizations").
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/tools/study_run.sh"
study_paths protocols
threads=${THREADS:-2}
vib_stop=${VIB_STOP:-0.05}
rot_steps=${ROT_STEPS:-400000}
# packed NAME CONFIG: the scene $out/NAME.h5 of data/scenes/CONFIG.toml, packed once.
packed() {
  [ -f "$out/$1.h5" ] || { "$bin" pack --config "$root/data/scenes/$2.toml" --out "$out/$1.tmp.h5" > "$out/pack_$1.log" &&
    mv "$out/$1.tmp.h5" "$out/$1.h5"; }
}
packed default default
scene=$out/default.h5

# run NAME ARGS...: one evacuation of $scene into $out/NAME, its wall time in NAME.seconds.
run() {
  local name=$1 kc=0 prev= a; shift
  for a in "$@"; do [ "$prev" = --kc ] && kc=$a; prev=$a; done
  # shellcheck disable=SC2046  # realizations' options are words
  evacuate_or_resume "$bin" "$scene" "$out/$name" "$threads" "$name" "$@" $(realizations "$kc")
}

for kc in 0 35; do
  for up in 001 011 111; do run "up${up}_kc${kc}" --kc "$kc" --up "[$up]"; done
done
for f in 50 200 1000; do
  for g in 0.5 1 2 5 10; do
    run "vib_f${f}_g${g}" --kc 35 --vibration-frequency "$f" --vibration-peak-acceleration "$g" --vibration-stop "$vib_stop"
  done
done
shake=(--vibration-frequency 200 --vibration-peak-acceleration 2)
run rot_flip --kc 35 --steps "$rot_steps" --tilt-axis '[100]' --tilt 0.3:180
run rot_twoaxis --kc 35 --steps "$rot_steps" --tilt-axis '[100]' --tilt 0.1:90 --rotation-rate 150
run rot_twoaxis_vib --kc 35 --steps "$rot_steps" --tilt-axis '[100]' --tilt 0.1:90 --rotation-rate 150 "${shake[@]}"
run rot_vib_only --kc 35 --steps "$rot_steps" "${shake[@]}"
for rpm in 1000 3000; do run "rot_spin$rpm" --kc 35 --steps "$rot_steps" --rotation-axis '[100]' --rotation-rate "$rpm"; done
packed gyroid_L50 gyroid_L50
scene=$out/gyroid_L50.h5
for kc in 0 35; do
  for up in 001 011 111; do run "g50_up${up}_kc${kc}" --kc "$kc" --up "[$up]"; done
done
packed schwarz_p_L50 schwarz_p_L50
scene=$out/schwarz_p_L50.h5
run p50_gravity_kc35 --kc 35
for g in 5 2 10 1; do
  for f in 50 1000 200; do
    [ "$g" = 1 ] && [ "$f" != 1000 ] && continue
    for cell in p50:schwarz_p_L50 g50:gyroid_L50; do
      scene=$out/${cell#*:}.h5
      run "${cell%%:*}_vib_f${f}_g${g}" --kc 35 --vibration-frequency "$f" --vibration-peak-acceleration "$g" --vibration-stop "$vib_stop"
    done
  done
done

/usr/bin/python3 "$root/tools/study.py" protocol-table "$out"
/usr/bin/python3 "$root/tools/study.py" protocol-figures "$out"
