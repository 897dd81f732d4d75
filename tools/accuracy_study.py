#!/usr/bin/python3
"""What accuracy costs in time: one axis of settings at a time on a reference
scene, each run beside the others, written up as docs/ACCURACY.md and a PNG.

For every case (type x k_c) and every setting it packs the bed the setting needs (one per
distinct [cell]/[bed]), runs `tpms_dem evacuate` with one thread, and reads back retention.csv
and summary.json. Per setting it reports the retention at t/sqrt(2L/g) = 1, 2, 4 and at the
end, the largest gap to the axis' reference curve (its most accurate setting), the wall time
and CPU time of the run, and mobile particle-steps per second. Seeds 2 and 3 give the
seed-to-seed spread that a gap should be read against.

    /usr/bin/python3 tools/accuracy_study.py --out out/accuracy [--cases schwarz_p:0,gyroid:35]
        [--axes time_step,modulus,wall,shell,skin,cell_size,switches,seed,coulomb_cap,precision] [--jobs 2]

Runs already complete in --out are reused and stopped ones resumed from their checkpoint (their CPU
time the sum of the tries), so a stopped study continues where it was; a run made with other
settings than the study's is refused (the studies' rule, tpms_runs.run_state).
"""
import argparse
import concurrent.futures as cf
import json
import os
import shutil
import subprocess
import sys
import time
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree or the installed share/
sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import tpms_runs  # noqa: E402
DEFAULT_SCENE = os.path.join(ROOT, "data", "scenes", "default.toml")
D_P = 45e-6
PAPER_E = 2.11e6
MARKS = (1.0, 2.0, 4.0)

# axis -> [(label, overrides, reference?)]; overrides: keys of settings() below.
AXES = {
    "time_step": [("dt 0.25 us", {"time_step": 0.25e-6}, True), ("dt 0.5 us", {"time_step": 0.5e-6}, False),
                  ("dt 1 us (paper)", {}, False), ("dt 2 us", {"time_step": 2e-6}, False)],
    # Delta t kept at the same fraction of the Rayleigh time (which goes as E^-1/2).
    "modulus": [("E 211 MPa", {"youngs_modulus": 100 * PAPER_E, "time_step": 0.1e-6}, True),
                ("E 21.1 MPa", {"youngs_modulus": 10 * PAPER_E, "time_step": 1e-6 / 10 ** 0.5}, False),
                ("E 2.11 MPa (paper)", {}, False)],
    "wall": [("particles (paper)", {}, False), ("sdf voxel 5 um", {"wall": "sdf", "voxel": "5um"}, True),
             ("sdf voxel 10 um", {"wall": "sdf", "voxel": "10um"}, False),
             ("sdf voxel 15 um", {"wall": "sdf", "voxel": "15um"}, False)],
    "shell": [("levelset (paper)", {}, True), ("distance", {"shell": "distance"}, False)],
    "skin": [("skin 2.5 um", {"skin": "2.5um"}, False), ("skin 5 um (paper)", {}, True),
             ("skin 10 um", {"skin": "10um"}, False)],
    "cell_size": [("L 24 d_p", {}, False), ("L 30 d_p", {"cells_dp": 30}, True)],
    "switches": [("needed kernels only", {}, True),
                 ("cohesion kernel on", {"always_cohesion_kernel": True}, False),
                 ("rolling kernel on", {"always_rolling_kernel": True}, False),
                 ("frozen pairs listed", {"list_frozen_pairs": True}, False),
                 ("unreachable wall kept", {"keep_unreachable_wall": True}, False)],
    "seed": [("seed 1", {}, True), ("seed 2", {"seed": 2}, False), ("seed 3", {"seed": 3}, False)],
    # Not an accuracy setting but a model choice (docs/PHYSICS.md 2.5): the gap is how far the
    # two LIGGGHTS behaviours part, against the seed spread; the same at k_c = 0.
    "coulomb_cap": [("repulsive cap (default)", {}, True), ("net cap", {"coulomb_cap": "net"}, False)],
    # [run] precision (docs/DESIGN.md "Precision") on three packings: each mixed run's gap to
    # the double run of its own seed is the precision's cost, read against the double seeds'
    # spread (the report's "precision against the seed spread" table).
    "precision": [(f"{p}, seed {seed}" + (" (paper)" if p == "double" and seed == 1 else ""),
                   ({"precision": "mixed"} if p == "mixed" else {}) | ({"seed": seed} if seed > 1 else {}),
                   p == "double" and seed == 1)
                  for seed in (1, 2, 3) for p in ("double", "mixed")],
}
# Where runs, report and figure go unless told; the report's command line names any other.
DEFAULT_PATHS = {"out": os.path.join(ROOT, "out", "accuracy"), "doc": os.path.join(ROOT, "docs", "ACCURACY.md"),
                 "png": os.path.join(ROOT, "docs", "figures", "accuracy.png")}
BED_KEYS = ("type", "cells_dp", "shell", "seed", "keep_unreachable_wall")


def settings(case, cells_dp, end):
    s = {"type": case[0], "kc": case[1], "cells_dp": cells_dp, "thickness_dp": 4, "shell": "levelset",
         "seed": 1, "keep_unreachable_wall": False, "youngs_modulus": PAPER_E, "time_step": 1e-6,
         "end": end, "wall": "particles", "voxel": "15um", "skin": "5um", "always_cohesion_kernel": False,
         "always_rolling_kernel": False, "list_frozen_pairs": False, "coulomb_cap": "repulsive",
         "precision": "double"}
    return s


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return json.dumps(v)
    return repr(v)


def toml(s):
    """The scene config of settings s: data/scenes/default.toml with the settings' keys replaced."""
    with open(DEFAULT_SCENE, "rb") as f:
        c = tomllib.load(f)
    l_m = s["cells_dp"] * D_P
    t_scale = (2 * l_m / 9.81) ** 0.5
    outputs = int(round(s["end"] / 0.165))
    every = int(round(0.165 * t_scale / s["time_step"]))
    c["cell"].update(type=s["type"], size=f"{s['cells_dp'] * 45}um", thickness=f"{s['thickness_dp'] * 45}um",
                     shell=s["shell"])
    c["bed"].update(seed=s["seed"], keep_unreachable_wall=s["keep_unreachable_wall"])
    c["material"].update(youngs_modulus=s["youngs_modulus"], cohesion_kJ_per_m3=s["kc"],
                         coulomb_cap=s["coulomb_cap"])
    c["run"].update(time_step=s["time_step"], steps=every * outputs, output_every=every, wall=s["wall"],
                    voxel=s["voxel"], skin=s["skin"], always_cohesion_kernel=s["always_cohesion_kernel"],
                    always_rolling_kernel=s["always_rolling_kernel"], list_frozen_pairs=s["list_frozen_pairs"])
    if s["precision"] != "double":  # the default, which a run's config.toml does not write either
        c["run"]["precision"] = s["precision"]
    return "".join(f"[{table}]\n" + "".join(f"{k} = {toml_value(v)}\n" for k, v in keys.items()) + "\n"
                   for table, keys in c.items())


def slug(text):
    return "".join(c if c.isalnum() else "_" for c in text).strip("_")


def run(cmd, log, append=False):
    """Runs cmd; returns its exit code and CPU seconds (user + system), which other load on the
    machine changes far less than wall time."""
    with open(log, "a" if append else "w") as f:
        p = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, env=dict(os.environ, OMP_WAIT_POLICY="PASSIVE"))
        _, status, usage = os.wait4(p.pid, 0)
    return os.waitstatus_to_exitcode(status), usage.ru_utime + usage.ru_stime


def must_run(cmd, log):
    code, cpu = run(cmd, log)
    if code != 0:
        sys.exit(f"accuracy_study: '{' '.join(cmd)}' failed (exit {code}); see {log}")
    return cpu


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=DEFAULT_PATHS["out"])
    ap.add_argument("--cases", default="schwarz_p:0,schwarz_p:35,gyroid:0,gyroid:35")
    ap.add_argument("--axes", default=",".join(AXES))
    ap.add_argument("--cells-dp", type=int, default=24, help="reference cell size in d_p (4 d_p shell: >= 24)")
    ap.add_argument("--end", type=float, default=4.125, help="end time, t/sqrt(2L/g)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--tpms-dem", default=os.path.join(ROOT, "build", "tools", "tpms_dem"))
    ap.add_argument("--doc", default=DEFAULT_PATHS["doc"])
    ap.add_argument("--png", default=DEFAULT_PATHS["png"])
    a = ap.parse_args()
    cases = []
    for c in a.cases.split(","):
        typ, _, kc = c.partition(":")
        cases.append((typ, float(kc)))
    axes = a.axes.split(",")
    for ax in axes:
        if ax not in AXES:
            sys.exit(f"accuracy_study: unknown axis '{ax}' (valid: {', '.join(AXES)})")
    if not os.access(a.tpms_dem, os.X_OK):
        sys.exit(f"accuracy_study: no tpms_dem at {a.tpms_dem} (build first: tools/build.sh)")
    os.makedirs(a.out, exist_ok=True)

    # Every (case, axis, setting) -> its settings; identical settings share one run.
    jobs = {}
    table = []
    for case in cases:
        for ax in axes:
            for label, over, ref in AXES[ax]:
                if ax == "switches" and label == "cohesion kernel on" and case[1] > 0:
                    continue  # the scene needs it already
                s = settings(case, a.cells_dp, a.end)
                s.update(over)
                key = slug(f"{case[0]}_kc{case[1]:g}_" + "_".join(f"{k}{v}" for k, v in sorted(over.items())))
                jobs[key] = s
                table.append((case, ax, label, ref, key))

    def bed_path(s):
        return os.path.join(a.out, "scenes", slug("_".join(f"{k}{s[k]}" for k in BED_KEYS)) + ".h5")

    os.makedirs(os.path.join(a.out, "scenes"), exist_ok=True)
    beds = {bed_path(s): s for s in jobs.values()}

    def pack(path):
        if os.path.exists(path):
            return
        cfg = path[:-3] + ".toml"
        with open(cfg, "w") as f:
            f.write(toml(beds[path]))
        must_run([a.tpms_dem, "pack", "--config", cfg, "--out", path], path[:-3] + ".log")

    def evacuate(key):
        s = jobs[key]
        d = os.path.join(a.out, "runs", key)
        os.makedirs(os.path.join(a.out, "runs"), exist_ok=True)
        cfg = d + ".toml"
        with open(cfg, "w") as f:
            f.write(toml(s))
        # The studies' rule: finished (summary.json) is reused, stopped (checkpoint.bin) resumed,
        # anything else started afresh; a run made with other settings is refused.
        try:
            state = tpms_runs.run_state(d, bed_path(s), ["--config", cfg])
            if state == "done" and not os.path.exists(d + ".cpu"):
                shutil.rmtree(d)  # finished, but its CPU time (what this study measures) is lost
                state = tpms_runs.run_state(d, bed_path(s), ["--config", cfg])
        except tpms_runs.RunError as e:
            sys.exit(f"accuracy_study: {e}")
        if state == "done":
            return key
        partial = d + ".cpu_partial"  # the CPU time of the tries so far of a stopped run
        if state == "fresh" and os.path.exists(partial):
            os.unlink(partial)
        cmd = [a.tpms_dem, "evacuate", "--threads", "1"] + (
            ["--resume", d] if state == "resume" else ["--scene", bed_path(s), "--out", d, "--config", cfg])
        code, cpu = run(cmd, d + ".log", append=state == "resume")
        if os.path.exists(partial):
            with open(partial) as f:
                cpu += float(f.read())
        if code != 0:
            with open(partial, "w") as f:
                f.write(f"{cpu:.3f}\n")
            sys.exit(f"accuracy_study: '{' '.join(cmd)}' " + ("stopped (run the study again to resume)"
                                                               if code == 130 else f"failed (exit {code})")
                     + f"; see {d}.log")
        with open(d + ".cpu", "w") as f:
            f.write(f"{cpu:.3f}\n")
        if os.path.exists(partial):
            os.unlink(partial)
        return key

    t0 = time.time()
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        list(ex.map(pack, sorted(beds)))
    # Longest first, so the pool stays busy to the end.
    order = sorted(jobs, key=lambda k: -(1e-6 / jobs[k]["time_step"]) * jobs[k]["cells_dp"] ** 3.5)
    done = 0
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        for key in ex.map(evacuate, order):
            done += 1
            print(f"accuracy_study: {done}/{len(order)} runs done ({key}), {time.time() - t0:.0f} s", flush=True)

    write_report(a, cases, axes, table)


def baseline(entries):
    """The label of an axis' paper setting (the cost unit): the first setting otherwise."""
    for label, _ in entries:
        if "(paper)" in label or label in ("needed kernels only", "seed 1"):
            return label
    return entries[0][0]


def largest_gap(r, ref):
    """The largest |difference| (points) of curve r from curve ref over the times both reach."""
    grid = ref["t"][ref["t"] <= min(ref["t"][-1], r["t"][-1]) + 1e-9]
    return float(np.max(np.abs(np.interp(grid, r["t"], r["p"]) - np.interp(grid, ref["t"], ref["p"]))))


def precision_table(cases, rows):
    """Each mixed run against the double run of its own seed, beside the double seeds' spread."""
    lines = ["## Precision against the seed spread", "",
             "Per case: the largest gap of each mixed run to the double run on the same packing, and the "
             "largest gap between any two double runs of the three packings (the seed spread).", "",
             "| case | mixed vs double, seed 1 / 2 / 3 (pp) | double seeds, largest pairwise gap (pp) | "
             "R(end) double / mixed per seed (%) |", "|---|---|---|---|"]
    for case in cases:
        double = [rows[(case, "precision", f"double, seed {k}" + (" (paper)" if k == 1 else ""))] for k in (1, 2, 3)]
        mixed = [rows[(case, "precision", f"mixed, seed {k}")] for k in (1, 2, 3)]
        gaps = [largest_gap(m, d) for m, d in zip(mixed, double)]
        spread = max(largest_gap(double[i], double[j]) for i in range(3) for j in range(i + 1, 3))
        ends = ", ".join(f"{d['p'][-1]:.2f} / {m['p'][-1]:.2f}" for d, m in zip(double, mixed))
        lines.append(f"| {case[0]}, k_c = {case[1]:g} | {' / '.join(f'{g:.2f}' for g in gaps)} | {spread:.2f} | "
                     f"{ends} |")
    return lines + [""]


def write_report(a, cases, axes, table):
    rows = {}
    for case, ax, label, ref, key in table:
        d = os.path.join(a.out, "runs", key)
        run_dir = tpms_runs.RunDir(d)
        c = run_dir.held_retention()
        t, p = c.t_norm, c.percent
        js = run_dir.summary
        with open(d + ".cpu") as f:
            cpu = float(f.read())
        rows[(case, ax, label)] = dict(t=t, p=p, ref=ref, wall=js["wall_time_s"], cpu=cpu,
                                       rate=js["particle_steps_per_s"],
                                       leaked=js.get("leaked_through_wall", 0), trapped=js["trapped_initial"])
    lines = [
        "# Accuracy against cost",
        "",
        "Generated by `/usr/bin/python3 tools/accuracy_study.py " + " ".join(
            f"--{k.replace('_', '-')} {v}" for k, v in (("cases", ",".join(f"{c[0]}:{c[1]:g}" for c in cases)),
                                                         ("axes", ",".join(axes)), ("cells_dp", a.cells_dp),
                                                         ("end", a.end), ("jobs", a.jobs))) +
        "".join(f" --{k} {os.path.relpath(os.path.abspath(getattr(a, k)), ROOT)}" for k in DEFAULT_PATHS
                if os.path.abspath(getattr(a, k)) != DEFAULT_PATHS[k]) + "`.",
        "",
        f"Reference scene: a {a.cells_dp} d_p cell, 4 d_p level-set shell, the paper's material and protocol "
        "(PHYSICS.md §1, 5), particle walls, one thread per run, "
        f"{a.jobs} runs at a time on this machine's 2 cores; retention to t* = t/sqrt(2L/g) = {a.end:g}.",
        "Each axis changes one setting from the paper's; `gap` is the largest |difference| in retention "
        "(percentage points) from the axis' reference curve (marked *, its most accurate setting) over the "
        "output times both share. `cpu s` is the CPU time of the whole `tpms_dem evacuate` process (reading the "
        "scene, SDF meshing and grid for sdf walls, the run, its outputs), `cost ×` that over the axis' paper "
        "setting: CPU time, because other runs shared the cores and stretched wall times unevenly. `wall s` is "
        "the evacuation loop's wall time and `p-steps/s` mobile particle-steps per wall second, both as "
        "measured under that load. The seed rows are the noise floor a gap should be read against.",
        "",
    ]
    for case in cases:
        lines += [f"## {case[0]}, k_c = {case[1]:g} kJ/m³", "",
                  "| axis | setting | R(1) % | R(2) % | R(4) % | R(end) % | gap pp | cpu s | cost × | wall s | p-steps/s |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for ax in axes:
            entries = [(label, rows[(case, ax, label)]) for c, x, label, _, _ in table if c == case and x == ax]
            refs = [r for _, r in entries if r["ref"]]
            for label, r in entries:
                ref = refs[0]
                gap = largest_gap(r, ref)
                at = [f"{np.interp(m, r['t'], r['p']):.2f}" if m <= r["t"][-1] + 1e-9 else "–" for m in MARKS]
                r["gap"] = gap
                base = rows[(case, ax, baseline(entries))]["cpu"]
                lines.append(f"| {ax} | {label}{' *' if r['ref'] else ''} | {at[0]} | {at[1]} | {at[2]} | "
                             f"{r['p'][-1]:.2f} | {gap:.2f} | {r['cpu']:.1f} | {r['cpu'] / base:.2f} | "
                             f"{r['wall']:.1f} | {r['rate']:.3g} |")
                if r["leaked"]:
                    lines[-1] += f" ({r['leaked']} leaked)"
        lines.append("")
    if "precision" in axes:
        lines += precision_table(cases, rows)
    # Hand-written findings between the markers survive a rerun.
    findings = "<!-- findings -->\n<!-- /findings -->"
    if os.path.exists(a.doc):
        old = open(a.doc).read()
        if "<!-- findings -->" in old and "<!-- /findings -->" in old:
            findings = old[old.index("<!-- findings -->"):old.index("<!-- /findings -->") + len("<!-- /findings -->")]
    lines[2:2] = [findings, ""]
    with open(a.doc, "w") as f:
        f.write("\n".join(lines) + "\n")

    ncols = min(2, len(cases))
    nrows = (len(cases) + ncols - 1) // ncols
    fig, axs = plt.subplots(nrows, ncols, figsize=(7 * ncols, 5 * nrows), squeeze=False)
    for ax in axs.flat[len(cases):]:
        ax.set_visible(False)
    for k, case in enumerate(cases):
        ax = axs.flat[k]
        for axis in axes:
            pts = [(rows[(case, axis, label)], label) for c, x, label, _, _ in table if c == case and x == axis]
            base = rows[(case, axis, baseline([(label, r) for r, label in pts]))]["cpu"]
            xs = [r["cpu"] / base for r, _ in pts]
            ys = [r["gap"] for r, _ in pts]
            ax.plot(xs, ys, "o-", label=axis, alpha=0.8)
            for (r, label), x, y in zip(pts, xs, ys):
                if y > 0.5 or x > 1.5 or x < 0.7:  # the rest sit at the paper's point
                    ax.annotate(label.replace(" (paper)", ""), (x, y), fontsize=7, alpha=0.8)
        ax.set_xscale("log")
        ax.set_xlabel("CPU time / the paper's setting")
        ax.set_ylabel("largest gap to the axis reference (pp)")
        ax.set_title(f"{case[0]}, k_c = {case[1]:g} kJ/m³")
        ax.grid(alpha=0.3)
    axs[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(a.png, dpi=120)
    print(f"accuracy_study: wrote {a.doc} and {a.png}")


if __name__ == "__main__":
    main()
