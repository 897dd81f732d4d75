"""One run directory (RunDir), and finding and loading several."""

import os
import re

import numpy as np

from .cells import Cells, read_cells_csv, summary_cells
from .curves import Band, Curve
from .files import RunError, parse_length_m, read_csv_table, read_json, read_toml, scene_of_config
from .labels import TYPE_NAMES
from .paper import PAPER_TIMES, Histograms, Slice


class RunDir:
    """One run directory: metadata, retention curve, and (lazily) its cells and paper-time
    files. Reads summary.json, config.toml and retention.csv when made (RunError for a
    missing or damaged one)."""

    RETENTION_COLUMNS = ["step", "t_s", "t_norm", "count", "retention_percent", "kinetic_energy_J"]
    BAND_COLUMNS = ["step", "t_norm", "median_percent", "q1_percent", "q3_percent", "min_percent", "max_percent"]

    def __init__(self, path):
        self.path = path
        if not os.path.exists(path):
            raise RunError(f"run directory '{path}' does not exist")
        if not os.path.isdir(path):
            raise RunError(f"'{path}' is not a run directory (not a directory)")
        self.retention_csv = os.path.join(path, "retention.csv")
        self.band = None  # an ensemble's (PHYSICS.md §11): its retention is the median
        ensemble = os.path.isfile(os.path.join(path, "realizations.txt"))
        if ensemble and not os.path.isfile(os.path.join(path, "retention_band.csv")):
            with open(os.path.join(path, "realizations.txt"), encoding="utf-8", errors="replace") as f:
                liggghts = "engine liggghts" in f.read()
            how = ("run its LIGGGHTS case on, then import-run it again" if liggghts
                   else f"continue it with tpms_dem evacuate --resume {path}")
            raise RunError(f"'{path}' is an ensemble of realizations not yet finished (no retention_band.csv; {how})")
        if not ensemble and not os.path.isfile(self.retention_csv):
            raise RunError(f"'{path}' is not a run directory (no retention.csv)")
        self.summary_json = os.path.join(path, "summary.json")
        self.summary = read_json(self.summary_json) if os.path.exists(self.summary_json) else None
        self.config_toml = os.path.join(path, "config.toml")
        self.config = read_toml(self.config_toml) if os.path.exists(self.config_toml) else None
        s, c = self.summary or {}, self.config or {}
        cp = self.config_toml
        self.type = s.get("type") or c.get("cell", {}).get("type")
        kc = s.get("cohesion_kJ_per_m3", c.get("material", {}).get("cohesion_kJ_per_m3"))
        self.kc = float(kc) if isinstance(kc, (int, float)) else None
        self.wall = s.get("wall") or c.get("run", {}).get("wall")
        if isinstance(s.get("cell_size_m"), (int, float)):
            self.L = float(s["cell_size_m"])
        elif "size" in c.get("cell", {}):
            self.L = parse_length_m(c["cell"]["size"], f"'{cp}' [cell] size")
        else:
            self.L = None
        self.array = s.get("cells") or c.get("cell", {}).get("cells") or "1x1x1"  # NxMxK
        d = c.get("bed", {}).get("diameter")
        if isinstance(s.get("d_p_m"), (int, float)):  # also a size distribution's d_p
            self.d = float(s["d_p_m"])
        else:
            self.d = parse_length_m(d, f"'{cp}' [bed] diameter") if d is not None else None

        if ensemble:
            self._read_band(os.path.join(path, "retention_band.csv"))
        else:
            self._read_retention()
        if np.any(np.diff(self.retention.t_norm) < 0):
            raise RunError(f"'{self.retention_csv}': t_norm decreases")
        self._cells = False  # not read yet

    def _read_band(self, band_csv):
        _, rows = read_csv_table(band_csv, self.BAND_COLUMNS)
        if not rows:
            raise RunError(f"'{band_csv}' has no rows")
        a = np.array(rows, dtype=float)
        self.retention_csv = band_csv
        self.retention = Curve(a[:, 1], a[:, 2], step=a[:, 0])
        n = (self.summary or {}).get("realizations")
        self.band = Band(a[:, 1], a[:, 3], a[:, 4], a[:, 5], a[:, 6], n if isinstance(n, int) else None)

    def _read_retention(self):
        columns = self.RETENTION_COLUMNS
        try:
            _, rows = read_csv_table(self.retention_csv, columns)
        except RunError:  # a run of an older tpms_dem, without the kinetic energy?
            with open(self.retention_csv, "r", encoding="utf-8", errors="replace") as f:
                older = [c.strip() for c in f.readline().split(",")] == columns[:5]
            if not older:
                raise
            _, rows = read_csv_table(self.retention_csv, columns[:5])
        if not rows:
            raise RunError(f"'{self.retention_csv}' has no rows")
        a = np.array(rows, dtype=float)
        self.retention = Curve(a[:, 2], a[:, 4], step=a[:, 0], count=a[:, 3])

    @property
    def name(self):
        return os.path.basename(os.path.normpath(self.path))

    @property
    def t_norm(self):
        return self.retention.t_norm

    @property
    def finished(self):
        return self.summary is not None

    @property
    def scene(self):
        """The scene file the run was made from (config.toml's '# scene: ' line), or None."""
        return scene_of_config(self.config_toml)

    def retention_at(self, t_norm, hold=False):
        """Retention (%) at t_norm, linear between outputs; NaN beyond the curve's end (with
        hold=True: its last value)."""
        return self.retention.at(t_norm, hold)

    @property
    def rest_hold(self):
        """(t_norm at rest, requested end t_norm) for a run that ended at rest, else None."""
        s = self.summary or {}
        end = s.get("t_norm_requested_end")
        if s.get("stopped_at_rest") is True and isinstance(end, (int, float)) and end > self.t_norm[-1]:
            return float(self.t_norm[-1]), float(end)
        return None

    def held_retention(self):
        """The retention curve, held at its last value to the requested end when the run
        ended at rest."""
        hold = self.rest_hold
        return self.retention.held_to(hold[1]) if hold else self.retention

    def final_retention(self):
        v = (self.summary or {}).get("final_retention_percent")
        if not isinstance(v, (int, float)):
            raise RunError(f"'{self.summary_json}' lacks final_retention_percent")
        return float(v)

    def final_draws(self):
        """The final retentions this run stands for: an ensemble's realizations' (PHYSICS.md §11),
        else its own one."""
        v = (self.summary or {}).get("realization_final_retention_percent")
        if isinstance(v, list) and v and all(isinstance(x, (int, float)) for x in v):
            return [float(x) for x in v]
        return [self.final_retention()]

    @property
    def cells(self):
        """Cells (per-cell retention) of the run, or None when it has neither
        retention_cells.csv nor summary.json's cell_retention (an ensemble's: the median of its
        realizations')."""
        if self._cells is False and self.band is not None:
            self._cells = self._ensemble_cells()
        if self._cells is False:
            p = os.path.join(self.path, "retention_cells.csv")
            t = index = pct = None
            if os.path.exists(p):
                t, index, pct = read_cells_csv(p)
            final = summary_cells(self.summary, self.summary_json) if self.summary else None
            if index is None and final is not None:
                index = [tuple(c["cell"]) for c in final]
            self._cells = None if index is None else Cells(index, t, pct, final)
        return self._cells

    def _ensemble_cells(self):
        """An ensemble's cells: at each output and in each cell the median of its realizations'
        retention (one that ended at rest holds its last row), and per cell the median of their
        final counts; None when its realizations have no retention_cells.csv."""
        n = (self.summary or {}).get("realizations")
        runs = [RunDir(os.path.join(self.path, f"realization_{i}")) for i in range(1, (n or 0) + 1)]
        cells = [r.cells for r in runs]
        if not cells or any(c is None or c.t_norm is None or c.final is None for c in cells):
            return None
        rows = max(len(c.t_norm) for c in cells)
        held = np.stack([np.vstack([c.percent, np.repeat(c.percent[-1:], rows - len(c.t_norm), axis=0)])
                         for c in cells])
        t_norm = max((c.t_norm for c in cells), key=len)
        final = []
        for k, first in enumerate(cells[0].final):
            end = float(np.median([c.final[k]["trapped_final"] for c in cells]))
            final.append({"cell": first["cell"], "trapped_initial": first["trapped_initial"], "trapped_final": end,
                          "final_retention_percent": float(np.median([c.final[k]["final_retention_percent"]
                                                                      for c in cells]))})
        return Cells(cells[0].index, t_norm, np.median(held, axis=0), final)

    def _paper_files(self, stem):
        d = os.path.join(self.path, "paper_times")
        found = []
        if os.path.isdir(d):
            for name in os.listdir(d):
                m = re.fullmatch(stem + r"_(\d+)\.csv", name)
                if m and 1 <= int(m.group(1)) <= len(PAPER_TIMES):
                    found.append((int(m.group(1)), os.path.join(d, name)))
        return sorted(found)

    def slices(self):
        return [Slice(p, k) for k, p in self._paper_files("slice")]

    def histograms(self):
        return [Histograms(p, k) for k, p in self._paper_files("histogram")]

    def name_fields(self):
        return {
            "type": TYPE_NAMES.get(self.type, self.type) if self.type else None,
            "kc": f"$k_c$ = {self.kc:g} kJ/m$^3$" if self.kc is not None else None,
            "wall": f"{self.wall} wall" if self.wall else None,
        }

    def label(self):
        f = [v for v in self.name_fields().values() if v]
        return ", ".join(f) if f else self.name


def load_runs(paths):
    return [RunDir(p) for p in paths]


def find_runs(root, pattern="*", finished=False):
    """The run directories root/pattern (a glob), in name order: those with retention.csv (or
    an ensemble's retention_band.csv), or with finished=True those with summary.json."""
    import glob
    markers = ("summary.json",) if finished else ("retention.csv", "retention_band.csv")
    dirs = {os.path.dirname(p) for m in markers for p in glob.glob(os.path.join(glob.escape(root), pattern, m))}
    return [RunDir(d) for d in sorted(dirs)]
