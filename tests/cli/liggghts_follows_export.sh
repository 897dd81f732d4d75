#!/usr/bin/env bash
# The exported LIGGGHTS case is the scene tpms_dem runs, with the Coulomb cap of the scene:
# a cohesive small cell (k_c = 35 kJ/m^3) with each cap, exported and run in LIGGGHTS 3.8.0
# for 1000 steps, ends where `tpms_dem evacuate` ends (every sphere within 1e-6 d_p), and
# LIGGGHTS run on the case of the other cap does not (so the keyword is what makes them agree).
set -u
source "$(dirname "$(realpath "$0")")/liggghts_scene.sh"
steps=1000
for cap in repulsive net; do
  "$bin" export --liggghts --scene scene.h5 --out "lig_$cap" --kc 35 --coulomb-cap "$cap" --steps $steps \
    --output-every $steps >/dev/null || fail "export ($cap)"
  line=$(grep '^pair_style' "lig_$cap/in.evacuate")
  if [ "$cap" = net ]; then want="cohesion sjkr tangential_reduce on"; else want="cohesion sjkr"; fi
  case "$line" in
    *"$want") ;;
    *) fail "$cap cap: in.evacuate has '$line', expected it to end in '$want'" ;;
  esac
  # The script unmodified, but for a dump of the positions at the last step.
  sed -i "s|^run |dump d powder custom $steps dump.end id x y z\ndump_modify d sort id format \"%d %.17g %.17g %.17g\"\nrun |" \
    "lig_$cap/in.evacuate"
  (cd "lig_$cap" && liggghts -in in.evacuate > log.liggghts 2>&1) || fail "LIGGGHTS on the $cap case: $(tail -3 lig_$cap/log.liggghts)"
  "$bin" evacuate --scene scene.h5 --out "run_$cap" --kc 35 --coulomb-cap "$cap" --steps $steps \
    --output-every $steps >/dev/null 2>&1 || fail "tpms_dem evacuate ($cap)"
  grep -q "\"coulomb_cap\": \"$cap\"" "run_$cap/summary.json" || fail "summary.json does not give the $cap cap"
  grep -q "^coulomb_cap = \"$cap\"" "run_$cap/config.toml" || fail "config.toml does not give the $cap cap"
done
/usr/bin/python3 - "$steps" "$(dirname "$(realpath "$0")")" <<'PY' || fail "positions"
import sys
sys.path.insert(0, sys.argv[2])
from final_positions import cases, deviation
liggghts, engine = cases(int(sys.argv[1]))
ok = True
for cap, other in (("repulsive", "net"), ("net", "repulsive")):
    same, crossed = deviation(engine(cap), liggghts(cap)), deviation(engine(cap), liggghts(other))
    print(f"{cap} cap: max |x - x_LIGGGHTS| = {same:.2e} d_p; against LIGGGHTS with the {other} cap {crossed:.2e} d_p")
    ok = ok and same < 1e-6 and crossed > 1e-4
sys.exit(0 if ok else 1)
PY
[ "$failures" -eq 0 ] && echo "PASS: the exported case follows tpms_dem with either Coulomb cap"
exit "$failures"
