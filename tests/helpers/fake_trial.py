"""A fake trial function for the experiments tests (a fixture, not a simulator).

``fake_trial_record(spec)`` is a deterministic function of the spec's seed and sizes with
the same columns as a real record (``rush`` gives no order: its attack share is
undefined). ``GUTREE_FAKE_DELAY`` (seconds) makes each trial sleep, so a subprocess can be
killed in the middle of a run. Selected in subprocesses with
``GUTREE_TRIAL_FN=helpers.fake_trial:fake_trial_record``.
"""

from __future__ import annotations

import os
import time
from typing import Any

import numpy as np

from gutree.experiments.spec import TrialSpec
from gutree.experiments.trial import make_record

FAKE_PATH = "helpers.fake_trial:fake_trial_record"


def fake_env(delay: str) -> dict[str, str]:
    """The environment of a subprocess that runs the fake trials, each sleeping ``delay`` s."""
    env = dict(os.environ)
    env["GUTREE_TRIAL_FN"] = FAKE_PATH
    env["GUTREE_FAKE_DELAY"] = delay
    tests = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env["PYTHONPATH"] = os.pathsep.join([tests, env.get("PYTHONPATH", "")])
    return env


# Win probability per policy in the fake world (FC strong, NC weak) and info model.
_POLICY_EDGE = {"gut-nc": -0.3, "qmix-greedy": -0.1, "gut-pc": 0.0, "gut-fc": 0.3}
_INFO_EDGE = {"complete": 0.2, "linear": 0.1, "poly": -0.2, "learned": 0.0}


def fake_trial_record(spec: TrialSpec) -> dict[str, Any]:
    """A record drawn from ``default_rng(spec.seed)``; ``never-wins`` policy never wins."""
    delay = float(os.environ.get("GUTREE_FAKE_DELAY", "0"))
    if delay:
        time.sleep(delay)
    rng = np.random.default_rng(spec.seed)
    strength = (spec.explorers - spec.aliens) / 10.0
    strength += _POLICY_EDGE.get(spec.policy, 0.0) + _INFO_EDGE.get(spec.info, 0.0)
    strength -= 0.3 * spec.mountains
    p_win = 1.0 / (1.0 + np.exp(-3.0 * strength))
    won = bool(rng.random() < p_win) and spec.policy != "never-wins"
    killed = int(rng.integers(0, spec.aliens + 1))
    lost = int(rng.integers(0, spec.explorers + 1))
    metrics = {
        "won": won,
        "steps": int(rng.integers(100, 5000)),
        "timed_out": False,
        "explorer_energy_spent": float(rng.uniform(500, 1500) * (1 + spec.mountains)),
        "alien_energy_spent": float(rng.uniform(100, 500)),
        "explorer_hp_spent": float(rng.uniform(0, 100 * spec.explorers) * (1 + spec.mountains)),
        "alien_hp_spent": float(rng.uniform(0, 100 * spec.aliens)),
        "explorers_lost": lost,
        "aliens_killed": killed,
        "decisions": int(rng.integers(1, 50)),
        "communication_rounds": int(rng.integers(0, 500)),
        "attack_orders": 0 if spec.policy == "rush" else int(rng.integers(0, 100)),
        "defend_orders": 0 if spec.policy == "rush" else int(rng.integers(0, 100)),
        "policy": "ignored-by-record",
    }
    return make_record(spec, metrics)
