#!/usr/bin/python3
"""One markdown table row per finished run directory, for the study docs:

  tools/run_table.py RUN_DIR...

type, cell size L/d_p, cells, k_c, trapped spheres at t = 0, R(1) (retention at
t/sqrt(2L/g) = 1, interpolated between outputs), final retention, where the run ended (t*, and
whether at rest), wall time and particle-steps per second. Runs without summary.json are
listed as unfinished, with their last output.
"""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree or the installed share/
sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from tpms_runs import RunDir, RunError  # noqa: E402


def row(path):
    run = RunDir(path)
    t, p = run.retention.t_norm, run.retention.percent
    r1 = run.retention_at(1.0)
    r1 = "–" if r1 != r1 else f"{r1:.2f}"
    if not run.finished:
        return f"| {run.name} | unfinished: {p[-1]:.2f} % at t* = {t[-1]:.2f} | | | | {r1} | | | | |"
    s = run.summary
    end = f"{s['t_norm_end']:.2f}" + (" (at rest)" if s["stopped_at_rest"] else "")
    d_p = s.get("d_p_m") or run.d  # d_p_m: also a size distribution's d_p
    if not d_p:
        raise RunError(f"'{run.config_toml}' has no [bed] diameter (and '{run.summary_json}' no d_p_m)")
    return (f"| {s['type']} | {s['cell_size_m'] / d_p:.3g} "
            f"| {s.get('cells', '1x1x1')} | {s['cohesion_kJ_per_m3']:g} | {s['trapped_initial']} | {r1} "
            f"| {s['final_retention_percent']:.3f} | {end} | {s['wall_time_s']:.0f} | {s['particle_steps_per_s']:.2e} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    try:
        rows = [row(run) for run in sys.argv[1:]]
    except RunError as e:
        sys.exit(f"run_table.py: error: {e}")
    print("| type | L (d_p) | cells | k_c (kJ/m³) | trapped | R(1) % | final % | ends at t* | wall s | p-steps/s |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(r)
