#!/usr/bin/env bash
# The cost-study switches through the whole pipeline: `evacuate --config` with
# the cohesion and rolling kernels forced on (k_c = μ_r = 0) and the frozen pairs listed runs
# the same packed scene to the same retention and the same paper-time slices, bit for bit.
set -u
bin=$(realpath "$1"); good=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/scratch.sh"
fail() { echo "FAIL: $*"; exit 1; }
"$bin" pack --config "$good" --out scene.h5 >/dev/null || fail "cannot pack"
"$bin" evacuate --scene scene.h5 --out base --steps 3000 --output-every 300 --threads 2 >/dev/null 2>&1 ||
  fail "base run"
sed -e 's/^wall = .*/&\nalways_cohesion_kernel = true\nalways_rolling_kernel = true\nlist_frozen_pairs = true/' \
  "$good" > switched.toml
"$bin" evacuate --scene scene.h5 --config switched.toml --out switched --steps 3000 --output-every 300 \
  --threads 2 >/dev/null 2>&1 || fail "switched run"
grep -q '"kernel": "hertz/history (particles only)"' base/summary.json || fail "base kernel: $(grep kernel base/summary.json)"
grep -q '"kernel": "hertz/history/sjkr/cdt (particles only)"' switched/summary.json ||
  fail "switched kernel: $(grep kernel switched/summary.json)"
grep -q '^list_frozen_pairs = true' switched/config.toml || fail "switches not recorded in config.toml"
cmp base/retention.csv switched/retention.csv || fail "retention differs"
for f in base/paper_times/*.csv; do cmp "$f" "switched/paper_times/$(basename "$f")" || fail "$f differs"; done
echo "PASS: $(tail -n 1 base/retention.csv) in both; $(ls base/paper_times | wc -l) paper-time files identical"
