#!/usr/bin/env bash
# tools/figures.py on a small synthetic run directory: `all` writes valid, non-trivial PNGs;
# a run without summary.json is left out of final.png with a warning; bad input gives a
# one-line error naming the path, exit != 0, and no PNG (nor temporary file) left. The drain-map
# figures: tests/python/test_drain_map_figures.py.
# Usage: figures.sh [path/to/figures.py]   (default: tools/figures.py next to this test)
set -u
here=$(cd "$(dirname "$0")" && pwd)
fig=$(realpath "${1:-$here/../../tools/figures.py}")
py=/usr/bin/python3
source "$(dirname "$(realpath "$0")")/scratch.sh"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# make_run DIR TYPE KC [finished]: a well-formed run directory with made-up numbers.
make_run() {
  "$py" - "$@" <<'EOF' || exit 1
import json, math, os, random, sys
d, typ, kc = sys.argv[1], sys.argv[2], float(sys.argv[3])
finished = len(sys.argv) > 4
at_rest = len(sys.argv) > 4 and sys.argv[4] == "at_rest"
rnd = random.Random(f"{typ} {kc}")
os.makedirs(os.path.join(d, "paper_times"))
L, dp = 1.35e-3, 45e-6
with open(os.path.join(d, "config.toml"), "w") as f:
    f.write(f'# scene: /nowhere/{typ}.h5\n[cell]\ntype = "{typ}"\nsize = "{L}m"\n'
            f'[bed]\ndiameter = "{dp}m"\n[material]\ncohesion_kJ_per_m3 = {kc}\n'
            '[run]\nwall = "particles"\n')
tau = 0.165 / 2737  # t_norm per step
steps = 2737 * 22
rows = []
with open(os.path.join(d, "retention.csv"), "w") as f:
    f.write("step,t_s,t_norm,count,retention_percent,kinetic_energy_J\n")
    for step in range(0, (steps // 2 if at_rest else steps) + 1, 2737):
        t = step * tau
        r = 100.0 * (0.02 + 0.98 * math.exp(-(t / 1.2) ** 2))
        rows.append(r)
        f.write(f"{step},{step * 1e-6:g},{t:.6f},{round(r * 120)},{r:.6f},{1e-9 * math.exp(-t):.9g}\n")
times = [0.165, 0.825, 1.49, 2.15, 2.81, 3.47]
peaks = []
for k, t in enumerate(times, start=1):
    step = round(t / tau)
    peak = 0.2 + 0.1 * k
    peaks.append(peak)
    with open(os.path.join(d, "paper_times", f"slice_{k}.csv"), "w") as f:
        f.write(f"# step={step} t_norm={t:.6f} peak_speed_norm={peak:.9g}\n")
        f.write("id,x_mm,z_mm,vx_norm,vz_norm\n")
        for i in range(400 - 50 * k):
            x, z = rnd.uniform(-0.65, 0.65), rnd.uniform(-0.65, 0.65)
            f.write(f"{i},{x:.6f},{z:.6f},{rnd.gauss(0, 0.02):.6g},{-peak * rnd.random():.6g}\n")
    with open(os.path.join(d, "paper_times", f"histogram_{k}.csv"), "w") as f:
        f.write(f"# step={step} t_norm={t:.6f} contacts={5000 - 500 * k}\n")
        f.write("quantity,bin_lo,bin_hi,count\n")
        f.write("overlap_over_d,-inf,0,0\n")
        for b in range(100):
            f.write(f"overlap_over_d,{b * 0.0005:.6g},{(b + 1) * 0.0005:.6g},"
                    f"{int(4000 * math.exp(-b / (1.0 + 0.3 * k)))}\n")
        f.write(f"overlap_over_d,0.05,inf,{k - 1}\n")
        f.write("force_over_weight,-inf,0.001,3\n")
        for b in range(120):
            lo, hi = 10 ** (-3 + b * 0.05), 10 ** (-3 + (b + 1) * 0.05)
            u = -3 + (b + 0.5) * 0.05
            f.write(f"force_over_weight,{lo:.6g},{hi:.6g},{int(900 * math.exp(-(u - 0.7) ** 2))}\n")
        f.write("force_over_weight,1000,inf,0\n")
if finished:
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump({"type": typ, "cell_size_m": L, "shell": "levelset", "kept_side": "A",
                   "wall": "particles", "cohesion_kJ_per_m3": kc, "steps": steps,
                   "t_norm_end": (steps // 2 if at_rest else steps) * tau, "trapped_initial": 12000,
                   "t_norm_requested_end": steps * tau, "stopped_at_rest": at_rest,
                   "trapped_final": round(rows[-1] * 120), "final_retention_percent": rows[-1],
                   "wall_time_s": 1.0, "particle_steps_per_s": 1e6,
                   "paper_times_t_norm": times, "peak_speed_norm": peaks}, f, indent=2)
EOF
}

make_run runs/p_kc0 schwarz_p 0 finished
make_run runs/g_kc35 gyroid 35 finished
make_run runs/g_running gyroid 0            # no summary.json: an unfinished run
make_run runs/p_rest schwarz_p 35 at_rest   # ended at rest half way, retention held

# is_png FILE: exists, PNG signature, over 10 kB.
is_png() {
  [ -f "$1" ] || { fail "$1 not written"; return; }
  [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "$1 is not a PNG"
  [ "$(stat -c %s "$1")" -gt 10000 ] || fail "$1 is only $(stat -c %s "$1") bytes"
}

# One run: retention, histograms, slices, and no final.png.
out=$("$py" "$fig" all runs/p_kc0 --out-dir figs1 2>err) || fail "all runs/p_kc0 -> rc=$?: $(cat err)"
for f in retention histograms slices; do is_png "figs1/$f.png"; done
[ ! -e figs1/final.png ] || fail "all with one run wrote final.png"
[ "$(grep -c '\.png$' <<<"$out")" -eq 3 ] || fail "all did not print its 3 paths: $out"

# Several runs: final.png too (the unfinished run left out with a warning), per-run figures.
"$py" "$fig" all runs/p_kc0 runs/g_running --out-dir figs2 >/dev/null 2>err ||
  fail "all with two runs -> rc=$?: $(cat err)"
for f in retention final p_kc0_histograms p_kc0_slices g_running_histograms g_running_slices; do
  is_png "figs2/$f.png"
done
grep -q "runs/g_running" err || fail "no warning about the unfinished run: $(cat err)"

# The single commands' options (histograms and slices ran through `all` above).
"$py" "$fig" retention runs/p_kc0 runs/g_kc35 --labels a b --logy --out figs3/r.png >/dev/null 2>err ||
  fail "retention -> $(cat err)"
is_png figs3/r.png
"$py" "$fig" final runs/p_kc0 runs/g_kc35 --paper --out figs3/f.png >/dev/null 2>err ||
  fail "final -> $(cat err)"
is_png figs3/f.png
"$py" "$fig" chart runs/p_kc0 runs/g_kc35 runs/g_running --paper --out figs3/c.png >/dev/null 2>err ||
  fail "chart -> $(cat err)"
is_png figs3/c.png
grep -q "runs/g_running.*skipped" err || fail "chart: no warning about the unfinished run: $(cat err)"
# The study's curves overlaid, and a run that ended at rest (its value held to the end).
"$py" "$fig" retention runs/p_kc0 runs/p_rest --paper --out figs3/rp.png >/dev/null 2>err ||
  fail "retention --paper -> $(cat err)"
is_png figs3/rp.png
printf 't_norm,a,b\n0,100,\n1,50,60\n2,20,30\n' > curves.csv
"$py" "$fig" retention runs/p_kc0 --curve "a table=curves.csv:a" --curve "b=curves.csv:b" --out figs3/rc.png >/dev/null 2>err ||
  fail "retention --curve -> $(cat err)"
is_png figs3/rc.png
"$py" - "$fig" <<'EOF' || fail "figures.py's reading of lengths or of the at-rest summary"
import importlib.util, sys
sys.dont_write_bytecode = True  # no __pycache__ beside figures.py
spec = importlib.util.spec_from_file_location("figures", sys.argv[1])
figures = importlib.util.module_from_spec(spec)
spec.loader.exec_module(figures)
# A bare number is millimetres, as scene configs read it.
assert abs(figures.parse_length_m(1.35, "x") - 1.35e-3) < 1e-15
assert abs(figures.parse_length_m("1.35", "x") - 1.35e-3) < 1e-15
assert abs(figures.parse_length_m("45um", "x") - 45e-6) < 1e-18
rest, done = figures.Run("runs/p_rest"), figures.Run("runs/p_kc0")
assert rest.rest_hold is not None and rest.rest_hold[1] > rest.t_norm[-1], rest.rest_hold
assert done.rest_hold is None
t, r = figures.study_curve(done)
assert t[0] == 0 and r[0] == 100 and len(t) == 51, (len(t), r[:2])
EOF

# drain-map and drain-map-orientations on a made-up `tpms_dem drain-map` directory, and their bad input.
"$py" "$here/../python/test_drain_map_figures.py" "$(dirname "$fig")" > drain_map.log 2>&1 ||
  fail "test_drain_map_figures.py: $(tail -20 drain_map.log)"

# Bad input. expect_error <text the one-line message must hold> <args...>; writes under bad/.
mkdir -p bad notarun
expect_error() {
  local needle="$1"; shift
  local err rc lines
  err=$("$py" "$fig" "$@" 2>&1 >/dev/null); rc=$?
  lines=$(printf '%s\n' "$err" | grep -c .)
  if [ "$rc" -eq 0 ] || [ "$lines" -ne 1 ] || ! grep -qF -- "$needle" <<<"$err"; then
    fail "figures.py $* -> rc=$rc, message: $err"
  fi
  if [ -n "$(find bad -type f | head -1)" ]; then
    fail "figures.py $* left: $(find bad -type f)"; rm -rf bad/*
  fi
}
expect_error "--curve 'x=curves.csv:c': 'curves.csv' has no t_norm or no 'c' column" retention runs/p_kc0 --curve x=curves.csv:c --out bad/r.png
expect_error "expected LABEL=FILE.csv:COLUMN" retention runs/p_kc0 --curve curves.csv --out bad/r.png
cp -r runs/p_kc0 broken_slice && printf '1,2,3\n' >>broken_slice/paper_times/slice_4.csv
cp -r runs/p_kc0 broken_hist && sed -i '5s/.*/overlap_over_d,0.001,0.0015,many/' broken_hist/paper_times/histogram_2.csv
cp -r runs/p_kc0 broken_ret && sed -i '3s/.*/0,0,0.1,oops,1/' broken_ret/retention.csv
cp -r runs/p_kc0 bad_json && printf '{"type": ' >bad_json/summary.json
cp -r runs/p_kc0 no_paper && rm -r no_paper/paper_times
cp -r runs/p_kc0 bad_cells && printf 'step,t_norm,cell_0_0_0,cell_1_0_0\n0,0,100,100\n300,0.1,99,what\n' >bad_cells/retention_cells.csv

expect_error "runs/nowhere" all runs/nowhere --out-dir bad
expect_error "does not exist" retention runs/nowhere --out bad/r.png
expect_error "notarun" all notarun --out-dir bad
expect_error "broken_slice/paper_times/slice_4.csv" all broken_slice --out-dir bad
expect_error "broken_slice/paper_times/slice_4.csv" all runs/p_kc0 broken_slice --out-dir bad
expect_error "broken_hist/paper_times/histogram_2.csv" histograms broken_hist --out bad/h.png
expect_error "broken_ret/retention.csv" retention runs/p_kc0 broken_ret --out bad/r.png
expect_error "bad_json/summary.json" final runs/p_kc0 bad_json --out bad/f.png
expect_error "no_paper" slices no_paper --out bad/s.png
expect_error "runs/g_running" final runs/g_running --out bad/f.png
expect_error "no finished run" chart runs/g_running --out bad/c.png
expect_error "has no retention_cells.csv" cells runs/p_kc0 --out bad/c.png
expect_error "bad_cells/retention_cells.csv" cells bad_cells --out bad/c.png
expect_error "bad_cells/retention_cells.csv" all bad_cells --out-dir bad
expect_error "--labels" retention runs/p_kc0 runs/g_kc35 --labels one --out bad/r.png

[ "$failures" -eq 0 ] && echo "figures: all checks passed"
exit $((failures > 0))
