"""The golden cases: whole trials, traces and env rollouts, reduced to JSON-able values.

``tests/golden/golden.json`` holds the trial records and the traces; ``env_rollout.json``
one hash per step of each world's env rollout (so a failing rollout names its first
differing step). ``make golden`` (``PYTHONPATH=tests python -m helpers.golden``) rewrites
both from the current code; ``--add`` writes only the cases missing from them and leaves
every record already there as it is. Rewrite them only in a commit that changes a rule or
a fitted value on purpose, and say which and why in the commit message
(``docs/architecture.md``, "Golden records").
"""

from __future__ import annotations

import argparse
import hashlib
import json
from pathlib import Path
from typing import Any

import numpy as np

from gutree.domain.explore import ExploreConfig, run_trial, trace_trial
from gutree.domain.explore.env.parallel import parallel_env
from gutree.policies import make_alien_policy, make_explorer_policy

GOLDEN_DIR = Path(__file__).resolve().parents[1] / "golden"
GOLDEN = GOLDEN_DIR / "golden.json"
ENV_GOLDEN = GOLDEN_DIR / "env_rollout.json"

Case = tuple[str, str, int, int]
#: (explorer policy, alien policy, mountains, seed): the paper's 25v25 reference cell.
TRIAL_CASES: tuple[Case, ...] = (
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
V1_CASES: tuple[Case, ...] = (
    ("gut-fc", "self", 0, 14),
    ("nearest", "self", 2, 15),
    ("gut-nc", "self", 0, 16),
    ("gut-pc", "self", 0, 17),
    ("gut-nc@linear", "self", 0, 18),
)
#: The same in the explore_v2 world (its rules on and its frozen fit: docs/calibration.md).
V2_CASES: tuple[Case, ...] = (
    ("gut-fc", "self", 0, 21),
    ("qmix-greedy", "self", 0, 22),
    ("gut-nc", "self", 0, 23),
    ("gut-pc", "qmix-greedy", 2, 24),
    ("nearest", "self", 2, 25),
    ("gut-nc@poly", "self", 0, 26),
)
#: Every trial case with its world.
CASES: tuple[tuple[Case, str], ...] = (
    *((c, "explore_v0") for c in TRIAL_CASES),
    *((c, "explore_v1") for c in V1_CASES),
    *((c, "explore_v2") for c in V2_CASES),
)
#: The traced trial of each world (explore_v0's is the record ``trace``).
TRACE_CASES: dict[str, Case] = {
    "explore_v0": ("gut-fc", "self", 2, 11),
    "explore_v1": ("gut-fc", "self", 2, 19),
    "explore_v2": ("gut-fc", "self", 2, 27),
}
#: The env rollouts by key: world, seed, steps, step mode. A world's bare key is the env's
#: first version, whose steps ended at a learner's decision (``step_mode="until-decision"``,
#: pinned before the default became ``"fixed"``); ``world/fixed`` is the default, steps of
#: exactly ``ticks_per_step`` ticks.
ENV_CASES: dict[str, tuple[str, int, int, str]] = {
    "explore_v0": ("explore_v0", 12, 50, "until-decision"),
    "explore_v1": ("explore_v1", 20, 50, "until-decision"),
    "explore_v0/fixed": ("explore_v0", 12, 50, "fixed"),
    "explore_v1/fixed": ("explore_v1", 20, 50, "fixed"),
    "explore_v2": ("explore_v2", 28, 50, "until-decision"),
    "explore_v2/fixed": ("explore_v2", 28, 50, "fixed"),
}


def _config(mountains: int, world: str = "explore_v0") -> ExploreConfig:
    return ExploreConfig.from_world(world, n_explorers=25, n_aliens=25, n_mountains=mountains)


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


def trial_key(case: Case, world: str = "explore_v0") -> str:
    pol, alien, mountains, seed = case
    prefix = "" if world == "explore_v0" else f"{world}/"
    return f"{prefix}{pol}/{alien}/m{mountains}/s{seed}"


def trial_record(case: Case, world: str = "explore_v0") -> dict[str, Any]:
    pol, alien, mountains, seed = case
    config = _config(mountains, world)
    return run_trial(config, _explorer(pol), make_alien_policy(alien), seed).to_record()


def trial_records() -> dict[str, dict[str, Any]]:
    return {trial_key(c, w): trial_record(c, w) for c, w in CASES}


def trace_key(world: str) -> str:
    """The record of a world's trace in ``golden.json`` (explore_v0's is ``trace``)."""
    return "trace" if world == "explore_v0" else f"trace/{world}"


def trace_record(world: str = "explore_v0") -> dict[str, Any]:
    pol, alien, mountains, seed = TRACE_CASES[world]
    result, trace = trace_trial(
        _config(mountains, world), _explorer(pol), make_alien_policy(alien), seed, trace_every=5
    )
    arrays = {
        name: np.asarray(value)
        for name, value in vars(trace).items()
        if isinstance(value, np.ndarray)
    }
    return {"result": result.to_record(), "sha256": _sha(arrays), "frames": trace.n_frames}


def env_steps(key: str = "explore_v0") -> list[dict[str, Any]]:
    """The rollout of env case ``key``: random actions from a seeded Generator, each step's
    observation and state hashes, rewards and the agents that ended."""
    world, seed, n_steps, step_mode = ENV_CASES[key]
    env = parallel_env(learnable="both", config=_config(0, world), step_mode=step_mode)
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    steps: list[dict[str, Any]] = [{"obs": _sha(obs), "state": _sha({"s": env.state()})}]
    for _ in range(n_steps):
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
    return steps


def step_hash(step: dict[str, Any]) -> str:
    """One step as a hash: sha256 of its JSON (sorted keys; floats as JSON writes them)."""
    return hashlib.sha256(json.dumps(step, sort_keys=True).encode()).hexdigest()


def env_rollout(key: str = "explore_v0") -> list[str]:
    """The step hashes of env case ``key``'s rollout (:func:`env_steps`)."""
    return [step_hash(json.loads(json.dumps(step))) for step in env_steps(key)]


def compute() -> dict[str, Any]:
    """Every record of ``golden.json``."""
    return {"trials": trial_records(), **{trace_key(w): trace_record(w) for w in TRACE_CASES}}


def compute_env() -> dict[str, list[str]]:
    """Every rollout of ``env_rollout.json``."""
    return {key: env_rollout(key) for key in ENV_CASES}


def _dump(path: Path, data: Any) -> None:
    path.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m helpers.golden")
    parser.add_argument("--add", action="store_true", help="write only the missing cases")
    args = parser.parse_args(argv)
    if args.add:
        golden = json.loads(GOLDEN.read_text())
        golden["trials"].update({trial_key(c, w): trial_record(c, w) for c, w in CASES
                                 if trial_key(c, w) not in golden["trials"]})  # fmt: skip
        golden.update({trace_key(w): trace_record(w) for w in TRACE_CASES
                       if trace_key(w) not in golden})  # fmt: skip
        rollouts = json.loads(ENV_GOLDEN.read_text()) if ENV_GOLDEN.exists() else {}
        rollouts.update({w: env_rollout(w) for w in ENV_CASES if w not in rollouts})
    else:
        golden, rollouts = compute(), compute_env()
    _dump(GOLDEN, golden)
    _dump(ENV_GOLDEN, rollouts)
    print(f"wrote {GOLDEN} and {ENV_GOLDEN}")


if __name__ == "__main__":
    main()
