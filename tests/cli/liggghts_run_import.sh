#!/usr/bin/env bash
# The round trip export --liggghts -> LIGGGHTS 3.8.0 (run.sh, 1 and 2 MPI processes) ->
# import-run gives a run directory like tpms_dem's own: the small cell at rest, vibrated
# (2 kHz along [011], 2 g), and with the SDF wall as a LIGGGHTS mesh wall, for 3000 steps.
# Checked: retention.csv counts the dumped powder whose centre is in the (moving) cube, 1 and 2
# processes give the same counts at rest (the vibrated and mesh cases run on 2 only: on a mesh
# wall LIGGGHTS' runs on 1 and 2 processes part by a few spheres, 1797 / 1800 after 3000 steps,
# its force sums being in another order), the counts stay within 1 point of tpms_dem evacuate on the
# same scene and the kinetic energy at the first output within 1e-3 of it (in the part's
# frame: the lab frame's is 17 % off there when vibrated; 1e-2 on the mesh wall, whose facets
# are not the trilinear SDF), the first paper time's histogram (with the mesh wall's contacts)
# and slice exist with tpms_dem's contact count within 2 % (20 % on the mesh wall: below), summary.json names the processes,
# figures.py draws the run; an exported ensemble of two realizations runs and reads back as one
# ensemble, its first realization the plain case's run; and the bad inputs: a case not run yet, a dump cut short, a run
# directory not empty, a directory that is no case, a case without its log, run.sh with a bad
# NP, a vibrated SDF wall.
set -u
bin=$(realpath "$1"); good=$(realpath "$2")
figures=$(dirname "$(realpath "$0")")/../../tools/figures.py
source "$(dirname "$(realpath "$0")")/expect_error.sh"
command -v liggghts >/dev/null || { echo "FAIL: liggghts not found (apt-get install liggghts)"; exit 1; }
command -v mpirun >/dev/null || { echo "FAIL: mpirun not found (it comes with the liggghts package)"; exit 1; }
source "$(dirname "$(realpath "$0")")/scratch.sh"
"$bin" pack --config "$good" --out scene.h5 >/dev/null || { echo "FAIL: cannot pack the good config"; exit 1; }
export MPIRUN="mpirun --allow-run-as-root --oversubscribe"

"$bin" export --liggghts --scene scene.h5 --out fresh >/dev/null || fail "export"
expect_error "has no powder.0.txt: the LIGGGHTS run of this case has not started" import-run --liggghts fresh --out never
out=$(fresh/run.sh 0 2>&1); rc=$?
[ "$rc" -ne 0 ] && grep -q "NP '0' is not allowed" <<<"$out" || fail "run.sh 0 -> rc=$rc: $out"

vib=(--vibration-frequency 2000 --vibration-peak-acceleration 2 --vibration-direction "[011]")
expect_error "does not write a vibrated SDF wall" export --liggghts --scene scene.h5 --out never --wall sdf "${vib[@]}"
for case in rest vib sdf; do
  opts=(); [ "$case" = vib ] && opts=("${vib[@]}"); [ "$case" = sdf ] && opts=(--wall sdf)
  "$bin" evacuate --scene scene.h5 --out "ours_$case" --threads 1 "${opts[@]}" >/dev/null 2>&1 || fail "evacuate ($case)"
  nps="1 2"; [ "$case" != rest ] && nps=2  # the others on 2 processes only: the suite's time
  for np in $nps; do
    "$bin" export --liggghts --scene scene.h5 --out "case_${case}_$np" "${opts[@]}" >/dev/null || fail "export ($case)"
    "case_${case}_$np/run.sh" "$np" > "lig_${case}_$np.log" 2>&1 || fail "run.sh $np ($case): $(tail -3 "lig_${case}_$np.log")"
    "$bin" import-run --liggghts "case_${case}_$np" --out "run_${case}_$np" > /dev/null || fail "import-run ($case, $np)"
  done
done

/usr/bin/python3 - <<'PY' || fail "the imported runs"
import csv, glob, json, os, re, sys
def rows(run):
    return list(csv.DictReader(open(f"{run}/retention.csv")))
def in_cube(case, step, cfg):
    # The dump's centres, in the part's frame, inside the cube [-L/2, L/2]^3.
    import math
    half = cfg["half"]
    shift = cfg["shift"](step)
    n = 0
    with open(f"{case}/post/powder.{step}.txt") as f:
        lines = f.read().splitlines()
    for line in lines[9:]:
        c = line.split()
        x = [float(c[1 + k]) - shift[k] for k in range(3)]
        n += all(-half <= v <= half for v in x)
    return n
ok = True
for case in ("rest", "vib", "sdf"):
    ours = rows(f"ours_{case}")
    half = 0.5 * json.load(open(f"ours_{case}/summary.json"))["cell_size_m"]
    s = json.load(open(f"ours_{case}/summary.json"))["protocol"]["vibration"]
    def shift(step, s=s):
        import math
        if not s: return (0.0, 0.0, 0.0)
        t = step * 1e-6
        if t > s["end_s"]: return (0.0, 0.0, 0.0)
        u = s["amplitude_m"] * (1 - math.cos(2 * math.pi * s["frequency_hz"] * t))
        return tuple(u * e for e in s["direction"])
    cfg = {"half": half, "shift": shift}
    counts = {}
    for np_ in (1, 2) if case == "rest" else (2,):
        run, case_dir = f"run_{case}_{np_}", f"case_{case}_{np_}"
        r = rows(run)
        counts[np_] = [int(x["count"]) for x in r]
        independent = [in_cube(case_dir, int(x["step"]), cfg) for x in r]
        if counts[np_] != independent:
            print(f"{run}: counts {counts[np_]} but the dumps hold {independent} in the cube"); ok = False
        summary = json.load(open(f"{run}/summary.json"))
        if summary["threads"] != np_ or not summary["kernel"].startswith("LIGGGHTS"):
            print(f"{run}: summary.json says threads {summary['threads']}, kernel {summary['kernel']}"); ok = False
        worst = max(abs(float(a["retention_percent"]) - float(b["retention_percent"])) for a, b in zip(r, ours))
        ke_ratio = float(r[1]["kinetic_energy_J"]) / float(ours[1]["kinetic_energy_J"])
        lig = open(f"{run}/paper_times/histogram_1.csv").readline()
        mine = open(f"ours_{case}/paper_times/histogram_1.csv").readline()
        nc = lambda h: int(re.search(r"\bcontacts=(\d+)", h).group(1))
        print(f"{case} np={np_}: {len(r)} outputs, max |retention - tpms_dem| = {worst:.3f} pp, "
              f"kinetic energy at step {r[1]['step']} / tpms_dem = {ke_ratio:.6f}, contacts at t*=0.165 "
              f"{nc(lig)} / {nc(mine)}")
        # On the mesh wall the contacts are those of another bed: the facets stand 0.1-0.2 um off
        # the trilinear surface (chords, h^2 kappa / 8), against nanometre overlaps at rest, so
        # marginal wall contacts and the bed's packing differ (measured 1342 against 1532).
        ke_tolerance, contact_tolerance = (1e-2, 0.2) if case == "sdf" else (1e-3, 0.02)
        if (len(r) != len(ours) or worst > 1.0 or abs(ke_ratio - 1) > ke_tolerance
                or abs(nc(lig) / nc(mine) - 1) > contact_tolerance):
            ok = False
        if not os.path.isfile(f"{run}/paper_times/slice_1.csv") or not glob.glob(f"{run}/snapshots/*.h5"):
            print(f"{run}: no slice or snapshots"); ok = False
    if 1 in counts and counts[1] != counts[2]:
        print(f"{case}: 1 and 2 processes count {counts[1]} and {counts[2]}"); ok = False
sys.exit(0 if ok else 1)
PY
/usr/bin/python3 "$figures" all --out-dir figs run_vib_2 >/dev/null 2>&1 && [ -s figs/retention.png ] ||
  fail "figures.py all does not draw the imported run"

# An ensemble (PHYSICS.md §11): two cases 1e-7 apart in time step, run by the top run.sh two at
# once, read back as one ensemble; realization 1 is the plain case's run, count for count.
"$bin" export --liggghts --scene scene.h5 --out case_ens --realizations 2 >/dev/null || fail "export --realizations 2"
for bad in "JOBS=0 1" "JOBS=1 0"; do  # the ensemble's run.sh refuses JOBS or NP 0, running nothing
  out=$(env ${bad% *} case_ens/run.sh "${bad#* }" 2>&1); rc=$?
  [ "$rc" -eq 2 ] && grep -q "is not allowed (allowed: an integer >= 1)" <<<"$out" && [ ! -e case_ens/realization_1/run.log ] ||
    fail "case_ens/run.sh with $bad -> rc=$rc: $out"
done
JOBS=2 case_ens/run.sh 1 > lig_ens.log 2>&1 || fail "the ensemble's run.sh: $(tail -3 lig_ens.log)"
"$bin" import-run --liggghts case_ens --out run_ens > import_ens.log || fail "import-run of the ensemble"
grep -q "(the median of 2 realizations)" import_ens.log || fail "import-run of the ensemble: $(cat import_ens.log)"
cmp -s run_rest_1/retention.csv run_ens/realization_1/retention.csv || fail "LIGGGHTS realization 1 is not the plain case"
[ -s run_ens/retention_band.csv ] && grep -q '"realizations": 2' run_ens/summary.json || fail "no band or summary"
expect_error "its realizations are LIGGGHTS runs read back by import-run" evacuate --resume run_ens

mkdir busy && touch busy/x
expect_error "exists and is not empty" import-run --liggghts case_rest_1 --out busy
cp -r case_rest_1 cut
last=$(ls cut/post/powder.*.txt | sort -t. -k2 -n | tail -1)
head -n 20 "$last" > "$last.tmp" && mv "$last.tmp" "$last"
expect_error "a dump cut short" import-run --liggghts cut --out cut_run
expect_error "is not a case written by tpms_dem export --liggghts" import-run --liggghts busy --out not_a_case
rm cut/log.liggghts
expect_error "has no log.liggghts or log.lammps" import-run --liggghts cut --out no_log
[ "$failures" -eq 0 ] && echo "PASS: LIGGGHTS runs of exported cases read back as run directories"
exit "$failures"
