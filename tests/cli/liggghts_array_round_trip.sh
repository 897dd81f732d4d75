#!/usr/bin/env bash
# An array of cells through LIGGGHTS: a 2 x 1 x 1 array of the small cell exported
# (export --liggghts), run on 2 MPI processes (run.sh 2), read back (import-run). The case's box
# and removal region are the array's; the run directory's retention_cells.csv has both cells,
# their counts add up to retention.csv's, each cell's curve stays within 1.5 points of
# tpms_dem evacuate on the same scene, and figures.py draws the cells.
set -euo pipefail
bin=$(realpath "$1"); config=$(realpath "$2"); figures=$(realpath "$3")
command -v liggghts >/dev/null || { echo "FAIL: liggghts not found (apt-get install liggghts)"; exit 1; }
source "$(dirname "$(realpath "$0")")/scratch.sh"
export MPIRUN="mpirun --allow-run-as-root --oversubscribe"
"$bin" pack --config "$config" --cells 2x1x1 --out array.h5 >/dev/null
"$bin" evacuate --scene array.h5 --out ours --threads 2 >/dev/null 2>&1
"$bin" export --liggghts --scene array.h5 --out case >/dev/null
case/run.sh 2 > lig.log 2>&1 || { echo "FAIL: run.sh 2: $(tail -3 lig.log)"; exit 1; }
"$bin" import-run --liggghts case --out lig >/dev/null
/usr/bin/python3 - <<'PY'
import csv, json, sys
# The case's box is the array's: 2 cells of 0.72 mm along x, one along y and z (boundary f f f).
box = {l.split()[2]: [float(v) for v in l.split()[:2]] for l in open("case/data.liggghts") if l.strip().endswith(("xhi", "yhi", "zhi"))}
want = {"xlo": [-0.36e-3, 1.08e-3], "ylo": [-0.36e-3, 0.36e-3], "zlo": [-0.36e-3, 0.36e-3]}
assert all(abs(box[k][i] - want[k][i]) < 1e-9 for k in want for i in (0, 1)), box
s = json.load(open("lig/summary.json"))
assert s["cells"] == "2x1x1" and s["threads"] == 2, (s["cells"], s["threads"])
initial = [c["trapped_initial"] for c in s["cell_retention"]]
assert sum(initial) == s["trapped_initial"]
rows = list(csv.DictReader(open("lig/retention.csv")))
lig = list(csv.DictReader(open("lig/retention_cells.csv")))
ours = list(csv.DictReader(open("ours/retention_cells.csv")))
labels = ["cell_0_0_0", "cell_1_0_0"]
assert list(lig[0].keys()) == ["step", "t_norm"] + labels, list(lig[0].keys())
assert len(lig) == len(ours) == len(rows), (len(lig), len(ours), len(rows))
for r, c in zip(rows, lig):
    assert sum(round(float(c[l]) * n / 100) for l, n in zip(labels, initial)) == int(r["count"]), r["step"]
worst = max(abs(float(a[l]) - float(b[l])) for a, b in zip(lig, ours) for l in labels)
print(f"LIGGGHTS 2 processes against tpms_dem, per cell: max |difference| {worst:.3f} pp over {len(lig)} outputs; "
      f"final {lig[-1]['cell_0_0_0']} / {lig[-1]['cell_1_0_0']} against {ours[-1]['cell_0_0_0']} / {ours[-1]['cell_1_0_0']} %")
sys.exit(0 if worst <= 1.5 else 1)
PY
"$figures" cells lig --out cells.png >/dev/null && [ -s cells.png ]
echo "PASS: the array's LIGGGHTS run reads back with its cells"
