"""What the command-line front ends (figures.py, study.py) do with an error: one line."""

import sys


def run_command(prog, run, errors):
    """Runs run() and returns its exit status (0 for None). An exception of `errors` (a type or a
    tuple of types) or an OSError becomes one line '<prog>: error: ...' on stderr and status 1."""
    try:
        return run() or 0
    except errors as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        where = f" '{e.filename}'" if e.filename else ""
        print(f"{prog}: error:{where} {e.strerror or e}", file=sys.stderr)
        return 1
