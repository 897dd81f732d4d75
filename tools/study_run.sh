# Sourced by the study scripts (lattice_study.sh, part_study.sh, powder_study.sh,
# protocol_study.sh, sdf_vs_mesh_study.sh and the others), with $root the checkout.
# study_paths NAME: sets bin (BIN, default build/tools/tpms_dem, which must be there) and out
# (OUT, default out/NAME, made) for the study.
# evacuate_or_resume BIN SCENE RUN THREADS LABEL [EVACUATE_OPTIONS...]: one run of the study,
# by the rule of `tpms_dem sweep` (tools/study.py run-state, tpms_runs.run_state):
#   - RUN has summary.json: finished, nothing to do;
#   - RUN has checkpoint.bin (or is an ensemble of realizations, realizations.txt): stopped,
#     `evacuate --resume RUN` continues it (log appended to RUN.log);
#   - else `evacuate --scene SCENE --out RUN EVACUATE_OPTIONS...` starts it afresh (log RUN.log),
#     after removing RUN where it is a run of SCENE that stopped before its first checkpoint;
# and a finished or stopped RUN made from another scene or with other settings (other options,
# or a config.toml that is not the scene's with them; checkpoint_every and --threads aside)
# ends the script with a one-line message, as does anything else in the way. The options a run
# was started with are kept in RUN.request.json; the wall-clock seconds of its tries add up in
# RUN.seconds. A run left unfinished ends the script: exit 130 when it was stopped by a signal
# (run the study again to resume), 1 when it failed.
study_py=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/study.py
evacuate_or_resume() {
  local bin=$1 scene=$2 run=$3 threads=$4 label=$5 rc=0 state t0
  shift 5
  state=$(/usr/bin/python3 "$study_py" run-state "$run" "$scene" -- "$@") || exit 1
  [ "$state" = done ] && return 0
  echo "$(date +%H:%M:%S) $label: ${state/fresh/start} $*"
  t0=$(date +%s.%N)
  if [ "$state" = resume ]; then
    "$bin" evacuate --resume "$run" --threads "$threads" >> "$run.log" 2>&1 || rc=$?
  else
    rm -f "$run.seconds"
    "$bin" evacuate --scene "$scene" --out "$run" --threads "$threads" "$@" > "$run.log" 2>&1 || rc=$?
  fi
  awk -v t0="$t0" -v t1="$(date +%s.%N)" -v f="$run.seconds" \
    'BEGIN { s = 0; if ((getline line < f) > 0) s = line; close(f); printf "%.3f\n", s + t1 - t0 > f }'
  [ -f "$run/summary.json" ] && return 0
  [ "$rc" = 130 ] && { echo "$(date +%H:%M:%S) $label stopped (resume: run this again)"; exit 130; }
  echo "$(date +%H:%M:%S) $label failed (exit $rc, see $run.log)"; exit 1
}

# realizations KC: the evacuate options that make a cohesive run (KC not 0) an ensemble of
# $REALIZATIONS realizations, 4 unless set (PHYSICS.md §11; docs/ACCURACY.md "How many
# realizations": 4 give a cohesive 30 d_p curve's R(2) to a point and show a cell near its
# jamming threshold as the band it is); nothing at KC = 0, where one run is enough, or with
# REALIZATIONS=1 (one run, as the studies took before).
realizations() {
  if [ "${REALIZATIONS:-4}" != 1 ] && [ "$1" != 0 ]; then echo "--realizations ${REALIZATIONS:-4}"; fi
}
case ${REALIZATIONS:-4} in  # checked once, where a study sources this file
  *[!0-9]* | 0*) echo "REALIZATIONS=$REALIZATIONS is not allowed (allowed: a whole number from 1)" >&2; exit 1 ;;
esac

study_paths() {
  bin=${BIN:-$root/build/tools/tpms_dem}
  out=$(realpath -m "${OUT:-$root/out/$1}")
  [ -x "$bin" ] || { echo "$(basename "$0"): no $bin (tools/build.sh first)" >&2; exit 1; }
  mkdir -p "$out"
}

# queue COMMAND ARGS...: runs it in the background once fewer than $jobs (default 1) queued
# commands run. drain: waits for every queued command; its status is the first non-zero one
# among theirs (0: all succeeded). Each status is kept by its pid: `wait -n` alone loses that of a
# command that ended before it was called.
queued=()
queue() {
  while [ "$(jobs -rp | wc -l)" -ge "${jobs:-1}" ]; do wait -n 2>/dev/null || true; done
  "$@" &
  queued+=($!)
}
drain() {
  local p rc=0 s
  for p in "${queued[@]}"; do
    s=0
    wait "$p" || s=$?
    [ "$rc" != 0 ] || rc=$s
  done
  queued=()
  return "$rc"
}
