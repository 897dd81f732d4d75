# The final positions of a tpms_dem run and of a LIGGGHTS run of its exported case, for the
# CLI tests that compare them (liggghts_follows_*.sh): imported by their inline scripts.
import h5py
import numpy as np

D_P = 45e-6  # the test scene's sphere diameter (m)


def liggghts(directory):
    """id -> position from the last frame of directory/dump.end (dump custom id x y z)."""
    frame = open(f"{directory}/dump.end").read().split("ITEM: ATOMS")[-1].split("\n")[1:]
    return {int(w[0]): np.array([float(v) for v in w[1:4]]) for w in (l.split() for l in frame) if len(w) == 4}


def engine(run, steps):
    """id -> position from the snapshot of tpms_dem run directory `run` at `steps`."""
    with h5py.File(f"{run}/snapshots/step_{steps:09d}.h5") as f:
        return dict(zip(f["id"][:].tolist(), f["x"][:]))


def deviation(a, b):
    """The largest distance between the spheres both have, in d_p. A sphere whose centre left
    the cell is gone from tpms_dem at once and from LIGGGHTS a little later (its next
    neighbour rebuild, or the next deletion), so a few may be missing from one side."""
    common = a.keys() & b.keys()
    assert len(common) >= len(a) - 5 and len(common) >= len(b) - 5, "different spheres present"
    return max(np.linalg.norm(a[k] - b[k]) for k in common) / D_P


def cases(steps):
    """The two readers by case name: LIGGGHTS in lig_<case>, tpms_dem in run_<case>."""
    return (lambda case: liggghts(f"lig_{case}")), (lambda case: engine(f"run_{case}", steps))
