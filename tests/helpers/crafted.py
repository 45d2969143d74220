"""Crafted fixtures for the Explore simulator's rule tests (imported by the tests)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from gutree.domain.explore import (
    HOLD,
    PATROL,
    AlienOrders,
    ExploreConfig,
    ExplorerOrders,
    Simulator,
)


def make_crafted(
    explorers: Sequence[tuple[float, float]],
    aliens: Sequence[tuple[float, float]],
    **overrides: object,
) -> Simulator:
    """A simulator with external orders and the agents placed by hand."""
    cfg = ExploreConfig.explore_v0(  # the rules of explore_v0 unless overridden
        **{"n_explorers": len(explorers), "n_aliens": len(aliens), **overrides}
    )
    sim = Simulator(cfg, None, None, 0)
    sim.place_agents(explorers, aliens)
    return sim


def order(
    sim: Simulator,
    target: Sequence[int],
    formation: int = PATROL,
    move: int = HOLD,
    comm_rounds: int = 0,
    group: Sequence[int] | None = None,
) -> None:
    """Give every explorer the same formation / move and the given targets."""
    n = sim.config.n_explorers
    sim.apply_explorer_orders(
        ExplorerOrders(
            formation=np.full(n, formation, dtype=np.int64),
            target=np.asarray(target, dtype=np.int64),
            group=np.zeros(n, dtype=np.int64) if group is None else np.asarray(group),
            comm_rounds=np.full(n, comm_rounds, dtype=np.int64),
            move=np.full(n, move, dtype=np.int64),
        )
    )


def alien_order(sim: Simulator, target: Sequence[int]) -> None:
    """Give the aliens their targets (Independent mode)."""
    t = np.asarray(target, dtype=np.int64)
    sim.apply_alien_orders(AlienOrders(target=t, mode=np.zeros_like(t)))
