"""sw.batch: the command line's batch runner from Python, results as a list of dicts.

    rows = sw.batch("experiments/diffusion.xml", runs=8, out="sweep", set={...}, ticks=100)
    df = sw.batch(..., as_frame=True)      # a pandas DataFrame, when pandas is installed

It runs `swarmanoid batch` (one process per run, resumable, atomic results; --slurm with
slurm=True) and reads DIR/summary.csv.
"""
import csv
import os
import shutil
import subprocess
from pathlib import Path

from ._swarmanoid import InputError


def _executable():
    """The swarmanoid command beside this package (build tree or install), else on PATH."""
    if os.environ.get("SWARMANOID_CLI"):
        return os.environ["SWARMANOID_CLI"]
    here = Path(__file__).resolve().parent
    for candidate in (here.parent.parent / "bin" / "swarmanoid", here.parents[3] / "bin" / "swarmanoid"
                      if len(here.parents) > 3 else None):
        if candidate is not None and candidate.is_file() and os.access(candidate, os.X_OK):
            return str(candidate)
    found = shutil.which("swarmanoid")
    if not found:
        raise FileNotFoundError("the swarmanoid command was not found beside the module nor on PATH "
                                "(set SWARMANOID_CLI)")
    return found


def _number(text):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def batch(experiment, *, runs, out, jobs=None, seed_base=None, ticks=None, threads=None, set=None,
          timeout=None, retry_failed=False, slurm=False, wait=True, allow_output_anywhere=False,
          as_frame=False, check=True):
    """Runs `runs` runs of `experiment` into the folder `out` (as `swarmanoid batch`) and returns
    one dict per run from DIR/summary.csv (numbers as int or float). With check, a batch whose
    runs failed raises InputError with the command's message (the rows are on the exception's
    `rows`)."""
    from . import _overrides
    command = [_executable(), "batch", str(experiment), "--runs", str(runs), "--out", str(out)]
    for flag, value in (("--jobs", jobs), ("--seed-base", seed_base), ("--ticks", ticks), ("--threads", threads),
                        ("--timeout", timeout)):
        if value is not None:
            command += [flag, str(value)]
    for assignment in _overrides(set):
        command += ["--set", assignment]
    if retry_failed:
        command.append("--retry-failed")
    if allow_output_anywhere:
        command.append("--allow-output-anywhere")
    if slurm:
        command.append("--slurm")
        if wait:
            command.append("--wait")
    done = subprocess.run(command, capture_output=True, text=True)
    summary = Path(out) / "summary.csv"
    rows = []
    if summary.is_file():
        with open(summary, newline="") as f:
            rows = [{k: _number(v) for k, v in row.items()} for row in csv.DictReader(f)]
    if check and done.returncode != 0:
        error = InputError((done.stderr or done.stdout).strip() or f"swarmanoid batch exited with {done.returncode}")
        error.rows = rows
        raise error
    if as_frame:
        import pandas
        return pandas.DataFrame(rows)
    return rows
