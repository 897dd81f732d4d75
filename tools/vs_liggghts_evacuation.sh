#!/usr/bin/env bash
# Runs the same evacuation scene in tpms_dem (--wall particles and --wall sdf) and in
# LIGGGHTS 3.8.0 (the exported data file and in.evacuate, unmodified) and prints the
# retention curves side by side (issue 4 acceptance: particles vs LIGGGHTS within 3
# percentage points at every output time).
#   tools/vs_liggghts_evacuation.sh [scene config] [work dir]
set -euo pipefail
cd "$(dirname "$0")/.."
config=${1:-data/scenes/default.toml}
work=${2:-out/vs_liggghts}
bin=build/tools/tpms_dem
[ -x "$bin" ] || tools/build.sh
command -v liggghts >/dev/null || { echo "liggghts not found (apt-get install liggghts)" >&2; exit 1; }
rm -rf "$work"; mkdir -p "$work"
"$bin" pack --config "$config" --out "$work/scene.h5"
"$bin" export --liggghts --scene "$work/scene.h5" --out "$work/liggghts"
# One core each: LIGGGHTS alongside the two tpms_dem runs, one after the other.
(cd "$work/liggghts" && /usr/bin/time -f "%e" -o wall_seconds liggghts -in in.evacuate > log.liggghts 2>&1) &
lig=$!
"$bin" evacuate --scene "$work/scene.h5" --out "$work/particles" --wall particles --threads 1 > "$work/particles.log"
"$bin" evacuate --scene "$work/scene.h5" --out "$work/sdf" --wall sdf --threads 1 > "$work/sdf.log"
wait "$lig" || { echo "LIGGGHTS failed, see $work/liggghts/log.liggghts" >&2; exit 1; }
/usr/bin/python3 - "$work" <<'PY'
import csv, json, sys
work = sys.argv[1]
def rows(run):
    with open(f"{work}/{run}/retention.csv") as f:
        return {int(r["step"]): (float(r["t_norm"]), float(r["retention_percent"])) for r in csv.DictReader(f)}
ours, sdf = rows("particles"), rows("sdf")
n0 = int(json.load(open(f"{work}/particles/summary.json"))["trapped_initial"])
lig = {0: 100.0}
for line in open(f"{work}/liggghts/retention_liggghts.txt"):
    if line.startswith("#") or not line.strip():
        continue
    step, count = line.split()
    lig[int(step)] = 100.0 * int(count) / n0
print(f"{'t/sqrt(2L/g)':>12} {'tpms_dem particles %':>21} {'LIGGGHTS %':>11} {'diff (pp)':>10} {'tpms_dem sdf %':>15}")
worst = 0.0
for step in sorted(ours):
    t, p = ours[step]
    l = lig.get(step)
    s = sdf.get(step, (t, float("nan")))[1]
    d = p - l if l is not None else float("nan")
    worst = max(worst, abs(d)) if l is not None else worst
    print(f"{t:12.3f} {p:21.2f} {l if l is not None else float('nan'):11.2f} {d:10.2f} {s:15.2f}")
times = {k: json.load(open(f"{work}/{k}/summary.json")) for k in ("particles", "sdf")}
lig_wall = float(open(f"{work}/liggghts/wall_seconds").read().split()[-1])
print(f"wall time: tpms_dem particles {times['particles']['wall_time_s']:.1f} s "
      f"({times['particles']['particle_steps_per_s']:.3g} particle-steps/s), "
      f"sdf {times['sdf']['wall_time_s']:.1f} s ({times['sdf']['particle_steps_per_s']:.3g}), LIGGGHTS {lig_wall:.1f} s")
print(f"max_abs_diff_pp={worst:.3f}")
sys.exit(0 if worst < 3.0 else 1)
PY
