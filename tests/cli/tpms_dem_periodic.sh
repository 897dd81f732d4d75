#!/usr/bin/env bash
# A periodic column through the pipeline (docs/DESIGN.md "Periodic boundaries"): pack --cells
# 1x1x2 --periodic xy records the axes in the scene, evacuate runs the periodic kernel with
# frozen-particle and SDF walls, 1 and 2 threads give the same bits, every snapshot lies in the
# box along x and y, powder leaves only through the open z faces, a run killed with kill -9 and
# resumed gives the same files, and bad axes or a periodic part are refused in one line.
set -euo pipefail
bin=$(realpath "$1"); config=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/kill_mid_run.sh"
source "$(dirname "$(realpath "$0")")/scratch.sh"
py=/usr/bin/python3
"$bin" pack --config "$config" --cells 1x1x2 --periodic xy --out column.h5 >/dev/null
$py - <<'PY'
import h5py
toml = h5py.File("column.h5", "r").attrs["config_toml"]
toml = toml.decode() if isinstance(toml, bytes) else toml
assert 'periodic = "xy"' in toml, toml
PY

"$bin" evacuate --scene column.h5 --out t1 --threads 1 --steps 3000 >/dev/null 2>&1
"$bin" evacuate --scene column.h5 --out t2 --threads 2 --steps 3000 >/dev/null 2>&1
for f in retention.csv retention_cells.csv; do
  cmp -s t1/$f t2/$f || { echo "FAIL: $f differs between 1 and 2 threads"; diff t1/$f t2/$f | head; exit 1; }
done
grep -q '"kernel": "hertz/history (particles only), periodic"' t1/summary.json || { echo "FAIL: kernel"; grep kernel t1/summary.json; exit 1; }
echo "PASS: a periodic column gives the same files on 1 and 2 threads, with the periodic kernel"

"$bin" evacuate --scene column.h5 --out sdf --threads 2 --steps 3000 --wall sdf >/dev/null 2>&1
grep -q '"kernel": "hertz/history + wall fields, periodic"' sdf/summary.json || { echo "FAIL: sdf kernel"; exit 1; }

# Every sphere of every snapshot in the box along x and y; those that left were last seen
# near a z face (they left through it), never in the middle of the column.
$py - <<'PY'
import glob, h5py, json
import numpy as np
a, L = 0.36e-3, 0.72e-3
for run in ("t1", "sdf"):
    s = json.load(open(f"{run}/summary.json"))
    assert s["trapped_final"] < s["trapped_initial"], (run, "nothing drained")
    snaps = sorted(glob.glob(f"{run}/snapshots/step_*.h5"))
    assert len(snaps) >= 2, snaps
    last = {}
    for name in snaps:
        with h5py.File(name, "r") as f:
            x = f["x"][:].reshape(-1, 3)
            ids = f["id"][:]
        assert (x[:, :2] >= -a).all() and (x[:, :2] < -a + L).all(), (run, name, x[:, :2].min(), x[:, :2].max())
        gone = set(last) - set(ids.tolist())
        for i in gone:
            z = last[i][2]
            # One output interval (300 steps) moves a sphere well under a quarter of the column.
            assert z < -a + 0.25 * 2 * L or z > -a + 0.75 * 2 * L, (run, i, last[i])
        last = dict(zip(ids.tolist(), x))
    print(f"{run}: {s['trapped_initial']} -> {s['trapped_final']} trapped, every snapshot in the box along x and y")
PY

# Killed without warning part-way, resumed on one thread: the same files.
steps=9000
"$bin" evacuate --scene column.h5 --out whole --threads 1 --steps $steps >/dev/null 2>&1
"$bin" evacuate --scene column.h5 --out cut --threads 2 --steps $steps --checkpoint-every 0.2 >/dev/null 2>&1 &
pid=$!
kill_mid_run "$pid" cut 10
echo "killed after step $(tail -n 1 cut/retention.csv | cut -d, -f1) of $steps"
"$bin" evacuate --resume cut --threads 1 >/dev/null 2>&1
for f in retention.csv retention_cells.csv; do
  cmp -s whole/$f cut/$f || { echo "FAIL: $f differs after resume"; diff whole/$f cut/$f | head; exit 1; }
done
echo "PASS: a periodic run killed and resumed gives the same files"

fails() {  # fails EXPECTED_TEXT COMMAND...: the command fails in one line that contains the text, no output left
  local expected=$1; shift
  local err
  err=$("$@" 2>&1 >/dev/null) && { echo "FAIL: accepted: $*"; exit 1; }
  [ "$(wc -l <<<"$err")" -eq 1 ] || { echo "FAIL: more than one line: $err"; exit 1; }
  grep -qF -- "$expected" <<<"$err" || { echo "FAIL: '$err' does not say '$expected'"; exit 1; }
}
fails "periodic axes 'xx' are not allowed (allowed: any of x, y, z, each once" "$bin" pack --config "$config" --periodic xx --out bad.h5
fails "periodic axes 'xw' are not allowed" "$bin" pack --config "$config" --set cell.periodic=xw --out bad.h5
fails "--periodic applies to TPMS arrays, not to a part (--stl)" "$bin" pack --config "$config" --stl part.stl --periodic x --out bad.h5
fails "cannot be combined" "$bin" evacuate --scene column.h5 --out spun --rotation-rate 60 --steps 600
fails "gravity has a part along the periodic axis x" "$bin" evacuate --scene column.h5 --out tilted --up "[101]" --steps 600
[ ! -e tilted ] || { echo "FAIL: a refused run left its directory"; exit 1; }
[ ! -e spun ] || { echo "FAIL: a refused run left its directory"; exit 1; }
fails "openings does not take a periodic scene" "$bin" openings --scene column.h5 --out bad_openings.csv
fails "drain-map does not take cell.periodic" "$bin" drain-map --config "$config" --set cell.periodic=xy --out bad_map
[ ! -e bad_openings.csv ] && [ ! -e bad_map ] || { echo "FAIL: a refused openings or drain-map left output"; exit 1; }
ls bad*.h5 2>/dev/null && { echo "FAIL: a refused pack left a file"; exit 1; }
echo "PASS: bad periodic axes, a periodic part, a spinning or tilted periodic column, openings and drain-map of a periodic scene are refused in one line"
