"""Names of runs: the types' names, legend labels and a shared title, names for file names."""

import os

TYPE_NAMES = {
    "schwarz_p": "Schwarz-P",
    "gyroid": "Gyroid",
    "diamond": "Diamond",
    "iwp": "I-WP",
    "frd": "F-RD",
    "i2y": r"$I_2$-$Y^{**}$",
}


def split_labels(runs):
    """Labels naming only what differs between runs, and a title with what they share."""
    fields = [r.name_fields() for r in runs]
    if len(runs) == 1:
        return [runs[0].label()], ""
    keys = ("type", "kc", "wall")
    varying = [k for k in keys if len({f[k] for f in fields}) > 1]
    common = [fields[0][k] for k in keys if k not in varying and fields[0][k]]
    labels = []
    for r, f in zip(runs, fields):
        parts = [f[k] for k in varying if f[k]]
        labels.append(", ".join(parts) if parts else r.name)
    return labels, ", ".join(common)


def run_names(runs):
    """Names that tell the runs apart, for file names: the directory names, else with their
    parent's, else type, k_c and wall."""
    paths = [os.path.normpath(os.path.abspath(r.path)) for r in runs]
    base = [os.path.basename(p) for p in paths]
    if len(set(base)) == len(base):
        return base
    two = [os.path.basename(os.path.dirname(p)) + "_" + b for p, b in zip(paths, base)]
    if len(set(two)) == len(two):  # e.g. sweep_a/run, sweep_b/run
        return two
    names, seen = [], {}
    for r in runs:
        slug = "_".join(str(x) for x in (r.type, f"kc{r.kc:g}" if r.kc is not None else None,
                                         r.wall) if x) or "run"
        seen[slug] = seen.get(slug, 0) + 1
        names.append(slug if seen[slug] == 1 else f"{slug}-{seen[slug]}")
    return names
