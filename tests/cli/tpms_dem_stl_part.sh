#!/usr/bin/env bash
# A user's part through the pipeline (PHYSICS.md §5.8): the small Schwarz-P cell written as an
# STL by tpms_mesh build and read back as [cell] stl gives the scene of the built-in type, both
# sides kept: the same spheres trapped within 1 % and the same roles for 99 % of the bed; its
# evacuation gives the same bits on 1 and 2 threads and when resumed, removes spheres only
# where they leave the part's box, starts no sphere against the SDF wall, and drains like the
# built-in cell's two sides together (within 2 points at every output); LIGGGHTS runs its
# export alike; figures.py draws it.
# Bad STLs and keys that do not apply to a part are refused in one line, leaving nothing.
set -euo pipefail
dem=$(realpath "$1"); mesh=$(realpath "$2"); config=$(realpath "$3"); figures=$(realpath "$4")
source "$(dirname "$(realpath "$0")")/scratch.sh"
py=/usr/bin/python3
"$mesh" build --type schwarz_p --cell-size 0.72mm --thickness 90um --shell levelset --out cell.stl >/dev/null
# [cell] of the config replaced by the part; everything else as the built-in scene's.
$py - "$config" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
cell = re.search(r"\[cell\]\n(.*?)\n\[", text, re.S)
part = text[:cell.start()] + '[cell]\nstl = "cell.stl"\nthickness = "90um"\n\n[' + text[cell.end():]
open("part.toml", "w").write(part)
open("side_a.toml", "w").write(text)
open("side_b.toml", "w").write(text.replace('kept_side = "A"', 'kept_side = "B"'))
PY
"$dem" pack --config part.toml --out part.h5 > pack.log
grep -q "^cell: part cell.stl" pack.log || { echo "FAIL: pack does not describe the part"; cat pack.log; exit 1; }
"$dem" pack --config side_a.toml --stl cell.stl --out part_cli.h5 >/dev/null  # --stl: the same part
"$dem" pack --config side_a.toml --out a.h5 >/dev/null
"$dem" pack --config side_b.toml --out b.h5 >/dev/null
$py - <<'PY'
import h5py, numpy as np
def roles(name):
    f = h5py.File(name, "r")
    return dict(zip(f["particles/id"][:], f["particles/role"][:])), int(f.attrs["count_trapped"])
part, n_part = roles("part.h5")
a, n_a = roles("a.h5")
b, n_b = roles("b.h5")
assert abs(n_part - (n_a + n_b)) <= 0.01 * (n_a + n_b), (n_part, n_a, n_b)
# Per sphere (the same bed, up to the STL's float corners): trapped in the part where trapped
# on either side of the built-in shell.
ids = set(a) | set(b) | set(part)
builtin = {i: 0 if (a.get(i) == 0 or b.get(i) == 0) else (1 if i in a or i in b else None) for i in ids}
same = sum(part.get(i) == builtin[i] for i in ids)
assert same >= 0.99 * len(ids), (same, len(ids))
f, g = h5py.File("part.h5", "r"), h5py.File("part_cli.h5", "r")
for k in ("id", "x", "radius", "role"):
    assert np.array_equal(f[f"particles/{k}"][:], g[f"particles/{k}"][:]), f"pack --stl differs from [cell] stl: {k}"
x = f["particles/x"][:].reshape(-1, 3)
assert x.min() >= -0.36e-3 - 1e-9 and x.max() <= 0.36e-3 + 1e-9, (x.min(), x.max())
print(f"pack: {n_part} trapped in the part, {n_a} + {n_b} = {n_a + n_b} on the built-in cell's sides; "
      f"{same} of {len(ids)} spheres with the same role")
PY

"$dem" evacuate --scene part.h5 --out t1 --threads 1 >/dev/null 2>&1
"$dem" evacuate --scene part.h5 --out t2 --threads 2 >/dev/null 2>&1
cmp -s t1/retention.csv t2/retention.csv || { echo "FAIL: retention.csv differs between 1 and 2 threads"; exit 1; }
"$dem" evacuate --scene part.h5 --out r --threads 2 --steps 1500 >/dev/null 2>&1
"$dem" evacuate --resume r --steps 3000 --threads 1 >/dev/null 2>&1
cmp -s t1/retention.csv r/retention.csv || { echo "FAIL: a part run resumed to its end differs"; exit 1; }
"$dem" evacuate --scene a.h5 --out ra --threads 2 >/dev/null 2>&1
"$dem" evacuate --scene b.h5 --out rb --threads 2 >/dev/null 2>&1
$py - <<'PY'
import csv, glob, h5py, json, numpy as np
def rows(run):
    return {int(r["step"]): int(r["count"]) for r in csv.DictReader(open(f"{run}/retention.csv"))}
part, a, b = rows("t1"), rows("ra"), rows("rb")
assert sorted(part) == sorted(a) == sorted(b)
worst = max(abs(100 * part[s] / part[0] - 100 * (a[s] + b[s]) / (a[0] + b[0])) for s in part)
assert part[max(part)] < part[0], "nothing left the part"
assert worst < 2.0, f"the part and the built-in cell's two sides differ by {worst:.2f} points"
# Removal only where a centre leaves the box: every present centre stays in it, and every
# sphere gone by the next output was near a face (within what it can travel by then).
snaps = sorted(glob.glob("t1/snapshots/step_*.h5"))
lo, hi, dt = -0.36e-3, 0.36e-3, 300 * 1e-6
for s0, s1 in zip(snaps, snaps[1:]):
    f0, f1 = h5py.File(s0, "r"), h5py.File(s1, "r")
    x0, v0 = f0["x"][:].reshape(-1, 3), f0["v"][:].reshape(-1, 3)
    assert x0.min() >= lo - 1e-12 and x0.max() <= hi + 1e-12
    gone = ~np.isin(f0["id"][:], f1["id"][:])
    face = np.minimum(x0[gone] - lo, hi - x0[gone]).min(axis=1)
    # (contacts push too: half a diameter more, far less than any depth inside the part)
    reach = 2 * np.linalg.norm(v0[gone], axis=1) * dt + 0.5 * 45e-6
    assert (face <= reach).all(), f"{s1}: a sphere left from {face.max() * 1e6:.1f} um inside the box"
print(f"evacuate: {part[0]} trapped, {part[max(part)]} left; within {worst:.2f} points of the built-in cell; "
      "1 and 2 threads and a resume the same bits; removal at the box's faces only")
PY

# A scene moved to another folder together with its STL finds the part beside itself.
mkdir moved && cp part.h5 moved/ && mv cell.stl moved/
"$dem" evacuate --scene moved/part.h5 --out moved/run --steps 300 --output-every 300 >/dev/null 2>&1 ||
  { echo "FAIL: a scene moved with its STL does not find it"; exit 1; }
grep -q "^stl = '$(realpath moved)/cell.stl'" moved/run/config.toml ||
  { echo "FAIL: the moved scene's run does not record where its part is now"; grep stl moved/run/config.toml; exit 1; }
if err=$("$dem" evacuate --scene part.h5 --out lost --steps 300 2>&1 >/dev/null); then
  echo "FAIL: a scene whose STL is gone ran"; exit 1
fi
grep -q "cannot open STL '.*cell.stl', nor '.*cell.stl'" <<<"$err" && [ ! -e lost ] ||
  { echo "FAIL: a scene without its STL: $err"; exit 1; }
mv moved/cell.stl .
"$dem" evacuate --scene part.h5 --out sdf --wall sdf --threads 2 --steps 300 --output-every 300 >/dev/null 2>&1
$py -c "import json; s = json.load(open('sdf/summary.json')); assert s['sdf_start_contacts'] == 0 and s['type'] == 'part', s"
# LIGGGHTS 3.8.0 on the exported part keeps the same powder (the first 600 steps).
"$dem" export --liggghts --scene part.h5 --out case --steps 600 --output-every 300 >/dev/null
(cd case && ./run.sh 1 > run.log 2>&1) || { echo "FAIL: LIGGGHTS did not run the exported part"; tail case/run.log; exit 1; }
mv case moved_case  # the case carries its part: import-run reads it wherever the case is
[ -s moved_case/part.stl ] && grep -q "^stl = 'part.stl'" moved_case/config.toml ||
  { echo "FAIL: the exported case does not carry the part's STL"; exit 1; }
"$dem" import-run --liggghts moved_case --out lig >/dev/null
$py - <<'PY'
import csv
lig = {int(r["step"]): float(r["retention_percent"]) for r in csv.DictReader(open("lig/retention.csv"))}
ours = {int(r["step"]): float(r["retention_percent"]) for r in csv.DictReader(open("t1/retention.csv"))}
worst = max(abs(lig[s] - ours[s]) for s in lig)
assert sorted(lig) == [0, 300, 600] and worst < 0.1, (lig, worst)
print(f"LIGGGHTS on the exported part: within {worst:.3f} points of tpms_dem")
PY
$py "$figures" all t1 --out-dir figs >/dev/null
[ -s figs/retention.png ] || { echo "FAIL: figures.py drew no retention.png of the part's run"; exit 1; }

# Bad input: one line, non-zero exit, no scene written (expect_error counts the failures).
set +e
bin=$dem
source "$(dirname "$(realpath "$0")")/expect_error.sh"
$py - <<'PY'
import struct
tri = [((0, 0, 0), (1, 0, 0), (0, 1, 0))]
with open("open.stl", "wb") as f:
    f.write(b"open".ljust(80, b" ") + struct.pack("<I", len(tri)))
    for t in tri:
        f.write(struct.pack("<3f", 0, 0, 1) + b"".join(struct.pack("<3f", *p) for p in t) + b"\0\0")
PY
sed 's/stl = "cell.stl"/stl = "open.stl"/' part.toml > open.toml
sed 's/stl = "cell.stl"/stl = "none.stl"/' part.toml > none.toml
sed 's/stl = "cell.stl"/stl = "cell.stl"\ntype = "gyroid"/' part.toml > typed.toml
sed 's/kept_side = "A"/kept_side = "B"/' part.toml > side.toml
expect_error "open.stl' is open: 3 edges have a triangle on one side only" pack --config open.toml --out x.h5
expect_error "cannot open STL" pack --config none.toml --out x.h5
expect_error "cell.type does not apply to a part" pack --config typed.toml --out x.h5
expect_error 'bed.kept_side = "B" does not apply to a part' pack --config side.toml --out x.h5
expect_error "open.stl' is open" pack --config side_a.toml --stl open.stl --out x.h5
expect_error "--cells applies to TPMS arrays, not to a part (--stl)" pack --config side_a.toml --stl cell.stl --cells 2x1x1 --out x.h5
[ "$failures" -eq 0 ] || exit 1
echo "PASS"
