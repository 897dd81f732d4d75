#!/usr/bin/python3
"""The Python of the benchmark scripts (tools/bench/*.sh): one line per run read from its files,
and the tables of medians they end with.

  bench_tables.py ab-rate SUMMARY_JSON                   ab_scale.sh: a run's particle_steps_per_s
  bench_tables.py ab-medians RESULTS BINARY...           ab_scale.sh: medians per binary and size
  bench_tables.py arrays-run RUN_DIR N THREADS           arrays.sh: the line of one evacuation
  bench_tables.py arrays-table RESULTS OUT N...          arrays.sh: the table and the last line
  bench_tables.py scale-tpms RUN_DIR L THREADS STEPS PRECISION   scale.sh: the line of one tpms_dem run
  bench_tables.py scale-lig DIR L STEPS SCENE NP         scale.sh: the line of one LIGGGHTS run
  bench_tables.py scale-table RESULTS SMALL LARGE        scale.sh: the table and the last lines
  bench_tables.py roofline MACHINE FORCES                roofline.sh: the force pass against the machine

A RESULTS file holds the lines the -run commands print (the scripts tee them into it).
"""

import collections
import json
import re
import statistics
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree


def ab_rate(summary_json):
    print(json.load(open(summary_json))['particle_steps_per_s'])


def ab_medians(results, *binaries):
    runs = collections.defaultdict(list)
    for line in open(results):
        k, L, rate = line.split()
        runs[(int(k), int(L))].append(float(rate))
    sizes = sorted({L for _, L in runs})
    for k, binary in enumerate(binaries, start=1):
        med = {L: statistics.median(runs[(k, L)]) for L in sizes}
        cells = "  ".join(f"{L} d_p {med[L]:.3e} (runs {', '.join(f'{x:.3e}' for x in runs[(k, L)])})" for L in sizes)
        print(f"{binary}: {cells}  largest_over_smallest={med[sizes[-1]] / med[sizes[0]]:.3f}")


def arrays_run(d, n, t):
    s = json.load(open(f"{d}/summary.json"))
    rss_kb = int(open(f"{d}.rss").read().split()[-1])
    spheres = s["trapped_initial"] + int(s["wall_description"].split()[0])
    print(f"tpms {n} {t} {s['particle_steps_per_s']:.4e} {rss_kb * 1024 / spheres:.0f} {s['trapped_initial']} {spheres}")


def arrays_table(results, out, *cells):
    import h5py
    rows = [line.split() for line in open(results)]

    def med(n, t, col):
        return statistics.median(float(r[col]) for r in rows if r[1] == n and r[2] == t)
    print("\n| cells | bed spheres | trapped | wall | pack s | pack peak bytes / bed sphere | threads | mobile p-steps/s (median) | evacuate peak bytes / sphere |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n in cells:
        with h5py.File(f"{out}/array_{n}.h5") as f:
            bed = int(f.attrs["bed_count"])
            trapped = int(f.attrs["count_trapped"])
            wall = int(f.attrs["count_wall"])
        secs, kb = open(f"{out}/pack_{n}.time").read().split()[-2:]
        for t in ("1", "2"):
            print(f"| {int(n) ** 3} | {bed} | {trapped} | {wall} | {float(secs):.1f} | {float(kb) * 1024 / bed:.0f} | {t} | "
                  f"{med(n, t, 3):.3e} | {med(n, t, 4):.0f} |")
    a, b = cells[0], cells[-1]
    print(f"\nper_sphere_rate_{int(b) ** 3}_vs_{int(a) ** 3}={med(b, '1', 3) / med(a, '1', 3):.2f} "
          f"memory_per_sphere_{int(b) ** 3}_vs_{int(a) ** 3}={med(b, '1', 4) / med(a, '1', 4):.2f}")


def scale_tpms(d, L, t, steps, precision):
    steps = int(steps)
    code = "tpms" if precision == "double" else f"tpms-{precision}"
    s = json.load(open(f"{d}/summary.json"))
    rss_kb = int(open(f"{d}.rss").read().split()[-1])
    spheres = int(open(f"{d}/run_info.txt").read().split()[1]) + int(s["wall_description"].split()[0])
    # The set-up build before the first step is not a rebuild (LIGGGHTS does not count it either).
    print(f"{code} {L} {t} {s['particle_steps_per_s']:.4e} {1000 * (s['neighbour_rebuilds'] - 1) / steps:.2f} "
          f"{rss_kb * 1024 / spheres:.0f} trapped={s['trapped_initial']} spheres={spheres} "
          f"split_s=integration:{s['seconds_in']['integration']:.2f},rebuilds:{s['seconds_in']['neighbour_rebuilds']:.2f},"
          f"forces:{s['seconds_in']['forces']:.2f}")


def scale_lig(d, L, steps, scene, np_):
    import h5py
    steps, np_ = int(steps), int(np_)
    log = open(f"{d}/log.liggghts").read()
    loop = float(re.search(r"Loop time of ([0-9.eE+-]+) on", log).group(1))
    builds = int(re.search(r"Neighbor list builds = (\d+)", log).group(1))
    with h5py.File(scene) as f:
        role = f["particles/role"][:]
    trapped, spheres = int((role == 0).sum()), len(role)
    rss_kb = int(open(f"{d}/rss").read().split()[-1])
    print(f"lig {L} {np_} {trapped * steps / loop:.4e} {1000 * builds / steps:.2f} "
          f"{rss_kb * 1024 / spheres if np_ == 1 else 0:.0f} "
          f"trapped={trapped} spheres={spheres} loop_s={loop:.2f}")


def scale_table(results, small, large):
    rows = [line.split() for line in open(results)]

    def med(code, L, t, col):
        v = [float(r[col]) for r in rows if r[0] == code and r[1] == L and r[2] == t]
        return statistics.median(v) if v else float("nan")
    print("\n| size (d_p) | spheres | trapped | code | threads | mobile p-steps/s (median) | rebuilds / 1000 steps | peak bytes / sphere |")
    print("|---|---|---|---|---|---|---|---|")
    for L in sorted({r[1] for r in rows}, key=int):
        info = next(r for r in rows if r[1] == L)
        trapped = info[6].split("=")[1]
        spheres = info[7].split("=")[1]
        for code, t in (("tpms", "1"), ("tpms-mixed", "1"), ("tpms", "2"), ("tpms-mixed", "2"), ("lig", "1"),
                        ("lig", "2")):
            if any(r[0] == code and r[1] == L and r[2] == t for r in rows):
                name = {"tpms": "tpms_dem", "tpms-mixed": "tpms_dem, mixed precision"}.get(
                    code, "LIGGGHTS 3.8.0" + (" (MPI)" if t != "1" else ""))
                memory = f"{med(code, L, t, 5):.0f}" if code != "lig" or t == "1" else "–"
                print(f"| {L} | {spheres} | {trapped} | {name} | {t} | {med(code, L, t, 3):.3e} | "
                      f"{med(code, L, t, 4):.1f} | {memory} |")
    x = med("tpms", large, "1", 3) / med("tpms", small, "1", 3)
    y = med("tpms", large, "1", 3) / med("lig", large, "1", 3)
    print(f"\ntwo threads over one: {med('tpms', small, '2', 3) / med('tpms', small, '1', 3):.2f} at {small} d_p, "
          f"{med('tpms', large, '2', 3) / med('tpms', large, '1', 3):.2f} at {large} d_p")
    z = med("tpms", large, "2", 3) / med("lig", large, "2", 3)
    if any(r[0] == "tpms-mixed" for r in rows):
        print(f"mixed precision at {large} d_p: over double {med('tpms-mixed', large, '1', 3) / med('tpms', large, '1', 3):.2f} "
              f"(1 thread), {med('tpms-mixed', large, '2', 3) / med('tpms', large, '2', 3):.2f} (2 threads); "
              f"mixed_large_vs_liggghts_1thread={med('tpms-mixed', large, '1', 3) / med('lig', large, '1', 3):.2f} "
              f"mixed_large_vs_liggghts_2={med('tpms-mixed', large, '2', 3) / med('lig', large, '2', 3):.2f}")
    print(f"per_thread_large_vs_small={x:.2f} large_vs_liggghts_1thread={y:.2f} large_vs_liggghts_2={z:.2f}")


# The force pass's work, counted from the code (src/dem/force_kernel.hpp, contact_law.hpp and the
# slots; docs/BENCHMARKS.md "The roofline"). Floating-point operations (a ÷, a √ and a comparison
# count one each):
FLOPS_TOUCHING = 154   # a sticking Hertz/history contact, one lane: the pair's geometry 20, the
#                        sphere law's kinematics 48, Hertz 13, the tangential spring and its
#                        cap 44, the torques 17, the sums into the two particles 12
FLOPS_SJKR = 21        # the lens area 14, the cohesive force along n 7
FLOPS_LISTED = 11      # every listed pair's touch test (its distance against R_i + R_j)
FLOPS_CROSSING = 6     # a crossing pair's share added at its second particle's completion
FLOPS_PARTICLE = 69    # gravity 6, the closing and the next opening half kicks 28, the drift
#                        and its watch 35
# Bytes that must come from memory once per step at the study's scale, where nothing stays in
# cache from one step to the next (a lower bound: a gather of a partner outside the block
# costs its whole cache line):
BYTES_LISTED = 5       # second (4), has_history (1)
BYTES_TOUCHING = 49    # shear read and written (48), has_history written (1)
BYTES_CROSSING = 96    # its share written, and read at completion
BYTES_MOBILE = 209     # x, v, ω read and written (144), radius, mass, 1/m, 1/I (32), the row
#                        and crossing starts (8), the position at the last rebuild (24), the
#                        removed flag (1)
BYTES_FROZEN = 88      # a wall particle read as a partner: x, v, ω, radius, 1/m


def roofline(machine, forces):
    """MACHINE: `dem_bench machine` lines; FORCES: `dem_bench checkpoint` output (a "touching"
    line before each run's line). The table per thread count: the force pass's time per step
    (median of the runs), its operations and bytes per step counted as above, what that
    achieves against the peak (double, no fused multiply-add) and the triad bandwidth, and the
    roofline's bound: the time the machine needs at least for that work."""
    def fields(line):
        w = line.split()
        return {w[i]: w[i + 1] for i in range(0, len(w) - 1, 2)}
    limits = {}
    for line in open(machine):
        f = fields(line)
        if "threads" in f:
            limits[int(f["threads"])] = f
    runs = collections.defaultdict(list)
    touching = None
    for line in open(forces):
        if line.startswith("touching "):
            touching = int(line.split()[1])
        elif line.startswith("mobile "):
            f = fields(line)
            f["touching"] = touching
            f["kernel"] = re.search(r"kernel '([^']*)'", line).group(1)
            runs[int(f["threads"])].append(f)
    print("| threads | force pass per step | GFLOP per step | GB per step (at least) | flop / byte "
          "| achieved GFLOP/s (of peak) | achieved GB/s (of triad) | roofline's least time (bound by) "
          "| force pass over it |")
    print("|---|---|---|---|---|---|---|---|---|")
    for t in sorted(runs):
        r = runs[t]
        f = r[0]
        mobile, total, pairs, crossing = int(f["mobile"]), int(f["total"]), int(f["pairs"]), int(f["crossing"])
        touch = f["touching"]
        sjkr = "/sjkr" in f["kernel"]
        flops = (touch * (FLOPS_TOUCHING + (FLOPS_SJKR if sjkr else 0)) + pairs * FLOPS_LISTED +
                 crossing * FLOPS_CROSSING + mobile * FLOPS_PARTICLE)
        nbytes = (pairs * BYTES_LISTED + touch * BYTES_TOUCHING + crossing * BYTES_CROSSING + mobile * BYTES_MOBILE +
                  (total - mobile) * BYTES_FROZEN)
        per_step = statistics.median(float(x["forces_s"]) / int(x["steps"]) for x in r)
        m = limits[t]
        peak, bw = float(m["double_GFLOP_per_s"]) * 1e9, float(m["triad_GB_per_s"]) * 1e9
        least = max(flops / peak, nbytes / bw)
        bound = "memory" if nbytes / bw > flops / peak else "arithmetic"
        print(f"| {t} | {per_step * 1e3:.2f} ms | {flops / 1e9:.3f} | {nbytes / 1e9:.3f} | {flops / nbytes:.2f} "
              f"| {flops / per_step / 1e9:.2f} ({100 * flops / per_step / peak:.1f} %) "
              f"| {nbytes / per_step / 1e9:.2f} ({100 * nbytes / per_step / bw:.1f} %) "
              f"| {least * 1e3:.2f} ms ({bound}) | {per_step / least:.1f}× |")
    for t in sorted(limits):
        m = limits[t]
        print(f"machine, {t} thread(s): read {m['read_GB_per_s']} GB/s, copy {m['copy_GB_per_s']}, triad "
              f"{m['triad_GB_per_s']}; double {m['double_GFLOP_per_s']} GFLOP/s ({m['double_fma_GFLOP_per_s']} with "
              f"FMA), single {m['float_GFLOP_per_s']} ({m['float_fma_GFLOP_per_s']})")
    f = runs[min(runs)][0]
    print(f"scene: {f['mobile']} mobile, {int(f['total']) - int(f['mobile'])} frozen, {f['pairs']} listed pairs, "
          f"{f['touching']} touching, {f['crossing']} crossing; kernel {f['kernel']}")


# name: (function, number of arguments (-n: at least n), usage)
COMMANDS = {
    "ab-rate": (ab_rate, 1, "SUMMARY_JSON"),
    "ab-medians": (ab_medians, -2, "RESULTS BINARY..."),
    "arrays-run": (arrays_run, 3, "RUN_DIR N THREADS"),
    "arrays-table": (arrays_table, -3, "RESULTS OUT N..."),
    "scale-tpms": (scale_tpms, 5, "RUN_DIR L THREADS STEPS PRECISION"),
    "scale-lig": (scale_lig, 5, "DIR L STEPS SCENE NP"),
    "scale-table": (scale_table, 3, "RESULTS SMALL LARGE"),
    "roofline": (roofline, 2, "MACHINE FORCES"),
}


def main(argv):
    if not argv or argv[0] not in COMMANDS:
        print("usage: bench_tables.py {" + ",".join(COMMANDS) + "} ARGS...", file=sys.stderr)
        return 2
    func, n, usage = COMMANDS[argv[0]]
    args = argv[1:]
    if (n >= 0 and len(args) != n) or (n < 0 and len(args) < -n):
        print(f"usage: bench_tables.py {argv[0]} {usage}", file=sys.stderr)
        return 2
    func(*args)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
