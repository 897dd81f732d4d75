#!/usr/bin/env bash
# sweep with cell sizes as an axis: --sizes 12,16 packs a scene per size, runs to the same t*
# (steps and outputs scaled by sqrt(L'/L), also when --steps and --output-every are given), writes
# sweep.csv with the sizes; run again it reuses the finished runs and resumes a stopped one;
# a second sweep with other settings, bad sizes, a size or k_c given twice and a scene of
# another array are refused in one line; --fit-shell gives a size too small for the shell the
# thickest shell it allows.
set -u
bin=$(realpath "$1"); good=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/expect_error.sh"
source "$(dirname "$(realpath "$0")")/scratch.sh"
"$bin" sweep --config "$good" --types p --sizes 12,16 --kc 0 --jobs 2 --out sw > sweep1.log 2>&1 || fail "sweep: $(tail -3 sweep1.log)"
# Printed once: what the sweep printed before it started its runs is not printed again by them.
[ "$(grep -c '^sweep: 2 runs' sweep1.log)" = 1 ] && [ "$(grep -c '^carved:' sweep1.log)" = 2 ] ||
  fail "sweep's output repeated: $(cat sweep1.log)"
/usr/bin/python3 - <<'PY' || fail "the sized runs"
import csv, json, tomllib
rows = list(csv.DictReader(open("sw/sweep.csv")))
assert [(r["type"], r["size_dp"], r["kc_kJ_per_m3"]) for r in rows] == [("schwarz_p", "12", "0"), ("schwarz_p", "16", "0")], rows
ends = []
for r, L, steps, every in ((rows[0], 0.54e-3, 2598, 260), (rows[1], 0.72e-3, 3000, 300)):
    s = json.load(open(f"{r['run_dir']}/summary.json"))
    c = tomllib.load(open(f"{r['run_dir']}/config.toml", "rb"))
    assert abs(s["cell_size_m"] - L) < 1e-12 and c["run"]["steps"] == steps and c["run"]["output_every"] == every, (s["cell_size_m"], c["run"])
    assert abs(float(c["cell"]["thickness"].rstrip("m")) - 90e-6) < 1e-12, c["cell"]
    ends.append(s["t_norm_requested_end"])
assert abs(ends[0] - ends[1]) < 1e-3, ends
print(f"PASS: L = 12 and 16 d_p run to the same t* ({ends[0]:.4f} / {ends[1]:.4f})")
PY
before=$(stat -c %.9Y sw/schwarz_p_L12_kc0/summary.json)
# A stopped run (SIGINT: checkpoint, no summary.json) for the second sweep to resume.
"$bin" evacuate --scene sw/schwarz_p_L12.h5 --out sw/schwarz_p_L12_kc35 --kc 35 --threads 1 > stop.log 2>&1 &
pid=$!
for _ in $(seq 1 1000); do
  [ -f sw/schwarz_p_L12_kc35/retention.csv ] && [ "$(wc -l < sw/schwarz_p_L12_kc35/retention.csv)" -ge 3 ] && break
  sleep 0.01
done
kill -INT "$pid"; wait "$pid" 2>/dev/null
[ -f sw/schwarz_p_L12_kc35/checkpoint.bin ] && [ ! -f sw/schwarz_p_L12_kc35/summary.json ] || fail "no stopped run to resume"
"$bin" sweep --config "$good" --types p --sizes 12,16 --kc 0,35 --jobs 2 --out sw > sweep2.log 2>&1 || fail "second sweep: $(tail -3 sweep2.log)"
grep -q "reused .*schwarz_p_L12_kc0 (finished)" sweep2.log && grep -q "reused .*schwarz_p_L16_kc0 (finished)" sweep2.log ||
  fail "finished runs not reused: $(cat sweep2.log)"
grep -q "resumed .*schwarz_p_L12_kc35" sweep2.log && grep -q "started .*schwarz_p_L16_kc35" sweep2.log ||
  fail "stopped run not resumed: $(cat sweep2.log)"
[ "$(stat -c %.9Y sw/schwarz_p_L12_kc0/summary.json)" = "$before" ] || fail "a finished run was run again"
[ -f sw/schwarz_p_L12_kc35/summary.json ] && [ "$(grep -c '^schwarz_p' sw/sweep.csv)" = 4 ] || fail "sweep.csv: $(cat sw/sweep.csv)"
[ "$failures" -eq 0 ] && echo "PASS: the second sweep reused 2 finished runs, resumed 1, started 1"

expect_error "was made from another scene or with other settings than this sweep's" sweep --config "$good" --types p --sizes 12,16 --kc 0 --steps 500 --out sw
expect_error "--sizes list: '12' is given twice" sweep --config "$good" --types p --sizes 12,16,12 --kc 0 --out sw
expect_error "gives a k_c twice" sweep --config "$good" --types p --kc 0,35,0 --out sw
expect_error "--sizes 10: thickness 0.09 mm is too large for a 0.45 mm cell" sweep --config "$good" --types p --sizes 10 --kc 0 --out sw
# --fit-shell: that size gets the thickest shell it allows, L/6 = 0.075 mm, and says so; 12 d_p keeps 0.09 mm.
"$bin" sweep --config "$good" --types p --sizes 10,12 --fit-shell --kc 0 --steps 300 --out sw4 > sweep6.log 2>&1 ||
  fail "sweep --fit-shell: $(tail -3 sweep6.log)"
[ "$(grep -c '^sweep: L = 10 d_p takes a shell of at most L/6 = 1.667 d_p: its shell is that, not 2 d_p$' sweep6.log)" = 1 ] &&
  ! grep -q "L = 12 d_p takes" sweep6.log || fail "--fit-shell did not say what it did: $(cat sweep6.log)"
/usr/bin/python3 - <<'PY' || fail "--fit-shell thickness"
import tomllib
for L, t in ((10, 75e-6), (12, 90e-6)):
    c = tomllib.load(open(f"sw4/schwarz_p_L{L}_kc0/config.toml", "rb"))["cell"]
    assert abs(float(c["thickness"].rstrip("m")) - t) < 1e-12, (L, c)
PY
expect_error "--sizes list: 'big' is not a cell edge" sweep --config "$good" --types p --sizes 12,big --kc 0 --out sw
expect_error "exists with another [cell] or [bed]" sweep --config "$good" --types p --sizes 12 --cells 2x1x1 --kc 0 --out sw
# A vibration given by its peak acceleration: the second sweep reuses the run as well.
vib=(--vibration-frequency 2000 --vibration-peak-acceleration 1)
"$bin" sweep --config "$good" --types p --sizes 12 --kc 0 "${vib[@]}" --out sw3 > sweep4.log 2>&1 || fail "vibrated sweep: $(tail -3 sweep4.log)"
"$bin" sweep --config "$good" --types p --sizes 12 --kc 0 "${vib[@]}" --out sw3 > sweep5.log 2>&1 || fail "second vibrated sweep: $(tail -3 sweep5.log)"
grep -q "reused .*schwarz_p_L12_kc0 (finished)" sweep5.log || fail "the vibrated run not reused: $(cat sweep5.log)"
# --steps and --output-every are for the config's cell and scaled for the others.
"$bin" sweep --config "$good" --types p --sizes 12,16 --kc 0 --steps 600 --output-every 200 --out sw2 > sweep3.log 2>&1 ||
  fail "sweep with --steps: $(tail -3 sweep3.log)"
/usr/bin/python3 - <<'PY' || fail "--steps with --sizes"
import tomllib
for L, steps, every in ((12, 520, 173), (16, 600, 200)):
    r = tomllib.load(open(f"sw2/schwarz_p_L{L}_kc0/config.toml", "rb"))["run"]
    assert (r["steps"], r["output_every"]) == (steps, every), (L, r)
PY
# Packing seeds and realizations combined: a scene and a run per seed, each an ensemble of two;
# sweep_band.csv is the order statistics of every draw of a point (PHYSICS.md §11).
"$bin" sweep --config "$good" --types p --kc 0,20 --seeds 1,2 --realizations 2 --steps 600 --out sw5 > sweep7.log 2>&1 ||
  fail "sweep --seeds --realizations: $(tail -3 sweep7.log)"
/usr/bin/python3 - <<'PY' || fail "sweep --seeds --realizations tables"
import csv, json, statistics
rows = list(csv.DictReader(open("sw5/sweep.csv")))
assert [(r["seed"], r["kc_kJ_per_m3"]) for r in rows] == [("1", "0"), ("1", "20"), ("2", "0"), ("2", "20")], rows
for r in rows:
    assert r["realizations"] == "2" and r["run_dir"].endswith(f"_seed{r['seed']}_kc{r['kc_kJ_per_m3']}"), r
for b in csv.DictReader(open("sw5/sweep_band.csv")):
    draws = sorted(v for r in rows if r["kc_kJ_per_m3"] == b["kc_kJ_per_m3"] for v in
                   json.load(open(f"{r['run_dir']}/summary.json"))["realization_final_retention_percent"])
    assert b["draws"] == "4" and abs(float(b["median_percent"]) - statistics.median(draws)) < 1e-6, (b, draws)
    assert abs(float(b["min_percent"]) - draws[0]) < 1e-6 and abs(float(b["max_percent"]) - draws[-1]) < 1e-6, b
PY
"$bin" sweep --config "$good" --types p --kc 0,20 --seeds 1,2 --realizations 2 --steps 600 --out sw5 > sweep8.log 2>&1 ||
  fail "second sweep --seeds: $(tail -3 sweep8.log)"
[ "$(grep -c '^reused .*(finished)' sweep8.log)" = 4 ] || fail "the seeds' ensembles not reused: $(cat sweep8.log)"
expect_error "--seeds and --set bed.seed both give the bed's seed" sweep --config "$good" --types p --kc 0 --seeds 1,2 --set bed.seed=3 --out sw
expect_error "--seeds list: '1' is given twice" sweep --config "$good" --types p --kc 0 --seeds 1,1 --out sw
[ "$failures" -eq 0 ] && echo "PASS: sweep with sizes"
exit "$failures"
