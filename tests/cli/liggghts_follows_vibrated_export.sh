#!/usr/bin/env bash
# The exported LIGGGHTS case of a vibrated part is the run tpms_dem makes: the small cohesive
# cell (k_c = 35 kJ/m^3) shaken along [011] at 2 kHz for 1000 steps (two whole cycles), at
# 0.5 g (the bed moves with the part) and 2 g (it lifts off), exported and run in LIGGGHTS
# 3.8.0, where the wall spheres follow the stroke (fix move variable) and the cube moves with
# them, against `tpms_dem evacuate`, which solves in the part's frame with the inertial
# acceleration (docs/PHYSICS.md section 7). At the end the part is back where it started, so
# the two frames coincide. Every sphere must agree to 2e-4 d_p at 0.5 g and 4e-3 d_p at 2 g
# (measured: 4.2e-5 and 7.9e-4; the schemes differ by O(Δt³ d³u/dt³) a step, which the lift-off
# impacts amplify), and LIGGGHTS without the vibration must be 1e-2 d_p away (measured: 0.046
# and 0.051), so the wall's motion is what makes them agree.
set -u
source "$(dirname "$(realpath "$0")")/liggghts_scene.sh"
steps=1000
for g in still 0.5 2; do
  shake=(); [ "$g" != still ] && shake=(--vibration-frequency 2000 --vibration-peak-acceleration "$g" --vibration-direction '[011]')
  "$bin" export --liggghts --scene scene.h5 --out "lig_$g" --kc 35 --steps $steps --output-every $steps \
    "${shake[@]}" >/dev/null || fail "export ($g)"
  if [ "$g" != still ]; then
    grep -q '^fix shake wall move variable' "lig_$g/in.evacuate" || fail "in.evacuate does not move the wall"
    grep -q 'delete_atoms region outside' "lig_$g/in.evacuate" || fail "in.evacuate does not delete what leaves the cube"
    "$bin" evacuate --scene scene.h5 --out "run_$g" --kc 35 --steps $steps --output-every $steps "${shake[@]}" \
      >/dev/null 2>&1 || fail "tpms_dem evacuate ($g g)"
    grep -q '"frequency_hz": 2000' "run_$g/summary.json" || fail "summary.json does not give the vibration"
  fi
  # The script unmodified, but for a dump of the positions at the last step, set before the
  # first run (or the loop of runs).
  sed -i -E "0,/^(run |label segment)/s//dump d powder custom $steps dump.end id x y z\ndump_modify d sort id format \"%d %.17g %.17g %.17g\"\n&/" \
    "lig_$g/in.evacuate"
  (cd "lig_$g" && liggghts -in in.evacuate > log.liggghts 2>&1) || fail "LIGGGHTS on the $g case: $(tail -3 lig_$g/log.liggghts)"
done
/usr/bin/python3 - "$steps" "$(dirname "$(realpath "$0")")" <<'PY' || fail "positions"
import sys
sys.path.insert(0, sys.argv[2])
from final_positions import cases, deviation
liggghts, engine = cases(int(sys.argv[1]))
ok = True
for g, tolerance in (("0.5", 2e-4), ("2", 4e-3)):
    same, still = deviation(engine(g), liggghts(g)), deviation(engine(g), liggghts("still"))
    print(f"{g} g: max |x - x_LIGGGHTS| = {same:.2e} d_p; against LIGGGHTS without the vibration {still:.2e} d_p")
    ok = ok and same < tolerance and still > 1e-2
sys.exit(0 if ok else 1)
PY
[ "$failures" -eq 0 ] && echo "PASS: the exported vibrated case follows tpms_dem"
exit "$failures"
