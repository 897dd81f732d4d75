#!/usr/bin/env bash
# Runs the same evacuation scene in tpms_dem (--wall particles and --wall sdf) and in
# LIGGGHTS 3.8.0 (the exported data file and in.evacuate, unmodified) and prints the
# retention curves side by side; the exit status says whether particles and LIGGGHTS stay
# within MAX_PP percentage points at every output time.
#   tools/vs_liggghts_evacuation.sh [scene config] [work dir]
# Environment (all optional):
#   SCENE         an existing scene file to run instead of packing the config's (then the
#                 config argument is not read)
#   KC, CAP, STEPS, OUTPUT_EVERY   k_c (kJ/m^3), Coulomb cap (repulsive | net), steps and
#                 steps between outputs for both codes (default: the scene's)
#   PROTOCOL      de-powdering options for both codes, e.g. "--vibration-frequency 200
#                 --vibration-peak-acceleration 2" (export --liggghts writes what LIGGGHTS can run)
#   NP            LIGGGHTS MPI processes (default 1)
#   SDF           0: no --wall sdf run
#   MESH          1: LIGGGHTS also on the SDF wall as a mesh wall (export --wall sdf: the
#                 wall's contact surface as an STL, fix mesh/surface + wall/gran), printed
#                 beside tpms_dem --wall sdf with their largest difference (needs SDF on)
#   MAX_PP        the exit status is 1 when particles and LIGGGHTS differ by more (default 3)
set -euo pipefail
cd "$(dirname "$0")/.."
config=${1:-data/scenes/default.toml}
work=${2:-out/vs_liggghts}
np=${NP:-1}
bin=build/tools/tpms_dem
[ -x "$bin" ] || tools/build.sh
command -v liggghts >/dev/null || { echo "liggghts not found (apt-get install liggghts)" >&2; exit 1; }
if [[ $np -gt 1 ]]; then
  command -v mpirun >/dev/null || { echo "NP=$np needs mpirun (Debian package 'liggghts' brings it)" >&2; exit 1; }
fi
run_options=()
[[ -n ${KC:-} ]] && run_options+=(--kc "$KC")
[[ -n ${CAP:-} ]] && run_options+=(--coulomb-cap "$CAP")
[[ -n ${STEPS:-} ]] && run_options+=(--steps "$STEPS")
[[ -n ${OUTPUT_EVERY:-} ]] && run_options+=(--output-every "$OUTPUT_EVERY")
# Word-split on purpose: PROTOCOL is a list of options.
[[ -n ${PROTOCOL:-} ]] && read -r -a protocol_options <<< "$PROTOCOL" && run_options+=("${protocol_options[@]}")
scene=$work/scene.h5
if [[ -n ${SCENE:-} ]]; then
  [[ -f $SCENE ]] || { echo "SCENE=$SCENE: no such scene file" >&2; exit 1; }
  case $(realpath "$SCENE") in
    "$(realpath -m "$work")"/*) echo "SCENE=$SCENE lies in the work dir $work, which is cleared first" >&2; exit 1 ;;
  esac
  scene=$SCENE
fi
rm -rf "$work"; mkdir -p "$work"
[[ -n ${SCENE:-} ]] || "$bin" pack --config "$config" --out "$scene"
"$bin" export --liggghts --scene "$scene" --out "$work/liggghts" "${run_options[@]}"
mesh=${MESH:-0}
[[ $mesh != 0 && ${SDF:-1} == 0 ]] && { echo "MESH=1 needs the --wall sdf run (SDF=1)" >&2; exit 1; }
[[ $mesh != 0 ]] && "$bin" export --liggghts --scene "$scene" --out "$work/liggghts_mesh" --wall sdf "${run_options[@]}"
launch=(liggghts)
[[ $np -gt 1 ]] && launch=(mpirun --allow-run-as-root -np "$np" liggghts)
# LIGGGHTS alongside the tpms_dem runs (one thread each), one after the other.
(for case in liggghts liggghts_mesh; do
   [[ -d $work/$case ]] || continue
   (cd "$work/$case" && /usr/bin/time -f "%e" -o wall_seconds "${launch[@]}" -in in.evacuate > log.liggghts 2>&1) || exit 1
 done) &
lig=$!
"$bin" evacuate --scene "$scene" --out "$work/particles" --wall particles --threads 1 "${run_options[@]}" > "$work/particles.log"
if [[ ${SDF:-1} != 0 ]]; then
  "$bin" evacuate --scene "$scene" --out "$work/sdf" --wall sdf --threads 1 "${run_options[@]}" > "$work/sdf.log"
fi
wait "$lig" || { echo "LIGGGHTS failed, see $work/liggghts/log.liggghts" >&2; exit 1; }
/usr/bin/python3 - "$work" "${MAX_PP:-3}" <<'PY'
import csv, json, os, sys
work, max_pp = sys.argv[1], float(sys.argv[2])
have_sdf = os.path.isdir(f"{work}/sdf")
have_mesh = os.path.isdir(f"{work}/liggghts_mesh")
def rows(run):
    with open(f"{work}/{run}/retention.csv") as f:
        return {int(r["step"]): (float(r["t_norm"]), float(r["retention_percent"])) for r in csv.DictReader(f)}
ours, sdf = rows("particles"), rows("sdf") if have_sdf else {}
n0 = int(json.load(open(f"{work}/particles/summary.json"))["trapped_initial"])
def liggghts(case):
    out = {0: 100.0}
    for line in open(f"{work}/{case}/retention_liggghts.txt"):
        if line.startswith("#") or not line.strip():
            continue
        step, count = line.split()
        out[int(step)] = 100.0 * int(count) / n0
    return out
lig = liggghts("liggghts")
mesh = liggghts("liggghts_mesh") if have_mesh else {}
nan = float("nan")
print(f"{'t/sqrt(2L/g)':>12} {'tpms_dem particles %':>21} {'LIGGGHTS %':>11} {'diff (pp)':>10} {'tpms_dem sdf %':>15}"
      + (f" {'LIGGGHTS mesh %':>16} {'diff (pp)':>10}" if have_mesh else ""))
worst = worst_mesh = 0.0
for step in sorted(ours):
    t, p = ours[step]
    l = lig.get(step)
    s = sdf.get(step, (t, nan))[1]
    d = p - l if l is not None else nan
    worst = max(worst, abs(d)) if l is not None else worst
    line = f"{t:12.3f} {p:21.2f} {l if l is not None else nan:11.2f} {d:10.2f} {s:15.2f}"
    if have_mesh:
        m = mesh.get(step)
        dm = s - m if m is not None else nan
        worst_mesh = max(worst_mesh, abs(dm)) if m is not None else worst_mesh
        line += f" {m if m is not None else nan:16.2f} {dm:10.2f}"
    print(line)
times = {k: json.load(open(f"{work}/{k}/summary.json")) for k in ("particles", "sdf") if k != "sdf" or have_sdf}
lig_wall = float(open(f"{work}/liggghts/wall_seconds").read().split()[-1])
if have_mesh:
    lig_wall_mesh = float(open(f"{work}/liggghts_mesh/wall_seconds").read().split()[-1])
print("wall time: " + ", ".join(f"tpms_dem {k} {v['wall_time_s']:.1f} s ({v['particle_steps_per_s']:.3g} particle-steps/s)"
                                for k, v in times.items()) + f", LIGGGHTS {lig_wall:.1f} s"
      + (f", LIGGGHTS mesh {lig_wall_mesh:.1f} s" if have_mesh else ""))
print(f"max_abs_diff_pp={worst:.3f}" + (f" sdf_vs_mesh_max_abs_diff_pp={worst_mesh:.3f}" if have_mesh else ""))
sys.exit(0 if worst < max_pp else 1)
PY
