"""The golden cases: whole trials, a trace and env rollouts, reduced to JSON-able values.

``python tests/golden/golden_cases.py`` rewrites ``golden.json`` from the current code. Do
that only in a commit that changes a rule or a fitted value on purpose, and say which and
why in the commit message (``docs/architecture.md``, "Golden records").
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import numpy as np

from gutree.domain.explore import ExploreConfig, run_trial, trace_trial
from gutree.domain.explore.env.parallel import parallel_env
from gutree.policies import make_alien_policy, make_explorer_policy

GOLDEN = Path(__file__).with_name("golden.json")

#: (explorer policy, alien policy, mountains, seed): the paper's 25v25 reference cell.
TRIAL_CASES: tuple[tuple[str, str, int, int], ...] = (
    ("nearest", "self", 0, 3),
    ("nearest", "self", 2, 4),
    ("gut-fc", "self", 0, 5),
    ("gut-fc", "self", 2, 6),
    ("gut-nc", "self", 0, 7),
    ("gut-nc", "qmix-greedy", 2, 8),
    ("qmix-greedy", "self", 0, 9),
    ("qmix-greedy", "self", 2, 10),
    ("rush", "self", 0, 13),
)
#: The same in the explore_v1 world (its rules on: docs/explore-domain.md); "name@info"
#: plays the policy with that information model.
V1_CASES: tuple[tuple[str, str, int, int], ...] = (
    ("gut-fc", "self", 0, 14),
    ("nearest", "self", 2, 15),
    ("gut-nc", "self", 0, 16),
    ("gut-pc", "self", 0, 17),
    ("gut-nc@linear", "self", 0, 18),
)
TRACE_CASE = ("gut-fc", "self", 2, 11)
ENV_STEPS = 50
#: The env rollouts by golden key: ``env`` is the env's first version, whose steps ended at
#: a learner's decision (``step_mode="until-decision"``, pinned before the default became
#: ``"fixed"``); ``env_fixed`` is the default, steps of exactly ``ticks_per_step`` ticks.
ENV_CASES: dict[str, str] = {"env": "until-decision", "env_fixed": "fixed"}


def _config(mountains: int, world: str = "explore_v0") -> ExploreConfig:
    fields = {"n_explorers": 25, "n_aliens": 25, "n_mountains": mountains}
    if world == "explore_v1":
        return ExploreConfig.explore_v1(**fields)
    return ExploreConfig.explore_v0(**fields)


def _explorer(name: str) -> Any:
    """A policy by name; ``"name@info"`` names its information model too."""
    policy, _, info = name.partition("@")
    return make_explorer_policy(policy, info or "complete")


def _sha(arrays: dict[str, np.ndarray]) -> str:
    h = hashlib.sha256()
    for key in sorted(arrays):
        a = np.ascontiguousarray(arrays[key])
        h.update(key.encode())
        h.update(str(a.dtype).encode())
        h.update(str(a.shape).encode())
        h.update(a.tobytes())
    return h.hexdigest()


def trial_key(case: tuple[str, str, int, int], world: str = "explore_v0") -> str:
    pol, alien, mountains, seed = case
    prefix = "" if world == "explore_v0" else f"{world}/"
    return f"{prefix}{pol}/{alien}/m{mountains}/s{seed}"


def trial_record(case: tuple[str, str, int, int], world: str = "explore_v0") -> dict[str, Any]:
    pol, alien, mountains, seed = case
    config = _config(mountains, world)
    return run_trial(config, _explorer(pol), make_alien_policy(alien), seed).to_record()


def trial_records() -> dict[str, dict[str, Any]]:
    cases = [(c, "explore_v0") for c in TRIAL_CASES] + [(c, "explore_v1") for c in V1_CASES]
    return {trial_key(c, w): trial_record(c, w) for c, w in cases}


def trace_record() -> dict[str, Any]:
    pol, alien, mountains, seed = TRACE_CASE
    result, trace = trace_trial(
        _config(mountains), _explorer(pol), make_alien_policy(alien), seed, trace_every=5
    )
    arrays = {
        name: np.asarray(value)
        for name, value in vars(trace).items()
        if isinstance(value, np.ndarray)
    }
    return {"result": result.to_record(), "sha256": _sha(arrays), "frames": trace.n_frames}


def env_record(step_mode: str = "until-decision") -> dict[str, Any]:
    env = parallel_env(learnable="both", config=_config(0), step_mode=step_mode)
    obs, _ = env.reset(seed=12)
    rng = np.random.default_rng(12)
    steps = [{"obs": _sha(obs), "state": _sha({"s": env.state()})}]
    for _ in range(ENV_STEPS):
        if not env.agents:
            break
        actions = {a: int(rng.integers(env.action_space(a).n)) for a in env.agents}
        obs, rewards, terms, truncs, _ = env.step(actions)
        steps.append(
            {
                "obs": _sha(obs),
                "state": _sha({"s": env.state()}),
                "rewards": rewards,
                "terminated": sorted(a for a, t in terms.items() if t),
                "truncated": sorted(a for a, t in truncs.items() if t),
            }
        )
    return {"steps": steps}


def compute() -> dict[str, Any]:
    envs = {key: env_record(mode) for key, mode in ENV_CASES.items()}
    return {"trials": trial_records(), "trace": trace_record(), **envs}


if __name__ == "__main__":
    GOLDEN.write_text(json.dumps(compute(), indent=1, sort_keys=True) + "\n")
    print(f"wrote {GOLDEN}")
