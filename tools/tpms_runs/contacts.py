"""The study's contacts (its Figs. 10 and 11, data/paper/contact_histograms.csv) and a run's
paper-time histograms set beside them (study.py paper-contacts).

The study gives ten linear bins per panel; a run's histograms are finer (delta/d_p linear,
F/F_g logarithmic, tpms_runs.paper.Histograms). A run's counts are put into the study's bins
by spreading each of its bins evenly over its width (in log F for the force), so a bin of the
run that straddles one of the study's edges is split by the share of its width on each side.
The means are over bin midpoints, the same way on both sides, so they compare like with like;
the force's first bin holds nearly every contact, so for it the share beyond that bin is given.
"""

import csv
import math
import os

import numpy as np

from .curves import HERE
from .files import RunError
from .paper import PAPER_TIMES

PAPER_CONTACTS = os.path.join(HERE, "..", "data", "paper", "contact_histograms.csv")
QUANTITIES = ("overlap_over_d", "force_over_weight")
COLUMNS = ["figure", "type", "kc_kJ_per_m3", "quantity", "t_norm", "bin_lo", "bin_hi", "contacts"]


class StudyHistogram:
    """One panel's histogram at one time: edges (11) and counts (10)."""

    def __init__(self, edges, counts):
        self.edges = np.asarray(edges, dtype=float)
        self.counts = np.asarray(counts, dtype=float)

    @property
    def total(self):
        return float(self.counts.sum())

    def tail_share(self):
        """The share of the contacts beyond the first bin (NaN for an empty histogram): for the
        force, whose first bin holds nearly all contacts, what the histogram says."""
        return float(self.counts[1:].sum() / self.total) if self.total > 0 else math.nan

    def mean(self):
        """The mean over bin midpoints (NaN for an empty histogram)."""
        mid = 0.5 * (self.edges[:-1] + self.edges[1:])
        return float((mid * self.counts).sum() / self.total) if self.total > 0 else math.nan


def read_study_contacts(path=PAPER_CONTACTS):
    """{(type, kc, quantity, t_norm): StudyHistogram} from the study's contact histograms, each
    with ten contiguous bins, every quantity at the six paper times."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.DictReader(f)
            if reader.fieldnames != COLUMNS:
                raise RunError(f"'{path}': columns {reader.fieldnames}, expected {COLUMNS}")
            rows = list(reader)
    except OSError as e:
        raise RunError(f"cannot read the study's contacts '{path}': {e.strerror}") from None
    panels = {}
    for line, r in enumerate(rows, start=2):
        try:
            key = (r["type"], float(r["kc_kJ_per_m3"]), r["quantity"], float(r["t_norm"]))
            lo, hi, n = float(r["bin_lo"]), float(r["bin_hi"]), float(r["contacts"])
        except ValueError:
            raise RunError(f"'{path}' line {line}: not a number") from None
        if r["quantity"] not in QUANTITIES or not hi > lo or n < 0:
            raise RunError(f"'{path}' line {line}: a bad bin ({r['quantity']}, {lo}..{hi}, {n})")
        panels.setdefault(key, []).append((lo, hi, n))
    out = {}
    for key, bins in panels.items():
        bins.sort()
        if len(bins) != 10 or any(not math.isclose(a[1], b[0], rel_tol=1e-4) for a, b in zip(bins, bins[1:])):
            raise RunError(f"'{path}': {key} has not ten contiguous bins")
        out[key] = StudyHistogram([b[0] for b in bins] + [bins[-1][1]], [b[2] for b in bins])
    return out


def rebin(hist, edges, logarithmic):
    """A run's histogram (tpms_runs.paper.Histograms' q[name]) put into other bins (edges):
    each of its bins spread evenly over its width (over log10 of it when logarithmic), the
    underflow counted in the first bin and the overflow in the last. Returns the counts."""
    src = np.asarray(hist["edges"], dtype=float)
    counts = np.asarray(hist["counts"], dtype=float)
    dst = np.asarray(edges, dtype=float)
    if logarithmic:
        src = np.log10(src)
        dst = np.log10(np.maximum(dst, 10.0 ** (src[0] - 6)))  # the study's first edge is ~0
    cum = np.concatenate([[0.0], np.cumsum(counts)])
    at = np.interp(dst, src, cum)  # the cumulative count at each edge, linear inside a bin
    out = np.diff(at)
    out[0] += at[0] + hist["under"]
    out[-1] += cum[-1] - at[-1] + hist["over"]
    return out


def contact_rows(run, study):
    """For each of the run's paper-time histograms with a study panel of the same type and k_c:
    the run's and the study's contact counts, the share of the run's with a wall partner (NaN
    for files written before it was counted), contacts per sphere present, the mean delta/d_p and
    the share of contacts beyond the first F/F_g bin, in the study's bins. The study gives no
    count of its spheres: those present are its retention curve times the run's trapped count
    scaled to the study's cell of 100 d_p by volume (the same cell and phi)."""
    from .curves import paper_curve
    rows = []
    curve = paper_curve(run.type, run.kc) if run.type and run.kc is not None else None
    n0 = run.retention.count[0] if run.retention.count is not None else None
    n0_study = n0 * (100.0 * run.d / run.L) ** 3 if (n0 and run.d and run.L) else None
    for h in run.histograms():
        t = min(PAPER_TIMES, key=lambda x: abs(x - h.t_norm))
        key = (run.type, run.kc, "overlap_over_d", t)
        if abs(t - h.t_norm) > 0.01 or key not in study:
            continue
        so, sf = study[key], study[(run.type, run.kc, "force_over_weight", t)]
        ro = rebin(h.q["overlap_over_d"], so.edges, False)
        rf = rebin(h.q["force_over_weight"], sf.edges, True)
        present = run.retention.at(h.t_norm, hold=True) / 100.0 * n0 if n0 else math.nan
        paper_present = curve.at(t) / 100.0 * n0_study if (curve is not None and n0_study) else math.nan
        rows.append({
            "t_norm": t, "contacts": h.contacts, "study_contacts": so.total,
            "wall_share": h.wall_contacts / h.contacts if (h.wall_contacts is not None and h.contacts) else math.nan,
            "per_sphere": h.contacts / present if present else math.nan,
            "study_per_sphere": so.total / paper_present if paper_present else math.nan,
            "mean_overlap": StudyHistogram(so.edges, ro).mean(), "study_mean_overlap": so.mean(),
            "force_tail": StudyHistogram(sf.edges, rf).tail_share(), "study_force_tail": sf.tail_share(),
            "overlap_counts": ro, "study_overlap_counts": so.counts, "overlap_edges": so.edges,
        })
    return rows
