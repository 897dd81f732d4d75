"""A `tpms_dem drain-map --orientations` directory: which build direction drains best, the
retained percent of each (orientations.csv) on an equal-area map of the up-vectors."""

import os

import numpy as np

from tpms_runs import TYPE_NAMES
from tpms_runs.files import read_text

from .common import FigError, import_matplotlib
from .drain_map import read_summary

RANKING_COLUMNS = ["rank", "direction", "up_x", "up_y", "up_z", "retained_percent", "retained_mass_kg",
                   "pocket_percent", "throat_percent", "enclosed_percent"]


def read_orientations(path):
    """DIR/orientations.csv (best first) -> (summary.json, rows of (rank, label, unit up, retained %))."""
    summary = read_summary(path)
    csv = os.path.join(path, "orientations.csv")
    if not os.path.isfile(csv):
        raise FigError(f"'{path}' has no orientations.csv (one build direction: rank several with "
                       "'tpms_dem drain-map --orientations N')")
    lines = read_text(csv, "a text CSV").splitlines()
    if not lines or lines[0].strip() != ",".join(RANKING_COLUMNS):
        raise FigError(f"'{csv}': header is '{lines[0] if lines else ''}', expected '{','.join(RANKING_COLUMNS)}'")
    rows = []
    for n, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        # The label ("[0, 0, 1]", "[111]") is unquoted and may hold commas: rank, then the label up to
        # the ']' matching its first '[', then the eight numbers.
        first, depth, end = line.find("["), 0, -1
        for m in range(max(first, 0), len(line)):
            depth += {"[": 1, "]": -1}.get(line[m], 0)
            if depth == 0:
                end = m
                break
        rank, label = line[:max(first, 0)], line[first:end + 1]
        numbers = line[end + 1:].split(",")
        try:
            if first < 1 or end < 0 or rank[-1] != "," or numbers[0].strip() != "" or len(numbers) != 9:
                raise ValueError
            r, v = int(rank[:-1]), [float(x) for x in numbers[1:]]
        except ValueError:
            raise FigError(f"'{csv}': line {n} is not 'rank,[direction],{','.join(RANKING_COLUMNS[2:])}'") from None
        up = np.array(v[:3])
        if not np.all(np.isfinite(v)) or not np.linalg.norm(up) > 0:
            raise FigError(f"'{csv}': line {n}: up {label} or its retained percent is not finite")
        rows.append((r, label, up / np.linalg.norm(up), v[3]))
    if not rows:
        raise FigError(f"'{csv}' has no rows")
    return summary, rows


def fig_orientations(summary, rows):
    """Retained % against the build direction: the up-vectors on a Mollweide (equal-area) map,
    azimuth atan2(up_y, up_x) across, elevation asin(up_z) up; the best (rank 1) a star."""
    _, plt = import_matplotlib()
    ups = np.array([u for _, _, u, _ in rows])
    pct = np.array([p for *_, p in rows])
    lon, lat = np.arctan2(ups[:, 1], ups[:, 0]), np.arcsin(np.clip(ups[:, 2], -1, 1))
    fig = plt.figure(figsize=(10, 6), dpi=150)
    ax = fig.add_subplot(projection="mollweide")
    sc = ax.scatter(lon, lat, c=pct, cmap="viridis_r", s=float(np.clip(3000 / len(rows), 12, 120)),
                    edgecolors="k", linewidths=0.3, zorder=3)
    best = min(range(len(rows)), key=lambda m: rows[m][0])
    rank, label, _, p = rows[best]
    ax.scatter(lon[best], lat[best], marker="*", s=380, c="gold", edgecolors="k", linewidths=0.8, zorder=4)
    ax.annotate(f"best: {label}\n{p:.2f} % retained", (lon[best], lat[best]), xytext=(12, 12),
                textcoords="offset points", fontsize=8, zorder=5,
                bbox=dict(boxstyle="round", facecolor="white", alpha=0.85, linewidth=0.4))
    ax.grid(alpha=0.4)
    ax.tick_params(labelsize=7)
    ax.set_xlabel("azimuth of up, atan2($u_y$, $u_x$)", fontsize=8)
    ax.set_ylabel("elevation of up, asin($u_z$) (+90°: up = +z)", fontsize=8)
    fig.colorbar(sc, ax=ax, orientation="horizontal", fraction=0.05, pad=0.1, shrink=0.7,
                 label="retained (% of the powder)")
    s = summary
    fig.suptitle(f"{TYPE_NAMES.get(s['type'], s['type'])}: $k_c$ = {s['kc_kJ_per_m3']:g} kJ/m$^3$, "
                 f"$w_c$ = {s['critical_width_dp']:g} $d_p$, repose {s['repose_deg']:g}°: {len(rows)} build "
                 f"directions\n(equal-area map of the up-vectors; worst {pct.max():.2f} %, best {p:.2f} %)",
                 fontsize=10)
    fig.tight_layout()
    return fig
