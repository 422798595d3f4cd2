"""The vectorised environment: the whole swarm in one call per tick, Gymnasium's API shape.

    env = sw.Env("experiments/python/phototaxis.xml", reward=lambda sim: ...)
    obs, info = env.reset(seed=1)                  # (robots, observation columns) float64
    obs, reward, terminated, truncated, info = env.step(actions)   # (robots, action columns)

The robots it drives run <python_batch_controller>; their observations are the flat readings of
the sensors in that controller's <sensors> (in the XML's order: env.observation_columns), their
actions the columns of its <actuators> (differential_steering: left, right in cm/s; leds: r, g,
b). Observations are read after the sense phase of the tick the actions will act in, so the
actions of step() answer exactly the observations returned before (Simulation.Sense).

Gymnasium is not needed; when it is importable the environment is registered with it as
"swarmanoid/Env-v0" and its spaces are gymnasium.spaces.Box.
"""
import numpy as np

from . import _swarmanoid


class Box:
    """Bounds and shape of an array, as gymnasium.spaces.Box (used when Gymnasium is absent)."""

    def __init__(self, low, high, shape, dtype=np.float64):
        self.low = np.full(shape, low, dtype=dtype)
        self.high = np.full(shape, high, dtype=dtype)
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def sample(self, rng=None):
        rng = rng or np.random.default_rng()
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        return rng.uniform(low, high).astype(self.dtype)

    def __repr__(self):
        return f"Box({self.shape}, {self.dtype})"


def _box(low, high, shape):
    try:
        import gymnasium
        return gymnasium.spaces.Box(low=low, high=high, shape=shape, dtype=np.float64)
    except ImportError:
        return Box(low, high, shape)


class Env:
    """A vectorised environment over one experiment.

    reward: a function reward(sim) -> float or per-robot array, called after each tick; or
    "loop_functions:NAME" for the loop functions' result NAME (C++); default 0.
    terminated: a function terminated(sim) -> bool; default: the loop functions say the
    experiment is over. truncated: the experiment's length is reached.
    Other keywords are the Simulation's (seed, threads, set, out...).
    """

    metadata = {"render_modes": []}

    def __init__(self, experiment=None, *, xml=None, reward=None, terminated=None, max_speed=30.0, **options):
        from . import Simulation
        if (experiment is None) == (xml is None):
            raise TypeError("Env needs an experiment file or xml=, not both")
        self.sim = Simulation.from_string(xml, **options) if xml is not None else Simulation(experiment, **options)
        ids, obs_columns, action_columns = self.sim._core.batch_bind()
        self.robot_ids = list(ids)
        self.observation_columns = list(obs_columns)
        self.action_columns = list(action_columns)
        self.num_robots = len(self.robot_ids)
        self._action_shape = (self.num_robots, len(self.action_columns))
        self.observation_space = _box(-np.inf, np.inf, (self.num_robots, len(self.observation_columns)))
        low = [-max_speed if c.startswith("differential_steering/") else 0.0 for c in self.action_columns]
        high = [max_speed if c.startswith("differential_steering/") else 255.0 for c in self.action_columns]
        self.action_space = _box(np.tile(low, (self.num_robots, 1)), np.tile(high, (self.num_robots, 1)),
                                 self._action_shape)
        if isinstance(reward, str):
            if not reward.startswith("loop_functions:"):
                raise ValueError(f"reward must be a function or 'loop_functions:NAME', not {reward!r}")
            name = reward.split(":", 1)[1]

            def from_loop_functions(sim, name=name):
                results = sim.results()
                if name not in results:
                    raise KeyError(f"the loop functions report no result '{name}' (they report: "
                                   f"{', '.join(results) or 'none'})")
                return results[name]
            reward = from_loop_functions
        self._reward = reward
        self._terminated = terminated
        self._obs = None

    def _check_actions(self, actions):
        a = np.asarray(actions)
        if a.dtype.kind not in "fiu":
            raise TypeError(f"actions must be real numbers (float or int), not dtype {a.dtype}")
        if a.shape != self._action_shape:
            raise ValueError(f"expected actions of shape {self._action_shape} (robots, "
                             f"{', '.join(self.action_columns)}), found {a.shape}")
        a = np.ascontiguousarray(a, dtype=np.float64)
        if not np.all(np.isfinite(a)):
            row = int(np.argwhere(~np.isfinite(a))[0][0])
            raise ValueError(f"actions of robot '{self.robot_ids[row]}' (row {row}) are not finite: {a[row]}")
        return a

    def reset(self, *, seed=None, options=None):
        """Tick 0 (with `seed`), then the first tick's observations: (obs, info)."""
        self.sim.reset(seed)
        self._obs = self.sim._core.batch_observe()
        return self._obs, {"tick": 0, "seed": self.sim.seed}

    def step(self, actions):
        """One tick with `actions`: (obs, reward, terminated, truncated, info)."""
        if self._obs is None:
            raise _swarmanoid.LogicError("Env.step before Env.reset")
        a = self._check_actions(actions)
        obs, finished = self.sim._core.batch_step(a)
        self._obs = obs
        reward = self._reward(self.sim) if self._reward else 0.0
        terminated = bool(self._terminated(self.sim)) if self._terminated else False
        truncated = False
        if finished and not terminated:
            # The length, or the loop functions' say-so.
            max_ticks = self.sim.info["max_ticks"]
            if max_ticks and self.sim.tick >= max_ticks:
                truncated = True
            else:
                terminated = True
        if terminated or truncated:
            self._obs = None  # the next step needs a reset
        return obs, reward, terminated, truncated, {"tick": self.sim.tick}

    def close(self):
        self.sim.close()


try:  # Gymnasium's registry, when it is there
    import gymnasium as _gymnasium
    if "swarmanoid/Env-v0" not in _gymnasium.registry:
        _gymnasium.register(id="swarmanoid/Env-v0", entry_point="swarmanoid.env:Env")
except ImportError:
    pass
