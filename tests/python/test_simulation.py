"""swarmanoid.Simulation: load, step, read, reset, run; the same runs as the command line."""
import os
import resource
import threading
import time

import numpy as np
import pytest

import swarmanoid as sw
from conftest import EXPERIMENTS, cli, experiment, wheels_xml


def rss_kib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * (os.sysconf("SC_PAGE_SIZE") // 1024)


def test_the_documented_snippet_runs_as_written(tmp_path, monkeypatch):
    # From a folder holding experiments/, as in the documentation (outputs go to output/diffusion/).
    monkeypatch.chdir(tmp_path)
    (tmp_path / "experiments").symlink_to(EXPERIMENTS)
    sim = sw.Simulation("experiments/diffusion.xml", seed=3, threads=2,
                        set={"arena/distribute/entity/@quantity": 200})
    assert sim.step(100) == 100
    p = sim.poses()
    assert p.dtype.names == ("id", "type", "x", "y", "z", "yaw")
    assert len(p[p["type"] == "foot-bot"]) == 201
    proximity = sim.robot("fb3").sensors["footbot_proximity"]
    assert proximity.shape == (24,) and proximity.dtype == np.float64
    assert np.all((proximity >= 0) & (proximity <= 1))
    sim.reset(seed=4)
    assert sim.tick == 0 and sim.seed == 4
    assert sim.run() == {}  # no loop functions
    assert sim.tick == 600 and sim.finished
    assert (tmp_path / "output" / "diffusion" / "poses.csv").is_file()


def test_the_trajectory_is_the_command_lines_byte_for_byte(tmp_path):
    status, text = cli("run", experiment("diffusion.xml"), "--seed", 5, "--ticks", 50, "--out", tmp_path / "cli",
                       "--quiet")
    assert status == 0, text
    sim = sw.Simulation(experiment("diffusion.xml"), seed=5, ticks=50, out=tmp_path / "py")
    sim.run()
    expected = (tmp_path / "cli" / "poses.csv").read_bytes()
    assert len(expected) > 1000
    assert (tmp_path / "py" / "poses.csv").read_bytes() == expected


def test_from_string_is_the_file(tmp_path):
    path = experiment("diffusion.xml")
    a = sw.Simulation(path, seed=2, out=tmp_path / "a")
    b = sw.Simulation.from_string(open(path).read(), seed=2, out=tmp_path / "b")
    a.step(30)
    b.step(30)
    np.testing.assert_array_equal(a.poses(), b.poses())


def test_reset_then_n_ticks_is_a_fresh_load_100_times_with_flat_memory(tmp_path):
    path = experiment("diffusion.xml")
    fresh = sw.Simulation(path, seed=42, out=tmp_path / "fresh")
    fresh.step(20)
    expected = fresh.poses()
    fresh.close()

    sim = sw.Simulation(path, seed=7, out=tmp_path / "reset")
    sim.step(13)
    sizes = []
    for i in range(110):
        sim.reset(seed=42)
        assert sim.tick == 0
        sim.step(20)
        poses = sim.poses()
        # Exact floats, every time.
        assert poses.tobytes() == expected.tobytes(), f"reset {i}"
        if i in (10, 109):
            sizes.append(rss_kib())
    grown = sizes[1] - sizes[0]
    assert grown < 2048, f"the resident set grew by {grown} KiB over 100 resets"


def test_reset_draws_the_distributed_robots_again_and_keeps_the_placed_ones(tmp_path):
    sim = sw.Simulation(experiment("diffusion.xml"), seed=3, out=tmp_path)
    before = sim.poses()
    sim.reset(seed=4)
    after = sim.poses()
    fb0 = before["id"] == "fb0"
    assert after[fb0].tobytes() == before[fb0].tobytes()
    assert not np.array_equal(after["x"][before["id"] == "fb5"], before["x"][before["id"] == "fb5"])


def test_run_returns_the_loop_functions_results(tmp_path):
    sim = sw.Simulation(experiment("phatbot_push.xml"), ticks=20, out=tmp_path)
    results = sim.run()
    assert isinstance(results, dict) and results
    assert all(isinstance(v, float) for v in results.values())
    assert sim.finished
    # After the end, stepping says so; a reset starts again.
    with pytest.raises(ValueError, match="the run is over"):
        sim.step()
    sim.reset()
    assert sim.step(3) == 3


def test_robot_reads_pose_leds_and_controller(tmp_path):
    sim = sw.Simulation(experiment("diffusion.xml"), out=tmp_path)
    sim.step(2)
    r = sim.robot("fb0")
    assert r.type == "foot-bot" and r.controller == "controller 'fdc'"
    assert r.pose["id"] == "fb0"
    assert r.leds.shape[1] == 3 and r.leds.dtype == np.uint8
    assert list(r.sensors) == ["footbot_proximity"]
    assert set(r.actuators) == {"differential_steering", "leds"}


def test_several_python_threads_stepping_one_simulation_are_serialised(tmp_path):
    sim = sw.Simulation(experiment("diffusion.xml"), out=tmp_path, set={"framework/experiment/@length": 0})
    errors = []

    def work():
        try:
            for _ in range(20):
                sim.step(3)
                sim.poses()
        except Exception as e:  # pragma: no cover - the assertion below shows it
            errors.append(e)

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert sim.tick == 4 * 20 * 3


def test_the_gil_is_released_while_stepping(tmp_path):
    # The main thread runs Python while another thread is inside step(): it sees the ticks go by
    # and stops the step. If step() held the GIL, it would run its million ticks first.
    sim = sw.Simulation(experiment("diffusion.xml"), out=tmp_path, set={"framework/experiment/@length": 0})
    done = []
    t = threading.Thread(target=lambda: done.append(sim.step(1_000_000)))
    t.start()
    deadline = time.monotonic() + 60
    while sim.tick < 5 and time.monotonic() < deadline:
        time.sleep(0.001)
    assert sim.stepping
    sim.interrupt()
    t.join()
    assert 5 <= done[0] < 1_000_000


def test_profile_and_info(tmp_path):
    sim = sw.Simulation(experiment("diffusion.xml"), out=tmp_path, profile=True)
    sim.step(5)
    assert sim.profile()["sense"] > 0
    info = sim.info
    assert info["max_ticks"] == 600 and info["ticks_per_second"] == 10
    assert info["output_dir"] == str(tmp_path)


def test_a_cpp_controller_run_gives_its_wheels_trajectory(tmp_path):
    sim = sw.Simulation.from_string(wheels_xml("cpp"), out=tmp_path)
    start = sim.poses()
    sim.step(5)
    moved = np.hypot(sim.poses()["x"] - start["x"], sim.poses()["y"] - start["y"])
    assert np.all(moved > 0.015)  # 5 ticks at 3 and 5 cm/s


ARGOS3_XML = """<?xml version="1.0" ?>
<argos-configuration>
  <framework><system threads="0" /><experiment length="2" ticks_per_second="10" random_seed="4" /></framework>
  <controllers>
    <test_wheels_controller id="c" library="libtest_controllers">
      <actuators><differential_steering implementation="default" /></actuators>
      <params left="5" right="5" />
    </test_wheels_controller>
  </controllers>
  <arena size="2,2,1" center="0,0,0.5">
    <foot-bot id="fb0"><body position="0,0,0" orientation="0,0,0" /><controller config="c" /></foot-bot>
  </arena>
  <physics_engines><dynamics2d id="dyn2d" /></physics_engines>
  <visualization><qt-opengl /></visualization>
</argos-configuration>
"""


def test_an_argos3_file_is_translated_as_the_command_line_translates_it(tmp_path, monkeypatch):
    # ARGoS3's <dynamics2d> and <qt-opengl> are not swarmanoid's: only the translation makes the
    # file load, and the run is the command line's.
    (tmp_path / "x.argos").write_text(ARGOS3_XML)
    monkeypatch.chdir(tmp_path)
    sim = sw.Simulation("x.argos", out=tmp_path / "py")
    sim.run()
    assert sim.tick == 20
    x = sim.robot("fb0").pose["x"]
    assert x == pytest.approx(0.05 * 2.0, abs=1e-9)  # 5 cm/s for 2 s, straight ahead
    status, output = cli("argos3", "-c", "x.argos", "-z", "--out", tmp_path / "cli", cwd=tmp_path)
    assert status == 0, output
