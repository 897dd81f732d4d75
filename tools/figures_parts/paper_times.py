"""The figures at the paper's times: contact histograms (Figs. 10, 11) and v_z in the slice
y = 0 (Figs. 8, 9), with the frozen wall particles cut by it."""

import math
import os

import numpy as np

from tpms_runs import T_LABEL

from .common import import_matplotlib, warn
from .style import TIME_COLOURS


def wall_slice(run):
    """Frozen wall particles cut by y = 0 as (x_mm, z_mm, cut diameter mm), or None."""
    p = os.path.join(run.path, "wall.h5")
    if not os.path.exists(p):
        return None
    try:
        import h5py
        with h5py.File(p, "r") as f:
            x = np.asarray(f["x"][:], dtype=float).reshape(-1, 3)
            r = np.asarray(f["radius"][:], dtype=float).reshape(-1)
    except Exception as e:  # optional backdrop only: never fatal
        warn(f"'{p}' unreadable ({e}); slices drawn without the wall")
        return None
    cut = np.abs(x[:, 1]) < r
    dia = 2.0 * np.sqrt(r[cut] ** 2 - x[cut, 1] ** 2)
    return x[cut, 0] * 1e3, x[cut, 2] * 1e3, dia * 1e3


def _hist_panel(ax, hists, name, logx):
    hi_edge, lo_edge = 0.0, math.inf
    for h in hists:
        q = h.q[name]
        e, c = q["edges"], q["counts"]
        nz = np.nonzero(c)[0]
        if nz.size:
            hi_edge = max(hi_edge, e[nz[-1] + 1])
            lo_edge = min(lo_edge, e[nz[0]])
        extra = []
        if q["under"]:
            extra.append(f"{q['under']} < {e[0]:g}")
        if q["over"]:
            extra.append(f"{q['over']} ≥ {e[-1]:g}")
        lab = f"{T_LABEL} = {h.t_norm:.3g}, {h.contacts} contacts"
        if extra:
            lab += " (" + ", ".join(extra) + ")"
        colour = TIME_COLOURS[(h.k - 1) % len(TIME_COLOURS)]
        ax.stairs(c, e, color=colour, lw=1.3, label=lab)
    ax.set_yscale("log")
    ax.set_ylabel(r"Number of contacts ($N_c$)")
    e0 = hists[0].q[name]["edges"]
    if logx:
        ax.set_xscale("log")
        if hi_edge > 0:
            ax.set_xlim(max(lo_edge, e0[0]) / 1.5, min(hi_edge * 1.5, e0[-1]))
    else:
        top = hi_edge * 1.1 if hi_edge > 0 else e0[-1]
        ax.set_xlim(e0[0] - 0.02 * top, min(max(top, 5 * (e0[1] - e0[0])), e0[-1]))
    ax.set_ylim(bottom=0.5)
    ax.tick_params(direction="out")
    ax.legend(fontsize=7, loc="best", framealpha=0.8)


def fig_histograms(run, hists):
    _, plt = import_matplotlib()
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.6), dpi=150)
    _hist_panel(a, hists, "overlap_over_d", logx=False)
    a.set_xlabel(r"$\delta/d_p$")
    _hist_panel(b, hists, "force_over_weight", logx=True)
    b.set_xlabel(r"$F_c\,/F_g$")
    fig.suptitle(run.label(), fontsize=10)
    fig.tight_layout()
    return fig


def fig_slices(run, slices):
    matplotlib, plt = import_matplotlib()
    from matplotlib.collections import EllipseCollection
    n = len(slices)
    ncols = min(3, n)
    nrows = (n + ncols - 1) // ncols
    # Layout in inches: square panels, room for two-line panel titles, the figure title
    # and a colour bar on the right, whatever the number of panels.
    panel, left, gap_x, right, bottom, gap_y, top = 3.0, 0.75, 0.75, 1.35, 0.55, 1.0, 1.05
    width = left + ncols * panel + (ncols - 1) * gap_x + right
    height = bottom + nrows * panel + (nrows - 1) * gap_y + top
    fig, axes = plt.subplots(nrows, ncols, figsize=(width, height), dpi=150, squeeze=False)
    fig.subplots_adjust(left=left / width, right=1 - right / width, bottom=bottom / height,
                        top=1 - top / height, wspace=gap_x / panel, hspace=gap_y / panel)
    vz = np.concatenate([s.vz for s in slices])
    vmin, vmax = (float(vz.min()), float(vz.max())) if vz.size else (-1.0, 0.0)
    if vmax <= vmin:
        vmin, vmax = vmin - 0.5, vmax + 0.5
    norm = matplotlib.colors.Normalize(vmin=vmin, vmax=vmax)
    cmap = plt.get_cmap("jet")
    if run.L is not None:
        half = run.L * 1e3 / 2
    else:
        ext = [np.abs(np.concatenate([s.x, s.z])).max() for s in slices if s.x.size]
        half = max(ext) if ext else 1.0
    if run.d is not None:
        d_mm = run.d * 1e3
    else:
        d_mm = 2 * half / 60
        warn(f"'{run.path}': no particle diameter in config.toml; drawn at L/60")
    wall = wall_slice(run)
    for ax, s in zip(axes.ravel(), slices):
        if wall is not None and wall[0].size:
            ax.add_collection(EllipseCollection(wall[2], wall[2], np.zeros_like(wall[2]), units="xy",
                                                offsets=np.column_stack(wall[:2]),
                                                offset_transform=ax.transData,
                                                facecolors="0.65", edgecolors="none"))
        if s.x.size:
            coll = EllipseCollection(np.full(s.x.size, d_mm), np.full(s.x.size, d_mm),
                                     np.zeros(s.x.size), units="xy",
                                     offsets=np.column_stack([s.x, s.z]),
                                     offset_transform=ax.transData, cmap=cmap, norm=norm,
                                     edgecolors="none")
            coll.set_array(s.vz)
            ax.add_collection(coll)
        else:
            ax.text(0.5, 0.5, "no particles in the slice", ha="center", va="center",
                    transform=ax.transAxes, fontsize=8)
        ax.plot([-half, half, half, -half, -half], [-half, -half, half, half, -half], lw=0.6,
                color="0.3")
        m = half * 1.03
        ax.set_xlim(-m, m)
        ax.set_ylim(-m, m)
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("z (mm)")
        ax.set_title(s.caption() + "\n" + r"peak $|v|/\sqrt{2gL}$" + f" = {s.peak:.2f}",
                     fontsize=9)
        ax.tick_params(labelsize=7, direction="out")
    for ax in axes.ravel()[n:]:
        ax.set_visible(False)
    cax = fig.add_axes([1 - (right - 0.25) / width, bottom / height, 0.15 / width,
                        1 - (bottom + top) / height])
    cb = fig.colorbar(matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap), cax=cax)
    cb.set_label(r"$v_z/\sqrt{2gL}$")
    fig.suptitle(run.label() + ": slice y = 0" + (" (wall particles grey)" if wall else ""),
                 fontsize=10, y=1 - 0.15 / height, va="top")
    return fig
