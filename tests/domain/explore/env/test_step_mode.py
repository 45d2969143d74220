"""What one env step is (``EnvConfig.step_mode``), the env's name and the world it plays."""

from __future__ import annotations

from collections import Counter

import numpy as np
import pytest

from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.env.parallel import ENV_NAME, ExploreParallelEnv, parallel_env
from gutree.domain.explore.env.spaces import STEP_MODES, EnvConfig
from gutree.domain.explore.sim.simulator import Simulator
from gutree.errors import ConfigError

SMALL = {"n_explorers": 8, "n_aliens": 8}


def _ticks_per_step(env: ExploreParallelEnv, seed: int) -> tuple[list[int], list[bool]]:
    """Ticks each step of one random episode advanced, and whether a learner's decision
    was pending when the step returned."""
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    ticks, pending = [], []
    while env.agents:
        sim = env.simulator
        before = sim.tick
        env.step({a: int(rng.integers(env.action_space(a).n)) for a in env.agents})
        ticks.append(sim.tick - before)
        pending.append(sim.needs_explorer_decision or sim.needs_alien_decision)
    return ticks, pending


@pytest.mark.parametrize("learnable", ["explorers", "both"])
@pytest.mark.parametrize("k", [8, 3])
def test_by_default_every_step_is_exactly_ticks_per_step(learnable: str, k: int) -> None:
    env = parallel_env(config=SMALL, learnable=learnable, ticks_per_step=k)
    assert env.options.step_mode == "fixed"
    ticks, _ = _ticks_per_step(env, seed=4)
    assert env.simulator.done  # the episode ran to the trial's end
    assert len(ticks) > 20
    assert set(ticks[:-1]) == {k}  # every step but the last, where the trial ended
    assert 1 <= ticks[-1] <= k


@pytest.mark.parametrize("learnable", ["explorers", "both"])
def test_until_decision_is_the_first_versions_step(learnable: str) -> None:
    """``step_mode="until-decision"`` keeps the old step: at most k ticks, ending at the
    learners' next decision (0 to k ticks); the golden record ``env`` pins it bit for bit."""
    k = 8
    env = parallel_env(config=SMALL, learnable=learnable, ticks_per_step=k,
                       step_mode="until-decision")  # fmt: skip
    ticks, pending = _ticks_per_step(env, seed=4)
    assert env.simulator.done
    assert all(0 <= t <= k for t in ticks)
    counts = Counter(ticks)
    assert counts[k] > 0 and sum(n for t, n in counts.items() if t < k) > 0
    for t, waiting in zip(ticks[:-1], pending[:-1], strict=True):
        assert t == k or waiting  # a short step ended at a learner's decision event
    # one Simulator.step(k) a step, which stops at the event (the old step, call by call)
    calls: list[int] = []
    original = Simulator.step

    def spy(self: Simulator, n_ticks: int = 1, stop_at_decision: bool = True) -> int:
        calls.append(n_ticks)
        return original(self, n_ticks, stop_at_decision)

    env.reset(seed=4)
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(Simulator, "step", spy)
        for _ in range(30):
            env.step({a: 0 for a in env.agents})
    assert calls == [k] * 30


class _Watched(ExploreParallelEnv):
    """Records, each time held actions become orders, the tick and the explorers that
    perceive a living alien but hold no living target (``attack-nearest`` held)."""

    def __init__(self, **kwargs: object) -> None:
        super().__init__(**kwargs)  # type: ignore[arg-type]
        self.served: list[tuple[int, int]] = []

    def _give_orders(self, sim: Simulator) -> None:
        super()._give_orders(sim)
        s, c = sim.state, self.config
        n = c.n_explorers
        untargeted = 0
        for i in np.flatnonzero(s.alive[:n]):
            near = ((s.pos[n:] - s.pos[i]) ** 2).sum(axis=1) <= c.explorer_sensing_range**2
            target = int(s.target[i])
            if (near & s.alive[n:]).any() and not (target >= 0 and s.alive[n + target]):
                untargeted += 1
        self.served.append((sim.tick, untargeted))


def test_decisions_inside_a_fixed_step_are_served_at_their_tick() -> None:
    env = _Watched(config={"n_explorers": 10, "n_aliens": 10}, ticks_per_step=32)
    env.reset(seed=3)
    starts = set()
    while env.agents:
        starts.add(env.simulator.tick)
        env.step({a: 1 for a in env.agents})  # everyone holds attack-nearest
    inside = [(tick, n) for tick, n in env.served if tick not in starts]
    assert len(inside) > 10  # served mid-step, at the events' ticks
    assert all(n == 0 for _, n in env.served)  # attack-nearest re-targeted at once


def test_step_mode_is_checked() -> None:
    assert STEP_MODES == ("fixed", "until-decision")
    with pytest.raises(ConfigError, match=r"EnvConfig\.step_mode: must be one of"):
        EnvConfig(step_mode="until")


@pytest.mark.parametrize(
    ("config", "world"),
    [
        (None, "explore_v2"),
        (ExploreConfig.explore_v0(), "explore_v0"),
        (ExploreConfig.explore_v1(), "explore_v1"),
        (SMALL, "explore_v2"),
    ],
)
def test_the_env_has_its_own_name_and_says_which_world_it_plays(config: object, world: str) -> None:
    env = parallel_env(config=config)
    assert ENV_NAME == "explore_env_v1" == env.metadata["name"]
    assert env.world == world == env.metadata["world"] == env.config.world
    assert isinstance(env.config, ExploreConfig)
    assert "world" not in ExploreParallelEnv.metadata  # per instance, not per class
