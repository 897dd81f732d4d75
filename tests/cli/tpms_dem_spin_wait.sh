#!/usr/bin/env bash
# tpms_dem starts itself again, once, with GOMP_SPINCOUNT=10000 (waiting OpenMP threads spin
# briefly, then sleep) unless the user chose a wait policy, and with glibc.malloc.hugetlb=1
# in GLIBC_TUNABLES (huge pages for large arrays) unless the user's GLIBC_TUNABLES names it;
# when the user set both, it runs as started. Seen through strace's record of every execve;
# the results are the same either way.
set -u
bin=$(realpath "$1")
source "$(dirname "$(realpath "$0")")/scratch.sh"
fail() { echo "FAIL: $*"; exit 1; }
traced() {  # log env-args... → runs tpms_dem contact-curve under strace, the execve record in log
  local log=$1; shift
  strace -f -qq -v -s 512 -e trace=execve -o "$log" env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT -u GLIBC_TUNABLES \
    "$@" "$bin" contact-curve --kc 10,35 > "$log.out" || fail "tpms_dem contact-curve failed ($log)"
}
restarts() { grep -c 'execve("/proc/self/exe"' "$1"; }
restart_has() { grep 'execve("/proc/self/exe"' "$1" | grep -q "$2"; }

traced default.log
[ "$(restarts default.log)" = 1 ] || fail "nothing set: expected one restart, got $(restarts default.log)"
restart_has default.log '"GOMP_SPINCOUNT=10000"' || fail "the restart does not carry GOMP_SPINCOUNT=10000"
restart_has default.log '"GLIBC_TUNABLES=glibc.malloc.hugetlb=1"' || fail "the restart does not ask for huge pages"

traced passive.log OMP_WAIT_POLICY=PASSIVE
[ "$(restarts passive.log)" = 1 ] ||
  fail "OMP_WAIT_POLICY set: expected one restart (for the tunable), got $(restarts passive.log): $(grep execve passive.log)"
grep -q '"GOMP_SPINCOUNT=' passive.log && fail "OMP_WAIT_POLICY set: GOMP_SPINCOUNT was added"

traced spin.log GOMP_SPINCOUNT=5 GLIBC_TUNABLES=glibc.malloc.hugetlb=0
[ "$(restarts spin.log)" = 0 ] ||
  fail "GOMP_SPINCOUNT and the tunable set: expected no restart, got $(restarts spin.log): $(grep execve spin.log)"
grep -q '"GOMP_SPINCOUNT=5"' spin.log || fail "GOMP_SPINCOUNT=5 was not kept"
grep -q '"GLIBC_TUNABLES=glibc.malloc.hugetlb=0"' spin.log || fail "the user's GLIBC_TUNABLES was not kept"

traced other.log GOMP_SPINCOUNT=5 GLIBC_TUNABLES=glibc.malloc.arena_max=2
restart_has other.log '"GLIBC_TUNABLES=glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1"' ||
  fail "the huge-page tunable is not appended to the user's other tunables"

cmp -s default.log.out passive.log.out && cmp -s default.log.out spin.log.out ||
  fail "the output depends on the environment"
grep -q '^35 ' default.log.out || fail "no k_c = 35 row in the output"
echo "PASS: one restart with GOMP_SPINCOUNT=10000 and huge pages by default, none when the user set both"
