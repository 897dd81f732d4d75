"""Retention curves: Curve (a run's or the study's), the study's published curves (data/paper/)
and curves from a CSV (figures.py retention --curve)."""

import math
import os

import numpy as np

from .files import RunError

# data/ beside tools/, in the source tree and installed (share/tpms_evacuation) alike.
HERE = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
PAPER_CURVES = os.path.join(HERE, "..", "data", "paper", "retention_curves.csv")


class Band:
    """The band of an ensemble of realizations (retention_band.csv): at each t_norm the
    quartiles q1, q3 and the lowest and highest retention (%) of the realizations."""

    def __init__(self, t_norm, q1, q3, lo, hi, realizations):
        self.t_norm, self.q1, self.q3, self.lo, self.hi = (np.asarray(v, dtype=float) for v in (t_norm, q1, q3, lo, hi))
        self.realizations = realizations


class Curve:
    """A retention curve: t_norm (t/sqrt(2L/g)) and percent arrays; step and count where the
    curve comes from a run's retention.csv (else None)."""

    def __init__(self, t_norm, percent, step=None, count=None):
        self.t_norm = np.asarray(t_norm, dtype=float)
        self.percent = np.asarray(percent, dtype=float)
        self.step = None if step is None else np.asarray(step, dtype=float)
        self.count = None if count is None else np.asarray(count, dtype=float)

    def __len__(self):
        return len(self.t_norm)

    def at(self, t_norm, hold=False):
        """The retention at t_norm, linear between outputs. Beyond the curve's end NaN, or with
        hold=True its last value (a run that ended at rest keeps it); before its start NaN."""
        if len(self.t_norm) == 0 or t_norm < self.t_norm[0]:
            return math.nan
        if t_norm > self.t_norm[-1]:
            return float(self.percent[-1]) if hold else math.nan
        return float(np.interp(t_norm, self.t_norm, self.percent))

    def held_to(self, t_end):
        """The curve with its last value held to t_end (when t_end is past its end)."""
        if len(self.t_norm) == 0 or not t_end > self.t_norm[-1]:
            return self
        return Curve(np.append(self.t_norm, t_end), np.append(self.percent, self.percent[-1]))

    def by_step(self):
        """{step: (t_norm, percent)} (a curve of a run directory)."""
        if self.step is None:
            raise ValueError("this curve has no steps")
        return {int(s): (float(t), float(p)) for s, t, p in zip(self.step, self.t_norm, self.percent)}


def paper_curve(typ, kc):
    """The study's published curve (Curve) of a type and k_c from data/paper/, or None when
    the study has none."""
    path = PAPER_CURVES
    column = f"{typ}_kc{kc:g}"
    try:
        with open(path, "r", encoding="utf-8") as f:
            header = f.readline().strip().split(",")
            if column not in header:
                return None
            k = header.index(column)
            rows = [line.split(",") for line in f if line.strip()]
    except OSError as e:
        raise RunError(f"cannot read the study's curves '{path}': {e.strerror}") from None
    return Curve([float(r[0]) for r in rows], [float(r[k]) for r in rows])


def study_curve(run):
    """The study's published curve (t_norm, %) of the run's type and k_c, or None."""
    if run.type is None or run.kc is None:
        return None
    c = paper_curve(run.type, run.kc)
    return None if c is None else (c.t_norm, c.percent)


def read_curve(spec):
    """'LABEL=FILE.csv:COLUMN' -> (label, t_norm, retention %): a curve from a CSV with a
    t_norm column (blank cells skipped), such as a LIGGGHTS run or a table kept in docs/."""
    label, eq, rest = spec.partition("=")
    path, colon, column = rest.rpartition(":")
    if not eq or not colon or not label or not column:
        raise RunError(f"--curve '{spec}': expected LABEL=FILE.csv:COLUMN")
    try:
        with open(path, "r", encoding="utf-8") as f:
            lines = f.read().splitlines()
    except OSError as e:
        raise RunError(f"cannot read '{path}': {e.strerror}") from None
    if not lines:
        raise RunError(f"'{path}' is empty")
    header = [c.strip() for c in lines[0].split(",")]
    data = [(n, line.split(",")) for n, line in enumerate(lines[1:], start=2) if line.strip()]
    if "t_norm" not in header or column not in header:
        raise RunError(f"--curve '{spec}': '{path}' has no t_norm or no '{column}' column (it has {', '.join(header)})")
    t, r = [], []
    for n, cells in data:
        if len(cells) != len(header):
            raise RunError(f"'{path}': line {n} has {len(cells)} fields, expected {len(header)}")
        a, b = cells[header.index("t_norm")], cells[header.index(column)]
        if a.strip() and b.strip():
            try:
                t.append(float(a))
                r.append(float(b))
            except ValueError:
                raise RunError(f"'{path}': line {n} is not numeric") from None
    if not t:
        raise RunError(f"--curve '{spec}': no values in column '{column}'")
    return label, np.array(t), np.array(r)
