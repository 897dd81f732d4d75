#!/usr/bin/env bash
# Bad input to tpms_mesh: a one-line error naming the bad value, exit != 0, no file left.
set -u
bin=$(realpath "$1")
work=$(mktemp -d)
trap 'chmod -R u+w "$work"; rm -rf "$work"' EXIT
cd "$work"
mkdir readonly && chmod a-w readonly
failures=0

# expect_error <text that must appear in the message> <args...>
expect_error() {
  local needle="$1"; shift
  local err rc lines
  err=$("$bin" "$@" 2>&1 >/dev/null); rc=$?
  lines=$(printf '%s\n' "$err" | grep -c .)
  if [ "$rc" -eq 0 ] || [ "$lines" -ne 1 ] || ! grep -qF -- "$needle" <<<"$err"; then
    echo "FAIL: tpms_mesh $* -> rc=$rc, message: $err"; failures=$((failures + 1))
  fi
  if [ -n "$(find . -name '*.stl*' -o -name '*.vdb*' | head -1)" ]; then
    echo "FAIL: tpms_mesh $* left a file: $(find . -name '*.stl*' -o -name '*.vdb*')"
    failures=$((failures + 1)); find . -name '*.stl*' -delete -o -name '*.vdb*' -delete
  fi
}

expect_error "octet" build --type octet
expect_error "valid: schwarz_p" build --type octet
expect_error "thickness" build --type p --thickness 0
expect_error "thickness" build --type p --thickness -5um
expect_error "too large" build --type p --thickness 1mm
expect_error "abc" build --type p --cell-size abc
expect_error "furlong" build --type p --cell-size 5furlong
expect_error "2x2" build --type p --cells 2x2
expect_error "cells '0x1x1': 0 cells along an axis is not allowed (allowed: 1 to 16)" build --type p --cells 0x1x1
expect_error "cells '1000x1000x1000': 1000 cells along an axis is not allowed (allowed: 1 to 16)" build --type p --cells 1000x1000x1000
expect_error "cells '99999999999x1x1': 99999999999 cells along an axis is not allowed" build --type p --cells 99999999999x1x1
expect_error "blob" build --type p --shell blob
expect_error "mean-thickness" build --type iwp --calibration paper
expect_error "does not exist" build --type p --out nowhere/p.stl
expect_error "cannot write '/proc/p.stl'" build --type p --out /proc/p.stl
[ "$(id -u)" -eq 0 ] || expect_error "Permission denied" build --type p --out readonly/p.stl
expect_error "--voxel" build --type p --vdb --voxel 0
expect_error "octet" info --type octet

if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "all bad inputs refused cleanly"
