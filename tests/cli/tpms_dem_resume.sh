#!/usr/bin/env bash
# Kill -9 during an evacuation, then --resume: retention.csv and retention_cells.csv must equal,
# byte for byte, those of an uninterrupted run of the same scene.
set -euo pipefail
bin=$(realpath "$1"); config=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/scratch.sh"
"$bin" pack --config "$config" --out scene.h5 >/dev/null
# Long enough (a few seconds) to be killed part-way, whatever the machine's speed.
steps=12000
"$bin" evacuate --scene scene.h5 --out whole --threads 1 --steps $steps >/dev/null

# Checkpoints every 0.2 s of wall time; killed without warning part-way (ten outputs in).
"$bin" evacuate --scene scene.h5 --out cut --threads 2 --steps $steps --checkpoint-every 0.2 >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 1000); do
  [ -f cut/checkpoint.state ] && [ "$(wc -l < cut/retention.csv)" -ge 12 ] && break
  sleep 0.02
done
kill -9 "$pid" 2>/dev/null || { echo "FAIL: the run ended before it could be killed"; exit 1; }
wait "$pid" 2>/dev/null || true
[ ! -f cut/summary.json ] || { echo "FAIL: the killed run completed"; exit 1; }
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
