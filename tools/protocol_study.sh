#!/usr/bin/env bash
# The de-powdering protocol study of docs/PROTOCOLS.md (a study, not a test): on the default
# scene (Schwarz-P, L = 30 d_p, particle walls),
#   1. build orientation: up = [001], [011], [111] at k_c = 0 and 35 kJ/m³;
#   2. vibration map of the jammed cohesive cell (k_c = 35): peak acceleration 0.5, 1, 2, 5,
#      10 g × 50, 200, 1000 Hz along up = [001], shaken from t = 0 to VIB_STOP (default 0.05 s,
#      t* ≈ 3.0), then left to rest (the run ends at rest, or at t* = 8.25);
#   3. rotation programmes of the jammed cohesive cell (k_c = 35) over ROT_STEPS steps (default
#      400 000, 0.4 s): a slow flip about [100] to 180° by 0.3 s; a two-axis programme (tilted
#      to 90° about [100] by 0.1 s, held, while the part spins at 150 rpm about its up); the
#      same with a 2 g, 200 Hz vibration along up; the 2 g vibration alone over 0.4 s; and a
#      spin about [100] (across gravity) at 1000 and 3000 rpm, whose centrifugal acceleration
#      at the cube's faces and edges is 0.75–1.07 g and 6.8–9.6 g;
#   4. build orientation of the 50 d_p Gyroid (data/scenes/gyroid_L50.toml, packed once):
#      up = [001], [011], [111] at k_c = 0 and 35 (runs g50_up*);
#   5. vibration maps of the 50 d_p cells at k_c = 35 (data/scenes/schwarz_p_L50.toml and
#      gyroid_L50.toml, runs p50_vib* and g50_vib*): peak acceleration 2, 5, 10 g × 50, 200,
#      1000 Hz, and 1 g at 1000 Hz, shaken as in part 2. Left out, as each of these runs costs
#      minutes to a quarter of an hour: 0.5 g, and 1 g at 50 and 200 Hz, where the 30 d_p map
#      (and the lift-off test) show the powder moving with the part. The 50 d_p Schwarz-P at
#      k_c = 35 under gravity alone is run p50_gravity_kc35 (the Gyroid's is g50_up001_kc35).
# Each run is skipped when its summary.json exists, so the study resumes where it stopped.
# Writes $OUT/protocols.csv (one row per run), $OUT/orientation.png (retention curves) and
# $OUT/vibration_map.png (final retention over acceleration × frequency, one panel per cell).
# Environment: OUT (default out/protocols), THREADS (default 2), VIB_STOP (s), ROT_STEPS.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/tools/tpms_dem
out=$(realpath -m "${OUT:-$root/out/protocols}")
threads=${THREADS:-2}
vib_stop=${VIB_STOP:-0.05}
rot_steps=${ROT_STEPS:-400000}
[ -x "$bin" ] || { echo "protocol_study.sh: no $bin (tools/build.sh first)" >&2; exit 1; }
mkdir -p "$out"
# packed NAME CONFIG: the scene $out/NAME.h5 of data/scenes/CONFIG.toml, packed once.
packed() {
  [ -f "$out/$1.h5" ] || { "$bin" pack --config "$root/data/scenes/$2.toml" --out "$out/$1.tmp.h5" > "$out/pack_$1.log" &&
    mv "$out/$1.tmp.h5" "$out/$1.h5"; }
}
packed default default
scene=$out/default.h5

# run NAME ARGS...: one evacuation of $scene into $out/NAME, its wall time in NAME.seconds.
run() {
  local name=$1; shift
  [ -f "$out/$name/summary.json" ] && return 0
  rm -rf "${out:?}/$name"
  echo "$(date +%H:%M:%S) $name: $*"
  local t0; t0=$(date +%s.%N)
  "$bin" evacuate --scene "$scene" --out "$out/$name" --threads "$threads" "$@" > "$out/$name.log" 2>&1
  echo "$(date +%s.%N) - $t0" | bc > "$out/$name.seconds"
}

for kc in 0 35; do
  for up in 001 011 111; do run "up${up}_kc${kc}" --kc "$kc" --up "[$up]"; done
done
for f in 50 200 1000; do
  for g in 0.5 1 2 5 10; do
    run "vib_f${f}_g${g}" --kc 35 --vibration-frequency "$f" --vibration-peak-acceleration "$g" --vibration-stop "$vib_stop"
  done
done
shake=(--vibration-frequency 200 --vibration-peak-acceleration 2)
run rot_flip --kc 35 --steps "$rot_steps" --tilt-axis '[100]' --tilt 0.3:180
run rot_twoaxis --kc 35 --steps "$rot_steps" --tilt-axis '[100]' --tilt 0.1:90 --rotation-rate 150
run rot_twoaxis_vib --kc 35 --steps "$rot_steps" --tilt-axis '[100]' --tilt 0.1:90 --rotation-rate 150 "${shake[@]}"
run rot_vib_only --kc 35 --steps "$rot_steps" "${shake[@]}"
for rpm in 1000 3000; do run "rot_spin$rpm" --kc 35 --steps "$rot_steps" --rotation-axis '[100]' --rotation-rate "$rpm"; done
packed gyroid_L50 gyroid_L50
scene=$out/gyroid_L50.h5
for kc in 0 35; do
  for up in 001 011 111; do run "g50_up${up}_kc${kc}" --kc "$kc" --up "[$up]"; done
done
packed schwarz_p_L50 schwarz_p_L50
scene=$out/schwarz_p_L50.h5
run p50_gravity_kc35 --kc 35
for g in 5 2 10 1; do
  for f in 50 1000 200; do
    [ "$g" = 1 ] && [ "$f" != 1000 ] && continue
    for cell in p50:schwarz_p_L50 g50:gyroid_L50; do
      scene=$out/${cell#*:}.h5
      run "${cell%%:*}_vib_f${f}_g${g}" --kc 35 --vibration-frequency "$f" --vibration-peak-acceleration "$g" --vibration-stop "$vib_stop"
    done
  done
done

/usr/bin/python3 - "$out" "$root" <<'PY'
import csv, json, os, subprocess, sys
out, root = sys.argv[1], sys.argv[2]
rows = []
for name in sorted(os.listdir(out)):
    s_path = os.path.join(out, name, "summary.json")
    if not os.path.isfile(s_path):
        continue
    s = json.load(open(s_path))
    p = s["protocol"]
    v = p["vibration"] or {}
    r = p.get("rotation") or {}
    rows.append({"run": name, "type": s["type"], "cell_size_mm": 1e3 * s["cell_size_m"],
                 "kc_kJ_per_m3": s["cohesion_kJ_per_m3"], "up": " ".join(f"{x:.4f}" for x in p["up"]),
                 "frequency_hz": v.get("frequency_hz", 0), "peak_acceleration_g": v.get("peak_acceleration_g", 0),
                 "amplitude_um": 1e6 * v.get("amplitude_m", 0), "vibration_end_s": v.get("end_s", 0),
                 "rotation_rpm": r.get("rate_rpm", 0),
                 "tilt_s_deg": " ".join(f"{t:g}:{a:g}" for t, a in r.get("tilt_s_deg", [])),
                 "particle_steps_per_s": s["particle_steps_per_s"],
                 "final_retention_percent": s["final_retention_percent"], "t_norm_end": s["t_norm_end"],
                 "stopped_at_rest": s["stopped_at_rest"],
                 "wall_s": float(open(os.path.join(out, name + ".seconds")).read())})
with open(os.path.join(out, "protocols.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
for r in rows:
    print(" ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}" for k, v in r.items()))
def curves(prefix, figure):
    runs = [os.path.join(out, r["run"]) for r in rows if r["run"].startswith(prefix)]
    if runs:
        subprocess.run(["/usr/bin/python3", os.path.join(root, "tools/figures.py"), "retention", *runs,
                        "--labels", *[os.path.basename(o) for o in runs], "--out", os.path.join(out, figure)],
                       check=True)
curves("up", "orientation.png")
curves("rot", "rotation.png")
curves("g50_up", "orientation_gyroid_L50.png")
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
# The vibration maps, one panel per jammed cell: final retention over acceleration x frequency
# (a blank square: a point not run).
maps = [("vib_", "Schwarz-P, 30 $d_p$"), ("p50_vib_", "Schwarz-P, 50 $d_p$"), ("g50_vib_", "Gyroid, 50 $d_p$")]
vib_all = [r for r in rows if any(r["run"].startswith(m) for m, _ in maps)]
fs = sorted({r["frequency_hz"] for r in vib_all}); gs = sorted({r["peak_acceleration_g"] for r in vib_all})
fig, axes = plt.subplots(1, len(maps), figsize=(5 * len(maps), 4), squeeze=False)
for ax, (prefix, title) in zip(axes[0], maps):
    vib = [r for r in rows if r["run"].startswith(prefix)]
    grid = [[next((r["final_retention_percent"] for r in vib if r["frequency_hz"] == f and abs(r["peak_acceleration_g"] - g) < 1e-9), float("nan"))
             for g in gs] for f in fs]
    im = ax.imshow(grid, origin="lower", cmap="viridis_r", vmin=0, vmax=100, aspect="auto")
    for i, f in enumerate(fs):
        for j, g in enumerate(gs):
            if grid[i][j] == grid[i][j]:
                ax.text(j, i, f"{grid[i][j]:.1f}", ha="center", va="center", color="w" if grid[i][j] > 50 else "k")
    ax.set_xticks(range(len(gs)), [f"{g:g}" for g in gs]); ax.set_yticks(range(len(fs)), [f"{f:g}" for f in fs])
    ax.set_xlabel("peak acceleration (g)")
    if ax is axes[0][0]: ax.set_ylabel("frequency (Hz)")
    ax.set_title(f"{title}, $k_c$ = 35 kJ/m$^3$")
fig.colorbar(im, ax=axes[0].tolist(), label="final retention (%)")
fig.savefig(os.path.join(out, "vibration_map.png"), dpi=120, bbox_inches="tight")
PY
