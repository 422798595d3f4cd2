"""Shared fixtures of the Python module's tests (run by ctest: tests/CMakeLists.txt sets
PYTHONPATH to the built package, SWARMANOID_CLI, SWARMANOID_SOURCE_DIR and the plugin path)."""
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("SWARMANOID_SOURCE_DIR", Path(__file__).resolve().parents[2]))
EXPERIMENTS = SOURCE / "experiments"
CLI = os.environ.get("SWARMANOID_CLI", str(SOURCE / "build" / "bin" / "swarmanoid"))


def experiment(name):
    return str(EXPERIMENTS / name)


def cli(*args, cwd=None):
    """Runs the swarmanoid command; (exit status, stdout + stderr)."""
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, cwd=cwd)
    return done.returncode, done.stdout + done.stderr


# A small experiment with the test plugins' constant-wheels controller and a hand-placed robot.
WHEELS_XML = """<swarmanoid-configuration>
  <framework><system threads="1"/><experiment length="{length}" ticks_per_second="10" random_seed="1"/></framework>
  <controllers>
    {controller}
  </controllers>
  <arena size="4,4,1" center="0,0,0.5">
    <distribute>
      <position method="uniform" min="-1.5,-1.5,0" max="1.5,1.5,0"/>
      <orientation method="uniform" min="0,0,0" max="360,0,0"/>
      <entity quantity="{robots}" max_trials="100"><foot-bot id="fb"><controller config="c"/></foot-bot></entity>
    </distribute>
  </arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
</swarmanoid-configuration>
"""

DEVICES = """<actuators><differential_steering implementation="default"/></actuators>
    <sensors><footbot_proximity implementation="default"/></sensors>"""


def wheels_xml(kind="cpp", robots=5, length=10, left=5, right=3):
    if kind == "cpp":
        controller = (f'<test_wheels_controller id="c" library="libtest_controllers">{DEVICES}'
                      f'<params left="{left}" right="{right}"/></test_wheels_controller>')
    elif kind == "batch":
        controller = f'<python_batch_controller id="c">{DEVICES}</python_batch_controller>'
    else:
        controller = f'<python_controller id="c">{DEVICES}<params left="{left}" right="{right}"/></python_controller>'
    return WHEELS_XML.format(controller=controller, robots=robots, length=length)


@pytest.fixture
def out(tmp_path):
    return tmp_path / "out"
