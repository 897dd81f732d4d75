"""The retention of each cell of an array run, one panel per layer of cells."""

import numpy as np

from tpms_runs import T_LABEL

from .common import import_matplotlib


def fig_cells(run, cells):
    """One panel per layer of cells (k, along z, lowest first; the bottom when up is +z): each
    cell's retention against t*,
    and in black the plain mean of the layer's cells (their initial counts differ by the bed's
    noise only: every cell of the array has the same shape)."""
    _, plt = import_matplotlib()
    t, index, pct = cells.t_norm, cells.index, cells.percent
    layers = sorted({k for _, _, k in index})
    n = len(layers)
    cols = min(n, 3)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.6 * rows), dpi=150, squeeze=False)
    top = max(105.0, float(np.nanmax(pct)) * 1.05)
    for ax, k in zip(axes.flat, layers):
        cols_k = [c for c, (_, _, kk) in enumerate(index) if kk == k]
        for m, c in enumerate(cols_k):
            i, j, _ = index[c]
            ax.plot(t, pct[:, c], lw=1.0, color=f"C{m % 10}", label=f"cell ({i},{j},{k})")
        with np.errstate(all="ignore"):  # a cell that started empty is nan: left out of the mean
            mean = np.nanmean(pct[:, cols_k], axis=1)
        ax.plot(t, mean, lw=2.0, color="k", label="layer mean")
        ax.set_title(f"layer k = {k}" + (" (lowest z)" if k == layers[0] and n > 1 else
                                         " (highest z)" if k == layers[-1] and n > 1 else ""), fontsize=9)
        ax.set_xlabel(T_LABEL)
        ax.set_ylabel("retention of the cell (%)")
        ax.set_ylim(-4.7, top)
        ax.tick_params(direction="out")
        ax.legend(frameon=False, fontsize=6, ncol=2 if len(cols_k) > 4 else 1)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    fig.suptitle(f"{run.label()}: where the powder stays (cell i, j, k along x, y, z)", fontsize=10)
    fig.tight_layout()
    return fig
