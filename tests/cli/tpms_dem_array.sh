#!/usr/bin/env bash
# An array of cells through the pipeline: pack --cells 2x1x2 fills the array's box, evacuate
# writes retention_cells.csv whose cells' counts add up to retention.csv's count in every row,
# 1 and 2 threads give the same bits, a run stopped by a signal and resumed gives the same
# files, and figures.py draws the cells. (The SDF wall over an array: CellRetention.TheSdfWall…)
set -euo pipefail
bin=$(realpath "$1"); config=$(realpath "$2"); figures=$(realpath "$3")
source "$(dirname "$(realpath "$0")")/scratch.sh"
py=/usr/bin/python3
"$bin" pack --config "$config" --cells 2x1x2 --out array.h5 >/dev/null
"$bin" pack --config "$config" --out one.h5 >/dev/null
$py - <<'PY'
import h5py, numpy as np
for name, n in (("one.h5", (1, 1, 1)), ("array.h5", (2, 1, 2))):
    f = h5py.File(name, "r")
    toml = f.attrs["config_toml"]
    toml = toml.decode() if isinstance(toml, bytes) else toml
    assert f'cells = "{n[0]}x{n[1]}x{n[2]}"' in toml, name
    x = f["particles/x"][:].reshape(-1, 3)
    L, a = 0.72e-3, 0.36e-3
    # The bed fills the array's box: its spheres reach every face of it.
    lo, hi = x.min(axis=0), x.max(axis=0)
    for k in range(3):
        assert lo[k] < -a + 45e-6 and hi[k] > -a + n[k] * L - 45e-6, (name, k, lo, hi)
        assert lo[k] >= -a - 1e-9 and hi[k] <= -a + n[k] * L + 1e-9, (name, k, lo, hi)
    trapped = int(f.attrs["count_trapped"])
    if name == "one.h5":
        one = trapped
    else:
        # Four cells: about four times one cell's trapped spheres (another bed: within 5 %).
        assert abs(trapped / (4 * one) - 1) < 0.05, (trapped, one)
        print(f"pack: one cell {one} trapped, 2x1x2 array {trapped} ({trapped / one:.3f} cells' worth)")
PY

"$bin" evacuate --scene array.h5 --out t1 --threads 1 --steps 1800 --output-every 300 >/dev/null 2>&1
"$bin" evacuate --scene array.h5 --out t2 --threads 2 --steps 1800 --output-every 300 >/dev/null 2>&1
for f in retention.csv retention_cells.csv; do
  cmp -s t1/$f t2/$f || { echo "FAIL: $f differs between 1 and 2 threads"; diff t1/$f t2/$f | head; exit 1; }
done
echo "PASS: 1 and 2 threads write the same retention.csv and retention_cells.csv"
$py - <<'PY'
import csv, json
s = json.load(open("t1/summary.json"))
assert s["cells"] == "2x1x2", s["cells"]
cells = s["cell_retention"]
assert [c["cell"] for c in cells] == [[0, 0, 0], [1, 0, 0], [0, 0, 1], [1, 0, 1]], cells
initial = [c["trapped_initial"] for c in cells]
assert sum(initial) == s["trapped_initial"], (initial, s["trapped_initial"])
assert sum(c["trapped_final"] for c in cells) == s["trapped_final"]
rows = list(csv.DictReader(open("t1/retention.csv")))
crows = list(csv.DictReader(open("t1/retention_cells.csv")))
assert len(rows) == len(crows) == 7, (len(rows), len(crows))
labels = ["cell_0_0_0", "cell_1_0_0", "cell_0_0_1", "cell_1_0_1"]
assert list(crows[0].keys()) == ["step", "t_norm"] + labels, list(crows[0].keys())
for r, c in zip(rows, crows):
    assert r["step"] == c["step"]
    counts = [float(c[l]) * n / 100 for l, n in zip(labels, initial)]
    assert all(abs(k - round(k)) < 1e-3 for k in counts), counts
    # Every present sphere is in exactly one cell.
    assert sum(round(k) for k in counts) == int(r["count"]), (r["step"], counts, r["count"])
lost = [100 - float(crows[-1][l]) for l in labels]
print("PASS: the cells' counts add up to the count in every row; lost by t*=%s: %s" %
      (crows[-1]["t_norm"], ", ".join(f"{l} {p:.2f} %" for l, p in zip(labels, lost))))
assert max(lost) > 0, "no cell lost powder"
PY

# Stopped by SIGINT part-way (a checkpoint is written), resumed: the same files.
"$bin" evacuate --scene array.h5 --out cut --threads 2 --steps 1800 --output-every 300 >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 2000); do
  [ -f cut/retention_cells.csv ] && [ "$(wc -l < cut/retention_cells.csv)" -ge 3 ] && break
  sleep 0.01
done
kill -INT "$pid" 2>/dev/null || { echo "FAIL: the run ended before it could be stopped"; exit 1; }
wait "$pid" 2>/dev/null || true
[ ! -f cut/summary.json ] || { echo "FAIL: the stopped run completed"; exit 1; }
at=$(tail -n 1 cut/retention.csv | cut -d, -f1)
"$bin" evacuate --resume cut --threads 1 >/dev/null 2>&1
for f in retention.csv retention_cells.csv; do
  cmp -s t1/$f cut/$f || { echo "FAIL: $f differs after the resume"; diff t1/$f cut/$f | head; exit 1; }
done
echo "PASS: stopped after step $at and resumed: the same retention.csv and retention_cells.csv"

"$figures" cells t1 --out cells.png >/dev/null
[ -s cells.png ] || { echo "FAIL: no cells.png"; exit 1; }
"$figures" all t1 --out-dir figs >/dev/null 2>&1
[ -s figs/cells.png ] || { echo "FAIL: figures.py all drew no cells.png"; exit 1; }
echo "PASS: figures.py draws the cells"
