"""The SuperSuit recipe of docs/env.md: black_death_v3, then pettingzoo_env_to_vec_env_v1
and concat_vec_envs_v1, over whole episodes.

PettingZoo's ``parallel_api_test`` takes a ParallelEnv, so it checks the env after
``black_death_v3`` (the wrapper that changes the env's semantics); the vectorised result
is a Gymnasium vector env, checked here for what a learner relies on: spaces, shapes,
dtypes, bounds, the reset at an episode's end and seeding.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import supersuit as ss
from pettingzoo.test import parallel_api_test

from gutree.domain.explore.env import parallel_env
from gutree.domain.explore.env.spaces import N_EXPLORER_ACTIONS

SMALL = {"n_explorers": 4, "n_aliens": 4}
COPIES = 2


def _wrapped(step_mode: str = "fixed"):  # type: ignore[no-untyped-def]
    return ss.black_death_v3(parallel_env(config=SMALL, step_mode=step_mode))


def _vec(step_mode: str = "fixed"):  # type: ignore[no-untyped-def]
    vec = ss.pettingzoo_env_to_vec_env_v1(_wrapped(step_mode))
    return ss.concat_vec_envs_v1(vec, COPIES, num_cpus=0, base_class="gymnasium")


@pytest.mark.parametrize("step_mode", ["fixed", "until-decision"])
def test_black_death_env_passes_the_parallel_api_test(step_mode: str) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the API test warns on convention breaches
        parallel_api_test(_wrapped(step_mode), num_cycles=400)


def _rollout(seed: int, steps: int) -> tuple[list[np.ndarray], int]:
    vec = _vec()
    n = vec.num_envs
    box = vec.observation_space
    obs, _ = vec.reset(seed=seed)
    rng = np.random.default_rng(seed)
    seen, ends = [obs.copy()], 0
    for _ in range(steps):
        obs, rewards, terms, truncs, _ = vec.step(rng.integers(N_EXPLORER_ACTIONS, size=n))
        assert obs.shape == (n, *box.shape) and obs.dtype == np.float32
        assert all(box.contains(o) for o in obs)
        assert rewards.shape == terms.shape == truncs.shape == (n,)
        assert np.isfinite(rewards).all()
        ends += int(np.logical_or(terms, truncs).any())
        seen.append(obs.copy())
    vec.close()
    return seen, ends


def test_the_vectorised_env_runs_whole_episodes() -> None:
    vec = _vec()
    assert vec.num_envs == COPIES * SMALL["n_explorers"]
    assert vec.action_space.n == N_EXPLORER_ACTIONS
    vec.close()
    seen, ends = _rollout(seed=0, steps=400)
    assert ends > 0  # episodes ended (agents died or won) and were reset by the wrappers
    twin, _ = _rollout(seed=0, steps=400)
    assert all(np.array_equal(a, b) for a, b in zip(seen, twin, strict=True))
