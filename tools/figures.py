#!/usr/bin/python3
"""Figures of tpms_dem evacuation runs, in the layout of the study (arXiv:2511.19821).

  figures.py retention RUN_DIR... --out PNG [--labels ...] [--logy] [--paper]   Fig. 5 / 6a,b
  figures.py final RUN_DIR... --out PNG [--paper]                      Fig. 6c
  figures.py histograms RUN_DIR --out PNG                              Fig. 10 / 11
  figures.py slices RUN_DIR --out PNG                                  Fig. 8 / 9
  figures.py cells RUN_DIR --out PNG                    retention per cell of an array
  figures.py chart RUN_DIR... --out PNG [--paper]       design chart: one panel per type
  figures.py all RUN_DIR... --out-dir DIR
  figures.py drain-map MAP_DIR --out PNG [--slices N]   where the powder stays (+ N z slices)
  figures.py drain-map-orientations MAP_DIR --out PNG   retention against the build direction

A run directory is what `tpms_dem evacuate` writes (retention.csv, config.toml,
summary.json once finished, paper_times/slice_<k>.csv and histogram_<k>.csv,
retention_cells.csv). A map directory is what `tpms_dem drain-map` writes (summary.json,
drain_map.vti, and orientations.csv when several build directions were ranked); --slices N
writes N horizontal slices more, beside --out as <stem>_slice_<k>.png (k = 1..N, lowest first).
Every input is read and checked before any figure is drawn; a bad one gives a one-line
error naming the path and exit status 1, and no PNG (each PNG is written under a temporary
name in its directory and renamed into place).
"""

import argparse
import os
import sys

# The run directories' readers (tpms_runs/) and the figures (figures_parts/), beside this file in
# the source tree and installed.
sys.dont_write_bytecode = True  # no __pycache__ in the source tree or the installed share/
sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from tpms_runs import (PAPER_TIMES, T_LABEL, TYPE_NAMES, Histograms, PaperTime, RunDir,  # noqa: E402,F401
                       RunError, Slice, load_runs, parse_header_comment, parse_length_m, read_csv_table,
                       read_curve, run_names, split_labels, study_curve)
from tpms_runs import run_command  # noqa: E402
from figures_parts.cells import fig_cells  # noqa: E402
from figures_parts.common import PROG, FigError, save, warn  # noqa: E402
from figures_parts.drain_map import DrainMap, fig_drain_map, fig_drain_slice, slice_layers  # noqa: E402
from figures_parts.drain_orientations import fig_orientations, read_orientations  # noqa: E402
from figures_parts.final import fig_chart, fig_final  # noqa: E402
from figures_parts.paper_times import fig_histograms, fig_slices, wall_slice  # noqa: E402,F401
from figures_parts.repose import fig_repose, read_heaps  # noqa: E402
from figures_parts.retention import fig_retention  # noqa: E402

Run = RunDir


def need(items, what, run):
    if not items:
        raise FigError(f"'{run.path}' has no paper_times/{what}_<k>.csv (no paper time reached)")
    return items


def cmd_retention(a):
    runs = load_runs(a.run_dirs)
    if a.labels is not None and len(a.labels) != len(runs):
        raise FigError(f"--labels gives {len(a.labels)} labels for {len(runs)} run directories")
    curves = [read_curve(c) for c in a.curve or []]
    print(save(fig_retention(runs, a.labels, a.logy, a.title, a.paper, curves), a.out))


def cmd_final(a):
    runs = load_runs(a.run_dirs)
    print(save(fig_final(runs, a.paper, a.title), a.out))


def cmd_histograms(a):
    run = Run(a.run_dir)
    print(save(fig_histograms(run, need(run.histograms(), "histogram", run)), a.out))


def cmd_slices(a):
    run = Run(a.run_dir)
    print(save(fig_slices(run, need(run.slices(), "slice", run)), a.out))


def cmd_chart(a):
    runs = load_runs(a.run_dirs)
    print(save(fig_chart(runs, a.paper, a.title), a.out))


def cmd_cells(a):
    run = Run(a.run_dir)
    cells = run.cells
    if cells is None or cells.t_norm is None:
        raise FigError(f"'{run.path}' has no retention_cells.csv (a run of an older tpms_dem)")
    print(save(fig_cells(run, cells), a.out))


def cmd_repose(a):
    tables = [(p, read_heaps(p)) for p in a.csvs]
    for p, rows in tables:
        if not rows:
            raise FigError(f"'{p}' has no heaps")
    labels = a.labels or [os.path.splitext(os.path.basename(p))[0] for p in a.csvs]
    if len(labels) != len(tables):
        raise FigError(f"--labels gives {len(labels)} labels for {len(tables)} CSV files")
    print(save(fig_repose(tables, labels, a.angle, a.title), a.out))


def cmd_drain_map(a):
    dm = DrainMap(a.map_dir)
    layers = slice_layers(dm, a.slices)  # checked before anything is drawn
    print(save(fig_drain_map(dm), a.out))
    stem = os.path.splitext(a.out)[0]
    for n, k in enumerate(layers, start=1):
        print(save(fig_drain_slice(dm, k, n, len(layers)), f"{stem}_slice_{n}.png"))


def cmd_drain_map_orientations(a):
    summary, rows = read_orientations(a.map_dir)
    print(save(fig_orientations(summary, rows), a.out))


def cmd_all(a):
    # Read and check everything first, so a bad input leaves no PNG at all.
    runs = load_runs(a.run_dirs)
    paper = [(r, r.histograms(), r.slices(), r.cells) for r in runs]
    finished = [r for r in runs if r.finished]
    if len(runs) > 1:
        for r in finished:
            r.final_retention()
    jobs = [("retention.png", lambda: fig_retention(runs))]
    if len(runs) > 1:
        if finished:
            jobs.append(("final.png", lambda: fig_final(runs)))
        else:
            warn("no finished run (with summary.json): final.png not written")
    names = run_names(runs) if len(runs) > 1 else [None]
    for (r, hists, slices, cells), name in zip(paper, names):
        prefix = f"{name}_" if name else ""
        if cells is not None and cells.t_norm is not None and len(cells.index) > 1:
            jobs.append((prefix + "cells.png", lambda r=r, c=cells: fig_cells(r, c)))
        if hists:
            jobs.append((prefix + "histograms.png", lambda r=r, h=hists: fig_histograms(r, h)))
        else:
            warn(f"'{r.path}' has no paper_times/histogram_<k>.csv: {prefix}histograms.png "
                 "not written")
        if slices:
            jobs.append((prefix + "slices.png", lambda r=r, s=slices: fig_slices(r, s)))
        else:
            warn(f"'{r.path}' has no paper_times/slice_<k>.csv: {prefix}slices.png not written")
    for name, make in jobs:
        print(save(make(), os.path.join(a.out_dir, name)))


def main(argv=None):
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True)

    s = sub.add_parser("retention", help="retention %% against t/sqrt(2L/g) (paper Figs. 5, 6a,b)")
    s.add_argument("run_dirs", nargs="+", metavar="RUN_DIR")
    s.add_argument("--out", required=True, metavar="PNG")
    s.add_argument("--labels", nargs="+", metavar="LABEL",
                   help="one legend label per run (default: type, k_c, wall)")
    s.add_argument("--logy", action="store_true", help="log retention axis (the paper: linear)")
    s.add_argument("--paper", action="store_true",
                   help="overlay the study's published curve of each run's type and k_c (data/paper)")
    s.add_argument("--curve", action="append", metavar="LABEL=FILE.csv:COLUMN",
                   help="overlay a curve from a CSV with a t_norm column (repeatable)")
    s.add_argument("--title")
    s.set_defaults(func=cmd_retention)

    def runs_figure(name, help, func, paper_help):  # several run directories, --paper, --title
        s = sub.add_parser(name, help=help)
        s.add_argument("run_dirs", nargs="+", metavar="RUN_DIR")
        s.add_argument("--out", required=True, metavar="PNG")
        s.add_argument("--paper", action="store_true", help=paper_help)
        s.add_argument("--title")
        s.set_defaults(func=func)

    def run_figure(name, help, func):  # one run directory
        s = sub.add_parser(name, help=help)
        s.add_argument("run_dir", metavar="RUN_DIR")
        s.add_argument("--out", required=True, metavar="PNG")
        s.set_defaults(func=func)

    runs_figure("final", "final retention against k_c, one line per type (Fig. 6c)", cmd_final,
                "overlay the paper's Fig. 6c values")
    run_figure("histograms", "delta/d_p and F/F_g histograms (Figs. 10, 11)", cmd_histograms)
    run_figure("slices", "v_z in the slice y = 0 at the paper's times (Figs. 8, 9)", cmd_slices)
    runs_figure("chart", "design chart: final retention against k_c, a panel per type, a line per L", cmd_chart,
                "mark the study's L = 100 d_p values (Fig. 6c)")
    run_figure("cells", "retention of each cell of an array, one panel per layer", cmd_cells)

    s = sub.add_parser("repose", help="angle of repose against k_c from 'tpms_dem calibrate' CSVs")
    s.add_argument("csvs", nargs="+", metavar="CSV")
    s.add_argument("--out", required=True, metavar="PNG")
    s.add_argument("--labels", nargs="+", metavar="LABEL", help="one legend label per CSV (default: file name)")
    s.add_argument("--angle", type=float, help="a measured angle to mark (deg)")
    s.add_argument("--title")
    s.set_defaults(func=cmd_repose)

    s = sub.add_parser("drain-map", help="a 'tpms_dem drain-map' directory: where the powder stays, "
                       "three slices by class and the retained voxels in 3D")
    s.add_argument("map_dir", metavar="MAP_DIR")
    s.add_argument("--out", required=True, metavar="PNG")
    s.add_argument("--slices", type=int, default=0, metavar="N",
                   help="also N horizontal (z) slices, beside --out as <stem>_slice_<k>.png (default 0)")
    s.set_defaults(func=cmd_drain_map)
    s = sub.add_parser("drain-map-orientations", help="a 'tpms_dem drain-map --orientations' directory: "
                       "retention against the build direction on an equal-area map")
    s.add_argument("map_dir", metavar="MAP_DIR")
    s.add_argument("--out", required=True, metavar="PNG")
    s.set_defaults(func=cmd_drain_map_orientations)

    s = sub.add_parser("all", help="retention, histograms, slices, cells (and final for several runs)")
    s.add_argument("run_dirs", nargs="+", metavar="RUN_DIR")
    s.add_argument("--out-dir", required=True, metavar="DIR")
    s.set_defaults(func=cmd_all)

    a = p.parse_args(argv)
    return run_command(PROG, lambda: a.func(a) and 0, FigError)


if __name__ == "__main__":
    sys.exit(main())
