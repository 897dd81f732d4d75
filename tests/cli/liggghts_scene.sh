# Sourced by the tests that run LIGGGHTS on an exported case (liggghts_follows_*.sh): bin and
# good from the test's arguments, expect_error, a scratch directory, LIGGGHTS on PATH, and the
# good config packed into scene.h5 there.
bin=$(realpath "$1"); good=$(realpath "$2")
source "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/expect_error.sh"
command -v liggghts >/dev/null || { echo "FAIL: liggghts not found (apt-get install liggghts)"; exit 1; }
source "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/scratch.sh"
"$bin" pack --config "$good" --out scene.h5 >/dev/null || { echo "FAIL: cannot pack the good config"; exit 1; }
