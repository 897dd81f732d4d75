#!/usr/bin/env bash
# tools/tpms_runs/ and tools/study.py: the Python test (tests/python/test_tpms_runs.py: RunDir
# on tiny made-up run directories, each study's table command, the skip/resume rule), then the
# shell side with a fake tpms_dem that writes made-up runs in a blink: tools/study_run.sh's
# evacuate_or_resume starts, skips, refuses, stops (exit 130) and resumes a run by that rule,
# and lattice_study.sh, powder_study.sh and part_study.sh pack with --set (no sed), run and
# write their tables; paper_spread_study.sh packs each seed once and runs both caps;
# packing_protocol_study.sh packs one FIRE bed a seed and a contact-law bed a k_c.
# Usage: tpms_runs.sh [path/to/tools]   (default: tools/ of this checkout)
set -u
here=$(dirname "$(realpath "$0")")
tools=$(realpath "${1:-$here/../../tools}")
py=/usr/bin/python3
source "$here/scratch.sh"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

"$py" "$here/../python/test_tpms_runs.py" "$tools" > python.log 2>&1 || fail "test_tpms_runs.py: $(tail -20 python.log)"

# The fake tpms_dem: pack writes a scene file with its config (the --config file with --set,
# --cells, --seed applied); evacuate writes a run directory (config.toml: the scene's config
# with --kc, --coulomb-cap, --set, --wall, --stop-at-rest, --realizations applied;
# retention.csv, retention_cells.csv, summary.json), or with FAKE_STOP=1 only a checkpoint, and exits 130; --resume finishes a
# stopped run; tpms_mesh build writes its --out. Every call is logged to $FAKE_LOG.
mkdir bin
cat > bin/fake.py <<'EOF'
import json, os, sys, tomllib
args = sys.argv[1:]
with open(os.environ["FAKE_LOG"], "a") as f:
    f.write(" ".join(args) + "\n")
def opt(name, default=None):
    return args[args.index(name) + 1] if name in args else default
def sets():
    return [args[i + 1] for i, a in enumerate(args) if a == "--set"]
def value(text):
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text
def dump(c):
    out = []
    for table, keys in c.items():
        out.append(f"[{table}]")
        out += [f"{k} = {json.dumps(v) if isinstance(v, str) else str(v).lower() if isinstance(v, bool) else v}"
                for k, v in keys.items()]
        out.append("")
    return "\n".join(out)
def apply_sets(c):
    for s in sets():
        key, _, v = s.partition("=")
        table, _, k = key.partition(".")
        c.setdefault(table, {})[k] = value(v)
if args[0] == "build":  # tpms_mesh
    open(opt("--out"), "w").write("solid fake\n")
elif args[0] == "pack":
    with open(opt("--config"), "rb") as f:
        c = tomllib.load(f)
    apply_sets(c)
    if opt("--cells"):
        c["cell"]["cells"] = opt("--cells")
    if opt("--seed"):
        c["bed"]["seed"] = int(opt("--seed"))
    if opt("--stl"):
        c["cell"] = {"stl": os.path.abspath(opt("--stl")), "size": c["cell"]["size"]}
    import h5py
    with h5py.File(opt("--out"), "w") as f:
        f.attrs["config_toml"] = dump(c)
        f.attrs["count_wall"] = 77
elif args[0] == "evacuate" and "--resume" in args:
    run = opt("--resume")
    os.unlink(os.path.join(run, "checkpoint.bin"))
    json.dump(json.load(open(os.path.join(run, "stopped.json"))), open(os.path.join(run, "summary.json"), "w"))
else:
    import h5py
    scene, run = opt("--scene"), opt("--out")
    with h5py.File(scene, "r") as f:
        c = tomllib.loads(f.attrs["config_toml"])
    if opt("--kc"):
        c["material"]["cohesion_kJ_per_m3"] = value(opt("--kc"))
    for name, key in (("--wall", "wall"), ("--stop-at-rest", "stop_at_rest"), ("--realizations", "realizations")):
        if opt(name):
            c["run"][key] = value(opt(name))
    if opt("--coulomb-cap"):
        c["material"]["coulomb_cap"] = opt("--coulomb-cap")
    apply_sets(c)
    os.makedirs(run)
    open(os.path.join(run, "config.toml"), "w").write(f"# scene: {os.path.abspath(scene)}\n" + dump(c))
    n = c["cell"].get("cells", "1x1x1").split("x")
    cells = [(i, j, k) for k in range(int(n[2])) for j in range(int(n[1])) for i in range(int(n[0]))]
    with open(os.path.join(run, "retention.csv"), "w") as f:
        f.write("step,t_s,t_norm,count,retention_percent,kinetic_energy_J\n0,0,0,100,100,0\n100,0.1,1,40,40,0\n"
                "200,0.2,2,20,20,0\n")
    with open(os.path.join(run, "retention_cells.csv"), "w") as f:
        f.write("step,t_norm," + ",".join("cell_%d_%d_%d" % c for c in cells) + "\n")
        for step, t, p in ((0, 0, 100), (100, 1, 40), (200, 2, 20)):
            f.write(f"{step},{t}," + ",".join(str(p + k) for _, _, k in cells) + "\n")
    summary = {"type": c["cell"].get("type", "part"), "cells": c["cell"].get("cells", "1x1x1"), "cell_size_m": 0.00135,
               "cohesion_kJ_per_m3": c["material"]["cohesion_kJ_per_m3"], "trapped_initial": 100, "trapped_final": 20,
               "final_retention_percent": 20.0, "t_norm_end": 2.0, "stopped_at_rest": False, "wall_time_s": 3.0,
               "particle_steps_per_s": 1e6,
               "cell_retention": [{"cell": list(x), "trapped_initial": 100, "trapped_final": 20 + x[2],
                                   "final_retention_percent": 20.0 + x[2]} for x in cells]}
    if os.environ.get("FAKE_STOP"):
        json.dump(summary, open(os.path.join(run, "stopped.json"), "w"))
        open(os.path.join(run, "checkpoint.bin"), "w").write("x")
        sys.exit(130)
    json.dump(summary, open(os.path.join(run, "summary.json"), "w"))
EOF
printf '#!/bin/sh\nexec /usr/bin/python3 "$(dirname "$0")/fake.py" "$@"\n' > bin/tpms_dem
chmod +x bin/tpms_dem
export FAKE_LOG=$work/fake.log
fake=$work/bin/tpms_dem
: > "$FAKE_LOG"
calls() { grep -c . "$FAKE_LOG"; }

# evacuate_or_resume: start, skip, refuse, stop, resume.
source "$tools/study_run.sh"
"$fake" pack --config "$tools/../data/scenes/test_small.toml" --set cell.type=gyroid --out scene.h5
(evacuate_or_resume "$fake" scene.h5 runs/a 1 "run a" --kc 20 > a.out 2>&1) || fail "start: $(cat a.out)"
[ -f runs/a/summary.json ] || fail "start: no runs/a/summary.json"
grep -q -- "^evacuate --scene scene.h5 --out runs/a --threads 1 --kc 20$" "$FAKE_LOG" || fail "start: $(cat "$FAKE_LOG")"
[ -f runs/a.request.json ] && [ -f runs/a.seconds ] || fail "start: no runs/a.request.json or runs/a.seconds"
n=$(calls)
(evacuate_or_resume "$fake" scene.h5 runs/a 2 "run a" --kc 20 > a.out 2>&1) || fail "skip: $(cat a.out)"
[ "$(calls)" = "$n" ] || fail "skip: a finished run was run again: $(tail -1 "$FAKE_LOG")"
[ ! -s a.out ] || fail "skip printed: $(cat a.out)"
(evacuate_or_resume "$fake" scene.h5 runs/a 1 "run a" --kc 35 > a.out 2>&1) && fail "a run made at k_c 20 taken for 35"
{ [ "$(grep -c . a.out)" = 1 ] && grep -q "material.cohesion_kJ_per_m3 is 20, this study asks for 35" a.out; } ||
  fail "refusal: $(cat a.out)"
(FAKE_STOP=1 evacuate_or_resume "$fake" scene.h5 runs/b 1 "run b" --kc 0 > b.out 2>&1); rc=$?
[ "$rc" = 130 ] && grep -q "stopped (resume: run this again)" b.out || fail "stop: rc $rc, $(cat b.out)"
[ -f runs/b/checkpoint.bin ] || fail "stop: no checkpoint"
s1=$(cat runs/b.seconds)
(evacuate_or_resume "$fake" scene.h5 runs/b 1 "run b" --kc 0 > b.out 2>&1) || fail "resume: $(cat b.out)"
[ "$(tail -1 "$FAKE_LOG")" = "evacuate --resume runs/b --threads 1" ] || fail "resume: $(tail -1 "$FAKE_LOG")"
grep -q "run b: resume --kc 0" b.out || fail "resume said: $(cat b.out)"
[ -f runs/b/summary.json ] || fail "resume: no summary.json"
"$py" -c "import sys; sys.exit(not float(sys.argv[2]) > float(sys.argv[1]))" "$s1" "$(cat runs/b.seconds)" ||
  fail "resume: RUN.seconds did not add up ($s1, then $(cat runs/b.seconds))"
mkdir -p runs/c && echo mine > runs/c/notes.txt
(evacuate_or_resume "$fake" scene.h5 runs/c 1 "run c" --kc 0 > c.out 2>&1) && fail "ran over a directory in the way"
grep -q "is in the way" c.out && [ -f runs/c/notes.txt ] || fail "in the way: $(cat c.out)"

# The study scripts on the fake: pack with --set, run, table.
root=$(dirname "$tools")
if BIN=$fake OUT=$work/lat CELLS=2 TYPES=gyroid KCS=20 bash "$tools/lattice_study.sh" > lat.out 2>&1; then
  grep -q -- "^pack --config $root/data/scenes/default.toml --set cell.type=gyroid --cells 2x2x2 --out $work/lat/gyroid_2x2x2.tmp.h5$" \
    "$FAKE_LOG" || fail "lattice_study.sh packed: $(grep pack "$FAKE_LOG")"
  [ "$(tail -1 lat.out)" = "gyroid_2x2x2_kc20,gyroid,2x2x2,,20,100,40.00,20.000,2.000,False,20.00/21.00,20.00/21.00,3,1.000e+06" ] ||
    fail "lattice_study.sh table: $(tail -3 lat.out)"
  [ -s lat/gyroid_2x2x2_kc20/cells.png ] || fail "lattice_study.sh drew no cells.png"
  # A cohesive run is an ensemble of 4 by default (docs/ACCURACY.md); REALIZATIONS sets it, 1 is one run.
  grep -q -- "^evacuate --scene $work/lat/gyroid_2x2x2.h5 .*--kc 20 --realizations 4" "$FAKE_LOG" ||
    fail "lattice_study.sh at k_c 20 did not run 4 realizations: $(grep evacuate "$FAKE_LOG" | tail -1)"
  BIN=$fake OUT=$work/lat1 CELLS=2 TYPES=gyroid KCS=20 REALIZATIONS=1 bash "$tools/lattice_study.sh" > lat1.out 2>&1 ||
    fail "lattice_study.sh REALIZATIONS=1: $(tail -3 lat1.out)"
  grep evacuate "$FAKE_LOG" | tail -1 | grep -q -- "--realizations" && fail "REALIZATIONS=1 ran an ensemble"
  (BIN=$fake OUT=$work/latx CELLS=2 TYPES=gyroid KCS=20 REALIZATIONS=x bash "$tools/lattice_study.sh" > latx.out 2>&1) &&
    fail "REALIZATIONS=x accepted"
  grep -q "REALIZATIONS=x is not allowed (allowed: a whole number from 1)" latx.out || fail "REALIZATIONS=x: $(cat latx.out)"
  n=$(calls)
  BIN=$fake OUT=$work/lat CELLS=2 TYPES=gyroid KCS=20 bash "$tools/lattice_study.sh" > lat2.out 2>&1 || fail "lattice_study.sh again: $(tail -3 lat2.out)"
  [ "$(calls)" = "$n" ] || fail "lattice_study.sh again ran: $(tail -1 "$FAKE_LOG")"
  [ "$(tail -1 lat2.out)" = "$(tail -1 lat.out)" ] || fail "lattice_study.sh again: $(cat lat2.out)"
  # The periodic columns: any arrays, packed periodic, the runs named for it.
  BIN=$fake OUT=$work/col ARRAYS=1x1x2 PERIODIC=xy TYPES=gyroid KCS=0 bash "$tools/lattice_study.sh" > col.out 2>&1 ||
    fail "lattice_study.sh PERIODIC=xy: $(tail -3 col.out)"
  grep -q -- "^pack --config $root/data/scenes/default.toml --set cell.type=gyroid --cells 1x1x2 --periodic xy --out $work/col/gyroid_1x1x2_pxy.tmp.h5$" \
    "$FAKE_LOG" || fail "lattice_study.sh PERIODIC=xy packed: $(grep pack "$FAKE_LOG" | tail -1)"
  [ -f col/gyroid_1x1x2_pxy_kc0/summary.json ] || fail "lattice_study.sh PERIODIC=xy: no run gyroid_1x1x2_pxy_kc0"
  grep evacuate "$FAKE_LOG" | tail -1 | grep -q -- "--realizations" && fail "a k_c = 0 run was made an ensemble"
else
  fail "lattice_study.sh: $(tail -5 lat.out)"
fi
if BIN=$fake OUT=$work/pow TYPES=schwarz_p bash "$tools/powder_study.sh" > pow.out 2>&1; then
  grep -q -- "^pack --config $root/data/scenes/default.toml --set cell.type=schwarz_p --set bed.diameter=30um --out" \
    "$FAKE_LOG" || fail "powder_study.sh packed: $(grep pack "$FAKE_LOG")"
  grep -qF "| schwarz_p | mono30 | 0 | 100 | 77 | 40.00 | 20.00 | 20.000 | 2.00 | 3 |" pow.out || fail "powder_study.sh: $(cat pow.out)"
  [ "$(grep -c . pow/powder.csv)" = 4 ] || fail "powder.csv: $(cat pow/powder.csv)"
else
  fail "powder_study.sh: $(tail -5 pow.out)"
fi
if BIN=$fake MESH=$fake OUT=$work/part TYPES=gyroid SEEDS=2 bash "$tools/part_study.sh" > part.out 2>&1; then
  grep -q -- "^pack --config $root/data/scenes/default.toml --stl $work/part/gyroid.stl --set bed.kept_side=A --seed 2 --out" \
    "$FAKE_LOG" || fail "part_study.sh packed the part: $(grep pack "$FAKE_LOG")"
  grep -q -- "--set cell.type=gyroid --set bed.kept_side=B --seed 2 --out $work/part/gyroid_s2_B.h5" "$FAKE_LOG" ||
    fail "part_study.sh packed side B: $(grep pack "$FAKE_LOG")"
  grep -qF "| gyroid | 2 | 100 / 200 | 40.00 / 40.00 | 20.00 / 20.00 | 20.000 / 20.000 | 0.00 |" part.out || fail "part_study.sh: $(cat part.out)"
else
  fail "part_study.sh: $(tail -5 part.out)"
fi

if BIN=$fake OUT=$work/spread SEEDS=3 KC0_SEEDS=3 TYPES=gyroid bash "$tools/paper_spread_study.sh" > spread.out 2>&1; then
  grep -q -- "^pack --config $root/data/scenes/paper_gyroid.toml --seed 3 --out $work/spread/gyroid_s3.tmp.h5$" "$FAKE_LOG" ||
    fail "paper_spread_study.sh packed: $(grep pack "$FAKE_LOG" | tail -1)"
  [ "$(grep -c -- "^pack --config $root/data/scenes/paper_gyroid.toml" "$FAKE_LOG")" = 1 ] ||
    fail "paper_spread_study.sh packed the seed more than once: $(grep paper_gyroid "$FAKE_LOG")"
  for run in gyroid_s3_kc0 gyroid_s3_kc35_repulsive gyroid_s3_kc35_net; do
    [ -f "spread/$run/summary.json" ] || fail "paper_spread_study.sh: no run $run"
  done
  grep -q -- "^evacuate --scene $work/spread/gyroid_s3.h5 --out $work/spread/gyroid_s3_kc35_net --threads 2 --kc 35 --coulomb-cap net$" \
    "$FAKE_LOG" || fail "paper_spread_study.sh net cap: $(grep evacuate "$FAKE_LOG" | tail -1)"
  grep evacuate "$FAKE_LOG" | grep spread/ | grep -q -- "--realizations" && fail "paper_spread_study.sh ran an ensemble"
  n=$(calls)
  BIN=$fake OUT=$work/spread SEEDS=3 KC0_SEEDS=3 TYPES=gyroid bash "$tools/paper_spread_study.sh" > spread2.out 2>&1 ||
    fail "paper_spread_study.sh again: $(tail -3 spread2.out)"
  [ "$(calls)" = "$n" ] || fail "paper_spread_study.sh again ran: $(tail -1 "$FAKE_LOG")"
else
  fail "paper_spread_study.sh: $(tail -5 spread.out)"
fi

if BIN=$fake OUT=$work/pp PROTOCOLS="fire law_moving gravity" TYPES=gyroid KCS="0 35" SEEDS=2 bash "$tools/packing_protocol_study.sh" > pp.out 2>&1; then
  [ "$(grep -c -- "^pack --config $root/data/scenes/schwarz_p_L50.toml --set cell.type=gyroid --seed 2 --out $work/pp/gyroid_fire_s2.tmp.h5$" "$FAKE_LOG")" = 1 ] ||
    fail "packing_protocol_study.sh fire bed: $(grep pp/ "$FAKE_LOG" | grep pack)"
  grep -q -- "^pack --config $root/data/scenes/schwarz_p_L50.toml --set cell.type=gyroid --seed 2 --set bed.relax=contact_law --set material.cohesion_kJ_per_m3=35 --set bed.relax_time=0.001 --out $work/pp/gyroid_law_moving_kc35_s2.tmp.h5$" \
    "$FAKE_LOG" || fail "packing_protocol_study.sh law bed: $(grep pp/ "$FAKE_LOG" | grep pack)"
  grep -q -- "^pack --config $root/data/scenes/schwarz_p_L50.toml --set cell.type=gyroid --seed 2 --set bed.relax=gravity --set material.cohesion_kJ_per_m3=0 --out $work/pp/gyroid_gravity_kc0_s2.tmp.h5$" \
    "$FAKE_LOG" || fail "packing_protocol_study.sh gravity bed: $(grep pp/ "$FAKE_LOG" | grep pack)"
  for run in gyroid_fire_kc0_s2 gyroid_fire_kc35_s2 gyroid_law_moving_kc0_s2 gyroid_law_moving_kc35_s2 gyroid_gravity_kc0_s2 \
    gyroid_gravity_kc35_s2; do
    [ -f "pp/$run/summary.json" ] || fail "packing_protocol_study.sh: no run $run"
  done
  grep -q -- "^evacuate --scene $work/pp/gyroid_fire_s2.h5 --out $work/pp/gyroid_fire_kc35_s2 --threads 1 --kc 35$" "$FAKE_LOG" ||
    fail "packing_protocol_study.sh: the fire bed at k_c 35: $(grep pp/ "$FAKE_LOG" | grep evacuate)"
  grep -qF "| gyroid | 35 | law_moving | 1 | – | – | 70.00 | 40.00 | 20.00 | 20.00 | 20.00 |" pp.out ||
    fail "packing_protocol_study.sh table: $(cat pp.out)"
  grep -qF "| gyroid | 35 | gravity | 1 |" pp.out || fail "packing_protocol_study.sh table, gravity: $(cat pp.out)"
  [ "$(grep -c . pp/packing_protocols.csv)" = 7 ] || fail "packing_protocols.csv: $(cat pp/packing_protocols.csv)"
else
  fail "packing_protocol_study.sh: $(tail -5 pp.out)"
fi
(BIN=$fake OUT=$work/ppx PROTOCOLS="fire settled" bash "$tools/packing_protocol_study.sh" > ppx.out 2>&1) &&
  fail "packing_protocol_study.sh took PROTOCOLS=settled"
grep -q "PROTOCOLS: 'settled' is not allowed (allowed: fire, law, law_moving, gravity)" ppx.out || fail "PROTOCOLS=settled: $(cat ppx.out)"

[ "$failures" -eq 0 ] && echo "tpms_runs: all checks passed"
exit $((failures > 0))
