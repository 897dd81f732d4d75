"""A `tpms_dem drain-map --out DIR` directory: where the powder stays, drain_map.vti's classes in
three slices and a 3D view, and in horizontal slices (its summary.json and drain_map.vti, read and
checked here; the ranking of build directions is drain_orientations')."""

import itertools
import os
import re

import numpy as np

from tpms_runs import TYPE_NAMES, read_json

from .common import FigError, import_matplotlib
from .style import DRAIN_CLASSES

CLASS_KEYS = ("solid", "drains", "pocket", "throat", "enclosed")  # drain_map.vti's values 0-4
MAX_POINTS = 200_000  # retained voxels drawn in the 3D view, at most
_APPENDED = b'<AppendedData encoding="raw">'


def read_vti(path):
    """drain_map.vti (ImageData, a UInt8 cell array 'class', appended raw, UInt64 byte count, and
    with --band a second one 'stays' after it) -> (classes as a (nz, ny, nx) array: x fastest in
    the file, origin (m), spacing (m))."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise FigError(f"cannot read '{path}': {e.strerror}") from None
    start = data.find(_APPENDED)
    if start < 0:
        raise FigError(f"'{path}' is not a drain-map VTI (no <AppendedData encoding=\"raw\">)")
    head = data[:start].decode("ascii", "replace")

    def attr(element, name):
        m = re.search(rf'<{element}\s[^>]*?\b{name}="([^"]*)"', head)
        return m.group(1) if m else None

    for element, name, value in (("VTKFile", "type", "ImageData"), ("VTKFile", "byte_order", "LittleEndian"),
                                 ("VTKFile", "header_type", "UInt64"), ("DataArray", "type", "UInt8"),
                                 ("DataArray", "Name", "class"), ("DataArray", "format", "appended")):
        if attr(element, name) != value:
            raise FigError(f"'{path}' is not a drain-map VTI ({element} {name} is "
                           f"{attr(element, name) or 'missing'}, expected {value})")
    try:
        ext = [int(v) for v in attr("ImageData", "WholeExtent").split()]
        origin = np.array([float(v) for v in attr("ImageData", "Origin").split()])
        spacing = np.array([float(v) for v in attr("ImageData", "Spacing").split()])
    except (AttributeError, ValueError):
        raise FigError(f"'{path}': ImageData's WholeExtent, Origin or Spacing is missing or not numbers") from None
    if (len(ext) != 6 or ext[0::2] != [0, 0, 0] or min(ext[1::2]) < 1 or origin.shape != (3,) or
            spacing.shape != (3,) or not np.all(np.isfinite(origin)) or not np.all(spacing > 0)):
        raise FigError(f"'{path}': ImageData WholeExtent=\"{attr('ImageData', 'WholeExtent')}\" Spacing="
                       f"\"{attr('ImageData', 'Spacing')}\" is not a grid (0 nx 0 ny 0 nz, spacings > 0)")
    nx, ny, nz = ext[1::2]
    count = nx * ny * nz
    p = start + len(_APPENDED)
    while data[p:p + 1] in (b" ", b"\t", b"\r", b"\n"):
        p += 1
    if data[p:p + 1] != b"_":
        raise FigError(f"'{path}' is truncated or damaged: no '_' after <AppendedData encoding=\"raw\">")
    if len(data) < p + 9:
        raise FigError(f"'{path}' is truncated: it ends before the class array's byte count")
    stored = int.from_bytes(data[p + 1:p + 9], "little")
    p += 9
    if stored != count:
        raise FigError(f"'{path}': the class array's byte count is {stored}, the grid {nx}x{ny}x{nz} has {count} cells")
    if len(data) - p < count:
        raise FigError(f"'{path}' is truncated: {len(data) - p} of the class array's {count} bytes")
    end = p + count
    if 'Name="stays"' in head:  # drain-map --band: its array follows the classes, of the same length
        if len(data) < end + 8 + count or int.from_bytes(data[end:end + 8], "little") != count:
            raise FigError(f"'{path}' is truncated or damaged: the 'stays' array is not {count} bytes")
        end += 8 + count
    if not data[end:].lstrip().startswith(b"</AppendedData>"):
        raise FigError(f"'{path}' is damaged: no </AppendedData> after the arrays' {count} bytes each")
    classes = np.frombuffer(data, dtype=np.uint8, count=count, offset=p).reshape(nz, ny, nx)
    top = int(classes.max())
    if top >= len(CLASS_KEYS):
        raise FigError(f"'{path}': class value {top} (allowed: 0 to {len(CLASS_KEYS) - 1})")
    return classes, origin, spacing


def _numbers(s, key, where, n=None):
    """summary.json's number (n None) or list of n numbers at key."""
    v = s.get(key)
    ok = (isinstance(v, list) and len(v) == n and all(isinstance(x, (int, float)) and not isinstance(x, bool)
                                                      for x in v)) if n else \
        isinstance(v, (int, float)) and not isinstance(v, bool)
    if not ok:
        raise FigError(f"'{where}': {key} is missing or not {f'{n} numbers' if n else 'a number'}")
    return np.array(v, dtype=float) if n else float(v)


def read_summary(path):
    """DIR/summary.json of `tpms_dem drain-map`, checked for the keys the figures use."""
    if not os.path.isdir(path):
        raise FigError(f"drain-map directory '{path}' does not exist or is not a directory")
    where = os.path.join(path, "summary.json")
    if not os.path.isfile(where):
        raise FigError(f"'{path}' is not a 'tpms_dem drain-map' directory (no summary.json)")
    s = read_json(where)
    for key in ("d_p_m", "kc_kJ_per_m3", "critical_width_dp", "repose_deg", "voxel_m", "retained_percent"):
        s[key] = _numbers(s, key, where)
    s["grid"], s["up"] = _numbers(s, "grid", where, 3), _numbers(s, "up", where, 3)
    if not isinstance(s.get("type"), str):
        raise FigError(f"'{where}': type is missing or not a string")
    if not np.linalg.norm(s["up"]) > 0:
        raise FigError(f"'{where}': up is not a direction")
    s["up"] = s["up"] / np.linalg.norm(s["up"])
    regions = s.get("largest_regions") or []
    if not isinstance(regions, list) or not all(isinstance(r, dict) for r in regions):
        raise FigError(f"'{where}': largest_regions is not a list of objects")
    s["largest_regions"] = [dict(r, volume_m3=_numbers(r, "volume_m3", where),
                                 centroid_m=_numbers(r, "centroid_m", where, 3))
                            for r in regions if r.get("class") in CLASS_KEYS[2:]]  # the retained ones
    return s


class DrainMap:
    """summary.json and drain_map.vti of a `tpms_dem drain-map` directory, read and checked."""

    def __init__(self, path):
        self.path, self.summary = path, read_summary(path)
        vti = os.path.join(path, "drain_map.vti")
        self.classes, self.origin, self.spacing = read_vti(vti)  # classes[k, j, i]: z, y, x
        n = self.classes.shape[::-1]
        if list(n) != [int(v) for v in self.summary["grid"]]:
            raise FigError(f"'{vti}': the grid is {'x'.join(map(str, n))}, summary.json's grid "
                           f"{'x'.join(str(int(v)) for v in self.summary['grid'])}")
        self.n = np.array(n)
        self.hi = self.origin + self.n * self.spacing

    def cut(self):
        """The voxel (i, j, k) the slices go through: the largest retained region's centroid, else the box's centre."""
        regions = self.summary["largest_regions"]
        at = max(regions, key=lambda r: r["volume_m3"])["centroid_m"] if regions else (self.origin + self.hi) / 2
        return np.clip(np.floor((at - self.origin) / self.spacing).astype(int), 0, self.n - 1), bool(regions)

    def title(self):
        s = self.summary
        what = s.get("cells") if isinstance(s.get("cells"), str) else \
            os.path.basename(str(s.get("part_stl", ""))) or None
        b = s.get("band")  # drain-map --band: the range over the powder's clogging band
        band = (f" (band {b['retained_percent_at_clog_width']:.1f}–{b['retained_percent_at_flow_width']:.1f} %, "
                f"expected {b['expected_retained_percent']:.1f} %)") if b else ""
        return (f"{TYPE_NAMES.get(s['type'], s['type'])}{f' ({what})' if what else ''}: "
                f"$k_c$ = {s['kc_kJ_per_m3']:g} kJ/m$^3$, $w_c$ = {s['critical_width_dp']:g} $d_p$, "
                f"repose {s['repose_deg']:g}°: {s['retained_percent']:.2f} % of the powder stays{band}")


def slice_layers(dm, count):
    """The grid's z layers of --slices count, spread evenly (the checks before any drawing)."""
    nz = int(dm.n[2])
    if not 0 <= count <= nz:
        raise FigError(f"--slices {count} is not allowed (allowed: 0 to the grid's {nz} z layers)")
    return [min(nz - 1, int((m + 0.5) * nz / count)) for m in range(count)]


def _class_image(ax, plane, extent, labels):
    mpl, _ = import_matplotlib()
    cmap = mpl.colors.ListedColormap([c for _, c in DRAIN_CLASSES])
    ax.imshow(plane, cmap=cmap, vmin=-0.5, vmax=len(DRAIN_CLASSES) - 0.5, origin="lower", extent=extent,
              interpolation="nearest", aspect="equal")
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    ax.tick_params(direction="out", labelsize=7)


def _mass(kg):
    for unit, name in ((1.0, "kg"), (1e-3, "g"), (1e-6, "mg")):
        if abs(kg) >= unit:
            return f"{kg / unit:.3g} {name}"
    return f"{kg * 1e9:.3g} µg"


def _legend_handles(summary):
    import_matplotlib()
    from matplotlib.patches import Patch
    classes = summary.get("classes") if isinstance(summary.get("classes"), dict) else {}
    out = []
    for key, (name, colour) in zip(CLASS_KEYS, DRAIN_CLASSES):
        c = classes.get(key) if isinstance(classes.get(key), dict) else {}
        pct, mass = c.get("percent_of_void"), c.get("mass_kg")
        extra = (f": {pct:.2f} % of the void" if isinstance(pct, (int, float)) else "") + \
            (f", {_mass(mass)}" if isinstance(mass, (int, float)) and key != "drains" else "")
        out.append(Patch(facecolor=colour, edgecolor="k", linewidth=0.4, label=name + extra))
    return out


def fig_drain_map(dm):
    """Left: three orthogonal slices through the largest retained region (else the centre), by class;
    right: the retained voxels (classes 2-4) in 3D over the box, with the up arrow."""
    mpl, plt = import_matplotlib()
    import mpl_toolkits.mplot3d  # noqa: F401  (the '3d' projection)
    s, lo, hi, h = dm.summary, dm.origin * 1e3, dm.hi * 1e3, dm.spacing * 1e3
    (i, j, k), at_region = dm.cut()
    centre = lo + (np.array([i, j, k]) + 0.5) * h
    fig = plt.figure(figsize=(15, 7.8), dpi=150)
    grid = fig.add_gridspec(2, 4)
    cuts = ((grid[0, 0], dm.classes[k], (lo[0], hi[0], lo[1], hi[1]), ("x (mm)", "y (mm)"), f"z = {centre[2]:.3g} mm",
             (centre[0], centre[1])),
            (grid[0, 1], dm.classes[:, j, :], (lo[0], hi[0], lo[2], hi[2]), ("x (mm)", "z (mm)"),
             f"y = {centre[1]:.3g} mm", (centre[0], centre[2])),
            (grid[1, 0], dm.classes[:, :, i], (lo[1], hi[1], lo[2], hi[2]), ("y (mm)", "z (mm)"),
             f"x = {centre[0]:.3g} mm", (centre[1], centre[2])))
    for cell, plane, extent, labels, name, (u, v) in cuts:
        ax = fig.add_subplot(cell)
        _class_image(ax, plane, extent, labels)
        ax.axvline(u, color="k", lw=0.5, ls=":")
        ax.axhline(v, color="k", lw=0.5, ls=":")
        ax.set_title(f"slice {name}", fontsize=8)
    ax = fig.add_subplot(grid[1, 1])
    ax.axis("off")
    ax.legend(handles=_legend_handles(s), loc="upper left", fontsize=7, frameon=False, title="voxel class",
              title_fontsize=8)
    up = s["up"]
    ax.text(0, 0.02, f"slices through {'the largest retained region' if at_region else 'the centre of the box'}\n"
            f"up = [{up[0]:.3g}, {up[1]:.3g}, {up[2]:.3g}] (gravity is −up)\n"
            f"$d_p$ = {s['d_p_m'] * 1e6:.3g} µm, voxel {s['voxel_m'] * 1e6:.3g} µm, grid "
            f"{'x'.join(map(str, dm.n))}" +
            (f"\nbest of {s['orientations']} build directions: {s.get('best_label')} "
             f"({s['best_retained_percent']:.2f} %)"
             if isinstance(s.get("orientations"), int) and isinstance(s.get("best_retained_percent"), (int, float))
             else ""), transform=ax.transAxes, fontsize=7, va="bottom")

    ax3 = fig.add_subplot(grid[:, 2:], projection="3d")
    flat = dm.classes.reshape(-1)
    kept = np.flatnonzero(flat >= 2)
    if len(kept) > MAX_POINTS:  # a fixed seed: the same points every time
        kept = np.sort(np.random.default_rng(0).choice(kept, MAX_POINTS, replace=False))
    kz, ky, kx = np.unravel_index(kept, dm.classes.shape)
    xyz = lo + (np.stack([kx, ky, kz], axis=1) + 0.5) * h
    colours = np.array([mpl.colors.to_rgba(c) for _, c in DRAIN_CLASSES])[flat[kept]]
    ax3.scatter(xyz[:, 0], xyz[:, 1], xyz[:, 2], c=colours, s=float(np.clip(4e4 / max(len(kept), 1), 0.3, 40)),
                marker="s", linewidths=0, depthshade=True)
    for bits in itertools.product((False, True), repeat=3):  # the box's 12 edges
        for a in range(3):
            if not bits[a]:
                p = np.where(bits, hi, lo)
                q = p.copy()
                q[a] = hi[a]
                ax3.plot(*zip(p, q), color="0.4", lw=0.6)
    size = hi - lo
    mid, length = (lo + hi) / 2, 0.45 * float(size.max())
    ax3.quiver(*mid, *(up * length), color="k", linewidth=1.5, arrow_length_ratio=0.15)
    ax3.text(*(mid + up * length * 1.1), "up", fontsize=9)
    ax3.set_box_aspect(size, zoom=0.85)  # room for the axes' labels
    ax3.set_xlabel("x (mm)", fontsize=8)
    ax3.set_ylabel("y (mm)", fontsize=8)
    ax3.set_zlabel("z (mm)", fontsize=8)
    ax3.tick_params(labelsize=7)
    n_ret = int(np.count_nonzero(flat >= 2))
    ax3.set_title("the powder that stays: every retained voxel" if n_ret <= MAX_POINTS else
                  f"the powder that stays: {MAX_POINTS} of its {n_ret} voxels" if n_ret else
                  "nothing stays: every void voxel drains", fontsize=9)
    fig.suptitle(dm.title(), fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    return fig


def fig_drain_slice(dm, k, number, count):
    """The horizontal slice (perpendicular to the grid's z) at layer k, by class."""
    _, plt = import_matplotlib()
    lo, hi, h = dm.origin * 1e3, dm.hi * 1e3, dm.spacing * 1e3
    plane = dm.classes[k]
    fig, ax = plt.subplots(figsize=(7.5, 6), dpi=150)
    _class_image(ax, plane, (lo[0], hi[0], lo[1], hi[1]), ("x (mm)", "y (mm)"))
    void = np.count_nonzero(plane >= 1)
    kept = np.count_nonzero(plane >= 2)
    ax.set_title(f"{dm.title()}\nslice {number} of {count}: z = {lo[2] + (k + 0.5) * h[2]:.4g} mm (grid layer "
                 f"{k}, of 0 to {dm.n[2] - 1}): {100.0 * kept / void if void else 0.0:.2f} % of its void retained",
                 fontsize=8)
    ax.legend(handles=_legend_handles({}), loc="upper left", bbox_to_anchor=(1.02, 1), fontsize=7, frameon=False)
    fig.tight_layout()
    return fig

