"""The heap test: angle of repose against k_c from `tpms_dem calibrate` CSVs."""

import csv

import numpy as np

from .common import FigError, import_matplotlib


def read_heaps(path):
    """The rows of a `tpms_dem calibrate` CSV: (k_c, angle, stands) per heap."""
    want = ["kc_kJ_per_m3", "seed", "angle_deg", "apex_over_d", "heap_spheres", "column_spheres", "t_end_s",
            "at_rest", "stands", "wall_s"]
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
            header = rows[0].keys() if rows else []
    except OSError as e:
        raise FigError(f"cannot read '{path}': {e.strerror}") from None
    if list(header) != want:
        raise FigError(f"'{path}' is not a 'tpms_dem calibrate' CSV (header {','.join(header) or 'missing'})")
    try:
        return [(float(r["kc_kJ_per_m3"]), float(r["angle_deg"]), r["stands"] == "true") for r in rows]
    except ValueError as e:
        raise FigError(f"'{path}': {e}") from None


def fig_repose(tables, labels, measured, title):
    _, plt = import_matplotlib()
    fig, ax = plt.subplots(figsize=(6.4, 4.8), dpi=150)
    for (path, rows), label, colour in zip(tables, labels, plt.rcParams["axes.prop_cycle"].by_key()["color"] * 9):
        kcs = sorted({k for k, _, _ in rows})
        angles = [[a for k2, a, _ in rows if k2 == k] for k in kcs]
        mean = [np.mean(a) for a in angles]
        sd = [np.std(a, ddof=1) if len(a) > 1 else 0.0 for a in angles]
        ax.errorbar(kcs, mean, yerr=sd, marker="o", capsize=3, color=colour, label=f"{label} (mean ± sd)")
        free = [(k, a) for k, a, st in rows if not st]
        stood = [(k, a) for k, a, st in rows if st]
        if free:
            ax.plot(*zip(*free), ".", color=colour, alpha=0.5)
        if stood:
            ax.plot(*zip(*stood), "^", color=colour, alpha=0.7, label=f"{label}: column stands (90°)")
    if measured is not None:
        ax.axhline(measured, color="k", linestyle="--", linewidth=1, label=f"measured {measured:g}°")
    ax.set_xlabel("k_c (kJ/m³)")
    ax.set_ylabel("angle of repose (°), fixed-base heap")
    ax.set_title(title or "Heap test: angle of repose against cohesion")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig
