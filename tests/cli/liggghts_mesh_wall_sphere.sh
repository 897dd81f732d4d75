#!/usr/bin/env bash
# One sphere against the SDF wall of the small cell, in tpms_dem (--wall sdf) and in LIGGGHTS
# 3.8.0 on the exported mesh wall (export --liggghts --wall sdf: the same contact surface as
# facets), with cohesion (k_c = 35 kJ/m^3) and gravity:
#   impact: from the cell centre along [111] at 0.2 m/s onto the chamber's curved corner, for
#           1500 steps (in contact and back off);
#   slide:  on the chamber's lower wall (reached along [10-1]), touching it, sent along the
#           wall at 0.05 m/s, for 3000 steps (it slides and rolls on the curved patch, held by
#           cohesion and gravity).
# The two walls differ by how the surface is interpolated between voxel values: trilinear with
# the gradient as normal in tpms_dem, planar facets in LIGGGHTS, whose neighbours meet at 1-2
# degrees (under 10), so the normals differ by a degree or two. Tolerances (measured values in
# the output): the final speed within 3 %, the velocity vector within 5 % of |v|, the final
# position within 0.15 d_p (measured 0.5 / 1.4 %, 2.7 / 2.1 %, 0.087 / 0.047 d_p). The mesh's
# curvature keyword (export.cpp) is what makes them agree: with LIGGGHTS' default every edge of
# the faceted surface is a contact of its own, and the impact sticks (0.016 m/s against 0.096).
set -u
bin=$(realpath "$1"); good=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/expect_error.sh"
command -v liggghts >/dev/null || { echo "FAIL: liggghts not found (apt-get install liggghts)"; exit 1; }
source "$(dirname "$(realpath "$0")")/scratch.sh"

# The mesh, to aim at: the exported wall of a one-sphere scene of the test cell.
one() {  # one NAME X Y Z VX VY VZ: a data file with one powder sphere (type 2)
  cat > "$1.data" <<EOF
one sphere
1 atoms
2 atom types
-0.00036 0.00036 xlo xhi
-0.00036 0.00036 ylo yhi
-0.00036 0.00036 zlo zhi

Atoms

1 2 4.5e-05 7980 $2 $3 $4

Velocities

1 $5 $6 $7 0 0 0
EOF
}
one probe 0 0 0 0 0 0
"$bin" import --liggghts probe.data --config "$good" --out probe.h5 >/dev/null || { echo "FAIL: import of one sphere"; exit 1; }
"$bin" export --liggghts --scene probe.h5 --out probe --wall sdf >/dev/null 2>&1 || { echo "FAIL: export --wall sdf"; exit 1; }

# aim DIR SPEED MODE: where a ray from the centre along DIR meets the mesh, and the start there:
# impact: R + 2 um short of the facet, moving along DIR; slide: touching it (centre R from the
# facet along its normal), moving along the facet's tangent in the plane of DIR and the normal.
aim() {
  /usr/bin/python3 - "$@" <<'PY'
import struct, sys
import numpy as np
d = np.array([float(x) for x in sys.argv[1].split(",")]); d /= np.linalg.norm(d)
speed, mode = float(sys.argv[2]), sys.argv[3]
data = open("probe/shell_wall.stl", "rb").read()
n = struct.unpack_from("<I", data, 80)[0]
tri = np.array([struct.unpack_from("<12f", data, 84 + 50 * k)[3:] for k in range(n)]).reshape(n, 3, 3) * 1e-3
best, hit = np.inf, None
for a, b, c in tri:  # Moeller-Trumbore along the ray from the origin
    e1, e2 = b - a, c - a
    p = np.cross(d, e2); det = e1 @ p
    if abs(det) < 1e-30: continue
    u = (-a) @ p / det; q = np.cross(-a, e1); v = d @ q / det; t = e2 @ q / det
    if u >= 0 and v >= 0 and u + v <= 1 and 0 < t < best:
        best, hit = t, np.cross(e1, e2)
normal = hit / np.linalg.norm(hit)
if normal @ d > 0: normal = -normal  # towards the centre, the side the sphere is on
R = 22.5e-6
point = best * d
if mode == "impact":
    x, v = point - (R + 2e-6) * d, speed * d
else:
    tangent = d - (d @ normal) * normal; tangent /= np.linalg.norm(tangent)
    x, v = point + R * normal, speed * tangent
print(" ".join(f"{c:.17g}" for c in (*x, *v)))
PY
}

run_case() {  # run_case NAME DIR SPEED MODE STEPS
  local name=$1 steps=$5 start
  start=$(aim "$2" "$3" "$4") || { fail "$name: cannot aim at the mesh"; return; }
  # shellcheck disable=SC2086
  one "$name" $start
  "$bin" import --liggghts "$name.data" --config "$good" --out "$name.h5" >/dev/null || { fail "$name: import"; return; }
  local o=(--wall sdf --kc 35 --steps "$steps" --output-every "$steps")
  "$bin" export --liggghts --scene "$name.h5" --out "lig_$name" "${o[@]}" >/dev/null 2>&1 || { fail "$name: export"; return; }
  (cd "lig_$name" && ./run.sh > run.log 2>&1) || { fail "$name: LIGGGHTS: $(tail -3 "lig_$name/run.log")"; return; }
  "$bin" import-run --liggghts "lig_$name" --out "back_$name" >/dev/null || { fail "$name: import-run"; return; }
  "$bin" evacuate --scene "$name.h5" --out "ours_$name" --threads 1 "${o[@]}" --stop-at-rest false >/dev/null 2>&1 ||
    { fail "$name: evacuate"; return; }
  /usr/bin/python3 - "$name" "$steps" <<'PY' || fail "$name: the two walls disagree"
import sys
import h5py, numpy as np
name, steps = sys.argv[1], int(sys.argv[2])
def state(run):
    with h5py.File(f"{run}/snapshots/step_{steps:09d}.h5", "r") as f:
        return np.array(f["x"])[0], np.array(f["v"])[0]
(x1, v1), (x2, v2) = state(f"ours_{name}"), state(f"back_{name}")
d = 45e-6
s1, s2 = np.linalg.norm(v1), np.linalg.norm(v2)
dx, dv, ds = np.linalg.norm(x1 - x2) / d, np.linalg.norm(v1 - v2) / s1, abs(s1 - s2) / s1
print(f"{name}: |v| tpms_dem {s1:.5f} m/s, LIGGGHTS {s2:.5f} m/s ({ds:.1e}); |dv|/|v| = {dv:.2e}, "
      f"|dx| = {dx:.2e} d_p")
sys.exit(0 if ds < 3e-2 and dv < 5e-2 and dx < 0.15 else 1)
PY
}
run_case impact 1,1,1 0.2 impact 1500
run_case slide 1,0,-1 0.05 slide 3000
[ "$failures" -eq 0 ] && echo "PASS: one sphere on the SDF wall follows LIGGGHTS on the exported mesh wall"
exit "$failures"
