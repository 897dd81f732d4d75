#!/usr/bin/env bash
# tools/chart_rest_study.sh on a tiny chart: a run and an ensemble that ended still draining,
# off their output schedule, are copied and taken on to twice their steps (each copy is the run
# asked for with that end: the same retention files), the chart's runs are left as they were, a
# second call redoes nothing, and the table lists both; a bad FACTOR is refused in one line.
set -euo pipefail
bin=$(realpath "$1"); config=$(realpath "$2"); tools=$(realpath "$3")
source "$(dirname "$(realpath "$0")")/scratch.sh"
"$bin" pack --config "$config" --out scene.h5 >/dev/null
mkdir chart
"$bin" evacuate --scene scene.h5 --out chart/schwarz_p_L7_kc0 --threads 1 --steps 450 >/dev/null 2>&1
"$bin" evacuate --scene scene.h5 --out chart/schwarz_p_L7_kc5 --threads 1 --steps 450 --kc 5 --realizations 2 >/dev/null 2>&1
"$bin" evacuate --scene scene.h5 --out whole --threads 1 --steps 900 >/dev/null 2>&1
"$bin" evacuate --scene scene.h5 --out whole_ensemble --threads 1 --steps 900 --kc 5 --realizations 2 >/dev/null 2>&1
mkdir chart/schwarz_p_L7_kc9  # not finished: not the chart's
cp chart/schwarz_p_L7_kc0/retention.csv before.csv

CHART=chart OUT=rest BIN="$bin" "$tools/chart_rest_study.sh" > first.log 2>&1 || { cat first.log; echo "FAIL: the study failed"; exit 1; }
grep -q "2 runs of .* did not end at rest" first.log || { cat first.log; echo "FAIL: not the two runs"; exit 1; }
for run in schwarz_p_L7_kc0 schwarz_p_L7_kc5; do
  grep -q '^steps = 900$' rest/$run/config.toml || { echo "FAIL: $run not taken on to step 900"; exit 1; }
done
cmp -s whole/retention.csv rest/schwarz_p_L7_kc0/retention.csv || { echo "FAIL: the run taken on is not the run of 900 steps"; exit 1; }
for f in retention_band.csv realization_1/retention.csv realization_2/retention.csv; do
  cmp -s whole_ensemble/$f rest/schwarz_p_L7_kc5/$f || { echo "FAIL: the ensemble taken on differs in $f"; exit 1; }
done
cmp -s before.csv chart/schwarz_p_L7_kc0/retention.csv || { echo "FAIL: the chart's run changed"; exit 1; }
[ "$(grep -c '^| Schwarz-P | [0-9]* | ' first.log)" = 2 ] || { cat first.log; echo "FAIL: the table"; exit 1; }
grep -q "^| Schwarz-P | [0-9]* | 5 | 2 | " first.log || { cat first.log; echo "FAIL: the ensemble's row"; exit 1; }
echo "PASS: a run and an ensemble ended off schedule are taken on to step 900, as the runs of 900"

CHART=chart OUT=rest BIN="$bin" "$tools/chart_rest_study.sh" > second.log 2>&1
if grep -q "on to step" second.log; then cat second.log; echo "FAIL: the second call redid a run"; exit 1; fi
cmp -s <(grep '^|' first.log) <(grep '^|' second.log) || { echo "FAIL: the second table differs"; exit 1; }
echo "PASS: a second call redoes nothing"

err=$(FACTOR=1 CHART=chart OUT=rest BIN="$bin" "$tools/chart_rest_study.sh" 2>&1) && { echo "FAIL: FACTOR=1 accepted"; exit 1; }
[ "$err" = "FACTOR=1 is not allowed (allowed: a whole number from 2)" ] || { echo "FAIL: $err"; exit 1; }
echo "PASS: a bad FACTOR refused in one line"
