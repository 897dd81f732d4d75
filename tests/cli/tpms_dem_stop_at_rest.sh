#!/usr/bin/env bash
# A run that comes to rest ends there: the small cell at k_c = 45 kJ/m^3 jams within
# t/sqrt(2L/g) = 0.5 and its kinetic energy decays; the run stops once no sphere has left for
# t* 0.5 and the energy stays low (PHYSICS.md section 5.6), says so in summary.json, and holds its
# retention. The same run with --stop-at-rest false goes to the end with the same rows up to
# that point, and `tpms_dem rest-check` on it finds the same point and nothing lost after it;
# rest-check on a directory that is not a run, or has no config, is a one-line error.
set -u
bin=$(realpath "$1"); good=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/expect_error.sh"
source "$(dirname "$(realpath "$0")")/scratch.sh"
"$bin" pack --config "$good" --out scene.h5 >/dev/null || { echo "FAIL: cannot pack the good config"; exit 1; }
run=(evacuate --scene scene.h5 --kc 45 --steps 40000 --output-every 1000 --threads 1)
"$bin" "${run[@]}" --out rest > rest.log 2>&1 || fail "the run at rest: $(tail -2 rest.log)"
"$bin" "${run[@]}" --out full --stop-at-rest false > full.log 2>&1 || fail "the run to the end: $(tail -2 full.log)"
grep -q "tpms_dem: at rest at step" rest.log || fail "the run at rest did not say so: $(tail -3 rest.log)"
/usr/bin/python3 - <<'PY' || fail "summaries and rows"
import json
rest, full = json.load(open("rest/summary.json")), json.load(open("full/summary.json"))
assert rest["stopped_at_rest"] is True and full["stopped_at_rest"] is False, (rest["stopped_at_rest"], full["stopped_at_rest"])
assert rest["t_norm_end"] < rest["t_norm_requested_end"] - 0.05, (rest["t_norm_end"], rest["t_norm_requested_end"])
assert abs(full["t_norm_end"] - full["t_norm_requested_end"]) < 1e-9
a, b = open("rest/retention.csv").read().splitlines(), open("full/retention.csv").read().splitlines()
assert b[:len(a)] == a, "the run that stopped is not the first part of the one that went on"
assert len(b) > len(a)
print(f"at rest at t* = {rest['t_norm_end']:.3f} of {rest['t_norm_requested_end']:.3f}, "
      f"{rest['final_retention_percent']:.3f} %; to the end {full['final_retention_percent']:.3f} %")
PY
check=$("$bin" rest-check full | tail -1)
want_t=$(/usr/bin/python3 -c "import json; print(f\"{json.load(open('rest/summary.json'))['t_norm_end']:.3f}\")")
read -r _ t _ _ lost _ <<<"$check"
[ "$t" = "$want_t" ] || fail "rest-check finds t* $t, the run stopped at $want_t ($check)"
[ "$lost" = "0.0000" ] || fail "rest-check: the run lost $lost pp after the rest point ($check)"
expect_error "it ended at rest (run.stop_at_rest), so nothing more would happen" evacuate --resume rest --steps 50000
expect_error "stop-at-rest = maybe" evacuate --scene scene.h5 --out bad --stop-at-rest maybe
expect_error "nowhere/retention.csv' is not a retention.csv" rest-check full nowhere
mkdir -p noconfig && cp full/retention.csv noconfig/
expect_error "noconfig/config.toml" rest-check noconfig
[ "$failures" -eq 0 ] && echo "PASS: the run at rest ends there, and rest-check agrees"
exit "$failures"
