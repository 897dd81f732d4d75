#!/usr/bin/python3
"""tools/tpms_runs/ and tools/study.py on tiny run directories made here (config.toml,
retention.csv, summary.json, scene files): RunDir's parsing, interpolation and one-line errors,
each study's table command and the row it writes, and the studies' skip/resume rule.

  /usr/bin/python3 tests/python/test_tpms_runs.py [TOOLS_DIR]   (default: tools/ of this checkout)
"""
import contextlib
import csv
import io
import json
import math
import os
import shutil
import sys
import tempfile
import unittest

TOOLS = os.path.realpath(sys.argv.pop(1) if len(sys.argv) > 1 else
                         os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree or the installed share/
sys.path.insert(0, TOOLS)
import study  # noqa: E402
import tpms_runs  # noqa: E402
from tpms_runs import RunDir, RunError  # noqa: E402

# A scene's config as `tpms_dem pack` stores it (packing::to_toml: lengths in metres).
SCENE_TOML = """[cell]
type = "schwarz_p"
size = "0.00135m"
thickness = "0.00018m"
shell = "levelset"
cells = "1x1x1"

[bed]
diameter = "4.5e-05m"
packing_fraction = 0.62
seed = 1
max_overlap = 0.0045
kept_side = "A"
keep_unreachable_wall = false

[material]
youngs_modulus = 2110000
poisson_ratio = 0.3
density = 7980
friction = 0.5
rolling_friction = 0
restitution = 0.64
cohesion_kJ_per_m3 = 0
coulomb_cap = "repulsive"

[run]
time_step = 1e-06
steps = 136850
output_every = 2737
wall = "particles"
voxel = "1.5e-05m"
skin = "5e-06m"
checkpoint_every = 600
stop_at_rest = true
always_cohesion_kernel = false
always_rolling_kernel = false
list_frozen_pairs = false

[protocol]
up = "[0, 0, 1]"
"""


def write(path, text):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def make_run(d, t_norm, counts, summary=None, config=SCENE_TOML, scene="/nowhere/scene.h5", extra_ke=True):
    """A run directory: retention.csv from t_norm and counts (percent of counts[0]), config.toml
    (with its '# scene: ' line) and, given a summary, summary.json."""
    os.makedirs(d, exist_ok=True)
    lines = ["step,t_s,t_norm,count,retention_percent" + (",kinetic_energy_J" if extra_ke else "")]
    for k, (t, n) in enumerate(zip(t_norm, counts)):
        lines.append(f"{k * 100},{k * 1e-4:g},{t:g},{n},{100.0 * n / counts[0]:.6f}" + (",1e-09" if extra_ke else ""))
    write(os.path.join(d, "retention.csv"), "\n".join(lines) + "\n")
    if config is not None:
        write(os.path.join(d, "config.toml"), f"# scene: {scene}\n{config}")
    if summary is not None:
        s = {"type": "schwarz_p", "cell_size_m": 0.00135, "cohesion_kJ_per_m3": 0, "trapped_initial": counts[0],
             "trapped_final": counts[-1], "final_retention_percent": 100.0 * counts[-1] / counts[0],
             "t_norm_end": t_norm[-1], "t_norm_requested_end": t_norm[-1], "stopped_at_rest": False,
             "wall_time_s": 12.4, "particle_steps_per_s": 1.5e6, "wall": "particles"}
        s.update(summary)
        write(os.path.join(d, "summary.json"), json.dumps(s))


def make_scene(path, config=SCENE_TOML, count_wall=321):
    import h5py
    with h5py.File(path, "w") as f:
        f.attrs["format"] = "tpms_scene"
        f.attrs["config_toml"] = config
        f.attrs["count_wall"] = count_wall


def run_study(*argv):
    """study.main(argv) -> (status, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = study.main(list(argv))
    return status, out.getvalue(), err.getvalue()


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


class Scratch(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="tpms_runs_test.")
        self.addCleanup(shutil.rmtree, self.dir)

    def p(self, *parts):
        return os.path.join(self.dir, *parts)

    def assertRunError(self, needle, fn, *args, **kw):
        with self.assertRaises(RunError) as cm:
            fn(*args, **kw)
        msg = str(cm.exception)
        self.assertIn(needle, msg)
        self.assertNotIn("\n", msg)
        return msg


class RunDirReading(Scratch):
    def test_parses_config_summary_and_curve(self):
        make_run(self.p("r"), [0, 0.5, 1.5, 2.0], [1000, 800, 400, 300], summary={"cohesion_kJ_per_m3": 35})
        r = RunDir(self.p("r"))
        self.assertTrue(r.finished)
        self.assertEqual(r.config["cell"]["type"], "schwarz_p")
        self.assertEqual(r.config["run"]["steps"], 136850)
        self.assertEqual(r.summary["trapped_initial"], 1000)
        self.assertEqual((r.type, r.kc, r.wall, r.array), ("schwarz_p", 35.0, "particles", "1x1x1"))
        self.assertAlmostEqual(r.L, 1.35e-3)
        self.assertAlmostEqual(r.d, 45e-6)
        self.assertEqual(r.scene, "/nowhere/scene.h5")
        self.assertEqual(r.name, "r")
        self.assertEqual(list(r.retention.t_norm), [0, 0.5, 1.5, 2.0])
        self.assertEqual(list(r.retention.percent), [100, 80, 40, 30])
        self.assertEqual(list(r.retention.count), [1000, 800, 400, 300])
        self.assertEqual(r.retention.by_step()[200], (1.5, 40.0))
        self.assertIs(r.t_norm, r.retention.t_norm)
        self.assertEqual(r.final_retention(), 30.0)
        self.assertEqual(r.label(), "Schwarz-P, $k_c$ = 35 kJ/m$^3$, particles wall")

    def test_interpolation(self):
        make_run(self.p("r"), [0, 0.5, 1.5], [1000, 800, 400])
        r = RunDir(self.p("r"))
        self.assertFalse(r.finished)
        self.assertIsNone(r.summary)
        self.assertAlmostEqual(r.retention_at(1.0), 60.0)  # linear between outputs
        self.assertAlmostEqual(r.retention_at(0.25), 90.0)
        self.assertEqual(r.retention_at(0.5), 80.0)
        self.assertEqual(r.retention_at(1.5), 40.0)  # the end itself
        self.assertTrue(math.isnan(r.retention_at(1.5000001)))  # beyond the end
        self.assertTrue(math.isnan(r.retention_at(2.0)))
        self.assertEqual(r.retention_at(2.0, hold=True), 40.0)
        self.assertTrue(math.isnan(r.retention_at(-0.1)))

    def test_a_run_at_rest_holds_its_value(self):
        make_run(self.p("r"), [0, 1, 2], [100, 50, 40],
                 summary={"stopped_at_rest": True, "t_norm_requested_end": 8.25})
        r = RunDir(self.p("r"))
        self.assertEqual(r.rest_hold, (2.0, 8.25))
        held = r.held_retention()
        self.assertEqual(list(held.t_norm), [0, 1, 2, 8.25])
        self.assertEqual(list(held.percent), [100, 50, 40, 40])
        make_run(self.p("s"), [0, 1, 2], [100, 50, 40], summary={})
        self.assertIsNone(RunDir(self.p("s")).rest_hold)
        self.assertIs(RunDir(self.p("s")).held_retention().t_norm.size, 3)

    def test_an_older_run_without_kinetic_energy(self):
        make_run(self.p("r"), [0, 1], [10, 5], extra_ke=False)
        self.assertEqual(list(RunDir(self.p("r")).retention.percent), [100, 50])

    def test_cells_of_an_array(self):
        cells = [{"cell": [i, 0, k], "trapped_initial": 100, "trapped_final": 10 * (i + 1) + 40 * k,
                  "final_retention_percent": 0.1 * (10 * (i + 1) + 40 * k) * 10} for k in (0, 1) for i in (0, 1)]
        make_run(self.p("a"), [0, 1], [400, 200], summary={"cells": "2x1x2", "cell_retention": cells})
        write(self.p("a", "retention_cells.csv"),
              "step,t_norm,cell_0_0_0,cell_1_0_0,cell_0_0_1,cell_1_0_1\n0,0,100,100,100,100\n100,1,10,20,50,60\n")
        c = RunDir(self.p("a")).cells
        self.assertEqual(c.index, [(0, 0, 0), (1, 0, 0), (0, 0, 1), (1, 0, 1)])
        self.assertEqual(list(c.t_norm), [0, 1])
        self.assertEqual(list(c.percent[1]), [10, 20, 50, 60])
        self.assertEqual(c.layers(), [(0, 200, 30), (1, 200, 110)])
        make_run(self.p("b"), [0, 1], [400, 200], summary={"cell_retention": cells})  # no CSV
        c = RunDir(self.p("b")).cells
        self.assertIsNone(c.t_norm)
        self.assertEqual(c.index[3], (1, 0, 1))
        make_run(self.p("c"), [0, 1], [4, 2])
        self.assertIsNone(RunDir(self.p("c")).cells)

    def test_paper_curve_and_labels(self):
        c = tpms_runs.paper_curve("schwarz_p", 0)
        self.assertEqual((c.t_norm[0], c.percent[0]), (0.0, 100.0))
        self.assertGreater(len(c), 10)
        self.assertIsNone(tpms_runs.paper_curve("schwarz_p", 1234))
        make_run(self.p("p"), [0, 1], [4, 2], summary={})
        make_run(self.p("g"), [0, 1], [4, 2], summary={"type": "gyroid"})
        labels, common = tpms_runs.split_labels([RunDir(self.p("p")), RunDir(self.p("g"))])
        self.assertEqual(labels, ["Schwarz-P", "Gyroid"])
        self.assertEqual(common, "$k_c$ = 0 kJ/m$^3$, particles wall")
        self.assertEqual([r.name for r in tpms_runs.find_runs(self.dir, "*", finished=True)], ["g", "p"])

    def test_lengths(self):
        self.assertAlmostEqual(tpms_runs.parse_length_m(1.35, "x"), 1.35e-3)
        self.assertAlmostEqual(tpms_runs.parse_length_m("45um", "x"), 45e-6)
        self.assertAlmostEqual(tpms_runs.parse_length_m("0.00135m", "x"), 1.35e-3)
        self.assertRunError("x: 'wide' is not a length", tpms_runs.parse_length_m, "wide", "x")


class RunDirErrors(Scratch):
    def test_missing_and_damaged_files_name_the_path(self):
        self.assertRunError(f"run directory '{self.p('none')}' does not exist", RunDir, self.p("none"))
        write(self.p("file"), "x")
        self.assertRunError("is not a run directory (not a directory)", RunDir, self.p("file"))
        os.makedirs(self.p("empty"))
        self.assertRunError(f"'{self.p('empty')}' is not a run directory (no retention.csv)", RunDir, self.p("empty"))
        make_run(self.p("r"), [0, 1], [10, 5], summary={})
        with open(self.p("r", "retention.csv")) as f:
            good = f.read()
        write(self.p("r", "summary.json"), '{"type": ')
        self.assertRunError(f"'{self.p('r', 'summary.json')}' is not valid JSON", RunDir, self.p("r"))
        write(self.p("r", "summary.json"), "[1, 2]")
        self.assertRunError("summary.json' is not a JSON object", RunDir, self.p("r"))
        os.unlink(self.p("r", "summary.json"))
        write(self.p("r", "config.toml"), "[cell\n")
        self.assertRunError(f"'{self.p('r', 'config.toml')}' is not valid TOML", RunDir, self.p("r"))
        write(self.p("r", "config.toml"), SCENE_TOML)
        write(self.p("r", "retention.csv"), good.replace("\n100,", "\n100,oops,", 1))
        self.assertRunError(f"'{self.p('r', 'retention.csv')}': line 3 has 7 fields, expected 6", RunDir, self.p("r"))
        write(self.p("r", "retention.csv"), good.replace(",5,", ",five,"))
        self.assertRunError("retention.csv': line 3: 'five' is not a number", RunDir, self.p("r"))
        write(self.p("r", "retention.csv"), good.splitlines()[0] + "\n")
        self.assertRunError("retention.csv' has no rows", RunDir, self.p("r"))
        write(self.p("r", "retention.csv"), good.replace("\n0,0,0,", "\n0,0,2,"))
        self.assertRunError("retention.csv': t_norm decreases", RunDir, self.p("r"))
        write(self.p("r", "retention.csv"), good)
        write(self.p("r", "retention_cells.csv"), "step,t_norm,cell_0_0_0\n0,0,what\n")
        r = RunDir(self.p("r"))
        self.assertRunError("retention_cells.csv': line 2: 'what' is not a number", lambda: r.cells)
        self.assertRunError("lacks final_retention_percent", r.final_retention)


class StudyTables(Scratch):
    def test_lattice_table(self):
        out = self.p("lattices")
        cells = [{"cell": [0, 0, k], "trapped_initial": 100, "trapped_final": f, "final_retention_percent": float(f)}
                 for k, f in ((0, 5), (1, 60))]
        make_run(os.path.join(out, "schwarz_p_1x1x2_kc20"), [0, 0.5, 1.5, 8.25], [200, 180, 100, 65],
                 summary={"cells": "1x1x2", "periodic": "xy", "cohesion_kJ_per_m3": 20, "cell_retention": cells, "wall_time_s": 99.6,
                          "particle_steps_per_s": 1234567.0})
        make_run(os.path.join(out, "unfinished_kc0"), [0, 1], [10, 5])
        status, stdout, err = run_study("lattice-table", out)
        self.assertEqual((status, err), (0, ""))
        want = ["schwarz_p_1x1x2_kc20", "schwarz_p", "1x1x2", "xy", "20", "200", "70.00", "32.500", "8.250", "False",
                "5.00/60.00", "5.00/60.00", "100", "1.235e+06"]
        self.assertEqual(stdout, ",".join(want) + "\n")
        rows = read_csv(os.path.join(out, "lattices.csv"))
        self.assertEqual(rows[0], ["run", "type", "cells", "periodic", "kc_kJ_per_m3", "trapped_initial", "R1_percent", "final_percent",
                                   "t_norm_end", "stopped_at_rest", "cell_min_max_percent", "layers_bottom_up_percent",
                                   "wall_s", "p_steps_per_s"])
        self.assertEqual(rows[1:], [want])
        status, _, err = run_study("lattice-table", self.p("nothing"))
        self.assertEqual(status, 1)
        self.assertIn("no finished run", err)

    def test_drain_map_table_reads_the_chart_bands_and_the_map_band(self):
        chart = self.p("chart.md")
        write(chart, "| type | L | cells | k_c | a | b | final % | c | d | e |\n|---|\n"
                     "| gyroid | 30 | 1x1x1 | 20 | - | - | 20.8 | at rest | - | - |\n"
                     "| gyroid | 30 | 1x1x1 | 0 | - | - | 3.0 | - | - | - |\n"
                     "| diamond | 30 | 1x1x1 | 20 | - | - | 75.9 | at rest | - | - |\n\n"
                     "| type | L (d_p) | k_c (kJ/m³) | median of 4, % | quartiles | range | single | inside |\n"
                     "|---|\n| Gyroid | 30 | 20 | 10.44 | 9.43–13.41 | 7.13–21.55 | 20.82 | yes |\n"
                     "| Diamond | 30 | 20 | 75.10 | 75.1–75.1 | all four 75.10 | 75.96 | no |\n\n"
                     + "| " + " | ".join(study.REST_TABLE_HEADER) + " |\n|---|\n"
                     "| Gyroid | 30 | 0 | 1 | 3.00 | 1.20 | 1 of 1 | 12.40 |\n")
        out = self.p("maps")
        classes = {k: {"percent_of_void": v} for k, v in (("pocket", 1.0), ("throat", 2.0), ("enclosed", 0.0))}
        for name, kc, m, band in (("gyroid_L30_kc20", 20, 100.0, (2.0, 100.0, 75.5)),
                                  ("gyroid_L30_kc0", 0, 1.0, None), ("diamond_L30_kc20", 20, 100.0, (90.0, 100.0, 97.5))):
            s = {"type": name.split("_")[0], "cell_size_m": 30 * 4.5e-5, "d_p_m": 4.5e-5, "kc_kJ_per_m3": kc,
                 "retained_percent": m, "classes": classes}
            if band:
                s["band"] = {"retained_percent_at_clog_width": band[0], "retained_percent_at_flow_width": band[1],
                             "expected_retained_percent": band[2]}
            write(os.path.join(out, name, "summary.json"), json.dumps(s))
        status, stdout, err = run_study("drain-map-table", out, "--chart", chart)
        self.assertEqual((status, err), (0, ""))
        rows = {r[0] + r[2]: r for r in read_csv(os.path.join(out, "drain_map_vs_dem.csv"))[1:]}
        # the chart's median and range where its band table has the point, the single run where not
        self.assertEqual(rows["gyroid20.0"][7:], ["2.0", "100.0", "75.5", "10.44", "7.13", "21.55", "4", "True"])
        self.assertEqual(rows["diamond20.0"][10:13], ["75.1", "75.1", "75.1"])
        # and the run taken on to rest where the chart's table of those has it
        self.assertEqual(rows["gyroid0.0"][7:], ["1.0", "1.0", "1.0", "1.2", "1.2", "1.2", "1", "True"])
        # at k_c 20 the map ties (no rank), the expected value ranks both as DEM does; the gyroid's
        # band spans 50 %: a coin toss
        self.assertIn("| 20 | 2 | nan, 1.000 | 57.2, 43.7 | 1, 1 of 2 | 1 | 1 |", stdout)

    def test_drain_map_parts_table_puts_the_band_beside_each_dem_run(self):
        out = self.p("parts")
        classes = {k: {"percent_of_void": v} for k, v in (("pocket", 0.4), ("throat", 0.0), ("enclosed", 0.0))}
        write(os.path.join(out, "neck5_kc0.map", "summary.json"), json.dumps({
            "retained_percent": 0.4, "classes": classes, "band": {"retained_percent_at_clog_width": 0.4,
                                                                  "retained_percent_at_flow_width": 100.0,
                                                                  "expected_retained_percent": 25.3}}))
        write(os.path.join(out, "vertical_kc0.map", "summary.json"),
              json.dumps({"retained_percent": 0.0, "classes": classes}))  # mapped without --band
        for name, counts, rest in (("neck5_kc0_s1", [100, 3], True), ("neck5_kc0_s2", [100, 91], True),
                                   ("vertical_kc0_s1", [100, 0], False)):
            make_run(os.path.join(out, name), [0, 4.5], counts, summary={"stopped_at_rest": rest})
        status, stdout, err = run_study("drain-map-parts-table", out)
        self.assertEqual((status, err), (0, ""))
        self.assertIn("| neck5 | 0 | 2 | 0.4 | 0.4 | 0.0 | 0.0 | 0.4–100.0 | 25.3 | 91.0 | 4.50 (at rest) |", stdout)
        self.assertIn("| vertical | 0 | 1 | 0.0 | 0.4 | 0.0 | 0.0 | 0.0–0.0 | 0.0 | 0.0 | 4.50 |", stdout)
        # the 91 % run is jammed, the map and its expected value say it drains; both neck5 runs are coin tosses
        self.assertIn("| 0 | 3 | 2, 2 of 3 | 31.1, 29.3 | 2 |", stdout)
        rows = read_csv(os.path.join(out, "drain_map_parts.csv"))
        self.assertEqual(rows[0][7:10], ["map_at_clog_width_percent", "map_at_flow_width_percent", "map_expected_percent"])
        self.assertEqual(len(rows), 4)

    def test_chart_band_table(self):
        chart, out = self.p("chart.md"), self.p("bands")
        write(chart, "| gyroid | 30 | 1x1x1 | 20 | - | - | 20.8 | - | - | - |\n"
                     "| diamond | 30 | 1x1x1 | 35 | - | - | 99.6 | - | - | - |\n")
        for name, typ, kc, band in (("gyroid_L30_kc20", "gyroid", 20, (10.44, 9.43, 13.41, 7.13, 21.55)),
                                    ("diamond_L30_kc35", "diamond", 35, (99.57,) * 5)):
            make_run(os.path.join(out, name), [0, 8.25], [100, 10], summary={
                "type": typ, "cohesion_kJ_per_m3": kc, "realization_final_retention_percent": [band[3], band[4]],
                "final_retention_band_percent": dict(zip(("median", "q1", "q3", "min", "max"), band))})
        make_run(os.path.join(out, "gyroid_L30_kc0"), [0, 8.25], [100, 3], summary={"type": "gyroid"})  # one run
        status, stdout, err = run_study("chart-band-table", out, "--chart", chart)
        self.assertEqual((status, err), (0, ""))
        self.assertEqual(stdout.splitlines()[2:], [
            "| Gyroid | 30 | 20 | 10.44 | 9.43–13.41 | 7.13–21.55 | 20.80 | yes |",
            "| Diamond | 30 | 35 | 99.57 | 99.57–99.57 | all 2 99.57 | 99.60 | no, 0.03 points off |"])
        self.assertIn("median of 2, %", stdout.splitlines()[0])

    def test_chart_rest_table(self):
        chart, out = self.p("chart"), self.p("rest")

        def ensemble(d, finals, at_rest, steps, t_end):
            make_run(d, [0, 1, t_end], [100, 50, 12], summary={
                "type": "gyroid", "cohesion_kJ_per_m3": 20, "steps": steps, "t_norm_end": t_end,
                "final_retention_percent": sorted(finals)[1], "realization_final_retention_percent": finals})
            for i, rest in enumerate(at_rest, 1):
                write(os.path.join(d, f"realization_{i}", "summary.json"), json.dumps({"stopped_at_rest": rest}))

        make_run(os.path.join(chart, "schwarz_p_L30_kc0"), [0, 1, 8.25], [200, 100, 10], summary={"steps": 136850})
        ensemble(os.path.join(chart, "gyroid_L30_kc20"), [10.0, 12.0, 20.0], [True, False, False], 136850, 8.25)
        make_run(os.path.join(chart, "diamond_L30_kc35"), [0, 1, 1.5], [100, 99, 99],
                 summary={"type": "diamond", "cohesion_kJ_per_m3": 35, "steps": 136850, "stopped_at_rest": True})
        make_run(os.path.join(chart, "iwp_L30_kc20"), [0, 8.25], [100, 20],
                 summary={"type": "iwp", "cohesion_kJ_per_m3": 20, "steps": 136850})
        # taken on: the single run to rest; the ensemble to its end, two of three at rest; the I-WP
        # copied but not yet taken on (its summary is the chart's)
        make_run(os.path.join(out, "schwarz_p_L30_kc0"), [0, 1, 8.25, 12.5], [200, 100, 10, 4],
                 summary={"steps": 273700, "stopped_at_rest": True})
        ensemble(os.path.join(out, "gyroid_L30_kc20"), [8.0, 9.0, 20.0], [True, False, True], 273700, 16.5)
        make_run(os.path.join(out, "iwp_L30_kc20"), [0, 8.25], [100, 20],
                 summary={"type": "iwp", "cohesion_kJ_per_m3": 20, "steps": 136850})
        status, stdout, err = run_study("chart-rest-table", out, "--chart-runs", chart)
        self.assertEqual(status, 0)
        self.assertIn("1 run(s) of", err)
        self.assertIn("not yet taken on to rest: iwp_L30_kc20", err)
        lines = stdout.splitlines()
        self.assertEqual(lines[0], "| " + " | ".join(study.REST_TABLE_HEADER) + " |")
        self.assertEqual(lines[2:], ["| Diamond | 30 | 35 | 1 | 99.00 | 99.00 | 1 of 1 | 1.50 |",
                                     "| Gyroid | 30 | 20 | 3 | 12.00 (10.00–20.00) | 9.00 (8.00–20.00) | 2 of 3 | 16.50 |",
                                     "| Schwarz-P | 30 | 0 | 1 | 5.00 | 2.00 | 1 of 1 | 12.50 |"])
        rows = read_csv(os.path.join(out, "chart_rest.csv"))
        self.assertEqual(rows[0], study.REST_HEADER)
        self.assertEqual(rows[2], ["gyroid", "30", "20.0", "3", "12.0", "10.0", "20.0", "9.0", "8.0", "20.0", "2", "16.5"])
        # the cells as the drain map's table reads them back (chart_rows)
        self.assertEqual(study.parse_draws("9.00 (8.00–20.00)"), (9.0, 8.0, 20.0))
        self.assertEqual(study.parse_draws("2.00"), (2.0, 2.0, 2.0))
        # the script's list: the chart's runs that did not end at rest, smaller cells first
        status, stdout, err = run_study("chart-rest-table", out, "--chart-runs", chart, "--draining")
        self.assertEqual((status, err), (0, ""))
        self.assertEqual(stdout.split(), ["gyroid_L30_kc20", "iwp_L30_kc20", "schwarz_p_L30_kc0"])
        status, _, err = run_study("chart-rest-table", out, "--chart-runs", self.p("nothing"))
        self.assertEqual(status, 1)
        self.assertIn("no finished run", err)

    def test_part_table(self):
        out = self.p("part")
        t = [0, 1, 2, 3]
        make_run(os.path.join(out, "gyroid_s1_part"), t, [300, 150, 60, 30])
        make_run(os.path.join(out, "gyroid_s1_A"), t, [200, 100, 40, 20])
        make_run(os.path.join(out, "gyroid_s1_B"), t, [100, 40, 20, 9])
        status, stdout, err = run_study("part-table", out, "--types", "gyroid", "--seeds", "1")
        self.assertEqual((status, err), (0, ""))
        lines = stdout.splitlines()
        self.assertEqual(lines[0], "| cell | seed | trapped: part / A + B | R(1) %: part / A + B | R(2) % | final % "
                                   "| largest difference (points) |")
        self.assertEqual(lines[2], "| gyroid | 1 | 300 / 300 | 50.00 / 46.67 | 20.00 / 20.00 | 10.000 / 9.667 | 3.33 |")

    def test_powder_table(self):
        out = self.p("powder")
        make_run(os.path.join(out, "gyroid_mono30_kc0"), [0, 0.5, 1.5], [400, 300, 100],
                 summary={"type": "gyroid", "stopped_at_rest": True, "t_norm_requested_end": 8.25, "wall_time_s": 61.7})
        make_scene(os.path.join(out, "gyroid_mono30.h5"), count_wall=4321)
        status, stdout, err = run_study("powder-table", out)
        self.assertEqual((status, err), (0, ""))
        self.assertEqual(stdout.splitlines()[2], "| gyroid | mono30 | 0 | 400 | 4321 | 50.00 | 25.00 | 25.000 | 1.50 | 62 |")
        rows = read_csv(os.path.join(out, "powder.csv"))
        self.assertEqual(rows[0], study.POWDER_HEADER)
        self.assertEqual(rows[1], ["gyroid", "mono30", "0", "400", "4321", "50.0", "25.0", "25.0", "1.5", "61.7"])
        os.unlink(os.path.join(out, "gyroid_mono30.h5"))
        status, _, err = run_study("powder-table", out)
        self.assertEqual(status, 1)
        self.assertIn("gyroid_mono30.h5' does not exist", err)

    def protocol_runs(self, out):
        make_run(os.path.join(out, "up111_kc35"), [0, 1], [100, 90],
                 summary={"cohesion_kJ_per_m3": 35, "t_norm_end": 8.25,
                          "protocol": {"up": [0.57735, 0.57735, 0.57735], "vibration": None}})
        write(os.path.join(out, "up111_kc35.seconds"), "123.4567\n")
        make_run(os.path.join(out, "vib_f200_g2"), [0, 1], [100, 40],
                 summary={"cohesion_kJ_per_m3": 35, "stopped_at_rest": True,
                          "protocol": {"up": [0, 0, 1], "vibration": {"frequency_hz": 200, "peak_acceleration_g": 2,
                                                                     "amplitude_m": 1.242e-5, "end_s": 0.05},
                                       "rotation": {"rate_rpm": 150, "tilt_s_deg": [[0.1, 90]]}}})
        write(os.path.join(out, "vib_f200_g2.seconds"), "7.5\n")

    def test_protocol_table(self):
        out = self.p("protocols")
        self.protocol_runs(out)
        status, stdout, err = run_study("protocol-table", out)
        self.assertEqual((status, err), (0, ""))
        lines = stdout.splitlines()
        self.assertEqual(lines[1], "run=vib_f200_g2 type=schwarz_p cell_size_mm=1.35 kc_kJ_per_m3=35 up=0.0000 0.0000 1.0000 "
                                   "frequency_hz=200 peak_acceleration_g=2 amplitude_um=12.42 vibration_end_s=0.05 "
                                   "rotation_rpm=150 tilt_s_deg=0.1:90 particle_steps_per_s=1.5e+06 "
                                   "final_retention_percent=40 realizations=1 final_min_percent=40 final_max_percent=40 "
                                   "t_norm_end=1 stopped_at_rest=True wall_s=7.5")
        rows = read_csv(os.path.join(out, "protocols.csv"))
        self.assertEqual(rows[0][:3], ["run", "type", "cell_size_mm"])
        self.assertEqual(rows[1], ["up111_kc35", "schwarz_p", "1.35", "35", "0.5774 0.5774 0.5774", "0", "0", "0.0", "0",
                                   "0", "", "1500000.0", "90.0", "1", "90.0", "90.0", "8.25", "False", "123.4567"])

    def test_protocol_figures(self):
        out = self.p("protocols")
        self.protocol_runs(out)
        status, _, err = run_study("protocol-figures", out)
        self.assertEqual(status, 0, err)
        for png in ("orientation.png", "vibration_map.png"):
            with open(os.path.join(out, png), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        os.unlink(os.path.join(out, "vib_f200_g2.seconds"))
        status, _, err = run_study("protocol-table", out)
        self.assertEqual(status, 1)
        self.assertIn("vib_f200_g2.seconds", err)

    def test_sdf_vs_mesh_table(self):
        out = self.p("sdf_vs_mesh")
        case = os.path.join(out, "gyroid_kc20")
        make_run(os.path.join(case, "sdf"), [0, 1, 2, 3], [100, 60, 30, 20], summary={"wall_time_s": 300.4})
        make_run(os.path.join(case, "mesh"), [0, 1, 2, 3], [100, 55, 29, 20], config=None)
        write(os.path.join(case, "liggghts_mesh", "wall_seconds"), "1234.56\n")
        status, stdout, err = run_study("sdf-vs-mesh-table", out)
        self.assertEqual((status, err), (0, ""))
        self.assertEqual(stdout.splitlines()[2], "| gyroid | 20 | 20.000 | 20.000 | 5.00 | 5.00, to 2.000 | 300 | 1235 |")
        rows = read_csv(os.path.join(out, "sdf_vs_mesh.csv"))
        self.assertEqual(rows[0], ["scene", "kc", "t_norm", "sdf_percent", "mesh_percent", "diff_pp"])
        self.assertEqual(rows[2], ["gyroid", "20", "1", "60", "55", "5"])
        self.assertEqual(len(rows), 5)

    def test_vs_liggghts_table(self):
        work = self.p("vs")
        make_run(os.path.join(work, "particles"), [0, 1, 2], [200, 100, 50], summary={})
        make_run(os.path.join(work, "sdf"), [0, 1, 2], [200, 110, 52], summary={"wall_time_s": 20.0})
        write(os.path.join(work, "liggghts", "retention_liggghts.txt"), "# step count\n100 96\n200 49\n")
        write(os.path.join(work, "liggghts", "wall_seconds"), "33.3\n")
        status, stdout, err = run_study("vs-liggghts-table", work, "3")
        self.assertEqual((status, err), (0, ""))
        lines = stdout.splitlines()
        self.assertEqual(lines[2].split(), ["1.000", "50.00", "48.00", "2.00", "55.00"])
        self.assertEqual(lines[-1], "max_abs_diff_pp=2.000")
        self.assertIn("LIGGGHTS 33.3 s", lines[-2])
        status, stdout, _ = run_study("vs-liggghts-table", work, "1.5")
        self.assertEqual(status, 1)


class StudyEnsembles(Scratch):
    def ensemble(self, name, n, rows):
        d = self.p(name)
        os.makedirs(d)
        write(os.path.join(d, "realizations.txt"), f"realizations {n}\n")
        write(os.path.join(d, "retention_band.csv"), "step,t_norm,median_percent,q1_percent,q3_percent,min_percent,"
              "max_percent\n" + "".join(f"{k},{r[0]},{r[1]},{r[2]},{r[3]},{r[4]},{r[5]}\n" for k, r in enumerate(rows)))
        write(os.path.join(d, "summary.json"), json.dumps({"realizations": n, "final_retention_percent": rows[-1][1]}))
        return d

    def test_two_ensembles_side_by_side(self):
        a = self.ensemble("a", 4, [(0, 100, 100, 100, 100, 100), (1, 80, 78, 82, 75, 85), (2, 40, 35, 45, 30, 50)])
        b = self.ensemble("b", 2, [(0, 100, 100, 100, 100, 100), (1, 84, 83, 85, 82, 86), (2, 60, 58, 62, 55, 65),
                                   (3, 50, 50, 50, 50, 50)])
        status, stdout, err = run_study("ensembles", a, b, "--labels", "one", "two", "--times", "1,1.5")
        self.assertEqual((status, err), (0, ""))
        lines = stdout.splitlines()
        self.assertEqual(lines[0], "| t* | one, 4: median (range) % | two, 2: median (range) % |")
        # 1.5: halfway between the outputs; the common end, t* = 2, is always a row
        self.assertEqual(lines[2:5], ["| 1 | 80.00 (75.00–85.00) | 84.00 (82.00–86.00) |",
                                      "| 1.5 | 60.00 (52.50–67.50) | 72.00 (68.50–75.50) |",
                                      "| 2 | 40.00 (30.00–50.00) | 60.00 (55.00–65.00) |"])
        # one's median lies in two's range at t* 0 only, two's in one's at 0 and 1 (84 in 75-85); the
        # quartiles overlap at 0 only (78-82 against 83-85 at 1)
        self.assertEqual(lines[-1], "over the 3 outputs to t* = 2: one's median inside two's range at 1, two's inside "
                                    "one's at 2, interquartile ranges overlapping at 1; the medians differ by at most "
                                    "20.00 points (t* = 2), where the wider range spans 20.00")
        make_run(self.p("single"), [0, 1], [10, 5], summary={})
        status, _, err = run_study("ensembles", a, self.p("single"))
        self.assertEqual(status, 1)
        self.assertIn("is not an ensemble of realizations", err)


class StudyContacts(Scratch):
    """tpms_runs.contacts and study.py paper-contacts: the study's Figs. 10, 11 and a run's
    paper-time histograms put into its bins."""

    def test_the_study_data(self):
        from tpms_runs.contacts import read_study_contacts
        study = read_study_contacts()
        self.assertEqual(len(study), 2 * 2 * 2 * 6)  # types, k_c, quantities, times
        for (typ, kc, q, t), h in study.items():
            self.assertEqual(len(h.counts), 10)
            other = study[(typ, kc, "force_over_weight" if q == "overlap_over_d" else "overlap_over_d", t)]
            self.assertEqual(h.total, other.total)  # both panels count the same contacts
        self.assertEqual(study[("schwarz_p", 0.0, "overlap_over_d", 0.165)].total, 966690)  # its README
        bad = self.p("bad.csv")
        write(bad, "figure,type,kc_kJ_per_m3,quantity,t_norm,bin_lo,bin_hi,contacts\n10a,schwarz_p,0,volume,0.165,0,1,5\n")
        self.assertRunError("line 2: a bad bin (volume", read_study_contacts, bad)

    def test_rebin_keeps_every_contact_and_splits_a_bin_by_its_width(self):
        from tpms_runs.contacts import rebin
        h = {"edges": [0.0, 1.0, 2.0, 3.0, 4.0], "counts": [10, 20, 30, 40], "under": 1, "over": 2}
        self.assertEqual(list(rebin(h, [0.0, 1.5, 4.0], False)), [21.0, 82.0])
        logh = {"edges": [1.0, 10.0, 100.0], "counts": [10, 10], "under": 3, "over": 0}
        self.assertEqual([round(x, 9) for x in rebin(logh, [0.0, 10 ** 0.5, 100.0], True)], [8.0, 15.0])

    def write_histogram(self, run, k, t, contacts, overlaps, forces, wall=None):
        counted = "" if wall is None else f" wall_contacts={wall}"  # files before it was counted lack it
        lines = [f"# step={k * 1000} t_norm={t} contacts={contacts}{counted}", "quantity,bin_lo,bin_hi,count"]
        for name, (edges, counts) in (("overlap_over_d", overlaps), ("force_over_weight", forces)):
            lines.append(f"{name},-inf,{edges[0]},0")
            lines += [f"{name},{a},{b},{n}" for a, b, n in zip(edges, edges[1:], counts)]
            lines.append(f"{name},{edges[-1]},inf,0")
        write(os.path.join(run, "paper_times", f"histogram_{k}.csv"), "\n".join(lines) + "\n")

    def test_paper_contacts_table(self):
        run = self.p("full")
        make_run(run, [0, 0.165, 0.33], [1000, 1000, 900], summary={"cell_size_m": 0.0045, "d_p_m": 4.5e-5})
        # 2 000 contacts, half of them at delta/d_p 0.5-1 per mille, half at 1-1.5; all F below 10 F_g
        self.write_histogram(run, 1, 0.165004, 2000, ([0.0, 0.0005, 0.001, 0.0015], [0, 1000, 1000]),
                             ([1.0, 10.0], [2000]), wall=500)
        out = self.p("contacts.csv")
        status, stdout, err = run_study("paper-contacts", run, "--out", out)
        self.assertEqual((status, err), (0, ""))
        header, row = read_csv(out)
        r = dict(zip(header, row))
        self.assertEqual((r["t_norm"], r["contacts"], r["study_contacts"]), ("0.165", "2000", "966690"))
        self.assertEqual(r["contacts_per_sphere"], "2.0000")  # 2 000 over the 1 000 present
        self.assertEqual(r["wall_share"], "0.2500")
        paper = tpms_runs.paper_curve("schwarz_p", 0).at(0.165)
        self.assertAlmostEqual(float(r["study_contacts_per_sphere"]), 966690 / (paper / 100 * 1000), places=3)
        self.assertEqual(r["force_tail_share"], "0.00000")  # every force in the study's first bin
        # the study's first bin is 0-1.38 per mille: 1000 + 1000 * 0.38/0.5 of the contacts, then the rest
        first = (1000 + 1000 * (0.0013812 - 0.001) / 0.0005) / 2000
        mid = [0.5 * (2.01764e-09 + 0.0013812), 0.5 * (0.0013812 + 0.00276239)]
        self.assertAlmostEqual(float(r["mean_overlap_over_d"]), first * mid[0] + (1 - first) * mid[1], places=6)
        self.assertIn("| 0.165 | 2000 | 25.0 | 966690 | 2.00 |", stdout)
        self.write_histogram(run, 1, 0.165004, 2000, ([0.0, 0.001], [2000]), ([1.0, 10.0], [2000]))
        status, stdout, _ = run_study("paper-contacts", run, "--out", out)
        self.assertIn("| 0.165 | 2000 | – | 966690 |", stdout)
        other = self.p("other")
        make_run(other, [0, 1], [10, 5], summary={"type": "diamond"})
        status, _, err = run_study("paper-contacts", other, "--out", out)
        self.assertEqual(status, 1)
        self.assertIn("no paper-time histogram the study has (type diamond", err)


class SkipResumeRule(Scratch):
    def setUp(self):
        super().setUp()
        self.scene = self.p("scene.h5")
        make_scene(self.scene)

    def made(self, name, files=("summary.json",), config=SCENE_TOML, scene=None):
        d = self.p(name)
        os.makedirs(d)
        write(os.path.join(d, "config.toml"), f"# scene: {scene or self.scene}\n{config}")
        for f in files:
            write(os.path.join(d, f), "{}")
        return d

    def state(self, run, *options):
        return tpms_runs.run_state(run, self.scene, list(options))

    def test_fresh_done_resume(self):
        run = self.p("new")
        self.assertEqual(self.state(run, "--kc", "35", "--up", "[111]", "--threads", "2"), "fresh")
        with open(run + ".request.json") as f:
            req = json.load(f)
        self.assertEqual(req["options"], [["--kc", "35"], ["--up", "[111]"]])  # --threads changes no result
        self.assertEqual(req["scene"], self.scene)
        kc35 = SCENE_TOML.replace("cohesion_kJ_per_m3 = 0", "cohesion_kJ_per_m3 = 35").replace(
            'up = "[0, 0, 1]"', 'up = "[0.57735026918962573, 0.57735026918962573, 0.57735026918962573]"')
        d = self.made("new", config=kc35)
        self.assertEqual(self.state(d, "--kc", "35", "--up", "[111]", "--threads", "1"), "done")
        self.assertEqual(self.state(d, "--up", "[111]", "--kc", "35.0"), "done")
        os.unlink(os.path.join(d, "summary.json"))
        write(os.path.join(d, "checkpoint.bin"), "")
        self.assertEqual(self.state(d, "--kc", "35", "--up", "[111]"), "resume")
        # The rule refuses what this study would not make.
        self.assertRunError("material.cohesion_kJ_per_m3 is 35, this study asks for 20", self.state, d, "--kc", "20",
                            "--up", "[111]")
        self.assertRunError("was started with --kc 35 --up [111], this study asks for --kc 35 --up [011]",
                            self.state, d, "--kc", "35", "--up", "[011]")

    def test_settings_compared_with_the_scene(self):
        d = self.made("r", config=SCENE_TOML.replace("checkpoint_every = 600", "checkpoint_every = 60"))
        self.assertEqual(self.state(d), "done")  # checkpoint_every aside
        d = self.made("seed", config=SCENE_TOML.replace("seed = 1", "seed = 2"))
        self.assertRunError("bed.seed is 2, the scene's (and this study's) is 1", self.state, d)
        d = self.made("other", scene="/elsewhere/scene.h5")
        self.assertRunError("was made from the scene '/elsewhere/scene.h5'", self.state, d)
        d = self.made("steps", config=SCENE_TOML.replace("steps = 136850", "steps = 1000"))
        self.assertRunError("run.steps is 1000, the scene's", self.state, d)
        self.assertEqual(self.state(d, "--steps", "1000"), "done")
        self.assertRunError("run.steps is 1000, this study asks for 2000", self.state, d, "--steps", "2000")
        d = self.made("sdf", config=SCENE_TOML.replace('wall = "particles"', 'wall = "sdf"').replace(
            'skin = "5e-06m"', 'skin = "1e-05m"').replace("stop_at_rest = true", "stop_at_rest = false"))
        self.assertEqual(self.state(d, "--wall", "sdf", "--stop-at-rest", "false", "--set", "run.skin=10um"), "done")
        self.assertRunError("run.skin is '1e-05m', this study asks for '5um'", self.state, d, "--wall", "sdf",
                            "--stop-at-rest", "false", "--set", "run.skin=5um")
        self.assertRunError("run.stop_at_rest is False, this study asks for True", self.state, d, "--wall", "sdf",
                            "--stop-at-rest", "true", "--set", "run.skin=10um")
        # The whole config from a file: the file's bytes are the request.
        cfg = self.p("run.toml")
        write(cfg, SCENE_TOML)
        self.assertEqual(self.state(self.p("c"), "--config", cfg), "fresh")
        d = self.made("c")
        self.assertEqual(self.state(d, "--config", cfg), "done")
        write(cfg, SCENE_TOML.replace("friction = 0.5", "friction = 0.4"))
        self.assertRunError(f"was started with another '{cfg}'", self.state, d, "--config", cfg)

    def test_what_is_in_the_way(self):
        dead = self.made("dead", files=())  # a run of this scene that never reached a checkpoint
        write(os.path.join(dead, "retention.csv"), "x")
        self.assertEqual(self.state(dead), "fresh")
        self.assertFalse(os.path.exists(dead))
        os.makedirs(self.p("empty"))
        self.assertEqual(self.state(self.p("empty")), "fresh")
        os.makedirs(self.p("stuff"))
        write(self.p("stuff", "notes.txt"), "mine")
        self.assertRunError("is in the way", self.state, self.p("stuff"))
        self.assertTrue(os.path.exists(self.p("stuff", "notes.txt")))
        other = self.made("other", files=(), scene="/elsewhere/s.h5")
        self.assertRunError("never reached a checkpoint", self.state, other)
        self.assertTrue(os.path.isdir(other))
        d = self.made("noconfig")
        os.unlink(os.path.join(d, "config.toml"))
        self.assertRunError("no config.toml", self.state, d)

    def test_the_command(self):
        status, stdout, err = run_study("run-state", self.p("x"), self.scene, "--", "--kc", "0")
        self.assertEqual((status, stdout, err), (0, "fresh\n", ""))
        d = self.made("y", config=SCENE_TOML.replace("seed = 1", "seed = 3"))
        status, stdout, err = run_study("run-state", d, self.scene, "--", "--kc", "0")
        self.assertEqual((status, stdout), (1, ""))
        self.assertEqual(err.count("\n"), 1)
        self.assertTrue(err.startswith("study.py: error: '"), err)
        status, _, err = run_study("run-state", self.p("z"), self.p("nothere.h5"), "--")
        self.assertEqual(status, 0)  # fresh: the scene is evacuate's to read
        d = self.made("w", scene=self.p("nothere.h5"))
        status, _, err = run_study("run-state", d, self.p("nothere.h5"), "--")
        self.assertEqual(status, 1)
        self.assertIn("nothere.h5' does not exist", err)


if __name__ == "__main__":
    unittest.main(verbosity=1)
