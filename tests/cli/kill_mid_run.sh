# Sourced by the CLI tests that kill a run and resume it.
# kill_mid_run PID RUN ROWS: waits until the evacuation PID, writing RUN, has a checkpoint and at
# least ROWS lines of retention.csv, then kills it with kill -9 (no warning, no last checkpoint)
# and fails the test if it had already ended or completed.
kill_mid_run() {
  local pid=$1 run=$2 rows=$3
  for _ in $(seq 1 1000); do
    [ -f "$run/checkpoint.state" ] && [ "$(wc -l < "$run/retention.csv")" -ge "$rows" ] && break
    sleep 0.02
  done
  kill -9 "$pid" 2>/dev/null || { echo "FAIL: the run ended before it could be killed"; exit 1; }
  wait "$pid" 2>/dev/null || true
  [ ! -f "$run/summary.json" ] || { echo "FAIL: the killed run completed"; exit 1; }
}
