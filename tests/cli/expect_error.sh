# Sourced by the CLI tests. expect_error <text that must appear> <args...> runs "$bin" with
# the arguments and checks the contract for bad input: a one-line error containing the text,
# exit != 0, and nothing new left in the current directory. Failures are counted.
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
expect_error() {
  local needle="$1"; shift
  local before after err rc lines
  before=$(find . | sort)
  err=$("$bin" "$@" 2>&1 >/dev/null); rc=$?
  lines=$(printf '%s\n' "$err" | grep -c .)
  if [ "$rc" -eq 0 ] || [ "$lines" -ne 1 ] || ! grep -qF -- "$needle" <<<"$err"; then
    fail "$(basename "$bin") $* -> rc=$rc, message: $err (wanted: $needle)"
  fi
  after=$(find . | sort)
  [ "$before" = "$after" ] ||
    fail "$(basename "$bin") $* left output: $(comm -13 <(echo "$before") <(echo "$after") | tr '\n' ' ')"
}
