#!/usr/bin/env bash
# Kill -9 during an evacuation, then --resume: retention.csv and retention_cells.csv must equal,
# byte for byte, those of an uninterrupted run of the same scene.
set -euo pipefail
bin=$(realpath "$1"); config=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/kill_mid_run.sh"
source "$(dirname "$(realpath "$0")")/scratch.sh"
"$bin" pack --config "$config" --out scene.h5 >/dev/null
# Long enough (a few seconds) to be killed part-way, whatever the machine's speed.
steps=12000
"$bin" evacuate --scene scene.h5 --out whole --threads 1 --steps $steps >/dev/null

# Checkpoints every 0.2 s of wall time; killed without warning part-way (ten outputs in).
"$bin" evacuate --scene scene.h5 --out cut --threads 2 --steps $steps --checkpoint-every 0.2 >/dev/null 2>&1 &
pid=$!
kill_mid_run "$pid" cut 12
at=$(tail -n 1 cut/retention.csv | cut -d, -f1)
echo "killed after step $at of $(tail -n 1 whole/retention.csv | cut -d, -f1)"
"$bin" evacuate --resume cut --threads 1 >/dev/null
for f in retention.csv retention_cells.csv; do
  if cmp -s whole/$f cut/$f; then
    echo "PASS: resumed $f is identical ($(wc -l < cut/$f) lines)"
  else
    echo "FAIL: $f differs after resume"; diff whole/$f cut/$f | head; exit 1
  fi
done
for k in 1 2 3 4 5 6; do
  [ -f whole/paper_times/slice_$k.csv ] || continue
  cmp -s whole/paper_times/slice_$k.csv cut/paper_times/slice_$k.csv || { echo "FAIL: slice_$k.csv differs"; exit 1; }
done

# A finished run taken further (--resume RUN --steps N): the same files as the run asked for
# with that end from the start.
"$bin" evacuate --scene scene.h5 --out short --threads 2 --steps 6000 >/dev/null 2>&1
[ -f short/summary.json ] || { echo "FAIL: the short run did not finish"; exit 1; }
err=$("$bin" evacuate --resume short --steps 6000 2>&1 >/dev/null) && { echo "FAIL: --steps 6000 accepted"; exit 1; }
grep -q "is not beyond the run's end, step 6000" <<<"$err" || { echo "FAIL: $err"; exit 1; }
err=$("$bin" evacuate --resume short --steps 9000 --kc 3 2>&1 >/dev/null) && { echo "FAIL: --kc accepted with --resume"; exit 1; }
grep -q "only --steps (a later end) and --threads" <<<"$err" || { echo "FAIL: $err"; exit 1; }
# An end off the output schedule (450, outputs every 300): its last row and snapshot are of the
# old end alone, and go, so the run taken further is again the run of $steps.
"$bin" evacuate --scene scene.h5 --out odd --threads 2 --steps 450 >/dev/null 2>&1
[ -f odd/snapshots/step_000000450.h5 ] || { echo "FAIL: no snapshot at the odd run's end"; exit 1; }
"$bin" evacuate --resume odd --threads 1 --steps $steps >/dev/null 2>&1
for f in retention.csv retention_cells.csv snapshots.xdmf; do
  cmp -s whole/$f odd/$f || { echo "FAIL: $f of the run taken on from an odd end differs"; diff whole/$f odd/$f | head; exit 1; }
done
[ ! -e odd/snapshots/step_000000450.h5 ] || { echo "FAIL: the old end's snapshot stayed"; exit 1; }
echo "PASS: a run that ended off its output schedule (step 450) taken on to $steps gives the run of $steps"
# Stopped just after the later end was written to config.toml, before the old end's row went:
# the next --resume drops it.
"$bin" evacuate --scene scene.h5 --out odd2 --threads 2 --steps 450 >/dev/null 2>&1
sed -i "s/^steps = 450$/steps = $steps/" odd2/config.toml
rm odd2/summary.json
"$bin" evacuate --resume odd2 --threads 1 >/dev/null 2>&1
cmp -s whole/retention.csv odd2/retention.csv || { echo "FAIL: stopped at the config's rewrite, the run differs"; exit 1; }
echo "PASS: stopped between the rewrite of its end and the drop of the old end's row, it resumes as the run of $steps"
"$bin" evacuate --scene scene.h5 --out vib --threads 2 --steps 600 --vibration-frequency 2000 \
  --vibration-peak-acceleration 1 >/dev/null 2>&1
err=$("$bin" evacuate --resume vib --steps 1200 2>&1 >/dev/null) && { echo "FAIL: a vibration to the end taken further"; exit 1; }
grep -q "its vibration lasts to its end" <<<"$err" || { echo "FAIL: $err"; exit 1; }
[ -f vib/summary.json ] || { echo "FAIL: the refused run lost its summary.json"; exit 1; }
"$bin" evacuate --resume short --threads 1 --steps $steps >/dev/null 2>&1
for f in retention.csv retention_cells.csv; do
  cmp -s whole/$f short/$f || { echo "FAIL: $f of the run taken further differs"; diff whole/$f short/$f | head; exit 1; }
done
grep -q "\"steps\": $steps" short/summary.json || { echo "FAIL: summary.json of the run taken further"; exit 1; }
echo "PASS: a finished run of 6000 steps taken on to $steps gives the same files as the run of $steps"
