"""Final retention against k_c: one line per type (the paper's Fig. 6c), and the design chart
(one panel per type, one line per cell size)."""

import math

import numpy as np

from tpms_runs import TYPE_NAMES

from .common import FigError, import_matplotlib, warn
from .style import CURVE_MARKERS, PAPER_FINAL, TYPE_STYLE


def point_bands(pts, floor):
    """[(k_c, draws...)] of one line -> k_c, median, lower and upper error-bar lengths (the
    range of the draws: the seeds' runs and the realizations of an ensemble at that k_c)."""
    by_kc = {}
    for kc, draws in pts:
        by_kc.setdefault(kc, []).extend(draws)
    kc = np.array(sorted(by_kc))
    d = [np.maximum(np.asarray(by_kc[k]), floor) for k in kc]
    med = np.array([np.median(x) for x in d])
    return kc, med, med - np.array([x.min() for x in d]), np.array([x.max() for x in d]) - med


def fig_final(runs, paper=False, title=None):
    matplotlib, plt = import_matplotlib()
    from matplotlib.lines import Line2D
    done, skipped = [], []
    for r in runs:
        if not r.finished:
            skipped.append(f"'{r.path}' has no summary.json (run not finished); skipped")
        elif r.type is None or r.kc is None:
            skipped.append(f"'{r.path}': summary.json lacks type or cohesion_kJ_per_m3; skipped")
        else:
            done.append((r, r.final_draws()))
    if not done:
        raise FigError("no finished run (with summary.json) among " +
                       ", ".join(f"'{r.path}'" for r in runs))
    for msg in skipped:
        warn(msg)
    walls = {r.wall for r, _ in done}
    sizes = {(round(r.L / r.d, 3) if r.L and r.d else None, r.array) for r, _ in done}
    groups = {}
    for r, v in done:  # one line per type (and wall, and size, where the runs have several)
        size = (round(r.L / r.d, 3) if r.L and r.d else None, r.array)
        key = (r.type, r.wall if len(walls) > 1 else None, size if len(sizes) > 1 else None)
        groups.setdefault(key, []).append((r.kc, v))
    order = list(TYPE_STYLE)
    fig, ax = plt.subplots(figsize=(6.4, 4.8), dpi=150)
    floor = 1e-3
    clipped = False
    xs, ys = [], []  # everything plotted, for the axis limits
    for i, ((typ, wall, size), pts) in enumerate(sorted(groups.items(),
                                                        key=lambda kv: (order.index(kv[0][0])
                                                                        if kv[0][0] in order else 99,
                                                                        str(kv[0][1]), str(kv[0][2])))):
        clipped = clipped or any(x <= 0 for _, draws in pts for x in draws)
        kc, v, lo, hi = point_bands(pts, floor)
        colour, marker = TYPE_STYLE.get(typ, (f"C{i % 10}", CURVE_MARKERS[i % len(CURVE_MARKERS)]))
        name = TYPE_NAMES.get(typ, typ) + (f" ({wall} wall)" if wall else "")
        if size:
            name += (f", L = {size[0]:g} $d_p$" if size[0] else "") + (f", {size[1]} cells" if size[1] != "1x1x1" else "")
        ls = "-" if len(kc) > 2 else "none"  # the paper joins only its k_c sweeps
        ax.errorbar(kc, v, yerr=[lo, hi], ls=ls, lw=1.2, color=colour, marker=marker, ms=7, mfc="none",
                    capsize=3, label=name)  # a band: the median of its draws, bars to their range
        xs += list(kc)
        ys += list(v - lo)
    handles, labels = ax.get_legend_handles_labels()
    if paper:
        for typ, pts in PAPER_FINAL.items():
            if not any(g[0] == typ for g in groups):
                continue
            colour, marker = TYPE_STYLE[typ]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], ls=":" if len(pts) > 2 else "none",
                    lw=1, color=colour, marker=marker, ms=4, alpha=0.6)
            xs += [p[0] for p in pts]
            ys += [p[1] for p in pts]
        handles.append(Line2D([], [], ls=":", color="0.4", marker="o", ms=4, alpha=0.6))
        labels.append("paper, Fig. 6c (filled, dotted)")
    if clipped:
        warn(f"final retention 0 plotted at {floor:g}% (log axis)")
    ax.set_yscale("log")
    ax.set_ylim(10 ** math.floor(math.log10(min(ys) / 1.5)), max(130, 1.3 * max(ys)))
    ax.yaxis.set_major_locator(matplotlib.ticker.LogLocator(base=10))
    ax.yaxis.set_major_formatter(matplotlib.ticker.LogFormatterSciNotation())
    ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel(r"cohesion energy density $k_c$ (kJ/m$^3$)")
    ax.set_ylabel("final retention (%)")
    span = max(xs) - min(xs)
    pad = 0.05 * span if span > 0 else 1.0
    ax.set_xlim(min(xs) - pad, max(xs) + pad)
    ax.tick_params(direction="out")
    ax.legend(handles, labels, frameon=False, fontsize=8)
    if title:
        ax.set_title(title, fontsize=10)
    fig.tight_layout()
    return fig


def fig_chart(runs, paper=False, title=None):
    """The design chart: one panel per type, final retention against k_c, one line per cell
    size L/d_p (and array of cells; finished runs only), the study's L = 100 d_p values
    (Fig. 6c) marked. Runs of one point (a sweep's seeds) and an ensemble's realizations are
    drawn as their median with bars to their range."""
    _, plt = import_matplotlib()
    done, skipped = [], []
    for r in runs:
        key = (r.type, round(r.L / r.d, 3), r.array, r.kc) if r.L and r.d else None
        if not (r.finished and r.type and r.kc is not None and key):
            skipped.append(f"'{r.path}': not finished, or its type, k_c, L or d_p unknown; skipped")
        else:  # runs of one type, size, array and k_c (its seeds) are one point, their band
            done.append(r)
    if not done:
        raise FigError("no finished run (with summary.json) among " + ", ".join(f"'{r.path}'" for r in runs))
    for msg in skipped:
        warn(msg)
    order = list(TYPE_STYLE)
    types = sorted({r.type for r in done}, key=lambda t: order.index(t) if t in order else 99)
    # One line per cell size and array of cells (and wall kind, where the runs have several).
    several_walls = len({r.wall for r in done}) > 1
    line = {r.path: (round(r.L / r.d, 3), r.array, r.wall if several_walls else "") for r in done}
    sizes = sorted(set(line.values()))
    cols = min(3, len(types))
    rows = (len(types) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.0 * cols, 3.4 * rows), dpi=150, squeeze=False)
    floor = 1e-2
    for ax, typ in zip(axes.flat, types):
        for m, (size, cells, wall) in enumerate(sizes):
            pts = [(r.kc, r.final_draws()) for r in done if r.type == typ and line[r.path] == (size, cells, wall)]
            if pts:
                label = (f"L = {size:g} $d_p$" + (f", {cells} cells" if cells != "1x1x1" else "") +
                         (f", {wall} wall" if wall else ""))
                kc, v, lo, hi = point_bands(pts, floor)
                ax.errorbar(kc, v, yerr=[lo, hi], ls="-", lw=1.2, color=f"C{m % 10}", capsize=2,
                            marker=CURVE_MARKERS[m % len(CURVE_MARKERS)], ms=6, mfc="none", label=label)
        if paper and typ in PAPER_FINAL:
            pts = PAPER_FINAL[typ]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], ls=":" if len(pts) > 2 else "none", lw=1, color="k",
                    marker="s", ms=4, label="study, L = 100 $d_p$")  # joined only where it swept k_c
        ax.set_yscale("log")
        ax.set_ylim(floor / 1.5, 150)
        ax.set_title(TYPE_NAMES.get(typ, typ), fontsize=10)
        ax.set_xlabel(r"$k_c$ (kJ/m$^3$)")
        ax.set_ylabel("final retention (%)")
        ax.tick_params(direction="out")
        ax.legend(frameon=False, fontsize=7)
    for ax in list(axes.flat)[len(types):]:
        ax.set_visible(False)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig
