#!/usr/bin/env bash
# The engine at the study's scale (a benchmark, not a test): the real workload, an
# evacuation's first steps on the study's scene kind, at three sizes.
#
# Scenes: Schwarz-P cells with the study's 4 d_p level-set shell, φ = 0.62, frozen wall
# particles, k_c = 0, of L = 44, 69 and 100 d_p: about 5·10⁴, 2·10⁵ and 6·10⁵ spheres in all
# (trapped plus wall). Each is packed once and kept in $BUILD/bench/scale/ (packing the largest
# takes about 2.5 minutes the first time). For each size, tpms_dem evacuates the scene for STEPS
# steps on 1 and on 2 threads, REPEATS times, the two thread counts back to back; LIGGGHTS 3.8.0
# runs the exported case (`tpms_dem export --liggghts`, unmodified but for the run length and
# without its dumps for import-run) on 1 and on 2 MPI processes (LIG_PROCS) at the smallest and
# the largest size, interleaved with them. Printed per run and
# as medians: mobile particle-steps per second of the time loop (tpms_dem: summary.json; LIGGGHTS:
# trapped spheres × steps / "Loop time"), neighbour rebuilds per 1 000 steps (the set-up build
# not counted), and peak memory
# per sphere (the process's maximum resident set over all spheres of the scene; not given for
# LIGGGHTS on several processes, whose resident sets time does not add up).
#
# The last line: per_thread_large_vs_small=<x> large_vs_liggghts_1thread=<y>, x the one-thread
# throughput at the largest size over that at the smallest, y tpms_dem over LIGGGHTS at the
# largest on one thread.
#
# Environment: BUILD (default build), STEPS (default 600), REPEATS (default 3), SIZES (default
# "44 69 100", in d_p), LIG_PROCS (default "1 2": LIGGGHTS' MPI process counts).
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(realpath -m "${BUILD:-$root/build}")
steps=${STEPS:-600}
repeats=${REPEATS:-3}
sizes=(${SIZES:-44 69 100})
lig_procs=(${LIG_PROCS:-1 2})
bin=$build/tools/tpms_dem
[ -x "$bin" ] || { echo "scale.sh: no $bin (tools/build.sh first)" >&2; exit 1; }
command -v liggghts >/dev/null || { echo "scale.sh: liggghts not found (Debian package 'liggghts')" >&2; exit 1; }
out=$build/bench/scale
mkdir -p "$out"
small=${sizes[0]} large=${sizes[${#sizes[@]}-1]}

echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'); load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "steps $steps, repeats $repeats, sizes ${sizes[*]} d_p; tpms_dem $("$bin" --version)"

for L in "${sizes[@]}"; do
  scene=$out/schwarz_p_L$L.h5
  if [ ! -f "$scene" ]; then
    sed -e "s/^size = .*/size = \"$((L * 45))um\"/" -e "s/^steps = .*/steps = $steps/" \
        -e "s/^output_every = .*/output_every = $steps/" "$root/data/scenes/default.toml" > "$out/schwarz_p_L$L.toml"
    echo "packing $scene (once)"
    "$bin" pack --config "$out/schwarz_p_L$L.toml" --out "$scene.tmp.h5" > "$out/pack_L$L.log" && mv "$scene.tmp.h5" "$scene"
  fi
  if [ "$L" = "$small" ] || [ "$L" = "$large" ]; then
    rm -rf "$out/lig_L$L"
    "$bin" export --liggghts --scene "$scene" --out "$out/lig_L$L" --steps "$steps" --output-every "$steps" > /dev/null
    # The dumps for import-run would time the writing of the powder (80 MB at 100 d_p) too.
    sed -i -e '/^dump/d' -e '/^compute pairs/d' -e '/^compute wall_pairs/d' "$out/lig_L$L/in.evacuate"
  fi
done

results=$out/results.txt
: > "$results"
# run_tpms L threads repeat: one evacuation; a line "tpms L threads rate rebuilds_per_1000 bytes_per_sphere".
run_tpms() {
  local L=$1 t=$2 d=$out/run_L$1_t$2
  rm -rf "$d"
  /usr/bin/time -f "%M" -o "$d.rss" "$bin" evacuate --scene "$out/schwarz_p_L$L.h5" --out "$d" --steps "$steps" \
    --output-every "$steps" --threads "$t" --stop-at-rest false > "$d.log" 2>&1
  /usr/bin/python3 - "$d" "$L" "$t" "$steps" <<'PY' | tee -a "$results"
import json, sys
d, L, t, steps = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
s = json.load(open(f"{d}/summary.json"))
rss_kb = int(open(f"{d}.rss").read().split()[-1])
spheres = int(open(f"{d}/run_info.txt").read().split()[1]) + int(s["wall_description"].split()[0])
# The set-up build before the first step is not a rebuild (LIGGGHTS does not count it either).
print(f"tpms {L} {t} {s['particle_steps_per_s']:.4e} {1000 * (s['neighbour_rebuilds'] - 1) / steps:.2f} "
      f"{rss_kb * 1024 / spheres:.0f} trapped={s['trapped_initial']} spheres={spheres} "
      f"split_s=integration:{s['seconds_in']['integration']:.2f},rebuilds:{s['seconds_in']['neighbour_rebuilds']:.2f},"
      f"forces:{s['seconds_in']['forces']:.2f}")
PY
}
# run_lig L NP: LIGGGHTS on NP processes; the same line with "lig" (bytes per sphere 0 for NP > 1).
run_lig() {
  local L=$1 np=$2 d=$out/lig_L$1
  local launch=(liggghts)
  [ "$np" -gt 1 ] && launch=(mpirun --allow-run-as-root -np "$np" liggghts)
  (cd "$d" && /usr/bin/time -f "%M" -o rss "${launch[@]}" -in in.evacuate > log.liggghts 2>&1)
  /usr/bin/python3 - "$d" "$L" "$steps" "$out/schwarz_p_L$L.h5" "$np" <<'PY' | tee -a "$results"
import re, sys, h5py
d, L, steps, scene, np_ = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], int(sys.argv[5])
log = open(f"{d}/log.liggghts").read()
loop = float(re.search(r"Loop time of ([0-9.eE+-]+) on", log).group(1))
builds = int(re.search(r"Neighbor list builds = (\d+)", log).group(1))
with h5py.File(scene) as f:
    role = f["particles/role"][:]
trapped, spheres = int((role == 0).sum()), len(role)
rss_kb = int(open(f"{d}/rss").read().split()[-1])
print(f"lig {L} {np_} {trapped * steps / loop:.4e} {1000 * builds / steps:.2f} "
      f"{rss_kb * 1024 / spheres if np_ == 1 else 0:.0f} "
      f"trapped={trapped} spheres={spheres} loop_s={loop:.2f}")
PY
}

for r in $(seq "$repeats"); do
  echo "repeat $r of $repeats"
  for L in "${sizes[@]}"; do
    run_tpms "$L" 1
    run_tpms "$L" 2
    if [ "$L" = "$small" ] || [ "$L" = "$large" ]; then
      for np in "${lig_procs[@]}"; do run_lig "$L" "$np"; done
    fi
  done
done

/usr/bin/python3 - "$results" "$small" "$large" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
small, large = sys.argv[2], sys.argv[3]
def med(code, L, t, col):
    v = [float(r[col]) for r in rows if r[0] == code and r[1] == L and r[2] == t]
    return statistics.median(v) if v else float("nan")
print("\n| size (d_p) | spheres | trapped | code | threads | mobile p-steps/s (median) | rebuilds / 1000 steps | peak bytes / sphere |")
print("|---|---|---|---|---|---|---|---|")
for L in sorted({r[1] for r in rows}, key=int):
    info = next(r for r in rows if r[1] == L)
    trapped = info[6].split("=")[1]
    spheres = info[7].split("=")[1]
    for code, t in (("tpms", "1"), ("tpms", "2"), ("lig", "1"), ("lig", "2")):
        if any(r[0] == code and r[1] == L and r[2] == t for r in rows):
            name = "tpms_dem" if code == "tpms" else "LIGGGHTS 3.8.0" + (" (MPI)" if t != "1" else "")
            memory = f"{med(code, L, t, 5):.0f}" if code == "tpms" or t == "1" else "–"
            print(f"| {L} | {spheres} | {trapped} | {name} | {t} | {med(code, L, t, 3):.3e} | "
                  f"{med(code, L, t, 4):.1f} | {memory} |")
x = med("tpms", large, "1", 3) / med("tpms", small, "1", 3)
y = med("tpms", large, "1", 3) / med("lig", large, "1", 3)
print(f"\ntwo threads over one: {med('tpms', small, '2', 3) / med('tpms', small, '1', 3):.2f} at {small} d_p, "
      f"{med('tpms', large, '2', 3) / med('tpms', large, '1', 3):.2f} at {large} d_p")
z = med("tpms", large, "2", 3) / med("lig", large, "2", 3)
print(f"per_thread_large_vs_small={x:.2f} large_vs_liggghts_1thread={y:.2f} large_vs_liggghts_2={z:.2f}")
PY
