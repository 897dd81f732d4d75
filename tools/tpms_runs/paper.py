"""The paper's times (Figs. 8-11) and a run's files of them: paper_times/slice_<k>.csv (Slice)
and paper_times/histogram_<k>.csv (Histograms)."""

import math
import re

import numpy as np

from .files import RunError, parse_header_comment, read_csv_table

# The paper's six times t/sqrt(2L/g) (Figs. 8-11, docs/PHYSICS.md section 6).
PAPER_TIMES = (0.165, 0.825, 1.49, 2.15, 2.81, 3.47)

# The label of the time axis t/sqrt(2L/g).
T_LABEL = r"$t\,/\sqrt{2L/g}$"


class PaperTime:
    def __init__(self, k, t_norm):
        self.k = k
        self.t_norm = t_norm

    def caption(self):
        return f"({'abcdef'[self.k - 1] if 1 <= self.k <= 6 else self.k}) " + \
            T_LABEL + f" = {self.t_norm:.3g}"


class Slice(PaperTime):
    """paper_times/slice_<k>.csv: the spheres cut by y = 0 (x_mm, z_mm, v_z/sqrt(2gL))."""

    def __init__(self, path, k):
        head, rows = read_csv_table(path, ["id", "x_mm", "z_mm", "vx_norm", "vz_norm"], 1)
        h = parse_header_comment(head[0], path, ["t_norm", "peak_speed_norm"])
        super().__init__(k, h["t_norm"])
        self.peak = h["peak_speed_norm"]
        a = np.array(rows, dtype=float).reshape(-1, 5)
        self.x, self.z, self.vz = a[:, 1], a[:, 2], a[:, 4]


class Histograms(PaperTime):
    """paper_times/histogram_<k>.csv: delta/d_p and F/F_g over all contacts."""

    QUANTITIES = ("overlap_over_d", "force_over_weight")

    def __init__(self, path, k):
        head, rows = read_csv_table(path, ["@quantity", "bin_lo", "bin_hi", "count"], 1)
        h = parse_header_comment(head[0], path, ["t_norm", "contacts"])
        super().__init__(k, h["t_norm"])
        self.contacts = int(h["contacts"])
        wall = re.search(r"\bwall_contacts=(\d+)", head[0])  # None in files written before it was counted
        self.wall_contacts = int(wall.group(1)) if wall else None
        self.q = {}
        for name in self.QUANTITIES:
            r = [row for row in rows if row[0] == name]
            if len(r) < 3:
                raise RunError(f"'{path}': no {name} rows")
            lo = np.array([x[1] for x in r])
            hi = np.array([x[2] for x in r])
            cnt = np.array([x[3] for x in r])
            if not (math.isinf(lo[0]) and math.isinf(hi[-1])):
                raise RunError(f"'{path}': {name} lacks its underflow/overflow rows")
            inner_lo, inner_hi = lo[1:-1], hi[1:-1]
            if not (np.all(np.isfinite(inner_lo)) and np.all(inner_hi > inner_lo)
                    and np.allclose(inner_lo[1:], inner_hi[:-1], rtol=1e-4, atol=0)):
                raise RunError(f"'{path}': {name} bins are not contiguous")
            if np.any(cnt < 0):
                raise RunError(f"'{path}': {name} has a negative count")
            self.q[name] = {
                "edges": np.append(inner_lo, inner_hi[-1]),
                "counts": cnt[1:-1],
                "under": int(cnt[0]),
                "over": int(cnt[-1]),
            }
        unknown = {row[0] for row in rows} - set(self.QUANTITIES)
        if unknown:
            raise RunError(f"'{path}': unknown quantity '{sorted(unknown)[0]}'")
