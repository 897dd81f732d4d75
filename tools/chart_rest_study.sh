#!/usr/bin/env bash
# The design chart's runs taken on to rest (docs/DESIGN_CHART.md "The runs taken on to rest"; a
# study, not a test). The drain map answers for powder at rest (docs/DRAIN_MAP.md), the chart's
# runs end at t* = 8.25 or at rest: each run of CHART (its single runs and its ensembles of
# realizations) that ended still draining is copied to OUT and taken on with
# `evacuate --resume RUN --steps FACTOR·N` (N its steps; t* = 16.5 by default) or to rest,
# whichever comes first, which gives the files of the run asked for with that end from the start.
# A run at rest in CHART is left there. A copy already taken on is skipped and one that was
# stopped is resumed, so the study continues where it was stopped. Smaller cells first, JOBS runs
# at a time. Then `study.py chart-rest-table OUT --chart-runs CHART` prints the table (and writes
# OUT/chart_rest.csv).
# Environment: CHART (default out/chart_band), OUT (default out/chart_rest), FACTOR (a whole
# number from 2, default 2), JOBS (default 2), THREADS (per run, default 1), BIN (default
# build/tools/tpms_dem).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
REALIZATIONS=1
source "$root/tools/study_run.sh"
study_paths chart_rest
chart=$(realpath -m "${CHART:-$root/out/chart_band}")
factor=${FACTOR:-2} jobs=${JOBS:-2} threads=${THREADS:-1}
case $factor in *[!0-9]* | "" | 0* | 1) echo "FACTOR=$factor is not allowed (allowed: a whole number from 2)" >&2; exit 1 ;; esac
case $jobs in *[!0-9]* | "" | 0*) echo "JOBS=$jobs is not allowed (allowed: a whole number from 1)" >&2; exit 1 ;; esac
[ -d "$chart" ] || { echo "$(basename "$0"): no chart '$chart' (CHART: the --out of the chart's sweep)" >&2; exit 1; }

steps_of() { sed -n 's/^steps = //p' "$1/config.toml"; }
take_on() {  # take_on NAME: OUT/NAME, a copy of CHART/NAME, taken on to FACTOR times its steps
  local src=$chart/$1 run=$out/$1 target rc=0
  target=$((factor * $(steps_of "$src")))
  [ -d "$run" ] || { rm -rf "$run.tmp"; cp -r "$src" "$run.tmp"; mv "$run.tmp" "$run"; }
  if [ "$(steps_of "$run")" = "$target" ]; then
    [ -f "$run/summary.json" ] && return 0
    "$bin" evacuate --resume "$run" --threads "$threads" >> "$run.log" 2>&1 || rc=$?
  else
    echo "$(date +%H:%M:%S) $1: on to step $target"
    "$bin" evacuate --resume "$run" --steps "$target" --threads "$threads" > "$run.log" 2>&1 || rc=$?
  fi
  [ -f "$run/summary.json" ] && { echo "$(date +%H:%M:%S) $1: $(tail -n 1 "$run.log")"; return 0; }
  echo "$(date +%H:%M:%S) $1 stopped or failed (exit $rc, see $run.log; run this again to resume)"
  return 1
}

list=$(/usr/bin/python3 "$study_py" chart-rest-table "$out" --chart-runs "$chart" --draining) || exit 1
names=()
[ -z "$list" ] || mapfile -t names <<< "$list"
echo "$(basename "$0"): ${#names[@]} runs of $chart did not end at rest, $jobs at a time"
for name in "${names[@]}"; do queue take_on "$name"; done
drain || { echo "$(basename "$0"): some runs did not finish (run this again to resume)" >&2; exit 1; }
/usr/bin/python3 "$study_py" chart-rest-table "$out" --chart-runs "$chart"
