"""What every figure shares: matplotlib (Agg, headless), imported only when a figure is drawn;
the program's name in its warnings; the one error of a bad input; the atomic PNG write."""

import os
import sys
import tempfile

from tpms_runs import RunError

PROG = "figures.py"

FigError = RunError  # a bad input: the message names the path

# matplotlib (Agg, headless) is imported only once every input has been read and checked,
# so that bad input is reported quickly.
_plt = None


def import_matplotlib():
    """(matplotlib, matplotlib.pyplot) on the Agg backend, imported on the first call."""
    global _plt
    import matplotlib
    if _plt is None:
        matplotlib.use("Agg")
        import matplotlib.cm
        import matplotlib.colors
        import matplotlib.pyplot
        import matplotlib.ticker
        _plt = matplotlib.pyplot
    return matplotlib, _plt


def warn(msg):
    print(f"{PROG}: warning: {msg}", file=sys.stderr)


def save(fig, out):
    """Writes fig as PNG to out atomically: a temp file in out's directory, then rename."""
    _, plt = import_matplotlib()
    out = os.path.abspath(out)
    d = os.path.dirname(out)
    if os.path.isdir(out):
        plt.close(fig)
        raise FigError(f"'{out}' is a directory")
    try:
        os.makedirs(d, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(out) + ".", suffix=".tmp", dir=d)
    except OSError as e:
        plt.close(fig)
        raise FigError(f"cannot write '{out}': {e.strerror}") from None
    try:
        with os.fdopen(fd, "wb") as f:
            fig.savefig(f, format="png", dpi=fig.dpi)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes it 0600
        os.replace(tmp, out)
    except BaseException as e:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        if isinstance(e, OSError):
            raise FigError(f"cannot write '{out}': {e.strerror}") from None
        raise
    finally:
        plt.close(fig)
    return out
