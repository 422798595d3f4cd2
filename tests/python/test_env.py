"""swarmanoid.Env (the vectorised path) and per-robot Python controllers: the same robots as the
C++ controller, Gymnasium's API shape."""
import numpy as np
import pytest

import swarmanoid as sw
from conftest import wheels_xml


def trajectory(sim, ticks):
    out = []
    for _ in range(ticks):
        sim.step()
        out.append(sim.poses().tobytes())
    return out


def test_the_vectorised_step_moves_the_robots_as_the_cpp_controller(tmp_path):
    # 1 s: 10 ticks.
    cpp = sw.Simulation.from_string(wheels_xml("cpp", robots=6, left=5, right=3, length=1), out=tmp_path / "cpp")
    expected = trajectory(cpp, 10)
    env = sw.Env(xml=wheels_xml("batch", robots=6, length=1), out=tmp_path / "env")
    obs, info = env.reset(seed=1)
    assert info == {"tick": 0, "seed": 1}
    actions = np.tile([5.0, 3.0], (6, 1))
    got = []
    for t in range(10):
        obs, reward, terminated, truncated, info = env.step(actions)
        got.append(env.sim.poses().tobytes())
        assert info["tick"] == t + 1
        assert truncated == (t == 9) and not terminated
    assert got == expected


def test_observations_are_the_readings_the_actions_answer(tmp_path):
    env = sw.Env(xml=wheels_xml("batch", robots=8), out=tmp_path)
    assert env.observation_columns[:2] == ["footbot_proximity/proximity0", "footbot_proximity/proximity1"]
    assert env.action_columns == ["differential_steering/left", "differential_steering/right"]
    assert env.observation_space.shape == (8, 24) and env.action_space.shape == (8, 2)
    obs, _ = env.reset(seed=3)
    assert obs.shape == (8, 24) and obs.dtype == np.float64
    for _ in range(5):
        for i, robot_id in enumerate(env.robot_ids):
            np.testing.assert_array_equal(obs[i], env.sim.robot(robot_id).sensors["footbot_proximity"])
        obs, *_ = env.step(np.full((8, 2), 20.0))


def test_reset_with_a_seed_replays_the_episode(tmp_path):
    env = sw.Env(xml=wheels_xml("batch", robots=8, length=30), out=tmp_path)
    rng = np.random.default_rng(0)
    plan = rng.uniform(-10, 10, (30, 8, 2))

    def episode(seed):
        obs, _ = env.reset(seed=seed)
        seen = [obs.tobytes() + env.sim.poses().tobytes()]
        for a in plan:
            obs, *_ = env.step(a)
            seen.append(obs.tobytes() + env.sim.poses().tobytes())
        return seen

    first = episode(4)
    assert episode(4) == first
    assert episode(6) != first


def test_reward_and_termination_from_python(tmp_path):
    def spread(sim):
        p = sim.poses()
        return float(np.std(p["x"]))

    env = sw.Env(xml=wheels_xml("batch", robots=4, length=100), out=tmp_path, reward=spread,
                 terminated=lambda sim: sim.tick >= 3)
    env.reset(seed=2)
    results = [env.step(np.zeros((4, 2))) for _ in range(3)]
    assert [r[2] for r in results] == [False, False, True]
    assert results[0][1] == pytest.approx(spread(env.sim))
    with pytest.raises(sw.LogicError, match="before Env.reset"):
        env.step(np.zeros((4, 2)))


def test_a_python_controller_per_robot_moves_the_robots_as_the_cpp_controller(tmp_path):
    class Wheels(sw.Controller):
        def init(self, robot, params):
            self.left, self.right = float(params["left"]), float(params["right"])

        def step(self, robot):
            assert robot.sensors["footbot_proximity"].shape == (24,)
            robot.set_wheels(self.left, self.right)

    cpp = sw.Simulation.from_string(wheels_xml("cpp", robots=5, left=4, right=-2), out=tmp_path / "cpp")
    py = sw.Simulation.from_string(wheels_xml("python", robots=5, left=4, right=-2), controllers={"c": Wheels},
                                   out=tmp_path / "py", threads=2)
    assert trajectory(py, 8) == trajectory(cpp, 8)
    # A reset makes the controllers again.
    py.reset(seed=1)
    cpp.reset(seed=1)
    assert trajectory(py, 3) == trajectory(cpp, 3)
