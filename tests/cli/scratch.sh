# Sourced by the CLI tests: a fresh working directory, removed on exit, as the current one.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
