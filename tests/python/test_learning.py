"""The learning-loop example (experiments/python/learn_phototaxis.py) improves its reward."""
import importlib.util

from conftest import EXPERIMENTS


def test_the_cross_entropy_method_brings_the_swarm_closer_to_the_light(monkeypatch, tmp_path):
    monkeypatch.setenv("SWARMANOID_EXAMPLE_OUT", str(tmp_path))
    spec = importlib.util.spec_from_file_location("learn_phototaxis", EXPERIMENTS / "python" / "learn_phototaxis.py")
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    history = example.learn(iterations=3, population=8, log=lambda line: None)
    # Minus the mean distance to the light (m) on held-out seeds: the robots start ~2.3 m away.
    assert history[-1] > history[0] + 0.3, history
