#!/usr/bin/env bash
# The DEM engine against LIGGGHTS 3.8.0.
#
# Builds, once, a dense settled bed of 45 000 spheres of the paper's material (PHYSICS.md §1) in a
# 30 d_p × 30 d_p box with a floor and four side walls (dem_bench bed: seeded, and the engine
# gives the same bits for any thread count, so the file is the same on every run; its
# sha256 is printed), written as a LIGGGHTS data file both codes read. Then runs STEPS steps
# of it in both codes with the same contact law (Hertz, tangential history, SJKR cohesion
# when k_c > 0, the same law on the five plane walls) for k_c = 0 and 35 kJ/m³, on 1 and 2
# threads (LIGGGHTS 3.8.0 as packaged has no OpenMP package: 2 MPI processes, the box cut
# in two along x), REPEATS times with the runs of both codes interleaved so that other load
# on the machine falls on both, each 1-thread run right before its 2-thread twin (so that a
# slow spell of the machine falls on both sides of the thread ratio), and prints the medians
# as particle-steps per second (and the fastest repeat, the best guide when other load was
# present).
# "engine, sjkr kernel" runs k_c = 0 through the cohesion kernel (k_c = 1e-200 J/m³: a force
# below the last bit of any contact force, the same trajectory): its difference to the
# k_c = 0 row is what computing an absent effect would cost. "engine, mixed" is
# `[run] precision = "mixed"` (docs/DESIGN.md "Precision"), at both k_c.
# Each repeat also times `dem_bench cores`, the same arithmetic on one and on two threads:
# what two cores of the machine deliver at that time, the ceiling of any code's scaling.
#
# The last line: speedup_vs_liggghts_1thread=<x> speedup_2threads_vs_1=<y>, each the
# smaller of its k_c = 0 and k_c = 35 kJ/m³ values; the line before it the same for mixed
# precision, against LIGGGHTS and against double.
#
# Environment: BUILD (build directory, default build-dem), STEPS (2000), REPEATS (5).
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(realpath -m "${BUILD:-$root/build-dem}")  # absolute: LIGGGHTS runs in another folder
steps=${STEPS:-2000}
repeats=${REPEATS:-5}
out=$build/bench
mkdir -p "$out"

command -v liggghts >/dev/null || { echo "vs_liggghts.sh: liggghts not found (Debian package 'liggghts')" >&2; exit 1; }
command -v mpirun >/dev/null || { echo "vs_liggghts.sh: mpirun not found (LIGGGHTS' 2-process runs)" >&2; exit 1; }
if ! { cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release &&
        cmake --build "$build" --target dem_bench; } >"$out/build.log" 2>&1; then
  cat "$out/build.log" >&2
  exit 1
fi
bench=$build/tools/dem_bench
[ -x "$bench" ] || bench=$build/tests/dem/dem_bench  # engines before 2026-12-23 built it there

bed=$out/bed_45k.data
if [[ ! -f $bed ]]; then
  echo "building the bed (once; minutes): $bed"
  "$bench" bed --out "$bed.tmp" && mv "$bed.tmp" "$bed"
fi
n=$(awk '/ atoms$/ {print $1; exit}' "$bed")

# LIGGGHTS: the same bed, material and law; the paper's skin; default neighbour settings
# (its contact_distance_factor 1.0 is the faster choice, so the comparison is not flattered).
cat >"$out/in.vs_liggghts" <<'EOF'
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
soft_particles yes
processors ${PX} 1 1
read_data ${BED}
neighbor 5e-6 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 2.11e6 2.11e6
fix m2 all property/global poissonsRatio peratomtype 0.3 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.64 0.64 0.64 0.64
fix m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
fix m5 all property/global cohesionEnergyDensity peratomtypepair 2 ${KC} ${KC} ${KC} ${KC}
pair_style gran model hertz tangential history ${COH}
pair_coeff * *
timestep 1e-6
fix grav all gravity 9.81 vector 0 0 -1
fix w1 all wall/gran model hertz tangential history ${COH} primitive type 1 zplane 0
fix w2 all wall/gran model hertz tangential history ${COH} primitive type 1 xplane 0
fix w3 all wall/gran model hertz tangential history ${COH} primitive type 1 xplane 0.00135
fix w4 all wall/gran model hertz tangential history ${COH} primitive type 1 yplane 0
fix w5 all wall/gran model hertz tangential history ${COH} primitive type 1 yplane 0.00135
fix int all nve/sphere
thermo 1000
run ${STEPS}
EOF

# Waiting threads spin only briefly before they sleep, and waiting MPI processes yield: on a
# machine with two cores any other load would otherwise stall every barrier of the 2-thread
# runs of both codes (on an idle machine this costs neither anything measurable).
export GOMP_SPINCOUNT=${GOMP_SPINCOUNT:-10000}
engine() {  # kc threads [variant: sjkr | mixed] → loop seconds
  local extra=()
  [[ ${3:-} == sjkr ]] && extra=(--sjkr-kernel)
  [[ ${3:-} == mixed ]] && extra=(--precision mixed)
  "$bench" run --data "$bed" --kc "$1" --threads "$2" --steps "$steps" "${extra[@]}" |
    sed -E 's/.* seconds ([0-9.]+) .*/\1/'
}
liggghts_run() {  # kc processes → loop seconds
  local coh="" launch=(liggghts)
  [[ $1 != 0 ]] && coh="cohesion sjkr"
  [[ $2 -gt 1 ]] && launch=(mpirun --allow-run-as-root --mca mpi_yield_when_idle 1 -np "$2" liggghts)
  (cd "$out" && "${launch[@]}" -in in.vs_liggghts -log none -var BED "$bed" -var KC "$1" \
    -var COH "$coh" -var PX "$2" -var STEPS "$steps") |
    awk '/^Loop time of/ {print $4; found = 1} END {if (!found) exit 1}'
}

echo "bed: $bed ($n spheres, sha256 $(sha256sum "$bed" | cut -c1-16)...), $steps steps, $repeats repeats"
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'); GOMP_SPINCOUNT=$GOMP_SPINCOUNT; load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
declare -A times cores
configs=("engine 0 1" "engine 0 1 mixed" "liggghts 0 1" "engine 0 1 sjkr" "engine 35000 1" "engine 35000 1 mixed"
         "liggghts 35000 1" "engine 0 2" "engine 0 2 mixed" "liggghts 0 2" "engine 0 2 sjkr" "engine 35000 2"
         "engine 35000 2 mixed" "liggghts 35000 2")
order=()  # the run order: each 1-thread configuration, then the same on 2 threads
for c in "${configs[@]}"; do
  read -r code kc threads kernel <<<"$c"
  [[ $threads == 1 ]] && order+=("$c" "$code $kc 2${kernel:+ $kernel}")
done
for ((r = 1; r <= repeats; ++r)); do
  for c in "${order[@]}"; do
    read -r code kc threads kernel <<<"$c"
    if [[ $code == engine ]]; then
      t=$(engine "$kc" "$threads" "${kernel:-}")
    else
      t=$(liggghts_run "$kc" "$threads")
    fi
    times[$c]="${times[$c]:-} $t"
  done
  for threads in 1 2; do
    cores[$threads]="${cores[$threads]:-} $("$bench" cores --threads "$threads" | sed -E 's/.* seconds ([0-9.]+) .*/\1/')"
  done
  echo "repeat $r of $repeats done (load average $(cut -d' ' -f1-3 /proc/loadavg))"
done

median() { tr ' ' '\n' | sed '/^$/d' | sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
rate() { awk -v n="$n" -v s="$steps" -v t="$1" 'BEGIN {printf "%.4g", n * s / t}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", a / b}'; }

declare -A rates
printf "\n%-20s %6s %7s  %-30s %8s %8s %18s %12s\n" code "k_c" threads "loop seconds (each repeat)" min median particle-steps/s "vs LIGGGHTS"
for c in "${configs[@]}"; do
  read -r code kc threads kernel <<<"$c"
  med=$(echo "${times[$c]}" | median)
  rates[$c]=$(rate "$med")
  name=$code
  [[ ${kernel:-} == sjkr ]] && name="engine, sjkr kernel"
  [[ ${kernel:-} == mixed ]] && name="engine, mixed"
  [[ $code == engine ]] && rel=$(ratio "${rates[$c]}" "$(rate "$(echo "${times["liggghts $kc $threads"]}" | median)")") || rel=1
  least=$(echo "${times[$c]}" | tr ' ' '\n' | sed '/^$/d' | sort -g | head -1)
  printf "%-20s %6s %7s  %-30s %8s %8s %18s %12s\n" "$name" "$kc" "$threads" "${times[$c]# }" "$least" "$med" "${rates[$c]}" "$rel"
done
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
# The machine's own ceiling at the time: the same arithmetic on each of two threads against
# one (2.00 where the second core is a full core; shared virtual machines often give less).
echo "two cores on pure arithmetic (dem_bench cores, each repeat): 1 thread${cores[1]} s; 2 threads${cores[2]} s;" \
  "they deliver $(ratio "$(echo "${cores[1]}" | median | awk '{print 2 * $1}')" "$(echo "${cores[2]}" | median)")× one core" \
  "(LIGGGHTS: 2 processes vs 1 at k_c = 0: $(ratio "${rates["liggghts 0 2"]}" "${rates["liggghts 0 1"]}")×, at 35 kJ/m³: $(ratio "${rates["liggghts 35000 2"]}" "${rates["liggghts 35000 1"]}")×)"

# Each 1-thread run ran right before its 2-thread twin: the median of those pairs' ratios,
# which a slow spell that covers one pair moves less than it moves a median of each column.
for kc in 0 35000; do
  read -ra one <<<"${times["engine $kc 1"]}"
  read -ra two <<<"${times["engine $kc 2"]}"
  pairs=$(for ((r = 0; r < repeats; ++r)); do ratio "${one[r]}" "${two[r]}"; echo; done)
  echo "engine at k_c = $kc J/m³, two threads over one in each repeat: $(echo $pairs); median $(echo "$pairs" | median)"
done

x=1e300 y=1e300
for kc in 0 35000; do
  x=$(awk -v a="$x" -v b="$(ratio "${rates["engine $kc 1"]}" "${rates["liggghts $kc 1"]}")" 'BEGIN {print (b < a) ? b : a}')
  y=$(awk -v a="$y" -v b="$(ratio "${rates["engine $kc 2"]}" "${rates["engine $kc 1"]}")" 'BEGIN {print (b < a) ? b : a}')
done
# Mixed precision: its own ratios, the smaller of the two k_c each.
m=1e300 md=1e300
for kc in 0 35000; do
  m=$(awk -v a="$m" -v b="$(ratio "${rates["engine $kc 1 mixed"]}" "${rates["liggghts $kc 1"]}")" 'BEGIN {print (b < a) ? b : a}')
  md=$(awk -v a="$md" -v b="$(ratio "${rates["engine $kc 1 mixed"]}" "${rates["engine $kc 1"]}")" 'BEGIN {print (b < a) ? b : a}')
done
echo "mixed precision: speedup_vs_liggghts_1thread=$m over_double_1thread=$md"
echo "speedup_vs_liggghts_1thread=$x speedup_2threads_vs_1=$y"
