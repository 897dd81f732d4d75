#!/usr/bin/env bash
# tpms_dem contact-curve against PHYSICS.md §2: F/F_g ≈ 3.5, 28.1, 94.4, 222.9, 316.6 at
# k_c = 10, 20, 30, 40, 45 kJ/m³ (rounded there, so within 0.05 + 0.05 %), overlaps < 1 % of d_p.
set -euo pipefail
out=$("$1" contact-curve --kc 10,20,30,40,45)
echo "$out"
[ "$(head -n 1 <<<"$out")" = "kc_kJ_per_m3 overlap_over_d force_over_weight" ]
tail -n +2 <<<"$out" | awk '
  BEGIN { want[10] = 3.5; want[20] = 28.1; want[30] = 94.4; want[40] = 222.9; want[45] = 316.6 }
  { d = $3 - want[$1]; if (d < 0) d = -d
    if (d > 0.05 + 5e-4 * want[$1] || $2 <= 0 || $2 >= 0.01) { print "FAIL: " $0; bad = 1 } ; n++ }
  END { if (n != 5) { print "FAIL: " n " rows"; bad = 1 }; if (!bad) print "PASS"; exit bad }'
