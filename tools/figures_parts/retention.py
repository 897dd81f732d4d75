"""Retention against t/sqrt(2L/g) of one or more runs (the paper's Figs. 5, 6a,b)."""

import numpy as np

from tpms_runs import T_LABEL, TYPE_NAMES, split_labels, study_curve

from .common import import_matplotlib
from .style import CURVE_MARKERS


def fig_retention(runs, labels=None, logy=False, title=None, paper=False, curves=()):
    _, plt = import_matplotlib()
    auto_labels, common = split_labels(runs)
    labels = labels or auto_labels
    fig, ax = plt.subplots(figsize=(6.4, 5.6), dpi=150)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    tmax = max(r.t_norm[-1] for r in runs)
    drawn_study = set()
    for i, (r, lab) in enumerate(zip(runs, labels)):
        last = r.retention.percent[-1]
        colour = colours[i % len(colours)]
        hold = r.rest_hold
        band = r.band
        if band is not None:  # an ensemble: the median drawn, the quartiles and the range shaded
            ax.fill_between(band.t_norm, band.lo, band.hi, color=colour, alpha=0.12, lw=0)
            ax.fill_between(band.t_norm, band.q1, band.q3, color=colour, alpha=0.3, lw=0)
            finals = (r.summary or {}).get("final_retention_band_percent", {})
            lab += f", median of {band.realizations} realizations"
        spread = f", range {finals['min']:.2f}-{finals['max']:.2f}%" if band is not None and finals else ""
        if hold:
            lab += f" ({last:.2f}% retained{spread}; at rest from {T_LABEL} = {hold[0]:.2f})"
        elif r.finished:
            lab += f" ({last:.2f}% retained{spread})"
        else:
            lab += f" (unfinished: {last:.2f}% at {T_LABEL} = {r.t_norm[-1]:.2f})"
        ax.plot(r.t_norm, r.retention.percent, lw=1.2, color=colour,
                marker=CURVE_MARKERS[i % len(CURVE_MARKERS)], ms=4, mfc="none",
                markevery=max(1, len(r.t_norm) // 50), label=lab)
        if hold:  # the value the run reached at rest, held to the requested end
            ax.plot(hold, [last, last], lw=1.2, ls=":", color=colour)
            tmax = max(tmax, hold[1])
        if paper:
            key = (r.type, r.kc)
            curve = study_curve(r) if key not in drawn_study else None
            if curve is not None:
                drawn_study.add(key)
                ax.plot(curve[0], curve[1], lw=1.0, ls="--", color="0.35" if len(runs) == 1 else colour,
                        label=f"study, {TYPE_NAMES.get(r.type, r.type)} $k_c$ = {r.kc:g} kJ/m$^3$")
                tmax = max(tmax, curve[0][-1])
    for k, (label, t, r) in enumerate(curves):
        ax.plot(t, r, lw=1.0, ls="-.", marker="s", ms=3, mfc="none", color=f"C{(len(runs) + k) % 10}", label=label)
        tmax = max(tmax, t[-1])
    ax.set_xlabel(T_LABEL)
    ax.set_ylabel("Particle Retention (%)")
    ax.set_xlim(-0.05 * tmax if tmax > 0 else -0.1, 1.05 * tmax if tmax > 0 else 1.0)
    if logy:
        ax.set_yscale("log")
        pos = np.concatenate([r.retention.percent[r.retention.percent > 0] for r in runs])
        ax.set_ylim(max(pos.min() / 2, 1e-3) if pos.size else 1e-2, 150)
    else:
        ax.set_ylim(-4.7, 105)
    ax.tick_params(direction="out")
    ax.legend(frameon=False, fontsize=8)
    t = title if title is not None else common
    if t:
        ax.set_title(t, fontsize=10)
    fig.tight_layout()
    return fig
