"""Records of a run from Python: the loop functions' results, FSM populations and the text
output's data as numpy arrays and plain dicts (pandas only when it is there)."""
import csv
import importlib.util
from collections import Counter

import numpy as np
import pytest

import swarmanoid as sw
from conftest import EXPERIMENTS, experiment, wheels_xml

TEXT = ('<visualization><text file="poses.csv" states_file="states.csv"/></visualization>\n'
        '</swarmanoid-configuration>')


def assembly(out, ticks=150, seed=2):
    """The phat-bot assembly (8 foot-bots, 1 hand-bot, loop functions, FSMs) with the text output."""
    xml = open(experiment("assembly.xml")).read().replace("</swarmanoid-configuration>", TEXT)
    return sw.Simulation.from_string(xml, name="assembly.xml", seed=seed, ticks=ticks, out=out)


def replay(changes, robots_of_entry):
    """FSM populations from the state changes alone: each robot in its last state; one that has
    not changed yet in the start state its controller entry's first change showed."""
    last, start, machines = {}, {}, {}
    for tick, robot, machine, old, new, _ in changes:
        entry = robots_of_entry[robot]
        start.setdefault((machine, entry), old)
        machines.setdefault(machine, set()).add(entry)
        last[(machine, robot)] = new
    out = {}
    for machine, entries in machines.items():
        counts = Counter()
        for robot, entry in robots_of_entry.items():
            if entry in entries:
                counts[last.get((machine, robot), start.get((machine, entry)))] += 1
        out[machine] = dict(counts)
    return out


def test_the_documented_snippet_runs_as_written(tmp_path, monkeypatch):
    # docs/python.md, "Records" (its block is a fragment of this test).
    monkeypatch.chdir(tmp_path)
    (tmp_path / "experiments").symlink_to(EXPERIMENTS)
    sim = sw.Simulation("experiments/assembly.xml", seed=2)
    sim.record(leds=True)            # from this tick on, every tick (period=1)
    results = sim.run()              # the loop functions' results at the end, a dict
    sim.fsm_populations()            # {machine: {state: robots}} now
    h = sim.history()                # one row per recorded tick, as numpy arrays
    h["x"][-1], h["results"]["assembled"], h["fsm"]
    tables = sim.history(form="table")      # the text output's layout, plain dicts of columns
    assert h["results"]["assembled"][-1] == results["assembled"]
    assert len(tables["poses"]["x"]) == len(h["tick"]) * len(sim.ids)


def test_the_record_is_the_text_outputs_data_with_results_and_fsm_populations(tmp_path):
    sim = assembly(tmp_path / "out")
    sim.record(leds=True)
    results = sim.run()
    assert sim.finished
    h = sim.history()
    t = len(h["tick"])
    assert list(h["tick"]) == list(range(t)) and t == sim.tick + 1  # tick 0 too
    assert h["x"].shape == (t, len(sim.ids)) and h["x"].dtype == np.float64

    # The poses and LEDs, value for value as the text output wrote them.
    table = sim.history(form="table")
    with open(tmp_path / "out" / "poses.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    poses = table["poses"]
    assert len(rows) == len(poses["tick"]) == t * len(sim.ids)
    assert [int(r["tick"]) for r in rows] == poses["tick"].tolist()
    assert [r["id"] for r in rows] == poses["id"].tolist()
    assert [r["type"] for r in rows] == poses["type"].tolist()
    for name in ("x", "y", "z", "yaw"):
        assert [float(r[name]) for r in rows] == poses[name].tolist(), name
    assert [r["leds"] for r in rows] == poses["leds"].tolist()
    assert any(r["leds"] for r in rows)

    # Every FSM state change, as the text output's states_file has them.
    with open(tmp_path / "out" / "states.csv", newline="") as f:
        states = [(int(r["tick"]), r["id"], r["machine"], r["from"], r["to"], r["label"]) for r in csv.DictReader(f)]
    assert len(states) >= 5
    c = table["state_changes"]
    assert list(zip(c["tick"].tolist(), c["id"], c["machine"], c["from"], c["to"], c["label"])) == states

    # The loop functions' results per tick; the last row is what run() returned.
    assert set(h["results"]) == set(results) and results
    for name, value in results.items():
        assert h["results"][name].shape == (t,)
        assert h["results"][name][-1] == value

    # FSM populations: the last row is fsm_populations(), which the changes alone give too.
    now = sim.fsm_populations()
    entry = {id_: ("hand-bot" if id_.startswith("hb") else "foot-bot") for id_ in sim.robot_ids}
    assert now == replay(states, entry)
    for machine, counts in now.items():
        robots = 1 if any(s[1].startswith("hb") and s[2] == machine for s in states) else 8
        assert sum(counts.values()) == robots, machine
        assert {s: int(h["fsm"][machine][s][-1]) for s in counts} == counts
    # ...and each row sums to the robots of its machine once the machine has appeared.
    for machine, columns in h["fsm"].items():
        total = sum(columns.values())
        assert set(total[total > 0].tolist()) <= {1, 8}


def test_a_period_reset_and_stop(tmp_path):
    sim = assembly(tmp_path / "out", ticks=0)
    sim.record(period=5, results=False, fsm=False)
    sim.step(12)
    h = sim.history()
    assert h["tick"].tolist() == [0, 5, 10]
    assert "results" not in h and "fsm" not in h and "leds" not in h
    np.testing.assert_array_equal(h["x"][-1], sim.history()["x"][-1])
    before = sim.fsm_populations()
    assert before
    # reset: the record starts again at tick 0, the FSM states are forgotten.
    sim.reset(seed=3)
    assert sim.fsm_populations() == {}
    assert sim.history()["tick"].tolist() == [0]
    sim.step(5)
    assert sim.history()["tick"].tolist() == [0, 5]
    sim.record(0)
    assert not sim.recording
    sim.step(5)
    assert sim.history()["tick"].tolist() == [0, 5]
    with pytest.raises(ValueError, match="period must be >= 0"):
        sim.record(-1)
    with pytest.raises(ValueError, match="form must be"):
        sim.history(form="pandas")


def test_fsm_populations_are_followed_without_a_record(tmp_path):
    a = assembly(tmp_path / "a", ticks=0)
    b = assembly(tmp_path / "b", ticks=0)
    b.record(period=1000)
    a.step(40)
    b.step(40)
    assert a.fsm_populations() == b.fsm_populations() != {}


def test_tables_as_data_frames_only_with_pandas(tmp_path):
    sim = assembly(tmp_path / "out", ticks=0)
    sim.record()
    sim.step(3)
    if importlib.util.find_spec("pandas") is None:
        with pytest.raises(ImportError, match="needs pandas.*form='table'"):
            sim.history(form="frame")
    else:
        frames = sim.history(form="frame")
        assert list(frames["poses"].columns) == ["tick", "id", "type", "x", "y", "z", "yaw"]
        assert len(frames["poses"]) == 4 * len(sim.ids)


def test_the_environment_records_its_ticks(tmp_path):
    env = sw.Env(xml=wheels_xml("batch", robots=3, length=0), out=tmp_path / "out")
    obs, _ = env.reset(seed=1)
    env.sim.record(period=2)
    for _ in range(4):
        obs, *_ = env.step(np.full((3, 2), 5.0))
    h = env.sim.history()
    # The environment's tick is half begun (sensed): the record holds whole ticks.
    assert h["tick"].tolist() == [0, 2, 4]
    np.testing.assert_array_equal(h["x"][-1], env.sim.poses()["x"])
