#!/usr/bin/env bash
# A periodic column through LIGGGHTS: the small cell as a 1 x 1 x 2 column periodic in x and y
# exported (export --liggghts writes boundary p p f and the column's box as the period), run on
# 2 MPI processes (the domain split across a periodic face), read back (import-run): its
# retention stays within 2 points of tpms_dem evacuate on the same scene at every output. A
# periodic SDF wall is refused in one line.
set -euo pipefail
bin=$(realpath "$1"); config=$(realpath "$2")
command -v liggghts >/dev/null || { echo "FAIL: liggghts not found (apt-get install liggghts)"; exit 1; }
source "$(dirname "$(realpath "$0")")/scratch.sh"
export MPIRUN="mpirun --allow-run-as-root --oversubscribe"
"$bin" pack --config "$config" --cells 1x1x2 --periodic xy --out column.h5 >/dev/null
"$bin" evacuate --scene column.h5 --out ours --threads 2 --steps 12000 --output-every 600 >/dev/null 2>&1
"$bin" export --liggghts --scene column.h5 --steps 12000 --output-every 600 --out case >/dev/null
grep -qx "boundary p p f" case/in.evacuate || { echo "FAIL: $(grep boundary case/in.evacuate)"; exit 1; }
case/run.sh 2 > lig.log 2>&1 || { echo "FAIL: run.sh 2: $(tail -3 lig.log)"; exit 1; }
"$bin" import-run --liggghts case --out lig >/dev/null
/usr/bin/python3 - <<'PY'
import csv, sys
box = {l.split()[2]: [float(v) for v in l.split()[:2]] for l in open("case/data.liggghts") if l.strip().endswith(("xhi", "yhi", "zhi"))}
want = {"xlo": [-0.36e-3, 0.36e-3], "ylo": [-0.36e-3, 0.36e-3], "zlo": [-0.36e-3, 1.08e-3]}
assert all(abs(box[k][i] - want[k][i]) < 1e-9 for k in want for i in (0, 1)), box
lig = list(csv.DictReader(open("lig/retention.csv")))
ours = list(csv.DictReader(open("ours/retention.csv")))
assert len(lig) == len(ours) == 21, (len(lig), len(ours))
assert float(ours[-1]["retention_percent"]) < 99.0, "nothing drained: the test does not test"
worst = max(abs(float(a["retention_percent"]) - float(b["retention_percent"])) for a, b in zip(lig, ours))
print(f"LIGGGHTS 2 processes (boundary p p f) against tpms_dem: max |difference| {worst:.3f} pp over {len(lig)} "
      f"outputs; final {lig[-1]['retention_percent']} against {ours[-1]['retention_percent']} %")
sys.exit(0 if worst <= 2.0 else 1)
PY
err=$("$bin" export --liggghts --scene column.h5 --wall sdf --out sdf_case 2>&1 >/dev/null) && { echo "FAIL: a periodic SDF wall exported"; exit 1; }
grep -q "does not write a periodic SDF wall" <<<"$err" || { echo "FAIL: $err"; exit 1; }
[ ! -e sdf_case ] || { echo "FAIL: the refused export left a directory"; exit 1; }
echo "PASS: a periodic column runs in LIGGGHTS as in tpms_dem; a periodic SDF wall is refused"
