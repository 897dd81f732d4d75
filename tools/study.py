#!/usr/bin/python3
"""The study scripts' Python: the tables and figures they write from their run directories,
and the skip/resume rule they share (tpms_runs.run_state, the rule of `tpms_dem sweep`).

  study.py run-state RUN SCENE [-- EVACUATE_OPTIONS...]   prints done, resume or fresh
  study.py lattice-table OUT        lattice_study.sh: OUT/lattices.csv, its rows on stdout
  study.py part-table OUT --types T... --seeds S...   part_study.sh: a markdown table
  study.py powder-table OUT         powder_study.sh: a markdown table, OUT/powder.csv
  study.py protocol-table OUT       protocol_study.sh: OUT/protocols.csv, its rows on stdout
  study.py protocol-figures OUT     protocol_study.sh: orientation, rotation, vibration maps
  study.py orifice-table OUT [--figure PNG]   orifice_study.sh: OUT/orifice.csv, OUT/critical_width.csv
  study.py drain-map-table OUT --chart DESIGN_CHART.md [--figure PNG]   drain_map_study.sh:
                                    the map beside the chart's DEM, OUT/drain_map_vs_dem.csv
  study.py chart-band-table OUT --chart DESIGN_CHART.md   the chart's ensembles in OUT (the sweep's
                                    --out): the table of DESIGN_CHART.md "The cohesive points as bands"
  study.py chart-rest-table OUT --chart-runs CHART [--draining]   chart_rest_study.sh: the chart's runs taken on to
                                    rest, OUT/chart_rest.csv and the table of DESIGN_CHART.md
  study.py drain-map-parts-table OUT   drain_map_parts_study.sh: OUT/drain_map_parts.csv
  study.py discharge-figures OUT [--figures DIR] [--compare DIR=LABEL ...]   discharge_study.sh: Beverloo's fit per packing,
                                    the clogging table, the Hall times (beverloo.png, clogging.png,
                                    hall_kc.png)
  study.py poured-table OUT [--figure PNG]   poured_study.sh: the poured packing fraction and
                                    apparent density per k_c (mean +- sd over the packings)
  study.py sdf-vs-mesh-table OUT    sdf_vs_mesh_study.sh: a markdown table, OUT/sdf_vs_mesh.csv
  study.py realizations ENSEMBLE... --out CSV   realizations_study.sh: the spread of the final
                                    retention, R(1), R(2), R(4) against the number of realizations,
                                    and the n at which the median's uncertainty is below 1 point
  study.py packing-protocol-table OUT   packing_protocol_study.sh: the beds' contacts and the
                                    retention per packing protocol, OUT/packing_protocols.csv
  study.py paper-contacts RUN... --out CSV [--figure PNG]   paper_spread_study.sh: the runs'
                                    paper-time contacts beside the study's Figs. 10 and 11
  study.py ensembles ENSEMBLE ENSEMBLE [--labels A B] [--times T,...]   two ensembles of one case
                                    (tpms_dem's and LIGGGHTS', say) side by side: medians, ranges,
                                    how often each median lies in the other's range
  study.py vs-liggghts-table WORK [MAX_PP]   vs_liggghts_evacuation.sh: the curves side by
                                    side; exit status 1 when particles and LIGGGHTS differ by
                                    MAX_PP points or more (default 3)

A bad or missing input gives a one-line error naming the path and exit status 1.
"""

import argparse
import csv
import glob
import json
import math
import os
import statistics
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree or the installed share/
sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from tpms_runs import (T_LABEL, TYPE_NAMES, RunDir, RunError, find_runs, read_json, read_number_file,  # noqa: E402
                       run_command, run_state, scene_attribute)

PROG = "study.py"
TOOLS = os.path.dirname(os.path.realpath(__file__))


def write_csv(path, header, rows):
    """Rows (lists) under a header, written atomically (a temporary file renamed into place)."""
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    os.replace(tmp, path)


def pyplot():
    """matplotlib's pyplot, headless (imported only by the tables that draw a figure)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save_figure(fig, path):
    """A figure as a PNG, written under a temporary name and renamed into place."""
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=130)
    os.replace(tmp, path)
    print(f"wrote {path}")


def need(runs, what, out):
    if not runs:
        raise RunError(f"no finished run ({what}) in '{out}'")
    return runs


# ----------------------------------------------------------------------------- run-state


def cmd_run_state(a):
    options = a.options[1:] if a.options[:1] == ["--"] else a.options
    print(run_state(a.run, a.scene, options))


# ----------------------------------------------------------------------------- lattice_study.sh


def lattice_rows(out):
    """One row per finished run OUT/*_kc*: final retention, R(1), wall time, the final
    retention of the least and most retaining cell and of each layer of cells (bottom up)."""
    rows = []
    for run in need(find_runs(out, "*_kc*", finished=True), "*_kc*/summary.json", out):
        s = run.summary
        r1 = run.retention_at(1.0)
        cells = run.cells
        if cells is None or cells.final is None:
            raise RunError(f"'{run.summary_json}' has no cell_retention")
        finals = [c["final_retention_percent"] for c in cells.final]
        rows.append({"run": run.name, "type": s["type"], "cells": s["cells"], "periodic": s.get("periodic", ""),
                     "kc_kJ_per_m3": s["cohesion_kJ_per_m3"], "trapped_initial": s["trapped_initial"],
                     "R1_percent": f"{r1:.2f}", "final_percent": f"{s['final_retention_percent']:.3f}",
                     "t_norm_end": f"{s['t_norm_end']:.3f}", "stopped_at_rest": s["stopped_at_rest"],
                     "cell_min_max_percent": f"{min(finals):.2f}/{max(finals):.2f}",
                     "layers_bottom_up_percent": "/".join(f"{100 * b / a:.2f}" for _, a, b in cells.layers()),
                     "wall_s": f"{s['wall_time_s']:.0f}", "p_steps_per_s": f"{s['particle_steps_per_s']:.3e}"})
    return rows


def cmd_lattice_table(a):
    rows = lattice_rows(a.out)
    write_csv(os.path.join(a.out, "lattices.csv"), list(rows[0].keys()), [list(r.values()) for r in rows])
    for r in rows:
        print(",".join(str(v) for v in r.values()))


# ----------------------------------------------------------------------------- part_study.sh


def part_lines(out, types, seeds):
    """The markdown table of part_study.sh: each TYPE_sSEED_part against _A and _B together."""
    def curve(name):
        c = RunDir(os.path.join(out, name)).retention
        return [(float(t), int(n)) for t, n in zip(c.t_norm, c.count)]

    def at(c, t):  # the output nearest to t
        return min(c, key=lambda p: abs(p[0] - t))[1]

    lines = ["| cell | seed | trapped: part / A + B | R(1) %: part / A + B | R(2) % | final % | largest difference (points) |",
             "|---|---|---|---|---|---|---|"]
    for t in types:
        for s in seeds:
            p, a, b = (curve(f"{t}_s{s}_{k}") for k in ("part", "A", "B"))
            n = min(len(p), len(a), len(b))
            both = [(a[i][0], a[i][1] + b[i][1]) for i in range(n)]

            def pct(c, i):
                return 100.0 * c[i][1] / c[0][1]

            def r(c, x):
                return 100.0 * at(c, x) / c[0][1]

            worst = max(abs(pct(p, i) - pct(both, i)) for i in range(n))
            lines.append(f"| {t} | {s} | {p[0][1]} / {both[0][1]} | {r(p, 1):.2f} / {r(both, 1):.2f} "
                         f"| {r(p, 2):.2f} / {r(both, 2):.2f} "
                         f"| {pct(p, len(p) - 1):.3f} / {100.0 * (a[-1][1] + b[-1][1]) / both[0][1]:.3f} | {worst:.2f} |")
    return lines


def cmd_part_table(a):
    print("\n".join(part_lines(a.out, a.types, a.seeds)))


# ----------------------------------------------------------------------------- powder_study.sh

POWDER_HEADER = ["cell", "bed", "kc", "trapped", "wall", "R1_percent", "R2_percent", "final_percent", "end_t_norm",
                 "wall_time_s"]


def powder_rows(out):
    """One row per finished run OUT/CELL_BED_kcK (a run at rest holds its value)."""
    rows = []
    for run in need(find_runs(out, "*_kc*", finished=True), "*_kc*/summary.json", out):
        s = run.summary
        t, p = run.retention.t_norm, run.retention.percent
        scene, kc = run.name.rsplit("_kc", 1)
        cell, bed = scene.rsplit("_", 1)
        wall = int(scene_attribute(os.path.join(out, f"{scene}.h5"), "count_wall"))
        rows.append([cell, bed, kc, s["trapped_initial"], wall, run.retention_at(1.0, hold=True),
                     run.retention_at(2.0, hold=True), float(p[-1]), float(t[-1]), s["wall_time_s"]])
    return rows


def cmd_powder_table(a):
    rows = powder_rows(a.out)
    print("| cell | bed | k_c | trapped | wall | R(1) % | R(2) % | final % | ended at t* | wall time s |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for row in rows:
        print(f"| {row[0]} | {row[1]} | {row[2]} | {row[3]} | {row[4]} | {row[5]:.2f} | {row[6]:.2f} | {row[7]:.3f} "
              f"| {row[8]:.2f} | {row[9]:.0f} |")
    write_csv(os.path.join(a.out, "powder.csv"), POWDER_HEADER, rows)


# ----------------------------------------------------------------------------- orifice_study.sh

ORIFICE_HEADER = ["D_over_dp", "kc", "seed", "trapped", "final_percent", "end_t_norm", "at_rest", "flows"]
CRITICAL_HEADER = ["kc", "w_c_over_dp", "largest_all_clog_over_dp", "smallest_all_flow_over_dp", "seeds"]


def orifice_rows(out):
    """One row per finished run OUT/D<D>_kc<K>_s<SEED>: a hopper flows when it discharged more
    than half its powder."""
    rows = []
    for run in need(find_runs(out, "D*_kc*_s*", finished=True), "D*_kc*_s*/summary.json", out):
        d, rest = run.name[1:].split("_kc")
        kc, seed = rest.split("_s")
        s = run.summary
        final = float(s["final_retention_percent"])
        rows.append([float(d), float(kc), int(seed), s["trapped_initial"], final, s["t_norm_end"],
                     bool(s["stopped_at_rest"]), final < 50.0])
    rows.sort(key=lambda r: (r[1], r[0], r[2]))
    return rows


def critical_widths(rows):
    """Per k_c: the orifice (d_p) at which half the seeds flow, interpolated linearly in the share
    that flows between the tested orifices on either side (the first crossing from below); inf
    where no orifice tested lets half of them flow, 0 where the smallest one already does."""
    out = []
    for kc in sorted({r[1] for r in rows}):
        by_d = {}
        for r in rows:
            if r[1] == kc:
                by_d.setdefault(r[0], []).append(r[7])
        ds = sorted(by_d)
        share = [sum(by_d[d]) / len(by_d[d]) for d in ds]
        w = float("inf")
        for i, (d, f) in enumerate(zip(ds, share)):
            if f >= 0.5:
                w = d if i == 0 else ds[i - 1] + (0.5 - share[i - 1]) / (f - share[i - 1]) * (d - ds[i - 1])
                break
        all_clog = max([d for d, f in zip(ds, share) if f == 0.0], default=0.0)
        all_flow = min([d for d, f in zip(ds, share) if f == 1.0], default=float("inf"))
        out.append([kc, w, all_clog, all_flow, max(len(v) for v in by_d.values())])
    return out


def cmd_orifice_table(a):
    rows = orifice_rows(a.out)
    print("| D (d_p) | k_c | seed | trapped | final % | ended at t* | flows |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        rest = " (at rest)" if r[6] else ""
        print(f"| {r[0]:g} | {r[1]:g} | {r[2]} | {r[3]} | {r[4]:.2f} | {r[5]:.2f}{rest} | {'yes' if r[7] else 'no'} |")
    write_csv(os.path.join(a.out, "orifice.csv"), ORIFICE_HEADER, rows)
    crit = critical_widths(rows)
    print()
    print("| k_c | w_c (d_p) | all clog up to (d_p) | all flow from (d_p) | seeds |")
    print("|---|---|---|---|---|")
    for c in crit:
        print(f"| {c[0]:g} | {c[1]:.2f} | {c[2]:g} | {c[3]:g} | {c[4]} |")
    write_csv(os.path.join(a.out, "critical_width.csv"), CRITICAL_HEADER, crit)
    if a.figure:
        plt = pyplot()
        fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.2))
        for kc in sorted({r[1] for r in rows}):
            ds = sorted({r[0] for r in rows if r[1] == kc})
            share = [sum(r[7] for r in rows if r[1] == kc and r[0] == d) / sum(1 for r in rows if r[1] == kc and r[0] == d)
                     for d in ds]
            left.plot(ds, share, marker="o", label=f"k_c = {kc:g}")
        left.axhline(0.5, color="grey", lw=0.6, ls=":")
        left.set_xlabel("orifice D (d_p)")
        left.set_ylabel("share of packings that flow")
        left.legend(fontsize=8)
        kcs = [c[0] for c in crit if c[1] != float("inf")]
        w = [c[1] for c in crit if c[1] != float("inf")]
        lo = [c[1] - c[2] for c in crit if c[1] != float("inf")]
        hi = [c[3] - c[1] if c[3] != float("inf") else 0.0 for c in crit if c[1] != float("inf")]
        right.errorbar(kcs, w, yerr=[lo, hi], marker="s", capsize=3)
        right.set_xlabel("k_c (kJ/m³)")
        right.set_ylabel("critical width w_c (d_p)")
        right.set_title("half the packings flow; bars: all clog / all flow (where tried)", fontsize=9)
        save_figure(fig, a.figure)


# ----------------------------------------------------------------------------- discharge_study.sh

ORIFICE_TEST_COLUMNS = ("D_over_d", "kc_kJ_per_m3", "seed", "W_kg_per_s", "W_early_kg_per_s", "W_late_kg_per_s",
                        "discharged_spheres", "clogged", "t_end_s")
FIT_COLUMNS = ("kc_kJ_per_m3", "C", "C_se", "k", "k_se", "a", "b", "hall_s_per_50g", "hall_s_low", "hall_s_high")


def calibrate_rows(paths, columns, what):
    """The rows of `tpms_dem calibrate` CSVs that have these columns."""
    rows = []
    for path in paths:
        try:
            with open(path, newline="") as f:
                r = csv.DictReader(f)
                if not r.fieldnames or any(c not in r.fieldnames for c in columns):
                    raise RunError(f"'{path}' is not a 'tpms_dem calibrate' {what} CSV")
                rows += [dict(row, path=path) for row in r]
        except OSError as e:
            raise RunError(f"'{path}': {e.strerror}")
    return rows


def stage_files(out, stage):
    """OUT/<stage>_*.csv and their fits, OUT/<stage>_*_fit.csv."""
    names = sorted(n for n in os.listdir(out) if n.startswith(stage + "_") and n.endswith(".csv"))
    runs = [os.path.join(out, n) for n in names if not n.endswith("_fit.csv")]
    fits = [os.path.join(out, n) for n in names if n.endswith("_fit.csv")]
    return runs, fits


def mean_sd(xs):
    m = sum(xs) / len(xs)
    return m, ((sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) ** 0.5 if len(xs) > 1 else float("nan"))


def beverloo_table(out, figure):
    runs, fits = stage_files(out, "beverloo")
    if not runs:
        return
    rows = calibrate_rows(runs, ORIFICE_TEST_COLUMNS, "--test orifice")
    flowing = [r for r in rows if r["W_kg_per_s"] != "" and r["clogged"] == "false"]
    print("Beverloo: W per orifice over the packings")
    print("| D (d_p) | packings | W (mg/s) | sd | early / late |")
    print("|---|---|---|---|---|")
    for dd in sorted({float(r["D_over_d"]) for r in flowing}):
        mine = [r for r in flowing if float(r["D_over_d"]) == dd]
        m, sd = mean_sd([float(r["W_kg_per_s"]) for r in mine])
        el = " ".join(f"{float(r['W_early_kg_per_s']) / float(r['W_late_kg_per_s']):.3f}" for r in mine
                      if r["W_late_kg_per_s"] != "")
        print(f"| {dd:g} | {len(mine)} | {m * 1e6:.4g} | {sd * 1e6:.2g} | {el} |")
    fit_rows = [f for f in calibrate_rows(fits, FIT_COLUMNS, "fit") if f["C"] != ""]
    print("| packing (file) | C | k |")
    print("|---|---|---|")
    for f in fit_rows:
        print(f"| {os.path.basename(f['path'])} | {float(f['C']):.3f} +- {float(f['C_se']):.3f} | "
              f"{float(f['k']):.2f} +- {float(f['k_se']):.2f} |")
    if len(fit_rows) > 1:
        c, c_sd = mean_sd([float(f["C"]) for f in fit_rows])
        k, k_sd = mean_sd([float(f["k"]) for f in fit_rows])
        print(f"over {len(fit_rows)} packings: C = {c:.3f} +- {c_sd:.3f}, k = {k:.2f} +- {k_sd:.2f} (mean +- sd)")
    if figure and fit_rows:
        plt = pyplot()
        fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.2))
        for f in fit_rows:
            mine = [r for r in flowing if r["path"] == f["path"].replace("_fit.csv", ".csv")]
            xs = [float(r["D_over_d"]) for r in mine]
            a, b = float(f["a"]), float(f["b"])
            line = [-b / a + 0.05 * i * (max(xs) * 1.05 + b / a) for i in range(21)]
            label = f"{os.path.basename(f['path'])[:-8]}: C = {float(f['C']):.3f}, k = {float(f['k']):.2f}"
            dots = left.plot(xs, [float(r["W_kg_per_s"]) * 1e6 for r in mine], "o", label=label)
            left.plot(line, [max(a * x + b, 0) ** 2.5 * 1e6 for x in line], color=dots[0].get_color(), lw=0.8)
            right.plot(xs, [float(r["W_kg_per_s"]) ** 0.4 for r in mine], "o", color=dots[0].get_color())
            right.plot(line, [a * x + b for x in line], color=dots[0].get_color(), lw=0.8)
        left.set_xlabel("orifice D (d_p)")
        left.set_ylabel("W (mg/s)")
        left.legend(fontsize=7)
        right.set_xlabel("orifice D (d_p)")
        right.set_ylabel("W^(2/5) ((kg/s)^(2/5))")
        right.set_title("Beverloo: a straight line crossing zero at D = k d_p", fontsize=9)
        save_figure(fig, os.path.join(figure, "beverloo.png"))


def clog_table(out, figure):
    """Per orifice: the share of runs that clogged within their run time and the mean number of
    spheres between clogs. A run that did not clog is a censored avalanche, so the mean is the
    exponential distribution's maximum-likelihood estimate, all spheres discharged over the
    number of clogs (a lower bound, marked >, where none clogged)."""
    runs, _ = stage_files(out, "clog")
    if not runs:
        return
    rows = calibrate_rows(runs, ORIFICE_TEST_COLUMNS, "--test orifice")
    table = []
    for kc in sorted({float(r["kc_kJ_per_m3"]) for r in rows}):
        for dd in sorted({float(r["D_over_d"]) for r in rows if float(r["kc_kJ_per_m3"]) == kc}):
            mine = [r for r in rows if float(r["kc_kJ_per_m3"]) == kc and float(r["D_over_d"]) == dd]
            clogs = sum(r["clogged"] == "true" for r in mine)
            spheres = sum(int(r["discharged_spheres"]) for r in mine)
            table.append([kc, dd, len(mine), clogs, clogs / len(mine), spheres,
                          spheres / clogs if clogs else float("inf"), max(float(r["t_end_s"]) for r in mine)])
    print("Clogging")
    print("| k_c | D (d_p) | runs | clogged | share clogged | spheres out | mean spheres between clogs |")
    print("|---|---|---|---|---|---|---|")
    for t in table:
        mean = f"{t[6]:.0f}" if t[3] else f"> {t[5]}"
        print(f"| {t[0]:g} | {t[1]:g} | {t[2]} | {t[3]} | {t[4]:.2f} | {t[5]} | {mean} |")
    if figure:
        plt = pyplot()
        fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.2))
        for kc in sorted({t[0] for t in table}):
            mine = [t for t in table if t[0] == kc]
            left.plot([t[1] for t in mine], [t[4] for t in mine], marker="o", label=f"k_c = {kc:g}")
            finite = [t for t in mine if t[3]]
            right.semilogy([t[1] for t in finite], [t[6] for t in finite], marker="o", label=f"k_c = {kc:g}")
            bound = [t for t in mine if not t[3]]
            if bound:
                right.semilogy([t[1] for t in bound], [t[5] for t in bound], "^", color="grey",
                               label="none clogged: the spheres out (a lower bound)")
        left.set_xlabel("orifice D (d_p)")
        left.set_ylabel(f"share of runs clogged within {max(t[7] for t in table):g} s")
        left.legend(fontsize=8)
        right.set_xlabel("orifice D (d_p)")
        right.set_ylabel("mean spheres between clogs")
        right.legend(fontsize=8)
        save_figure(fig, os.path.join(figure, "clogging.png"))


def hall_points(out):
    """OUT's Hall fits, printed: (k_c, Hall time, low, high) per fit, the time None for no flow."""
    _, fits = stage_files(out, "hall")
    points = []
    for f in calibrate_rows(fits, FIT_COLUMNS, "fit"):
        kc = float(f["kc_kJ_per_m3"])
        where = os.path.join(os.path.basename(out), os.path.basename(f["path"]))
        if f["C"] == "":
            why = "no flow" if f["hall_s_per_50g"] == "no flow" else "too few flowing runs for a fit"
            print(f"Hall, {where}: k_c = {f['kc_kJ_per_m3']}: {why}")
            if why == "no flow":
                points.append((kc, None, None, None))
            continue
        print(f"Hall, {where}: k_c = {f['kc_kJ_per_m3']} kJ/m^3: C = {float(f['C']):.3f}, "
              f"k = {float(f['k']):.2f}, {float(f['hall_s_per_50g']):.3g} s per 50 g "
              f"({f['hall_s_low']} to {f['hall_s_high']} s)")
        high = float("inf") if f["hall_s_high"] == "no flow" else float(f["hall_s_high"])
        points.append((kc, float(f["hall_s_per_50g"]), float(f["hall_s_low"]), high))
    return sorted(points, key=lambda p: (p[0], p[1] is None))


def hall_table(out, figure, compare=()):
    """Per Hall fit: k_c, C, k and the Hall time with its band, or no flow; with a figure, the Hall
    time against k_c beside the published range of 316L PBF powders, and the fits of each
    (folder, label) of `compare` (another modulus, other orifices) beside OUT's."""
    series = [(hall_points(out), "this engine, the default material, E = 2.11 MPa (each packing's fit)")]
    series += [(hall_points(d), label) for d, label in compare]
    if not (figure and series[0][0]):
        return
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    every = [p for points, _ in series for p in points]
    top = max([p[1] for p in every if p[1] is not None] + [20.0]) * 1.6
    ax.axhspan(14, 20, color="0.88", label="published 316L PBF powders, 15-45 um (14-20 s)")
    for n, (points, label) in enumerate(series):
        flows = [p for p in points if p[1] is not None]
        if not flows:
            continue
        shift = 0.4 * n  # k_c apart a little, so that the bars of one k_c do not hide each other
        ax.errorbar([p[0] + shift for p in flows], [p[1] for p in flows],
                    yerr=[[p[1] - p[2] for p in flows], [min(p[3], top) - p[1] for p in flows]],
                    marker="osD^v"[n % 5], capsize=3, ls="none", color=f"C{n}", label=label)
        kcs = sorted({p[0] for p in flows})
        ax.plot([k + shift for k in kcs],
                [50.0 / (sum(50.0 / p[1] for p in flows if p[0] == k) / sum(p[0] == k for p in flows)) for k in kcs],
                color=f"C{n}", lw=1)  # through the mean flow rate per k_c
    stuck = sorted({p[0] for p in every if p[1] is None})
    if stuck:
        ax.plot(stuck, [top * 0.95] * len(stuck), "x", color="C3", ms=9, label="no flow: every simulated funnel clogged (narrower than ASTM's)")
    ax.set_xlabel("k_c (kJ/m^3)")
    ax.set_ylabel("Hall time (s per 50 g), ASTM B213")
    ax.set_ylim(0, top)
    ax.legend(fontsize=8, loc="upper left")
    save_figure(fig, os.path.join(figure, "hall_kc.png"))


def checks_table(out):
    runs, _ = stage_files(out, "check")
    for r in calibrate_rows(runs, ORIFICE_TEST_COLUMNS, "--test orifice"):
        w = float(r["W_kg_per_s"]) * 1e6 if r["W_kg_per_s"] else float("nan")
        print(f"check {os.path.basename(r['path'])[:-4]}: D = {r['D_over_d']} d_p, container {r['container_over_d']} d_p: "
              f"W = {w:.4g} mg/s (early / late {r['W_early_kg_per_s']} / {r['W_late_kg_per_s']})")


def gather_csvs(paths, out_path):
    """The rows of CSVs with one header, with the file each came from first."""
    rows, header = [], None
    for path in paths:
        with open(path, newline="") as f:
            r = csv.reader(f)
            head = next(r)
            header = header or head
            if head != header:
                raise RunError(f"'{path}' has other columns than '{paths[0]}'")
            rows += [[os.path.basename(path)[:-4]] + row for row in r]
    if header:
        write_csv(out_path, ["run"] + header, rows)


def cmd_discharge_figures(a):
    if not os.path.isdir(a.out):
        raise RunError(f"'{a.out}' is not a folder")
    for c in a.compare:
        if "=" not in c or not os.path.isdir(c.split("=", 1)[0]):
            raise RunError(f"--compare '{c}' is not allowed (allowed: DIR=LABEL, DIR a folder of Hall fits)")
    runs, fits = [], []
    for stage in ("beverloo", "clog", "hall", "check"):
        r, f = stage_files(a.out, stage)
        runs += r
        fits += f
    gather_csvs(runs, os.path.join(a.out, "discharge_runs.csv"))
    gather_csvs(fits, os.path.join(a.out, "discharge_fits.csv"))
    if a.figures:
        os.makedirs(a.figures, exist_ok=True)
    beverloo_table(a.out, a.figures)
    clog_table(a.out, a.figures)
    hall_table(a.out, a.figures, [tuple(c.split("=", 1)) for c in a.compare])
    checks_table(a.out)


# ----------------------------------------------------------------------------- poured_study.sh

def cmd_poured_table(a):
    """OUT/poured.csv: per k_c the poured packing fraction's mean and sd over the packings and the
    apparent density; with --figure, both against k_c beside 316L datasheets' apparent density
    and the study's bed."""
    rows = calibrate_rows([os.path.join(a.out, "poured.csv")], ("kc_kJ_per_m3", "packing_fraction",
                                                               "apparent_density_g_per_cm3", "at_rest"),
                          "--test apparent-density")
    table = []
    for kc in sorted({float(r["kc_kJ_per_m3"]) for r in rows}):
        mine = [r for r in rows if float(r["kc_kJ_per_m3"]) == kc]
        phi, sd = mean_sd([float(r["packing_fraction"]) for r in mine])
        solid = float(mine[0]["apparent_density_g_per_cm3"]) / float(mine[0]["packing_fraction"])
        table.append((kc, len(mine), phi, sd, phi * solid, sum(r["at_rest"] == "true" for r in mine),
                      " / ".join(f"{float(r['packing_fraction']):.4f}" for r in mine)))
    print("| k_c (kJ/m^3) | beds | phi, each | phi mean +- sd | apparent density (g/cm^3) | at rest |")
    print("|---|---|---|---|---|---|")
    for kc, n, phi, sd, rho, rest, each in table:
        print(f"| {kc:g} | {n} | {each} | {phi:.4f} +- {sd:.4f} | {rho:.2f} | {rest} of {n} |")
    if a.figure:
        plt = pyplot()
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        solid = table[0][4] / table[0][2]
        ax.axhspan(4.0 / solid, 4.5 / solid, color="0.88", label="316L PBF datasheets, 4.0-4.5 g/cm^3")
        ax.axhline(0.62, color="C2", ls="--", lw=1, label="the study's bed, phi = 0.62")
        ax.errorbar([t[0] for t in table], [t[2] for t in table], yerr=[t[3] for t in table], marker="o", capsize=3,
                    label="poured, this engine (mean +- sd over the packings)")
        ax.set_xlabel("k_c (kJ/m^3)")
        ax.set_ylabel("packing fraction phi")
        right = ax.secondary_yaxis("right", functions=(lambda p: p * solid, lambda r: r / solid))
        right.set_ylabel(f"apparent density (g/cm^3, solid {solid:.2f})")
        ax.legend(fontsize=8, loc="lower left")
        save_figure(fig, a.figure)


# ----------------------------------------------------------------------------- drain_map_study.sh

DRAIN_HEADER = ["type", "L_dp", "kc", "map_percent", "pocket_percent", "throat_percent", "enclosed_percent",
                "map_at_clog_width_percent", "map_at_flow_width_percent", "map_expected_percent", "dem_percent",
                "dem_min_percent", "dem_max_percent", "dem_realizations", "dem_at_rest"]

# The chart's band table names the types as the docs do.
CHART_TYPE_KEYS = {"Schwarz-P": "schwarz_p", "Gyroid": "gyroid", "Diamond": "diamond", "I-WP": "iwp", "F-RD": "frd",
                   "I2-Y**": "i2y"}
CHART_TYPE_NAMES = {key: name for name, key in CHART_TYPE_KEYS.items()}


def chart_single_rows(path):
    """The design chart's table of single runs (docs/DESIGN_CHART.md): (type, L, k_c) -> (final %,
    ended at rest), with each line's cells, the other tables' parsers' input."""
    try:
        with open(path) as f:
            lines = f.readlines()
    except OSError as e:
        raise RunError(f"cannot read the chart '{path}': {e.strerror}")
    rows = {}
    for line in lines:
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.startswith("|") and len(cells) == 10 and cells[2] == "1x1x1":
            rows[(cells[0], int(cells[1]), float(cells[3]))] = (float(cells[6]), "at rest" in cells[7])
    if not rows:
        raise RunError(f"'{path}' has no design-chart table")
    return rows, lines


def chart_rows(path):
    """The design chart's DEM rows (docs/DESIGN_CHART.md): (type, L, k_c) -> (final %, at rest, min %,
    max %, realizations). From its table of single runs; where its table of bands has the point,
    the median of the realizations with their range; and where its table of the runs taken on to
    rest has it, that row's (the drain map answers for powder at rest)."""
    single, lines = chart_single_rows(path)
    rows = {key: [final, at_rest, final, final, 1] for key, (final, at_rest) in single.items()}
    bands, rest = {}, {}
    table, realizations = None, 0
    for line in lines:
        if not line.startswith("|"):
            table = None  # a markdown table is one block of lines
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 8 and cells[3].startswith("median of "):  # the band table's header
            table, realizations = "band", int(cells[3].split()[2].rstrip(","))
        elif cells == REST_TABLE_HEADER:
            table = "rest"
        elif table and cells[0] in CHART_TYPE_KEYS and cells[1].isdigit():
            key = (CHART_TYPE_KEYS[cells[0]], int(cells[1]), float(cells[2]))
            if table == "band":
                words = cells[5].split()
                lo, hi = (words[-1], words[-1]) if words[0] == "all" else cells[5].split("–")
                bands[key] = [float(cells[3]), None, float(lo), float(hi), realizations]
            else:
                median, lo, hi = parse_draws(cells[5])
                at_rest, n = (int(w) for w in cells[6].split(" of "))
                rest[key] = [median, at_rest == n, lo, hi, n]
    for key, band in bands.items():
        if key in rows:
            rows[key] = band[:1] + rows[key][1:2] + band[2:]
    # The runs taken on replace the chart's where they are at least as many draws.
    rows.update((key, row) for key, row in rest.items() if key in rows and row[4] >= rows[key][4])
    return rows


def cmd_chart_band_table(a):
    """The table of DESIGN_CHART.md "The cohesive points as bands": per ensemble in OUT, the
    median, quartiles and range of its realizations' final retention beside the chart's single
    run of the point (its table of single runs in --chart)."""
    single, _ = chart_single_rows(a.chart)
    runs = [r for r in find_runs(a.out, "*_L*_kc*", finished=True) if len(r.final_draws()) > 1]
    if not runs:
        raise RunError(f"no finished ensemble of realizations (*_L*_kc*) in '{a.out}'")
    order = list(CHART_TYPE_KEYS.values())
    runs.sort(key=lambda r: (order.index(r.type) if r.type in order else 99, round(r.L / r.d), r.kc))
    n = len(runs[0].final_draws())
    print(f"| type | L (d_p) | k_c (kJ/m³) | median of {n}, % | quartiles | range | the single run above "
          "| inside the range |")
    print("|---|---|---|---|---|---|---|---|")
    for r in runs:
        b, L = r.summary["final_retention_band_percent"], round(r.L / r.d)
        spread = (f"all {len(r.final_draws())} {b['min']:.2f}" if b["min"] == b["max"]
                  else f"{b['min']:.2f}–{b['max']:.2f}")
        one = single.get((r.type, L, r.kc), (None,))[0]
        inside = ("–" if one is None else "yes" if b["min"] - 0.005 <= one <= b["max"] + 0.005 else
                  f"no, {min(abs(one - b['min']), abs(one - b['max'])):.2f} points off")
        print(f"| {CHART_TYPE_NAMES.get(r.type, r.type)} | {L} | {r.kc:g} | {b['median']:.2f} "
              f"| {b['q1']:.2f}–{b['q3']:.2f} | {spread} | {'–' if one is None else f'{one:.2f}'} | {inside} |")


# ----------------------------------------------------------------------------- chart_rest_study.sh

REST_TABLE_HEADER = ["type", "L (d_p)", "k_c (kJ/m³)", "runs", "final at the chart's end, %",
                     "taken on, %", "at rest", "ends at t*"]
REST_HEADER = ["type", "L_dp", "kc", "runs", "chart_end_median_percent", "chart_end_min_percent",
               "chart_end_max_percent", "median_percent", "min_percent", "max_percent", "at_rest", "end_t_norm"]


def format_draws(median, lo, hi):
    """A run's final retention: its value, or an ensemble's median with its range."""
    return f"{median:.2f}" if lo == hi else f"{median:.2f} ({lo:.2f}–{hi:.2f})"


def parse_draws(text):
    """format_draws read back: (median, min, max)."""
    words = text.replace("(", " ").replace(")", " ").split()
    lo, hi = words[1].split("–") if len(words) > 1 else (words[0], words[0])
    return float(words[0]), float(lo), float(hi)


def at_rest_count(run):
    """(how many of the run's draws ended at rest, how many draws): an ensemble's realizations,
    else the run itself."""
    paths = sorted(glob.glob(os.path.join(run.path, "realization_*", "summary.json"))) or [run.summary_json]
    return sum(read_json(p).get("stopped_at_rest") is True for p in paths), len(paths)


def chart_runs(chart):
    """The finished runs of the chart CHART, smaller cells first, each with whether it ended at
    rest (every one of its draws)."""
    runs = need(find_runs(chart, "*_L*_kc*", finished=True), "*_L*_kc*/summary.json", chart)
    runs.sort(key=lambda r: (r.L / r.d, r.name))
    return [(r, rest == n) for r in runs for rest, n in [at_rest_count(r)]]


def chart_rest_rows(out, chart):
    """One row per finished run of the chart CHART: its final retention there, and that of OUT's
    copy of it taken on to rest (a run that ended at rest in CHART is its own row); the names of
    the runs not yet taken on."""
    rows, pending = [], []
    for src, at_rest in chart_runs(chart):
        run = src
        if not at_rest:
            copy = os.path.join(out, src.name)
            run = RunDir(copy) if os.path.isfile(os.path.join(copy, "summary.json")) else None
            if run is None or run.summary.get("steps", 0) <= src.summary.get("steps", 0):
                pending.append(src.name)
                continue
        before, after = src.final_draws(), run.final_draws()
        rest, n = at_rest_count(run)
        rows.append([src.type, round(src.L / src.d), src.kc, n, statistics.median(before), min(before), max(before),
                     statistics.median(after), min(after), max(after), rest, float(run.summary["t_norm_end"])])
    rows.sort(key=lambda r: (r[0], r[1], r[2]))
    return rows, pending


def cmd_chart_rest_table(a):
    if a.draining:  # chart_rest_study.sh's list of the runs to take on
        for run, at_rest in chart_runs(a.chart_runs):
            if not at_rest:
                print(run.name)
        return
    rows, pending = chart_rest_rows(a.out, a.chart_runs)
    if not rows:
        raise RunError(f"no run of '{a.chart_runs}' is at rest or taken on to rest in '{a.out}'")
    write_csv(os.path.join(a.out, "chart_rest.csv"), REST_HEADER, rows)
    print("| " + " | ".join(REST_TABLE_HEADER) + " |")
    print("|" + "---|" * len(REST_TABLE_HEADER))
    for r in rows:
        print(f"| {CHART_TYPE_NAMES.get(r[0], r[0])} | {r[1]} | {r[2]:g} | {r[3]} | {format_draws(*r[4:7])} "
              f"| {format_draws(*r[7:10])} | {r[10]} of {r[3]} | {r[11]:.2f} |")
    if pending:
        print(f"{PROG}: {len(pending)} run(s) of '{a.chart_runs}' not yet taken on to rest: {' '.join(pending)}",
              file=sys.stderr)


def ranks(xs):
    """Ranks from 1, ties given their mean rank."""
    order = sorted(range(len(xs)), key=lambda i: xs[i])
    r = [0.0] * len(xs)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and xs[order[j + 1]] == xs[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = (i + j) / 2.0 + 1.0
        i = j + 1
    return r


def spearman(a, b):
    ra, rb = ranks(a), ranks(b)
    ma, mb = sum(ra) / len(ra), sum(rb) / len(rb)
    cov = sum((x - ma) * (y - mb) for x, y in zip(ra, rb))
    va = sum((x - ma) ** 2 for x in ra) ** 0.5
    vb = sum((y - mb) ** 2 for y in rb) ** 0.5
    return cov / (va * vb) if va > 0 and vb > 0 else float("nan")


def drain_map_rows(out, chart):
    """One dict per map in OUT that the chart has (its band, where mapped with --band; else the
    map's value at both ends)."""
    dem = chart_rows(chart)
    rows = []
    for name in sorted(os.listdir(out)):
        path = os.path.join(out, name, "summary.json")
        if not os.path.isfile(path):
            continue
        with open(path) as f:
            s = json.load(f)
        key = (s["type"], round(s["cell_size_m"] / s["d_p_m"]), float(s["kc_kJ_per_m3"]))
        if key not in dem:
            continue
        c, m = s["classes"], s["retained_percent"]
        b = s.get("band", {})
        final, at_rest, lo, hi, n = dem[key]
        rows.append(dict(zip(DRAIN_HEADER, [
            key[0], key[1], key[2], m, c["pocket"]["percent_of_void"], c["throat"]["percent_of_void"],
            c["enclosed"]["percent_of_void"], b.get("retained_percent_at_clog_width", m),
            b.get("retained_percent_at_flow_width", m), b.get("expected_retained_percent", m), final, lo, hi, n,
            at_rest])))
    if not rows:
        raise RunError(f"no drain map in '{out}' matches a row of the chart '{chart}'")
    return rows


def cmd_drain_map_table(a):
    rows = drain_map_rows(a.out, a.chart)
    print("| type | L (d_p) | k_c | map % | pocket | throat | enclosed | band: clog–flow width % | expected % "
          "| DEM final % (range, realizations) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        rest = ", at rest" if r["dem_at_rest"] else ""
        spread = (f"{r['dem_min_percent']:.1f}–{r['dem_max_percent']:.1f} of {r['dem_realizations']}"
                  if r["dem_realizations"] > 1 else "1 run")
        print(f"| {r['type']} | {r['L_dp']} | {r['kc']:g} | {r['map_percent']:.1f} | {r['pocket_percent']:.1f} "
              f"| {r['throat_percent']:.1f} | {r['enclosed_percent']:.1f} "
              f"| {r['map_at_clog_width_percent']:.1f}–{r['map_at_flow_width_percent']:.1f} "
              f"| {r['map_expected_percent']:.1f} | {r['dem_percent']:.1f} ({spread}{rest}) |")
    write_csv(os.path.join(a.out, "drain_map_vs_dem.csv"), DRAIN_HEADER, [list(r.values()) for r in rows])
    print()
    print("| k_c | cases | Spearman: map, expected | mean abs. error (points): map, expected "
          "| jammed (≥ 50 %) right: map, expected | jammed in DEM | coin tosses (the band spans 50 %) |")
    print("|---|---|---|---|---|---|---|")
    for kc in sorted({r["kc"] for r in rows}) + [None]:
        sel = [r for r in rows if kc is None or r["kc"] == kc]
        dem = [r["dem_percent"] for r in sel]
        cols = []
        for field in ("map_percent", "map_expected_percent"):
            x = [r[field] for r in sel]
            cols.append((spearman(x, dem), sum(abs(p - q) for p, q in zip(x, dem)) / len(sel),
                         sum((p >= 50.0) == (q >= 50.0) for p, q in zip(x, dem))))
        jammed = sum(q >= 50.0 for q in dem)
        tosses = sum(min(r["map_at_clog_width_percent"], r["map_at_flow_width_percent"]) < 50.0 <=
                     max(r["map_at_clog_width_percent"], r["map_at_flow_width_percent"]) for r in sel)
        label = "all" if kc is None else f"{kc:g}"
        print(f"| {label} | {len(sel)} | {cols[0][0]:.3f}, {cols[1][0]:.3f} | {cols[0][1]:.1f}, {cols[1][1]:.1f} "
              f"| {cols[0][2]}, {cols[1][2]} of {len(sel)} | {jammed} | {tosses} |")
    if a.figure:
        plt = pyplot()
        fig, ax = plt.subplots(figsize=(5.2, 5.0))
        for kc, marker in zip(sorted({r["kc"] for r in rows}), "osD^v"):
            sel = [r for r in rows if r["kc"] == kc]
            x = [r["dem_percent"] for r in sel]
            y = [r["map_expected_percent"] for r in sel]
            err_x = [[q - r["dem_min_percent"] for q, r in zip(x, sel)], [r["dem_max_percent"] - q for q, r in zip(x, sel)]]
            lo = [min(r["map_at_clog_width_percent"], r["map_at_flow_width_percent"]) for r in sel]
            hi = [max(r["map_at_clog_width_percent"], r["map_at_flow_width_percent"]) for r in sel]
            err_y = [[max(0.0, p - q) for p, q in zip(y, lo)], [max(0.0, q - p) for p, q in zip(y, hi)]]
            ax.errorbar(x, y, xerr=err_x, yerr=err_y, fmt=marker, ms=5, elinewidth=0.6, capsize=1.5,
                        label=f"k_c = {kc:g} kJ/m³")
        rest = [r for r in rows if r["dem_at_rest"]]
        ax.scatter([r["dem_percent"] for r in rest], [r["map_expected_percent"] for r in rest], s=90,
                   facecolors="none", edgecolors="black", linewidths=0.7, label="DEM at rest")
        ax.plot([0, 100], [0, 100], color="grey", lw=0.8)
        ax.axhline(50, color="grey", lw=0.5, ls=":")
        ax.axvline(50, color="grey", lw=0.5, ls=":")
        ax.set_xlabel("DEM final retention % (design chart; bars: its realizations)")
        ax.set_ylabel("drain map: expected retained % (bars: the band)")
        ax.set_xlim(-2, 102)
        ax.set_ylim(-2, 102)
        ax.legend(loc="lower right", fontsize=8)
        ax.set_title("drain map against DEM, 18 cells × 3 k_c")
        save_figure(fig, a.figure)


PARTS_HEADER = ["part", "kc", "seed", "map_percent", "pocket_percent", "throat_percent", "enclosed_percent",
                "map_at_clog_width_percent", "map_at_flow_width_percent", "map_expected_percent",
                "dem_percent", "dem_at_rest", "dem_end_t_norm"]


def cmd_drain_map_parts_table(a):
    rows = []
    for run in need(find_runs(a.out, "*_kc*_s*", finished=True), "*_kc*_s*/summary.json", a.out):
        part_kc, seed = run.name.rsplit("_s", 1)
        part, kc = part_kc.rsplit("_kc", 1)
        path = os.path.join(a.out, f"{part_kc}.map", "summary.json")
        try:
            with open(path) as f:
                m = json.load(f)
        except OSError as e:
            raise RunError(f"cannot read '{path}': {e.strerror}")
        c, s, b = m["classes"], run.summary, m.get("band", {})
        r = m["retained_percent"]  # a map without --band: its value at both ends
        rows.append([part, float(kc), int(seed), r, c["pocket"]["percent_of_void"],
                     c["throat"]["percent_of_void"], c["enclosed"]["percent_of_void"],
                     b.get("retained_percent_at_clog_width", r), b.get("retained_percent_at_flow_width", r),
                     b.get("expected_retained_percent", r),
                     float(s["final_retention_percent"]), bool(s["stopped_at_rest"]), float(s["t_norm_end"])])
    print("| part | k_c | seed | map % | pocket | throat | enclosed | band: clog–flow width % | expected % "
          "| DEM final % | DEM ends at t* |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        rest = " (at rest)" if r[11] else ""
        print(f"| {r[0]} | {r[1]:g} | {r[2]} | {r[3]:.1f} | {r[4]:.1f} | {r[5]:.1f} | {r[6]:.1f} "
              f"| {r[7]:.1f}–{r[8]:.1f} | {r[9]:.1f} | {r[10]:.1f} | {r[12]:.2f}{rest} |")
    print()
    print("| k_c | runs | jammed (≥ 50 %) right: map, expected | mean abs. error (points): map, expected "
          "| coin tosses (the band spans 50 %) |")
    print("|---|---|---|---|---|")
    for kc in sorted({r[1] for r in rows}) + [None]:
        sel = [r for r in rows if kc is None or r[1] == kc]
        right = [sum((r[i] >= 50.0) == (r[10] >= 50.0) for r in sel) for i in (3, 9)]
        error = [sum(abs(r[i] - r[10]) for r in sel) / len(sel) for i in (3, 9)]
        tosses = sum(min(r[7], r[8]) < 50.0 <= max(r[7], r[8]) for r in sel)
        print(f"| {'all' if kc is None else f'{kc:g}'} | {len(sel)} | {right[0]}, {right[1]} of {len(sel)} "
              f"| {error[0]:.1f}, {error[1]:.1f} | {tosses} |")
    write_csv(os.path.join(a.out, "drain_map_parts.csv"), PARTS_HEADER, rows)


# ----------------------------------------------------------------------------- protocol_study.sh


def protocol_rows(out):
    """One row per finished run in OUT (in name order): its cell, k_c, protocol, speed, final
    retention and wall time (OUT/RUN.seconds)."""
    rows = []
    for run in need(sorted(find_runs(out, "*", finished=True), key=lambda r: r.name), "*/summary.json", out):
        s = run.summary
        p = s["protocol"]
        v = p["vibration"] or {}
        r = p.get("rotation") or {}
        rows.append({"run": run.name, "type": s["type"], "cell_size_mm": 1e3 * s["cell_size_m"],
                     "kc_kJ_per_m3": s["cohesion_kJ_per_m3"], "up": " ".join(f"{x:.4f}" for x in p["up"]),
                     "frequency_hz": v.get("frequency_hz", 0), "peak_acceleration_g": v.get("peak_acceleration_g", 0),
                     "amplitude_um": 1e6 * v.get("amplitude_m", 0), "vibration_end_s": v.get("end_s", 0),
                     "rotation_rpm": r.get("rate_rpm", 0),
                     "tilt_s_deg": " ".join(f"{t:g}:{a:g}" for t, a in r.get("tilt_s_deg", [])),
                     "particle_steps_per_s": s["particle_steps_per_s"],
                     "final_retention_percent": s["final_retention_percent"],
                     "realizations": s.get("realizations", 1),  # an ensemble's median and range
                     "final_min_percent": min(run.final_draws()), "final_max_percent": max(run.final_draws()),
                     "t_norm_end": s["t_norm_end"], "stopped_at_rest": s["stopped_at_rest"],
                     "wall_s": read_number_file(os.path.join(out, run.name + ".seconds"))})
    return rows


def cmd_protocol_table(a):
    rows = protocol_rows(a.out)
    write_csv(os.path.join(a.out, "protocols.csv"), list(rows[0]), [list(r.values()) for r in rows])
    for r in rows:
        print(" ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}" for k, v in r.items()))


def cmd_protocol_figures(a):
    import figures
    out = a.out
    rows = protocol_rows(out)

    def curves(prefix, figure):
        runs = [os.path.join(out, r["run"]) for r in rows if r["run"].startswith(prefix)]
        if runs and figures.main(["retention", *runs, "--labels", *[os.path.basename(o) for o in runs],
                                  "--out", os.path.join(out, figure)]) != 0:
            raise RunError(f"figures.py could not draw '{os.path.join(out, figure)}'")

    curves("up", "orientation.png")
    curves("rot", "rotation.png")
    curves("g50_up", "orientation_gyroid_L50.png")
    plt = pyplot()
    # The vibration maps, one panel per jammed cell: final retention over acceleration x frequency
    # (a blank square: a point not run).
    maps = [("vib_", "Schwarz-P, 30 $d_p$"), ("p50_vib_", "Schwarz-P, 50 $d_p$"), ("g50_vib_", "Gyroid, 50 $d_p$")]
    vib_all = [r for r in rows if any(r["run"].startswith(m) for m, _ in maps)]
    fs = sorted({r["frequency_hz"] for r in vib_all})
    gs = sorted({r["peak_acceleration_g"] for r in vib_all})
    fig, axes = plt.subplots(1, len(maps), figsize=(5 * len(maps), 4), squeeze=False)
    for ax, (prefix, title) in zip(axes[0], maps):
        vib = [r for r in rows if r["run"].startswith(prefix)]
        cell = [[next((r for r in vib if r["frequency_hz"] == f and abs(r["peak_acceleration_g"] - g) < 1e-9), None)
                 for g in gs] for f in fs]
        grid = [[c["final_retention_percent"] if c else float("nan") for c in row] for row in cell]
        im = ax.imshow(grid, origin="lower", cmap="viridis_r", vmin=0, vmax=100, aspect="auto")
        for i, f in enumerate(fs):
            for j, g in enumerate(gs):
                c = cell[i][j]
                if c:  # an ensemble's square: its median over the range of its realizations
                    text = f"{c['final_retention_percent']:.1f}" + (
                        f"\n{c['final_min_percent']:.1f}-{c['final_max_percent']:.1f}" if c["realizations"] > 1 else "")
                    ax.text(j, i, text, ha="center", va="center", fontsize=8 if c["realizations"] > 1 else 10,
                            color="w" if grid[i][j] > 50 else "k")
        ax.set_xticks(range(len(gs)), [f"{g:g}" for g in gs])
        ax.set_yticks(range(len(fs)), [f"{f:g}" for f in fs])
        ax.set_xlabel("peak acceleration (g)")
        if ax is axes[0][0]:
            ax.set_ylabel("frequency (Hz)")
        ax.set_title(f"{title}, $k_c$ = 35 kJ/m$^3$")
    fig.colorbar(im, ax=axes[0].tolist(), label="final retention (%)")
    fig.savefig(os.path.join(out, "vibration_map.png"), dpi=120, bbox_inches="tight")


# ----------------------------------------------------------------------------- sdf_vs_mesh_study.sh


def sdf_vs_mesh(out):
    """(markdown lines, CSV rows) of the cases OUT/SCENE_kcK: sdf/ (tpms_dem) against mesh/
    (LIGGGHTS on the mesh wall, read back), at the outputs both have."""
    import glob
    lines = ["| scene | k_c | final, SDF % | final, mesh % | max diff (pp) | max diff while draining (pp), to t* "
             "| tpms_dem s | LIGGGHTS s |",
             "|---|---|---|---|---|---|---|---|"]
    rows = []
    cases = sorted(glob.glob(os.path.join(glob.escape(out), "*_kc*", "")))
    if not cases:
        raise RunError(f"no case (*_kc*/) in '{out}'")
    for case in cases:
        sdf_run = RunDir(os.path.join(case, "sdf"))
        sdf, mesh = sdf_run.retention.by_step(), RunDir(os.path.join(case, "mesh")).retention.by_step()
        steps = sorted(set(sdf) & set(mesh))
        if not steps:
            raise RunError(f"'{case}': sdf/ and mesh/ share no output step")
        name = os.path.basename(case.rstrip("/"))
        scene, kc = name.rsplit("_kc", 1)
        final_s, final_m = sdf[steps[-1]][1], mesh[steps[-1]][1]
        # Draining freely: before the slower curve comes within 1 pp of its final value.
        free = [s for s in steps if max(sdf[s][1] - final_s, mesh[s][1] - final_m) > 1.0]
        worst = max(abs(sdf[s][1] - mesh[s][1]) for s in steps)
        worst_free = max((abs(sdf[s][1] - mesh[s][1]) for s in free), default=0.0)
        t_free = sdf[free[-1]][0] if free else 0.0
        for s in steps:
            rows.append([scene, kc, sdf[s][0], sdf[s][1], mesh[s][1], sdf[s][1] - mesh[s][1]])
        if not sdf_run.finished:
            raise RunError(f"'{sdf_run.path}' has no summary.json (run not finished)")
        t_ours = sdf_run.summary["wall_time_s"]
        t_lig = read_number_file(os.path.join(case, "liggghts_mesh", "wall_seconds"))
        lines.append(f"| {scene} | {kc} | {final_s:.3f} | {final_m:.3f} | {worst:.2f} | {worst_free:.2f}, to {t_free:.3f} "
                     f"| {t_ours:.0f} | {t_lig:.0f} |")
    return lines, [r[:2] + [f"{x:.6g}" for x in r[2:]] for r in rows]


def cmd_sdf_vs_mesh_table(a):
    lines, rows = sdf_vs_mesh(a.out)
    print("\n".join(lines))
    write_csv(os.path.join(a.out, "sdf_vs_mesh.csv"), ["scene", "kc", "t_norm", "sdf_percent", "mesh_percent", "diff_pp"],
              rows)


# ----------------------------------------------------------------------------- vs_liggghts_evacuation.sh


def liggghts_counts(path, n0):
    """retention_liggghts.txt ('step count' lines, # comments) as {step: percent of n0}."""
    out = {0: 100.0}
    try:
        with open(path, "r", encoding="utf-8") as f:
            lines = f.read().splitlines()
    except OSError as e:
        raise RunError(f"cannot read '{path}': {e.strerror}") from None
    for n, line in enumerate(lines, start=1):
        if line.startswith("#") or not line.strip():
            continue
        try:
            step, count = line.split()
            out[int(step)] = 100.0 * int(count) / n0
        except ValueError:
            raise RunError(f"'{path}': line {n} is not 'step count'") from None
    return out


def vs_liggghts(work, max_pp):
    """(lines, exit status) of vs_liggghts_evacuation.sh: WORK/particles, sdf (if run), and
    LIGGGHTS' liggghts (and liggghts_mesh) side by side at every output."""
    have_sdf = os.path.isdir(f"{work}/sdf")
    have_mesh = os.path.isdir(f"{work}/liggghts_mesh")
    particles = RunDir(f"{work}/particles")
    sdf_run = RunDir(f"{work}/sdf") if have_sdf else None
    ours = particles.retention.by_step()
    sdf = sdf_run.retention.by_step() if have_sdf else {}
    for r in (particles, sdf_run):
        if r is not None and not r.finished:
            raise RunError(f"'{r.path}' has no summary.json (run not finished)")
    n0 = int(particles.summary["trapped_initial"])
    lig = liggghts_counts(f"{work}/liggghts/retention_liggghts.txt", n0)
    mesh = liggghts_counts(f"{work}/liggghts_mesh/retention_liggghts.txt", n0) if have_mesh else {}
    nan = float("nan")
    lines = [f"{'t/sqrt(2L/g)':>12} {'tpms_dem particles %':>21} {'LIGGGHTS %':>11} {'diff (pp)':>10} {'tpms_dem sdf %':>15}"
             + (f" {'LIGGGHTS mesh %':>16} {'diff (pp)':>10}" if have_mesh else "")]
    worst = worst_mesh = 0.0
    for step in sorted(ours):
        t, p = ours[step]
        li = lig.get(step)
        s = sdf.get(step, (t, nan))[1]
        d = p - li if li is not None else nan
        worst = max(worst, abs(d)) if li is not None else worst
        line = f"{t:12.3f} {p:21.2f} {li if li is not None else nan:11.2f} {d:10.2f} {s:15.2f}"
        if have_mesh:
            m = mesh.get(step)
            dm = s - m if m is not None else nan
            worst_mesh = max(worst_mesh, abs(dm)) if m is not None else worst_mesh
            line += f" {m if m is not None else nan:16.2f} {dm:10.2f}"
        lines.append(line)
    times = {"particles": particles.summary}
    if have_sdf:
        times["sdf"] = sdf_run.summary
    lig_wall = read_number_file(f"{work}/liggghts/wall_seconds")
    lig_wall_mesh = read_number_file(f"{work}/liggghts_mesh/wall_seconds") if have_mesh else None
    lines.append("wall time: " + ", ".join(f"tpms_dem {k} {v['wall_time_s']:.1f} s ({v['particle_steps_per_s']:.3g} "
                                           "particle-steps/s)" for k, v in times.items())
                 + f", LIGGGHTS {lig_wall:.1f} s" + (f", LIGGGHTS mesh {lig_wall_mesh:.1f} s" if have_mesh else ""))
    lines.append(f"max_abs_diff_pp={worst:.3f}" + (f" sdf_vs_mesh_max_abs_diff_pp={worst_mesh:.3f}" if have_mesh else ""))
    return lines, 0 if worst < max_pp else 1


def cmd_vs_liggghts_table(a):
    lines, status = vs_liggghts(a.work, a.max_pp)
    print("\n".join(lines))
    return status


# ----------------------------------------------------------------------------- two ensembles


def ensemble_of(path):
    run = RunDir(path)
    if run.band is None:
        raise RunError(f"'{path}' is not an ensemble of realizations (no retention_band.csv)")
    return run


def cmd_ensembles(a):
    """Two ensembles of one case side by side (tpms_dem's and LIGGGHTS', two options, two
    engines; PHYSICS.md §11): at the --times the median and range of each, and over every output
    of the first within both curves, where each median lies in the other's range and whether
    the interquartile ranges overlap, and the largest difference of the medians."""
    import numpy as np
    runs = [ensemble_of(a.first), ensemble_of(a.second)]
    labels = a.labels or [os.path.basename(os.path.normpath(r.path)) for r in runs]
    if len(labels) != 2:
        raise RunError(f"--labels gives {len(labels)} labels for 2 ensembles")
    first, second = runs
    end = min(first.band.t_norm[-1], second.band.t_norm[-1])
    ts = [t for t in first.band.t_norm if t <= end + 1e-9]

    def at(run, t):  # median, q1, q3, min, max at t, linear between outputs
        b = run.band
        return [float(np.interp(t, b.t_norm, v)) for v in (run.retention.percent, b.q1, b.q3, b.lo, b.hi)]

    rows = [(t, at(first, t), at(second, t)) for t in ts]
    times = sorted(set([float(x) for x in a.times.split(",")] + [end])) if a.times else [end]
    print(f"| t* | {labels[0]}, {first.band.realizations}: median (range) % "
          f"| {labels[1]}, {second.band.realizations}: median (range) % |")
    print("|---|---|---|")
    for t in times:
        if t > end + 1e-9:
            continue
        x, y = at(first, t), at(second, t)
        print(f"| {t:.3g} | {x[0]:.2f} ({x[3]:.2f}–{x[4]:.2f}) | {y[0]:.2f} ({y[3]:.2f}–{y[4]:.2f}) |")
    inside_first = sum(y[3] - 1e-9 <= x[0] <= y[4] + 1e-9 for _, x, y in rows)
    inside_second = sum(x[3] - 1e-9 <= y[0] <= x[4] + 1e-9 for _, x, y in rows)
    overlap = sum(x[1] <= y[2] + 1e-9 and y[1] <= x[2] + 1e-9 for _, x, y in rows)
    t_max, x_max, y_max = max(rows, key=lambda r: abs(r[1][0] - r[2][0]))
    width = max(x_max[4] - x_max[3], y_max[4] - y_max[3])
    print()
    print(f"over the {len(rows)} outputs to t* = {end:.3g}: {labels[0]}'s median inside {labels[1]}'s range at "
          f"{inside_first}, {labels[1]}'s inside {labels[0]}'s at {inside_second}, interquartile ranges overlapping "
          f"at {overlap}; the medians differ by at most {abs(x_max[0] - y_max[0]):.2f} points (t* = {t_max:.3g}), "
          f"where the wider range spans {width:.2f}")


# ----------------------------------------------------------------------------- main


# ----------------------------------------------------------------------------- realizations

REALIZATION_TIMES = (("final", None), ("R1", 1.0), ("R2", 2.0), ("R4", 4.0))


def realization_values(ensemble):
    """{quantity: [value of realization 1, 2, ...]} of a finished ensemble: the final retention
    and R(1), R(2), R(4) (%, a realization at rest held at its last value)."""
    run = RunDir(ensemble)
    n = (run.summary or {}).get("realizations")
    if run.band is None or not isinstance(n, int):
        raise RunError(f"'{ensemble}' is not a finished ensemble of realizations")
    values = {q: [] for q, _ in REALIZATION_TIMES}
    for i in range(1, n + 1):
        r = RunDir(os.path.join(ensemble, f"realization_{i}"))
        for q, t in REALIZATION_TIMES:
            values[q].append(r.final_retention() if t is None else r.held_retention().at(t, hold=True))
    return run, values


def median_se(values, n, rng, draws=4000):
    """The standard error of the median of n realizations: the spread of the medians of n values
    drawn with replacement from all of them (bootstrap)."""
    import numpy as np
    v = np.asarray(values, dtype=float)
    return float(np.std(np.median(rng.choice(v, size=(draws, n), replace=True), axis=1)))


def cmd_realizations(a):
    import numpy as np
    header = ["ensemble", "kc_kJ_per_m3", "quantity", "n", "median_percent", "min_percent", "max_percent",
              "iqr_percent", "median_se_percent"]
    rows, enough, widest = [], [], []
    for e in a.ensembles:
        run, values = realization_values(e)
        k = int(np.argmax(run.band.hi - run.band.lo))  # where along the curve the draws differ most
        widest.append((run.kc, float(run.band.t_norm[k]), float(run.band.lo[k]), float(run.band.hi[k]),
                       float(run.band.q3[k] - run.band.q1[k])))
        for q, _ in REALIZATION_TIMES:
            v = values[q]
            rng = np.random.default_rng(1)
            first_below = None
            for n in range(1, len(v) + 1):
                w = np.asarray(v[:n])
                se = median_se(v, n, rng)
                if first_below is None and se < 1.0:
                    first_below = n
                rows.append([os.path.basename(os.path.normpath(e)), f"{run.kc:g}", q, n, f"{np.median(w):.3f}",
                             f"{w.min():.3f}", f"{w.max():.3f}",
                             f"{np.percentile(w, 75) - np.percentile(w, 25):.3f}", f"{se:.3f}"])
            enough.append((run.kc, q, len(v), float(np.std(v, ddof=1)), first_below))
    write_csv(a.out, header, rows)
    print("| k_c | quantity | N | sd of one realization (points) | n for a median within 1 point |")
    print("|---|---|---|---|---|")
    for kc, q, n, sd, first in enough:
        print(f"| {kc:g} | {q} | {n} | {sd:.2f} | {first if first else f'> {n}'} |")
    print("\n| k_c | widest range at t* | range % | interquartile range (points) |\n|---|---|---|---|")
    for kc, t, lo, hi, iqr in widest:
        print(f"| {kc:g} | {t:.2f} | {lo:.2f}-{hi:.2f} | {iqr:.2f} |")
    print(f"wrote {a.out}")

# ----------------------------------------------------------------------------- packing-protocol-table

PROTOCOL_RUN = r"^(?P<type>.+?)_(?P<protocol>fire|law_moving|law|gravity)_kc(?P<kc>[0-9.]+)_s(?P<seed>[0-9]+)$"
PROTOCOL_TIMES = (0.5, 1.0, 2.0, 4.0)


def protocol_bed(run):
    """The contacts of the bed a run was made from (its scene's attributes): touching
    neighbours per sphere and their mean delta/d_p, NaN for a scene without them."""
    out = []
    for name in ("bed_contacts_per_sphere", "bed_mean_overlap_over_d"):
        try:
            out.append(float(scene_attribute(run.scene, name)))
        except RunError:
            out.append(math.nan)
    return out


def cmd_packing_protocol_table(a):
    import re
    rows, groups = [], {}
    for run in need(find_runs(a.out, "*_kc*_s*", finished=True), "a packing protocol's", a.out):
        m = re.match(PROTOCOL_RUN, os.path.basename(run.path))
        if not m:
            continue
        contacts, overlap = protocol_bed(run)
        r = [run.retention_at(t, hold=True) for t in PROTOCOL_TIMES] + [run.final_retention()]
        rows.append([m["type"], m["protocol"], m["kc"], m["seed"], f"{contacts:.4f}", f"{overlap:.6f}"] +
                    [f"{x:.3f}" for x in r])
        groups.setdefault((m["type"], float(m["kc"]), m["protocol"]), []).append([contacts, 1e2 * overlap] + r)
    write_csv(os.path.join(a.out, "packing_protocols.csv"),
              ["type", "protocol", "kc_kJ_per_m3", "seed", "bed_contacts_per_sphere", "bed_mean_overlap_over_d"] +
              [f"R_{t:g}_percent" for t in PROTOCOL_TIMES] + ["final_percent"], rows)

    def cell(values, fmt):
        v = sorted(x for x in values if not math.isnan(x))
        if not v:
            return "–"
        med = v[len(v) // 2] if len(v) % 2 else 0.5 * (v[len(v) // 2 - 1] + v[len(v) // 2])
        return fmt.format(med) + ("" if len(v) == 1 else (" (" + fmt + "–" + fmt + ")").format(v[0], v[-1]))

    print("| type | k_c | protocol | seeds | bed: contacts a sphere | bed: mean δ/d_p (%) | " +
          " | ".join(f"R({t:g}) %" for t in PROTOCOL_TIMES) + " | final % |")
    print("|---|---|---|---|---|---|" + "---|" * (len(PROTOCOL_TIMES) + 1))
    order = {"fire": 0, "law": 1, "law_moving": 2, "gravity": 3}
    for (typ, kc, protocol), vs in sorted(groups.items(), key=lambda g: (g[0][0], g[0][1], order[g[0][2]])):
        cols = list(zip(*vs))
        print(f"| {typ} | {kc:g} | {protocol} | {len(vs)} | {cell(cols[0], '{:.2f}')} | {cell(cols[1], '{:.3f}')} | " +
              " | ".join(cell(c, "{:.2f}") for c in cols[2:]) + " |")
    print(f"wrote {os.path.join(a.out, 'packing_protocols.csv')}")


# ----------------------------------------------------------------------------- paper-contacts

def cmd_paper_contacts(a):
    """Each run's paper-time contacts beside the study's (tpms_runs.contacts): one CSV row per
    run and time; a markdown table per type, k_c and cap (the range over the runs); a figure of
    contacts per sphere present and mean delta/d_p against t*."""
    from tpms_runs.contacts import contact_rows, read_study_contacts
    study = read_study_contacts()
    rows, groups = [], {}
    for path in a.runs:
        run = RunDir(path)
        cap = (run.config or {}).get("material", {}).get("coulomb_cap", "repulsive")
        got = contact_rows(run, study)
        if not got:
            raise RunError(f"'{path}': no paper-time histogram the study has (type {run.type}, k_c {run.kc})")
        for r in got:
            rows.append([path, run.type, f"{run.kc:g}", cap, r["t_norm"], r["contacts"], f"{r['wall_share']:.4f}",
                         int(r["study_contacts"]),
                         f"{r['per_sphere']:.4f}", f"{r['study_per_sphere']:.4f}", f"{r['mean_overlap']:.6f}",
                         f"{r['study_mean_overlap']:.6f}", f"{r['force_tail']:.5f}", f"{r['study_force_tail']:.5f}"])
            scale = round(run.L / run.d) if (run.L and run.d) else 0
            groups.setdefault((run.type, run.kc, cap, scale), {}).setdefault(r["t_norm"], []).append(r)
    write_csv(a.out, ["run", "type", "kc_kJ_per_m3", "coulomb_cap", "t_norm", "contacts", "wall_share", "study_contacts",
                      "contacts_per_sphere", "study_contacts_per_sphere", "mean_overlap_over_d",
                      "study_mean_overlap_over_d", "force_tail_share", "study_force_tail_share"], rows)

    def span(rs, key, fmt):
        v = [r[key] for r in rs]
        return fmt.format(min(v)) if min(v) == max(v) else (fmt + "–" + fmt).format(min(v), max(v))

    for (typ, kc, cap, scale), by_t in sorted(groups.items()):
        n = len(next(iter(by_t.values())))
        print(f"\n{typ}, L = {scale} d_p, k_c = {kc:g} kJ/m³, {cap} cap ({n} run{'s' if n > 1 else ''}; "
              "ranges over the runs)\n")
        print("| t* | contacts | with a wall (%) | study | per sphere present | study | mean δ/d_p (‰) | study "
              "| F beyond the first bin (%) | study |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for t, rs in sorted(by_t.items()):
            s0 = rs[0]
            scaled = [dict(r, mean_overlap=1e3 * r["mean_overlap"], force_tail=100 * r["force_tail"],
                           wall_share=100 * r["wall_share"]) for r in rs]
            wall = "–" if any(math.isnan(r["wall_share"]) for r in rs) else span(scaled, "wall_share", "{:.1f}")
            print(f"| {t:g} | {span(rs, 'contacts', '{:.0f}')} | {wall} | {s0['study_contacts']:.0f} | "
                  f"{span(rs, 'per_sphere', '{:.2f}')} | {s0['study_per_sphere']:.2f} | "
                  f"{span(scaled, 'mean_overlap', '{:.2f}')} | {1e3 * s0['study_mean_overlap']:.2f} | "
                  f"{span(scaled, 'force_tail', '{:.2f}')} | {100 * s0['study_force_tail']:.2f} |")
    print(f"wrote {a.out}")
    if not a.figure:
        return
    plt = pyplot()
    types = sorted({(k[0], k[3]) for k in groups})
    fig, axes = plt.subplots(len(types), 2, figsize=(10, 3.6 * len(types)), squeeze=False)
    for row, (typ, scale) in zip(axes, types):
        study_done = set()
        for (t_, kc, cap, s_), by_t in sorted(groups.items()):
            if (t_, s_) != (typ, scale):
                continue
            ts = sorted(by_t)
            label = f"$k_c$ = {kc:g}" + (f", {cap} cap" if kc else "")
            for ax, key, factor in ((row[0], "per_sphere", 1.0), (row[1], "mean_overlap", 1e3)):
                for i in range(len(by_t[ts[0]])):
                    ax.plot(ts, [factor * by_t[t][i][key] for t in ts], "o-", ms=3, lw=1,
                            color="C0" if not kc else ("C3" if cap == "repulsive" else "C2"),
                            label=label if i == 0 else None)
                if kc not in study_done:
                    ax.plot(ts, [factor * by_t[t][0]["study_" + key] for t in ts], "k--" if kc else "k:", lw=1.5,
                            marker="s", ms=3, label=f"the study, $k_c$ = {kc:g}")
            study_done.add(kc)
        row[0].set_ylabel("contacts per sphere present")
        row[1].set_ylabel(r"mean $\delta/d_p$ (‰)")
        for ax in row:
            ax.set_xlabel(T_LABEL)
            ax.set_title(f"{TYPE_NAMES.get(typ, typ)}, L = {scale} $d_p$", fontsize=10)
            ax.grid(alpha=0.3)
        row[0].legend(fontsize=7)
    save_figure(fig, a.figure)


def main(argv=None):
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True)

    s = sub.add_parser("run-state", help="done, resume or fresh: the studies' skip/resume rule (tpms_runs.run_state)")
    s.add_argument("run", metavar="RUN")
    s.add_argument("scene", metavar="SCENE")
    s.add_argument("options", nargs=argparse.REMAINDER, metavar="-- EVACUATE_OPTIONS")
    s.set_defaults(func=cmd_run_state)

    def out_command(name, help, func):
        s = sub.add_parser(name, help=help)
        s.add_argument("out", metavar="OUT")
        s.set_defaults(func=func)
        return s

    out_command("lattice-table", "lattice_study.sh: OUT/lattices.csv", cmd_lattice_table)
    s = out_command("part-table", "part_study.sh: the part against the built-in cell's two sides", cmd_part_table)
    s.add_argument("--types", nargs="+", required=True)
    s.add_argument("--seeds", nargs="+", required=True)
    out_command("powder-table", "powder_study.sh: OUT/powder.csv and a markdown table", cmd_powder_table)
    s = out_command("poured-table", "poured_study.sh: the poured packing fraction per k_c", cmd_poured_table)
    s.add_argument("--figure")
    s = out_command("orifice-table", "orifice_study.sh: OUT/orifice.csv and OUT/critical_width.csv", cmd_orifice_table)
    s.add_argument("--figure")
    s = out_command("drain-map-table", "drain_map_study.sh: the map beside the design chart's DEM",
                    cmd_drain_map_table)
    s.add_argument("--chart", required=True)
    s.add_argument("--figure")
    s = out_command("chart-band-table", "the design chart's ensembles beside its single runs", cmd_chart_band_table)
    s.add_argument("--chart", required=True)
    s = out_command("chart-rest-table", "chart_rest_study.sh: the chart's runs taken on to rest",
                    cmd_chart_rest_table)
    s.add_argument("--chart-runs", required=True, metavar="CHART", help="the chart's runs (the sweep's --out)")
    s.add_argument("--draining", action="store_true",
                   help="only list CHART's runs that did not end at rest, smaller cells first")
    out_command("drain-map-parts-table", "drain_map_parts_study.sh: the map beside DEM on the channel parts",
                cmd_drain_map_parts_table)
    out_command("protocol-table", "protocol_study.sh: OUT/protocols.csv", cmd_protocol_table)
    out_command("protocol-figures", "protocol_study.sh: orientation, rotation and vibration-map figures",
                cmd_protocol_figures)
    out_command("sdf-vs-mesh-table", "sdf_vs_mesh_study.sh: OUT/sdf_vs_mesh.csv and a markdown table",
                cmd_sdf_vs_mesh_table)
    s = out_command("discharge-figures", "discharge_study.sh: Beverloo, clogging and Hall tables (and PNGs)",
                    cmd_discharge_figures)
    s.add_argument("--figures", metavar="DIR")
    s.add_argument("--compare", metavar="DIR=LABEL", action="append", default=[],
                   help="another study's folder of Hall fits, plotted beside OUT's with LABEL (repeatable)")
    s = sub.add_parser("realizations", help="realizations_study.sh: the spread against the number of realizations")
    s.add_argument("ensembles", nargs="+", metavar="ENSEMBLE")
    s.add_argument("--out", required=True)
    s.set_defaults(func=cmd_realizations)
    out_command("packing-protocol-table", "packing_protocol_study.sh: OUT/packing_protocols.csv",
                cmd_packing_protocol_table)
    s = sub.add_parser("paper-contacts", help="the runs' paper-time contacts beside the study's Figs. 10, 11")
    s.add_argument("runs", nargs="+", metavar="RUN")
    s.add_argument("--out", required=True)
    s.add_argument("--figure")
    s.set_defaults(func=cmd_paper_contacts)
    s = sub.add_parser("ensembles", help="two ensembles of one case side by side")
    s.add_argument("first", metavar="ENSEMBLE")
    s.add_argument("second", metavar="ENSEMBLE")
    s.add_argument("--labels", nargs=2)
    s.add_argument("--times", help="comma-separated t* of the table (default: the common end only)")
    s.set_defaults(func=cmd_ensembles)
    s = sub.add_parser("vs-liggghts-table", help="vs_liggghts_evacuation.sh: the curves side by side")
    s.add_argument("work", metavar="WORK")
    s.add_argument("max_pp", metavar="MAX_PP", type=float, nargs="?", default=3.0)
    s.set_defaults(func=cmd_vs_liggghts_table)

    a = p.parse_args(argv)
    return run_command(PROG, lambda: a.func(a), RunError)


if __name__ == "__main__":
    sys.exit(main())
