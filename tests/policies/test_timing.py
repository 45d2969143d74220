"""When an explorer decides (``gutree.policies.timing``): at every team event, or at the
events of its own knowledge (``ExploreConfig.nc_events`` / ``local_events``)."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.domain.explore import ExploreConfig, ExplorerOrders, Simulator
from gutree.policies import make_explorer_policy

SCENE_E = [(40.0, 30.0), (40.0, 90.0)]  # 60 apart: they do not perceive each other
SCENE_A = [(50.0, 30.0), (150.0, 90.0)]  # alien 0 near explorer 0; alien 1 far away


def _first_two_decisions(policy: str, events: str) -> list[np.ndarray | None]:
    field = "nc_events" if policy == "gut-nc" else "local_events"
    cfg = ExploreConfig.explore_v0(n_explorers=2, n_aliens=2, **{field: events})
    sim = Simulator(cfg, None, None, 0)
    sim.place_agents(SCENE_E, SCENE_A)
    pol = make_explorer_policy(policy)
    rng = np.random.default_rng(0)
    pol.reset(cfg, rng)
    out = []
    for _ in range(2):
        while not sim.needs_explorer_decision:
            sim.step(1)
        orders = pol.decide(sim.explorer_view(), rng)
        out.append(None if orders.decided is None else orders.decided.copy())
        sim.apply_explorer_orders(orders)
        sim.state.pos[3] = (50.0, 90.0)  # alien 1 comes near explorer 1: a new alien
    return out


@pytest.mark.parametrize("policy", ["gut-nc", "qmix-greedy", "gut-pc"])
def test_under_own_events_only_the_explorer_whose_knowledge_changed_decides(policy: str) -> None:
    first, second = _first_two_decisions(policy, "own")
    assert first is not None and second is not None
    assert first.tolist() == [True, False]  # explorer 1 knows of no alien yet
    assert second.tolist() == [False, True]  # explorer 0's knowledge did not change


@pytest.mark.parametrize("policy", ["gut-nc", "qmix-greedy", "gut-pc"])
def test_under_team_events_every_explorer_decides(policy: str) -> None:
    assert _first_two_decisions(policy, "team") == [None, None]


def test_only_the_explorers_that_decided_are_counted() -> None:
    cfg = ExploreConfig.explore_v0(n_explorers=2, n_aliens=2)
    counts = []
    for decided in (None, np.array([True, False])):
        sim = Simulator(cfg, None, None, 0)
        two = np.ones(2, dtype=np.int64)
        sim.apply_explorer_orders(ExplorerOrders(two, 0 * two, 0 * two, 0 * two, 0 * two, decided))
        counts.append(sim.result().attack_orders)
    assert counts == [2, 1]


@pytest.mark.parametrize("bad", [np.array([1, 0]), np.array([True]), [True, False]])
def test_a_bad_decided_mask_is_an_error_naming_it(bad: object) -> None:
    two = np.ones(2, dtype=np.int64)
    orders = ExplorerOrders(two, 0 * two, 0 * two, 0 * two, 0 * two, bad)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"^ExplorerOrders.decided: must be None or a bool array"):
        orders.validate(2, 2)
