"""A short learning loop: the cross-entropy method over a linear policy for phototaxis.

Ten foot-bots (phototaxis.xml) share one policy: wheel speeds = W @ [light on the left, light on
the right, 1] (the sums of the light ring's two halves), clipped to +-15 cm/s: six parameters. Each candidate W is scored by one 15 s episode of the vectorised environment
(swarmanoid.Env, reset with the iteration's seed): the return is minus the robots' mean distance
to the light at the end. The elite candidates' mean and spread make the next population.

    scripts/python experiments/python/learn_phototaxis.py [--iterations N] [--population P]

prints, per iteration, the mean policy's return on held-out seeds; its test
(tests/python/test_learning.py) asserts that it improves.
"""
import argparse
import os
import sys
import time

import numpy as np

import swarmanoid as sw

HERE = os.path.dirname(os.path.abspath(__file__))
EXPERIMENT = os.path.join(HERE, "phototaxis.xml")
LIGHT = np.array([1.5, 0.0])
MAX_SPEED = 15.0  # cm/s


def make_env(**options):
    def mean_distance(sim):
        p = sim.poses()
        robots = p[p["type"] == "foot-bot"]
        return -float(np.mean(np.hypot(robots["x"] - LIGHT[0], robots["y"] - LIGHT[1])))
    return sw.Env(EXPERIMENT, reward=mean_distance, **options)


def features(env, obs):
    """(robots, 3): light on the left (sensors 0-11), on the right (12-23), and 1."""
    light = obs[:, [i for i, c in enumerate(env.observation_columns) if c.startswith("footbot_light/")]]
    return np.stack([light[:, :12].sum(axis=1), light[:, 12:].sum(axis=1), np.ones(len(obs))], axis=1)


def episode(env, weights, seed):
    """One episode with the policy `weights` (2 x 3); its final reward."""
    obs, _ = env.reset(seed=seed)
    while True:
        actions = np.clip(features(env, obs) @ weights.T, -MAX_SPEED, MAX_SPEED)
        obs, reward, terminated, truncated, _ = env.step(actions)
        if terminated or truncated:
            return reward


def learn(iterations=6, population=12, elite=3, seed=0, eval_seeds=(101, 102), log=print):
    """Runs the cross-entropy method; returns the held-out return of the mean policy before the
    first iteration and after each one."""
    env = make_env(out=os.environ.get("SWARMANOID_EXAMPLE_OUT"))
    shape = (2, 3)
    rng = np.random.default_rng(seed)
    mean = np.zeros(shape)
    spread = np.full(shape, 8.0)

    def held_out(w):
        return float(np.mean([episode(env, w, s) for s in eval_seeds]))

    history = [held_out(mean)]
    log(f"iteration 0: held-out return {history[0]:.3f} (mean distance to the light, m, negated)")
    for it in range(1, iterations + 1):
        candidates = mean + spread * rng.standard_normal((population,) + shape)
        scores = np.array([episode(env, w, seed=it) for w in candidates])
        best = candidates[np.argsort(scores)[-elite:]]
        mean = best.mean(axis=0)
        spread = best.std(axis=0) + 0.5
        history.append(held_out(mean))
        log(f"iteration {it}: best {scores.max():.3f}, held-out return of the mean {history[-1]:.3f}")
    env.close()
    return history


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--iterations", type=int, default=6)
    parser.add_argument("--population", type=int, default=12)
    args = parser.parse_args(argv)
    start = time.perf_counter()
    history = learn(args.iterations, args.population)
    print(f"{time.perf_counter() - start:.1f} s; return {history[0]:.3f} -> {history[-1]:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
