"""Finds a Python with matplotlib for the plot scripts (scripts/plot_*.py).

`#!/usr/bin/env python3` may find a Python without matplotlib (a pyenv or a virtualenv first on
the PATH). The plot scripts call ensure_matplotlib() first: when this Python lacks matplotlib and
Debian's /usr/bin/python3 has it (python3-matplotlib, which scripts/setup installs), the script
runs again under /usr/bin/python3; otherwise it stops with a message saying which Python to use.
"""
import os
import subprocess
import sys

# SWARMANOID_PLOT_PYTHON names another Python to try (the tests use it).
DEBIAN_PYTHON = os.environ.get("SWARMANOID_PLOT_PYTHON", "/usr/bin/python3")


def has_matplotlib(python):
    try:
        return subprocess.run([python, "-c", "import matplotlib"], stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL).returncode == 0
    except OSError:
        return False


def ensure_matplotlib():
    try:
        import matplotlib  # noqa: F401
        return
    except ImportError:
        pass
    script = os.path.basename(sys.argv[0])
    # Once only: the Python run again must find matplotlib itself.
    if not os.environ.get("SWARMANOID_PLOT_REEXEC") and has_matplotlib(DEBIAN_PYTHON):
        os.environ["SWARMANOID_PLOT_REEXEC"] = "1"
        os.execv(DEBIAN_PYTHON, [DEBIAN_PYTHON, os.path.abspath(sys.argv[0])] + sys.argv[1:])
    sys.stderr.write(
        f"{script}: this Python ({sys.executable or 'python3'}) has no matplotlib, nor has "
        f"{DEBIAN_PYTHON}; install Debian's python3-matplotlib (scripts/setup does) and run "
        f"{DEBIAN_PYTHON} scripts/{script}, or use a Python that has matplotlib\n")
    sys.exit(1)
