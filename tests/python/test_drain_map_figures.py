#!/usr/bin/python3
"""figures.py drain-map and drain-map-orientations on a tiny made-up `tpms_dem drain-map`
directory (a 6x5x4 grid with voxels of every class, summary.json, orientations.csv of 3 rows):
the VTI reader, the PNGs (and --slices N of them), and bad input: a truncated or damaged
drain_map.vti, no orientations.csv, a bad --slices, each one line naming the path, status 1 and
no PNG.

  /usr/bin/python3 tests/python/test_drain_map_figures.py [TOOLS_DIR]   (default: tools/ of this checkout)
"""
import contextlib
import io
import json
import os
import shutil
import struct
import sys
import tempfile
import unittest

TOOLS = os.path.realpath(sys.argv.pop(1) if len(sys.argv) > 1 else
                         os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree or the installed share/
sys.path.insert(0, TOOLS)
import figures  # noqa: E402
from figures_parts import drain_map  # noqa: E402
from figures_parts.drain_orientations import read_orientations  # noqa: E402
from tpms_runs import RunError  # noqa: E402

N = (6, 5, 4)  # nx, ny, nz
H = 2.5e-5  # voxel edge (m)
ORIGIN = (-7.5e-5, -6.25e-5, 0.0)


def make_classes():
    """classes[i][j][k] (x, y, z): a solid floor and x = 0 wall, drains elsewhere, and a few voxels of
    each retained class."""
    c = [[[1] * N[2] for _ in range(N[1])] for _ in range(N[0])]
    for i in range(N[0]):
        for j in range(N[1]):
            c[i][j][0] = 0
    for j in range(N[1]):
        for k in range(N[2]):
            c[0][j][k] = 0
    for i, j, k in ((1, 1, 1), (2, 1, 1), (1, 2, 1)):
        c[i][j][k] = 2  # pocket
    for i, j, k in ((4, 3, 2), (4, 4, 2)):
        c[i][j][k] = 3  # throat
    c[3][2][3] = 4  # enclosed
    return c


def vti_bytes(c, stays=None):
    """drain_map.vti as tpms_dem writes it (drainage::write_vti; with --band a second array)."""
    head = ('<?xml version="1.0"?>\n'
            '<VTKFile type="ImageData" version="1.0" byte_order="LittleEndian" header_type="UInt64">\n'
            f'<ImageData WholeExtent="0 {N[0]} 0 {N[1]} 0 {N[2]}" Origin="{ORIGIN[0]:.9g} {ORIGIN[1]:.9g} '
            f'{ORIGIN[2]:.9g}" Spacing="{H:.9g} {H:.9g} {H:.9g}">\n'
            f'<Piece Extent="0 {N[0]} 0 {N[1]} 0 {N[2]}">\n<CellData Scalars="class">\n'
            '<DataArray type="UInt8" Name="class" format="appended" offset="0"/>\n')
    data = bytes(c[i][j][k] for k in range(N[2]) for j in range(N[1]) for i in range(N[0]))  # x fastest
    if stays is not None:
        head += f'<DataArray type="UInt8" Name="stays" format="appended" offset="{8 + len(data)}"/>\n'
    head += '</CellData>\n</Piece>\n</ImageData>\n<AppendedData encoding="raw">\n_'
    arrays = struct.pack("<Q", len(data)) + data
    if stays is not None:
        arrays += struct.pack("<Q", len(data)) + bytes(stays for _ in data)
    return head.encode() + arrays + b"\n</AppendedData>\n</VTKFile>\n"


def make_map(d, orientations=True):
    os.makedirs(d)
    with open(os.path.join(d, "drain_map.vti"), "wb") as f:
        f.write(vti_bytes(make_classes()))
    cell = H ** 3
    classes = {"drains": 80, "pocket": 3, "throat": 2, "enclosed": 1}
    void = sum(classes.values())
    s = {"type": "gyroid", "cells": "1x1x1", "cell_size_m": 1.5e-4, "d_p_m": 4.5e-5, "kc_kJ_per_m3": 35,
         "critical_width_dp": 4.2, "repose_deg": 41.5, "rule": "made up", "voxel_m": H, "voxel_dp": H / 4.5e-5,
         "grid": list(N), "up": [0, 0, 1], "retained_percent": 100.0 * 6 / void,
         "classes": {k: {"volume_m3": n * cell, "mass_kg": 4947 * n * cell, "percent_of_void": 100.0 * n / void}
                     for k, n in classes.items()},
         "largest_regions": [{"class": "pocket", "volume_m3": 3 * cell, "mass_kg": 4947 * 3 * cell,
                              "centroid_m": [-2.9167e-5, -1.6667e-5, 3.75e-5], "box_lo_m": [-5e-5, -3.75e-5, 2.5e-5],
                              "box_hi_m": [0.0, 1.25e-5, 5e-5]},
                             {"class": "throat", "volume_m3": 2 * cell, "mass_kg": 4947 * 2 * cell,
                              "centroid_m": [3.75e-5, 3.75e-5, 6.25e-5], "box_lo_m": [2.5e-5, 1.25e-5, 5e-5],
                              "box_hi_m": [5e-5, 6.25e-5, 7.5e-5]}],
         "wall_time_s": 0.1}
    if orientations:
        s.update({"orientations": 3, "best_up": [0, 0, 1], "best_label": "[0, 0, 1]", "best_retained_percent": 6.9})
        with open(os.path.join(d, "orientations.csv"), "w") as f:
            f.write("rank,direction,up_x,up_y,up_z,retained_percent,retained_mass_kg,pocket_percent,throat_percent,"
                    "enclosed_percent\n"
                    "1,[0, 0, 1],0.000000,0.000000,1.000000,6.9767,3.8e-10,3.4884,2.3256,1.1628\n"
                    "2,[111],0.577350,0.577350,0.577350,12.5000,6.9e-10,8.0000,3.5000,1.0000\n"
                    "3,[0.5, -0.5, -0.707107],0.500000,-0.500000,-0.707107,40.0000,2.2e-09,30.0,9.0,1.0\n")
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump(s, f, indent=2)
    return d


def run_figures(*argv):
    """figures.main(argv) -> (status, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = figures.main(list(argv))
    return status, out.getvalue(), err.getvalue()


class DrainMapFigures(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="drain_map_test.")
        self.addCleanup(shutil.rmtree, self.dir)
        self.map = make_map(self.p("map"))

    def p(self, *parts):
        return os.path.join(self.dir, *parts)

    def assertPng(self, path):
        self.assertTrue(os.path.isfile(path), path)
        with open(path, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", path)
        self.assertGreater(os.path.getsize(path), 5000, path)

    def assertFails(self, needle, *argv):
        """One line 'figures.py: error: ...' holding needle, status 1, nothing written under out/."""
        status, stdout, err = run_figures(*argv)
        self.assertEqual(status, 1, err)
        self.assertEqual(stdout, "")
        self.assertEqual(err.count("\n"), 1, err)
        self.assertTrue(err.startswith("figures.py: error: "), err)
        self.assertIn(needle, err)
        self.assertEqual(os.listdir(self.p("out")) if os.path.isdir(self.p("out")) else [], [])
        return err

    def test_reads_the_vti(self):
        classes, origin, spacing = drain_map.read_vti(os.path.join(self.map, "drain_map.vti"))
        self.assertEqual(classes.shape, (N[2], N[1], N[0]))  # [k, j, i]: x fastest in the file
        c = make_classes()
        self.assertTrue(all(classes[k, j, i] == c[i][j][k]
                            for i in range(N[0]) for j in range(N[1]) for k in range(N[2])))
        self.assertEqual([int((classes == v).sum()) for v in (2, 3, 4)], [3, 2, 1])
        self.assertEqual(list(origin), list(ORIGIN))
        self.assertEqual(list(spacing), [H] * 3)
        dm = drain_map.DrainMap(self.map)
        (i, j, k), at_region = dm.cut()  # through the largest retained region: the pocket
        self.assertTrue(at_region)
        self.assertEqual((i, j, k), (1, 1, 1))

    def test_reads_the_vti_with_the_band(self):
        vti = os.path.join(self.map, "drain_map.vti")
        with open(vti, "wb") as f:
            f.write(vti_bytes(make_classes(), stays=1))
        classes, _, _ = drain_map.read_vti(vti)
        self.assertEqual([int((classes == v).sum()) for v in (2, 3, 4)], [3, 2, 1])
        with open(vti, "wb") as f:
            f.write(vti_bytes(make_classes(), stays=1)[:-40])  # cut in the band's array
        with self.assertRaises(RunError) as cm:
            drain_map.read_vti(vti)
        self.assertIn("the 'stays' array is not 120 bytes", str(cm.exception))

    def test_drain_map_and_its_slices(self):
        out = self.p("out", "map.png")
        status, stdout, err = run_figures("drain-map", self.map, "--out", out, "--slices", "2")
        self.assertEqual((status, err), (0, ""))
        pngs = [out, self.p("out", "map_slice_1.png"), self.p("out", "map_slice_2.png")]
        self.assertEqual(stdout.split(), pngs)
        for png in pngs:
            self.assertPng(png)
        self.assertEqual(sorted(os.listdir(self.p("out"))), sorted(os.path.basename(p) for p in pngs))

    def test_drain_map_subsampled_and_without_regions(self):
        old = drain_map.MAX_POINTS
        drain_map.MAX_POINTS = 2  # the deterministic subsample of the retained voxels
        self.addCleanup(setattr, drain_map, "MAX_POINTS", old)
        with open(os.path.join(self.map, "summary.json")) as f:
            s = json.load(f)
        s["largest_regions"] = []
        with open(os.path.join(self.map, "summary.json"), "w") as f:
            json.dump(s, f)
        status, _, err = run_figures("drain-map", self.map, "--out", self.p("out", "m.png"))
        self.assertEqual((status, err), (0, ""))
        self.assertPng(self.p("out", "m.png"))

    def test_orientations(self):
        _, rows = read_orientations(self.map)
        self.assertEqual([(r, label) for r, label, _, _ in rows],
                         [(1, "[0, 0, 1]"), (2, "[111]"), (3, "[0.5, -0.5, -0.707107]")])
        self.assertAlmostEqual(rows[2][3], 40.0)
        status, stdout, err = run_figures("drain-map-orientations", self.map, "--out", self.p("out", "o.png"))
        self.assertEqual((status, err), (0, ""))
        self.assertEqual(stdout.strip(), self.p("out", "o.png"))
        self.assertPng(self.p("out", "o.png"))

    def test_bad_input(self):
        vti = os.path.join(self.map, "drain_map.vti")
        with open(vti, "rb") as f:
            good = f.read()
        out = self.p("out", "map.png")
        with open(vti, "wb") as f:
            f.write(good[:-60])  # cut in the class array
        err = self.assertFails("truncated", "drain-map", self.map, "--out", out, "--slices", "1")
        self.assertIn(f"'{vti}'", err)
        with open(vti, "wb") as f:
            f.write(good[:200])  # cut in the header
        self.assertFails(f"'{vti}' is not a drain-map VTI", "drain-map", self.map, "--out", out)
        with open(vti, "wb") as f:
            f.write(good.replace(struct.pack("<Q", 120), struct.pack("<Q", 119)))
        self.assertFails(f"'{vti}': the class array's byte count is 119", "drain-map", self.map, "--out", out)
        with open(vti, "wb") as f:
            f.write(good.replace(b'type="UInt8"', b'type="Int32"'))
        self.assertFails("DataArray type is Int32, expected UInt8", "drain-map", self.map, "--out", out)
        with open(vti, "wb") as f:
            f.write(good)
        self.assertFails("--slices 5 is not allowed", "drain-map", self.map, "--out", out, "--slices", "5")
        os.unlink(os.path.join(self.map, "orientations.csv"))
        self.assertFails(f"'{self.map}' has no orientations.csv", "drain-map-orientations", self.map,
                         "--out", out)
        self.assertFails("no summary.json", "drain-map", self.dir, "--out", out)
        self.assertFails("does not exist", "drain-map", self.p("nowhere"), "--out", out)
        with self.assertRaises(RunError):
            drain_map.read_vti(self.p("nowhere.vti"))


if __name__ == "__main__":
    unittest.main(verbosity=1)
