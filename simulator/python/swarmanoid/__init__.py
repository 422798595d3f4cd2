"""swarmanoid from Python: load, step, reset, read and act through numpy (docs/python.md).

    import swarmanoid as sw
    sim = sw.Simulation("experiments/diffusion.xml", seed=3, threads=2,
                        set={"arena/distribute/entity/@quantity": 200})
    sim.step(100)                  # ticks; the GIL is released while they run
    p = sim.poses()                # numpy structured array: id, type, x, y, z, yaw
    sim.robot("fb3").sensors["footbot_proximity"]
    sim.reset(seed=4)              # tick 0, as a fresh load with that seed
    sim.run()                      # to the end: the loop functions' results as a dict

The simulation is the one the `swarmanoid` command drives (the same loading, the same errors,
the same output folder); errors are swarmanoid.Error and its subclasses, with the command
line's message.
"""
from collections.abc import Mapping

import numpy as np

from ._swarmanoid import ConfigError, Error, InputError, LogicError
from . import _swarmanoid

__all__ = ["Simulation", "Robot", "Controller", "Env", "batch", "Error", "InputError", "ConfigError",
           "LogicError", "POSE_DTYPE"]

# One row per entity, in the experiment's order.
POSE_DTYPE = np.dtype([("id", "U32"), ("type", "U16"), ("x", "f8"), ("y", "f8"), ("z", "f8"), ("yaw", "f8")])


def _overrides(settings):
    if settings is None:
        return []
    if isinstance(settings, Mapping):
        items = settings.items()
    else:
        items = settings
    out = []
    for key, value in items:
        if isinstance(value, bool):
            value = "true" if value else "false"
        out.append(f"{key}={value}")
    return out


class Simulation:
    """One experiment, loaded from a file (or from_string), at tick 0.

    seed, threads, ticks: as the command line's --seed, --threads, --ticks.
    set: {"path/@attribute": value} as --set PATH=VALUE (applied before loading).
    out: the run's output folder (--out; default output/NAME/ under the current folder), and
    allow_output_anywhere as --allow-output-anywhere.
    controllers: {"controller id": class} for <python_controller> entries (see Controller).
    """

    def __init__(self, path, *, seed=None, threads=None, ticks=None, set=None, out=None,
                 allow_output_anywhere=False, controllers=None, profile=False, _text=None, _name=None):
        self._core = _swarmanoid.Core(
            None if _text is not None else str(path), _text, _name or str(path), seed, threads, ticks,
            _overrides(set), None if out is None else str(out), allow_output_anywhere, dict(controllers or {}),
            profile)
        self._ids = list(self._core.ids)
        self._index = {id_: i for i, id_ in enumerate(self._ids)}
        self._robots = frozenset(self._ids[i] for i in self._core.robot_indices)
        self._pose_template = np.empty(len(self._ids), dtype=POSE_DTYPE)
        self._pose_template["id"] = self._ids
        self._pose_template["type"] = list(self._core.types)

    @classmethod
    def from_string(cls, xml, *, name="<string>", **options):
        """An experiment from its XML text; `name` stands for the file in messages."""
        return cls(None, _text=xml, _name=name, **options)

    # --- running ---
    def step(self, ticks=1):
        """Runs `ticks` ticks (fewer at the experiment's end); returns how many ran."""
        if ticks < 0:
            raise ValueError(f"ticks must be >= 0, not {ticks}")
        return self._core.step(int(ticks))

    def run(self):
        """Runs to the experiment's end, ends the run (outputs written) and returns the loop
        functions' results ({} without loop functions)."""
        return dict(self._core.run())

    def reset(self, seed=None):
        """Back to tick 0 with `seed` (default: the current one): the same state as a fresh load
        with that seed, without reading the file again."""
        self._core.reset(seed)

    def close(self):
        """Ends the run: outputs replace earlier ones if it reached its end, else they are kept
        as NAME.partial. Called when the simulation is dropped."""
        self._core.close()

    def interrupt(self):
        """Asks a step() or run() running in another thread to stop after the current tick."""
        self._core.interrupt()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    # --- reading ---
    @property
    def tick(self):
        """Ticks done since tick 0."""
        return self._core.tick

    @property
    def seed(self):
        return self._core.seed

    @property
    def finished(self):
        return self._core.finished

    @property
    def stepping(self):
        """True while a step() or run() is running (in any thread)."""
        return self._core.stepping

    @property
    def ids(self):
        """Every entity's id, in the experiment's order."""
        return list(self._ids)

    @property
    def robot_ids(self):
        return [self._ids[i] for i in self._core.robot_indices]

    @property
    def info(self):
        """The file, the length (max_ticks), ticks per second, threads, output folder..."""
        return dict(self._core.info())

    def poses(self):
        """Every entity's pose, one copy: a structured array of POSE_DTYPE (x, y, z in m; yaw in
        rad), in the experiment's order."""
        out = self._pose_template.copy()
        xyzyaw = self._core.poses()
        out["x"], out["y"], out["z"], out["yaw"] = xyzyaw.T
        return out

    def robot(self, robot_id):
        """The robot `robot_id` (KeyError when there is none)."""
        i = self._index.get(robot_id)
        if i is None:
            robots = self.robot_ids
            shown = ", ".join(robots[:8]) + (", ..." if len(robots) > 8 else "")
            raise KeyError(f"no robot '{robot_id}' in {self.info['file']} (robots: {shown or 'none'})")
        if robot_id not in self._robots:
            raise KeyError(f"'{robot_id}' is a {self._core.types[i]}, not a robot")
        return Robot(self, i)

    def results(self):
        """The loop functions' results now ({} without loop functions)."""
        return dict(self._core.results())

    def state_changes(self):
        """The last tick's FSM state changes: (robot id, machine, from, to, label) tuples."""
        return self._core.state_changes()

    def fsm_populations(self):
        """How many robots are in each state of each state machine now: {machine: {state:
        count}}, machines and states in the order they first appeared. A machine reports its
        changes only: a robot that has not changed state yet counts in its machine's start state
        (the state the first change of that machine by a robot of the same controller entry
        left); a machine appears once one of its robots has changed state."""
        out = {}
        for machine, state, count in self._core.fsm_populations():
            out.setdefault(machine, {})[state] = count
        return out

    # --- records ---
    def record(self, period=1, *, poses=True, leds=False, results=True, fsm=True):
        """Records the run from this tick on, every `period` ticks (this tick too when it is a
        multiple of `period`), in memory: what the text output writes (poses; LED colours with
        leds=True; every FSM state change), the loop functions' results and the FSM populations.
        Forgets an earlier record; reset() starts it again at tick 0; record(0) stops it.
        Memory: 32 bytes per entity per recorded tick for the poses, 3 per LED with leds=True."""
        period = int(period)
        if period < 0:
            raise ValueError(f"period must be >= 0 ticks, not {period}")
        self._core.record(period, bool(poses), bool(leds), bool(results), bool(fsm))

    @property
    def recording(self):
        return self._core.recording

    def history(self, form="arrays"):
        """The record (see record()), as copies.

        form="arrays": a dict of numpy arrays, one row per recorded tick:
            tick (T,); id, type (E,): the entities in the experiment's order;
            x, y, z, yaw (T, E) in m and rad; with leds=True, leds (T, E, L, 3) uint8 and
            led_count (E,) (the colours past an entity's count are 0);
            results {name: (T,)} (NaN where the loop functions did not report it);
            fsm {machine: {state: (T,) robots}};
            state_changes {tick, id, machine, from, to, label}: every change, each an array.
        form="table": plain dicts of equal-length numpy columns, one per table, in the text
            output's layout: poses (tick, id, type, x, y, z, yaw[, leds as "r:g:b|..."]),
            state_changes (tick, id, machine, from, to, label), results (tick, one column per
            name), fsm (tick, machine, state, robots).
        form="frame": the same tables as pandas DataFrames (pandas is needed for this form only).
        """
        if form not in ("arrays", "table", "frame"):
            raise ValueError(f"form must be 'arrays', 'table' or 'frame', not {form!r}")
        raw = self._core.history()
        ticks = raw["tick"].astype(np.int64)
        ids = np.array(self._ids)
        types = np.array(list(self._core.types))
        arrays = {"tick": ticks, "id": ids, "type": types}
        if "poses" in raw:
            poses = raw["poses"]
            for k, name in enumerate(("x", "y", "z", "yaw")):
                arrays[name] = np.ascontiguousarray(poses[:, :, k])
        if "leds" in raw:
            arrays["leds"] = raw["leds"]
            arrays["led_count"] = raw["led_count"].astype(np.int64)
        if "results" in raw:
            arrays["results"] = dict(raw["results"])
        if "fsm" in raw:
            arrays["fsm"] = {m: dict(states) for m, states in raw["fsm"].items()}
        c = raw["state_changes"]
        arrays["state_changes"] = {
            "tick": c["tick"].astype(np.int64),
            **{k: np.array(c[k], dtype=str) for k in ("id", "machine", "from", "to", "label")}}
        if form == "arrays":
            return arrays
        tables = _tables(arrays)
        if form == "table":
            return tables
        try:
            import pandas
        except ImportError:
            raise ImportError("history(form='frame') needs pandas, which is not installed; "
                              "form='table' gives the same tables as dicts of numpy arrays") from None
        return {name: pandas.DataFrame(table) for name, table in tables.items()}

    def profile(self):
        """Seconds spent in each phase so far (with profile=True)."""
        return dict(self._core.profile())

    def __repr__(self):
        info = self.info
        return f"<swarmanoid.Simulation {info['file']} tick {self.tick} seed {self.seed}>"


def _tables(a):
    """The long tables of a history's arrays (Simulation.history(form="table"))."""
    t, e = len(a["tick"]), len(a["id"])
    tables = {}
    poses = {"tick": np.repeat(a["tick"], e), "id": np.tile(a["id"], t), "type": np.tile(a["type"], t)}
    if "x" in a:
        for name in ("x", "y", "z", "yaw"):
            poses[name] = a[name].reshape(-1)
    if "leds" in a:
        # As the text output writes them: r:g:b per LED, separated by '|'; "" without LEDs.
        counts = a["led_count"]
        rings = []
        for row in a["leds"]:
            for i, ring in enumerate(row):
                rings.append("|".join(f"{r}:{g}:{b}" for r, g, b in ring[:counts[i]].tolist()))
        poses["leds"] = np.array(rings, dtype=str)
    tables["poses"] = poses
    tables["state_changes"] = dict(a["state_changes"])
    if "results" in a:
        tables["results"] = {"tick": a["tick"], **a["results"]}
    if "fsm" in a:
        columns = [(m, s, counts) for m, states in a["fsm"].items() for s, counts in states.items()]
        k = len(columns)
        tables["fsm"] = {
            "tick": np.repeat(a["tick"], k),
            "machine": np.array([m for m, _, _ in columns] * t, dtype=str),
            "state": np.array([s for _, s, _ in columns] * t, dtype=str),
            "robots": (np.stack([c for _, _, c in columns], axis=1).reshape(-1) if k
                       else np.zeros(0, dtype=np.int64)),
        }
    return tables


class _Sensors(Mapping):
    """A robot's sensors by name; each reading is a numpy array, read when asked."""

    def __init__(self, robot):
        self._robot = robot
        self._names = robot._sim._core.sensor_names(robot._index)

    def __getitem__(self, name):
        if name not in self._names:
            raise KeyError(f"robot '{self._robot.id}' has no sensor <{name}> (it has: "
                           f"{', '.join(self._names) or 'none'})")
        return self._robot._sim._core.sensor(self._robot._index, name)

    def __iter__(self):
        return iter(self._names)

    def __len__(self):
        return len(self._names)


class Robot:
    """One robot of a Simulation: its pose, sensors' readings, LEDs."""

    def __init__(self, sim, index):
        self._sim = sim
        self._index = index

    @property
    def id(self):
        return self._sim._ids[self._index]

    @property
    def type(self):
        return self._sim._core.types[self._index]

    @property
    def pose(self):
        return self._sim.poses()[self._index]

    @property
    def sensors(self):
        return _Sensors(self)

    @property
    def actuators(self):
        return list(self._sim._core.actuator_names(self._index))

    @property
    def leds(self):
        """The LED ring's colours, (n, 3) uint8."""
        return self._sim._core.leds(self._index)

    @property
    def controller(self):
        return self._sim._core.controller_label(self._index)

    def __repr__(self):
        return f"<swarmanoid.Robot {self.id} ({self.type})>"


class Controller:
    """A per-robot controller in Python, for <python_controller id="..."> entries:

        class Wanderer(sw.Controller):
            def init(self, robot, params):        # optional; params: the <params> attributes
                self.speed = float(params.get("speed", 5))
            def step(self, robot):                # every tick
                p = robot.sensors["footbot_proximity"]
                robot.set_wheels(self.speed, self.speed if p[:3].max() < 0.1 else -self.speed)

        sim = sw.Simulation("my.xml", controllers={"pc": Wanderer})

    `robot` has id, tick, sensors (a dict of numpy arrays), sensor(name), set_wheels(left,
    right) in cm/s, set_leds(r, g, b) and uniform(low, high) from the robot's random stream.
    It is the slow path (the GIL is taken once per robot per tick): see Env for the fast one.
    """

    def init(self, robot, params):
        pass

    def step(self, robot):
        raise NotImplementedError("a swarmanoid.Controller must define step(self, robot)")


from .env import Env  # noqa: E402
from .batch import batch  # noqa: E402
