"""Bad input from Python: each a Python exception carrying the command line's message."""
import numpy as np
import pytest

import swarmanoid as sw
from conftest import cli, experiment, wheels_xml

BAD_ATTRIBUTE = """<swarmanoid-configuration>
  <framework><experiment length="1" ticks_per_second="10"/></framework>
  <controllers/>
  <arena size="4,4,1" center="0,0,0.5">
    <cylinder id="c" radious="0.2" height="0.5" movable="false"><body position="1,1,0"/></cylinder>
  </arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
</swarmanoid-configuration>
"""


def test_a_missing_file(tmp_path):
    missing = tmp_path / "nowhere.xml"
    with pytest.raises(sw.InputError) as error:
        sw.Simulation(missing)
    assert str(error.value) == f"{missing}: cannot read the experiment file"
    status, text = cli("run", missing)
    assert status == 1 and str(error.value) in text


def test_an_xml_error_names_file_line_element_attribute_as_the_command_line(tmp_path):
    path = tmp_path / "bad.xml"
    path.write_text(BAD_ATTRIBUTE)
    with pytest.raises(sw.ConfigError) as error:
        sw.Simulation(path, out=tmp_path / "out")
    e = error.value
    assert isinstance(e, sw.InputError) and isinstance(e, sw.Error)
    assert (e.file, e.line, e.element, e.attribute) == (str(path), 5, "cylinder", "radious")
    assert "did you mean `radius`" in str(e) or "did you mean 'radius'" in str(e) or "radius" in str(e)
    status, text = cli("run", path, "--out", tmp_path / "out")
    assert status == 1 and str(e) in text


def test_malformed_xml_from_a_string():
    with pytest.raises(sw.ConfigError) as error:
        sw.Simulation.from_string("<swarmanoid-configuration><framework>", name="mine.xml")
    assert str(error.value).startswith("mine.xml:1")


def test_a_bad_override():
    with pytest.raises(sw.InputError, match=r"--set arena/nothing/@x=1: .*no element matches 'nothing'"):
        sw.Simulation(experiment("diffusion.xml"), set={"arena/nothing/@x": 1})


def test_unknown_robot_and_sensor(tmp_path):
    sim = sw.Simulation(experiment("diffusion.xml"), out=tmp_path)
    with pytest.raises(KeyError, match="no robot 'fb99'"):
        sim.robot("fb99")
    with pytest.raises(KeyError, match="'c1' is a cylinder, not a robot"):
        sim.robot("c1")
    with pytest.raises(KeyError, match=r"robot 'fb3' has no sensor <camera> \(it has: footbot_proximity\)"):
        sim.robot("fb3").sensors["camera"]


def test_actions_of_the_wrong_shape_or_dtype(tmp_path):
    env = sw.Env(xml=wheels_xml("batch", robots=4), out=tmp_path)
    env.reset(seed=1)
    with pytest.raises(ValueError, match=r"expected actions of shape \(4, 2\) \(robots, differential_steering/left, "
                                         r"differential_steering/right\), found \(4, 3\)"):
        env.step(np.zeros((4, 3)))
    with pytest.raises(ValueError, match=r"found \(2,\)"):
        env.step(np.zeros(2))
    with pytest.raises(TypeError, match="actions must be real numbers .* not dtype <U1"):
        env.step(np.full((4, 2), "a"))
    with pytest.raises(TypeError, match="not dtype object"):
        env.step(np.array([[None, 1]] * 4, dtype=object))
    bad = np.zeros((4, 2))
    bad[2, 1] = np.nan
    with pytest.raises(ValueError, match="actions of robot 'fb2' \\(row 2\\) are not finite"):
        env.step(bad)
    # Integers are numbers; the environment is still usable after the refusals.
    obs, reward, terminated, truncated, info = env.step(np.ones((4, 2), dtype=np.int32))
    assert info["tick"] == 1


def test_a_python_controller_that_throws_raises_with_the_tick_and_the_robot(tmp_path):
    class Faulty(sw.Controller):
        def step(self, robot):
            if robot.tick == 3 and robot.id == "fb1":
                raise ZeroDivisionError("no speed today")
            robot.set_wheels(1, 1)

    sim = sw.Simulation.from_string(wheels_xml("python", robots=3), controllers={"c": Faulty}, out=tmp_path)
    with pytest.raises(sw.InputError) as error:
        sim.step(10)
    assert "tick 3, robot fb1 (controller 'c'), control step: ZeroDivisionError: no speed today" in str(error.value)
    assert sim.tick == 3


def test_a_python_controller_without_its_class(tmp_path):
    with pytest.raises(sw.ConfigError, match=r"<python_controller id=\"c\"> needs its class from Python: "
                                             r"swarmanoid.Simulation\(..., controllers=\{'c': MyController\}\)"):
        sw.Simulation.from_string(wheels_xml("python", robots=1), out=tmp_path)


def test_a_simulation_is_not_used_from_inside_its_own_step(tmp_path):
    holder = {}

    class Curious(sw.Controller):
        def step(self, robot):
            holder["sim"].poses()

    sim = sw.Simulation.from_string(wheels_xml("python", robots=1), controllers={"c": Curious}, out=tmp_path)
    holder["sim"] = sim
    with pytest.raises(sw.InputError, match="cannot be used from inside its own step"):
        sim.step()


def test_the_environment_needs_batch_robots(tmp_path):
    with pytest.raises(ValueError, match="no robot runs <python_batch_controller>"):
        sw.Env(experiment("diffusion.xml"), out=tmp_path)
