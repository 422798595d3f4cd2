"""The vectorised environment with a hand-written policy: a Braitenberg vehicle per robot.

    scripts/python experiments/python/gym_phototaxis.py [--episodes 3]

Each robot turns towards the brighter side of its light ring and away from obstacles on its
proximity ring; one numpy expression gives every robot's wheel speeds from every robot's
readings, once per tick (swarmanoid.Env: obs, reward, terminated, truncated, info).
"""
import argparse
import os

import numpy as np

import swarmanoid as sw

HERE = os.path.dirname(os.path.abspath(__file__))
LIGHT = np.array([1.5, 0.0])


def distance_to_light(sim):
    p = sim.poses()
    robots = p[p["type"] == "foot-bot"]
    return float(np.mean(np.hypot(robots["x"] - LIGHT[0], robots["y"] - LIGHT[1])))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=3)
    args = parser.parse_args(argv)
    env = sw.Env(os.path.join(HERE, "phototaxis.xml"), reward=lambda sim: -distance_to_light(sim),
                 out=os.environ.get("SWARMANOID_EXAMPLE_OUT"))
    light = np.array([c.startswith("footbot_light/") for c in env.observation_columns])
    proximity = np.array([c.startswith("footbot_proximity/") for c in env.observation_columns])
    # Sensors 0-11 look left of the front, 12-23 right of it.
    left = np.r_[np.ones(12), -np.ones(12)]
    for episode in range(args.episodes):
        obs, info = env.reset(seed=episode + 1)
        start = distance_to_light(env.sim)
        total = 0.0
        while True:
            turn = obs[:, light] @ left - 2.0 * (obs[:, proximity] @ left)
            actions = np.clip(np.stack([10 - 20 * turn, 10 + 20 * turn], axis=1), -15, 15)
            obs, reward, terminated, truncated, info = env.step(actions)
            total += reward
            if terminated or truncated:
                break
        print(f"episode {episode}: seed {episode + 1}, {info['tick']} ticks, mean distance to "
              f"the light {start:.2f} m -> {-reward:.2f} m")
    env.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
