"""The examples of experiments/python/ run (briefly)."""
import subprocess
import sys

from conftest import EXPERIMENTS


def run_example(name, *args, tmp_path):
    import os
    env = dict(os.environ, SWARMANOID_EXAMPLE_OUT=str(tmp_path))
    done = subprocess.run([sys.executable, str(EXPERIMENTS / "python" / name), *args], capture_output=True,
                          text=True, env=env, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_the_gymnasium_style_example(tmp_path):
    out = run_example("gym_phototaxis.py", "--episodes", "1", tmp_path=tmp_path)
    assert "episode 0" in out and "150 ticks" in out


def test_the_sweep_example(tmp_path):
    out = run_example("sweep.py", "--sizes", "5", "10", "--seeds", "2", "--ticks", "20", tmp_path=tmp_path)
    assert "robots" in out
