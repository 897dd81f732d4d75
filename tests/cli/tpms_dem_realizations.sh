#!/usr/bin/env bash
# evacuate --realizations N (PHYSICS.md §11): realization 1 is the plain run, bit for bit; the
# realizations are the same bits on 1 and 2 threads and after kill -9, SIGINT and resume (of the
# ensemble, or of one realization alone); retention_band.csv is the order statistics of the
# realizations' curves; a finished ensemble is taken further with --steps; bad N is refused.
set -euo pipefail
bin=$(realpath "$1"); config=$(realpath "$2")
here=$(dirname "$(realpath "$0")")
source "$here/scratch.sh"
source "$here/expect_error.sh"
"$bin" pack --config "$config" --out scene.h5 >/dev/null
steps=6000
run() { "$bin" evacuate --scene scene.h5 --kc 20 --steps $steps "$@" >/dev/null 2>&1; }
same() {  # same DIR_A DIR_B: every realization's retention files and the band are the same bytes
  for f in "$1"/realization_*/retention.csv "$1"/realization_*/retention_cells.csv "$1"/retention_band.csv; do
    cmp -s "$f" "$2/${f#"$1"/}" || fail "$2/${f#"$1"/} differs from $f"
  done
}

run --out plain --threads 2
run --out one --threads 2 --realizations 1
cmp -s plain/retention.csv one/retention.csv || fail "--realizations 1 changed retention.csv"
[ ! -e one/realization_1 ] && [ ! -e one/retention_band.csv ] || fail "--realizations 1 made an ensemble"

run --out ens --threads 2 --realizations 3
cmp -s plain/retention.csv ens/realization_1/retention.csv || fail "realization 1 is not the plain run"
cmp -s ens/realization_1/retention.csv ens/realization_3/retention.csv && fail "realizations 1 and 3 are the same run"
grep -q "time_step = 1.0000001999999998e-06" ens/realization_3/config.toml || fail "realization 3's time step"
run --out ens1 --threads 1 --realizations 3
same ens ens1
echo "PASS: realization 1 is the plain run; 3 realizations on 1 and 2 threads are the same bits"
# The SDF wall, built once and sampled by two realizations at once.
"$bin" evacuate --scene scene.h5 --kc 20 --steps 3000 --wall sdf --out sdf_plain --threads 1 >/dev/null 2>&1
"$bin" evacuate --scene scene.h5 --kc 20 --steps 3000 --wall sdf --out sdf_ens --threads 2 --realizations 2 >/dev/null 2>&1
cmp -s sdf_plain/retention.csv sdf_ens/realization_1/retention.csv || fail "realization 1 of an SDF-wall ensemble"
echo "PASS: an SDF-wall ensemble shares its wall: realization 1 is the plain run"

# The band against a direct computation of the order statistics (linear between them).
python3 - ens <<'PY' || fail "retention_band.csv is not the realizations' order statistics"
import csv, json, sys
d = sys.argv[1]
curves = [list(csv.DictReader(open(f"{d}/realization_{i}/retention.csv"))) for i in (1, 2, 3)]
band = list(csv.DictReader(open(f"{d}/retention_band.csv")))
assert len(band) == max(len(c) for c in curves)
def q(v, p):
    v = sorted(v); h = (len(v) - 1) * p; lo = int(h)
    return v[lo] if lo + 1 >= len(v) else v[lo] + (h - lo) * (v[lo + 1] - v[lo])
for k, row in enumerate(band):
    v = [float(c[min(k, len(c) - 1)]["retention_percent"]) for c in curves]
    for col, p in (("min_percent", 0), ("q1_percent", .25), ("median_percent", .5), ("q3_percent", .75), ("max_percent", 1)):
        assert abs(float(row[col]) - q(v, p)) < 2e-6, (k, col, row[col], q(v, p))
s = json.load(open(f"{d}/summary.json"))
finals = [json.load(open(f"{d}/realization_{i}/summary.json"))["final_retention_percent"] for i in (1, 2, 3)]
assert s["realization_final_retention_percent"] == finals
assert s["final_retention_percent"] == sorted(finals)[1] == s["final_retention_band_percent"]["median"]
assert s["realizations"] == 3 and "trapped_final" not in s
print("PASS: retention_band.csv and summary.json are the order statistics of", len(band), "outputs")
PY

# The Python readers and figures take an ensemble as one run: the band's median, the band, the draws.
/usr/bin/python3 - ens "$here/../../tools" <<'PY' || fail "tpms_runs.RunDir of an ensemble"
import sys
sys.path.insert(0, sys.argv[2])
import csv, tpms_runs
r = tpms_runs.RunDir(sys.argv[1])
band = list(csv.DictReader(open(f"{sys.argv[1]}/retention_band.csv")))
assert r.band is not None and r.band.realizations == 3 and len(r.t_norm) == len(band)
assert abs(r.retention.percent[-1] - float(band[-1]["median_percent"])) < 1e-9
assert abs(r.band.hi[-1] - float(band[-1]["max_percent"])) < 1e-9 and len(r.final_draws()) == 3
assert r.final_retention() == sorted(r.final_draws())[1]
each = [tpms_runs.RunDir(f"{sys.argv[1]}/realization_{i}").cells for i in (1, 2, 3)]
assert abs(r.cells.percent[-1][0] - sorted(c.percent[-1][0] for c in each)[1]) < 1e-9  # the cells' median
PY
for fig in retention chart cells; do
  runs="ens plain"; [ $fig = cells ] && runs=ens
  /usr/bin/python3 "$here/../../tools/figures.py" $fig $runs --out $fig.png >/dev/null 2>&1 && [ -s $fig.png ] ||
    fail "figures.py $fig of an ensemble"
done

# rest-check reads an ensemble realization by realization, then as a band.
out=$("$bin" rest-check ens)
[ "$(grep -c '^ens/realization_[123] ' <<<"$out")" = 3 ] && grep -q "^ens: " <<<"$out" || fail "rest-check of an ensemble: $out"

# Killed without warning part-way, then resumed: the same bits as the uninterrupted ensemble.
"$bin" evacuate --scene scene.h5 --kc 20 --steps $steps --out cut --threads 2 --realizations 3 \
  --checkpoint-every 0.2 >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 1000); do
  [ -f cut/realization_2/checkpoint.state ] && [ "$(wc -l < cut/realization_2/retention.csv)" -ge 6 ] && break
  sleep 0.02
done
kill -9 "$pid" 2>/dev/null || fail "the ensemble ended before it could be killed"
wait "$pid" 2>/dev/null || true
[ ! -f cut/summary.json ] || fail "the killed ensemble completed"
"$bin" evacuate --resume cut --threads 1 >/dev/null 2>&1 || fail "resume of the killed ensemble"
same ens cut
echo "PASS: killed with -9 and resumed: the same bits"

# SIGINT: every running realization checkpoints, exit 130; one realization resumed alone, then
# the ensemble.
"$bin" evacuate --scene scene.h5 --kc 20 --steps $steps --out int --threads 2 --realizations 3 >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 1000); do
  [ -f int/realization_2/retention.csv ] && [ "$(wc -l < int/realization_2/retention.csv)" -ge 6 ] && break
  sleep 0.02
done
kill -INT "$pid"
rc=0; wait "$pid" || rc=$?
[ "$rc" -eq 130 ] || fail "SIGINT: exit $rc, not 130"
[ -f int/realization_1/checkpoint.bin ] && [ -f int/realization_2/checkpoint.bin ] || fail "SIGINT left no checkpoints"
"$bin" evacuate --resume int/realization_2 --threads 2 >/dev/null 2>&1 || fail "resume of one realization"
"$bin" evacuate --resume int --threads 2 >/dev/null 2>&1 || fail "resume of the interrupted ensemble"
same ens int
echo "PASS: SIGINT, one realization resumed alone, then the ensemble: the same bits"

# A finished ensemble of 3000 steps taken on to 6000: the ensemble of 6000.
"$bin" evacuate --scene scene.h5 --kc 20 --steps 3000 --out short --threads 2 --realizations 3 >/dev/null 2>&1
"$bin" evacuate --resume short --steps $steps --threads 2 >/dev/null 2>&1 || fail "--steps on an ensemble"
same ens short
grep -q "\"steps\": $steps" short/summary.json || fail "summary.json of the ensemble taken further"
echo "PASS: an ensemble taken further with --steps is the longer ensemble"

# Packing realizations: pack --seeds writes one scene per seed, each the scene of --seed.
"$bin" pack --config "$config" --seeds 2,3 --out beds.h5 >/dev/null
"$bin" pack --config "$config" --seed 3 --out bed3.h5 >/dev/null
/usr/bin/python3 - <<'PY' || fail "pack --seeds 2,3: beds_seed3.h5 is not the bed of --seed 3, or seed 2's is the same"
import h5py, numpy as np
x = {n: h5py.File(n, "r")["particles/x"][()] for n in ("bed3.h5", "beds_seed3.h5", "beds_seed2.h5")}
assert np.array_equal(x["bed3.h5"], x["beds_seed3.h5"])
assert x["beds_seed2.h5"].shape != x["bed3.h5"].shape or not np.array_equal(x["beds_seed2.h5"], x["bed3.h5"])
PY

set +e  # expect_error runs commands that fail
for n in 0 -1 257; do
  expect_error "--realizations $n is not allowed (run.realizations = $n; allowed: >= 1 and <= 256)" \
    evacuate --scene scene.h5 --out bad --realizations "$n"
done
expect_error "Could not convert: --realizations = two" evacuate --scene scene.h5 --out bad --realizations two
expect_error "the ensemble is complete" evacuate --resume ens
expect_error "--seeds and --seed both give the bed's seed" pack --config "$config" --seeds 1,2 --seed 3 --out x.h5
[ "$failures" -eq 0 ] || exit 1
echo "PASS: bad N refused in one line, nothing left behind"
