"""The per-cell retention of an array run: retention_cells.csv and summary.json's cell_retention."""

import re

import numpy as np

from .files import RunError, read_csv_table


class Cells:
    """The per-cell retention of an array run. index: the cells (i, j, k), in the order of
    retention_cells.csv's columns (else of summary.json's cell_retention); t_norm and percent
    (rows x cells): retention_cells.csv, None when the run has none; final: summary.json's
    cell_retention, one dict per cell (cell, trapped_initial, trapped_final,
    final_retention_percent), None while the run is unfinished."""

    def __init__(self, index, t_norm=None, percent=None, final=None):
        self.index, self.t_norm, self.percent, self.final = index, t_norm, percent, final

    def layers(self):
        """[(k, trapped at t = 0, trapped at the end)] of each layer of cells (k along z),
        lowest first, from summary.json."""
        if self.final is None:
            raise RunError("the run is unfinished: no cell_retention in summary.json")
        layers = {}
        for c in self.final:
            a, b = layers.get(c["cell"][2], (0, 0))
            layers[c["cell"][2]] = (a + c["trapped_initial"], b + c["trapped_final"])
        return [(k, a, b) for k, (a, b) in sorted(layers.items())]


def read_cells_csv(p):
    """retention_cells.csv as (t_norm, [(i, j, k)], percent array rows x cells)."""
    try:
        with open(p, "r", encoding="utf-8") as f:
            header = f.readline().strip().split(",")
    except (OSError, UnicodeDecodeError) as e:
        raise RunError(f"cannot read '{p}': {e}") from None
    index = []
    for name in header[2:]:
        m = re.fullmatch(r"cell_(\d+)_(\d+)_(\d+)", name)
        if not m:
            raise RunError(f"'{p}': column '{name}' is not cell_i_j_k")
        index.append(tuple(int(g) for g in m.groups()))
    if header[:2] != ["step", "t_norm"] or not index:
        raise RunError(f"'{p}': header is '{','.join(header)}', expected 'step,t_norm,cell_i_j_k,...'")
    _, rows = read_csv_table(p, header)
    if not rows:
        raise RunError(f"'{p}' has no rows")
    a = np.array(rows, dtype=float)
    return a[:, 1], index, a[:, 2:]


def summary_cells(summary, sp):
    """summary.json's cell_retention, checked, or None when it has none."""
    cells = summary.get("cell_retention")
    if cells is None:
        return None
    if not isinstance(cells, list) or not cells:
        raise RunError(f"'{sp}': cell_retention is not a list of cells")
    for n, c in enumerate(cells):
        ok = isinstance(c, dict) and isinstance(c.get("cell"), list) and len(c["cell"]) == 3 and all(
            isinstance(c.get(k), (int, float)) for k in ("trapped_initial", "trapped_final", "final_retention_percent"))
        if not ok:
            raise RunError(f"'{sp}': cell_retention entry {n} lacks cell, trapped_initial, trapped_final or "
                           "final_retention_percent")
    return cells
