"""A crafted simulator for the policy tests: one explorer retreating from one alien."""

from __future__ import annotations

import numpy as np

from gutree.domain.explore import PATROL, RETREAT, ExploreConfig, ExplorerOrders, Simulator
from gutree.domain.explore.sim.params import retreat_clear_ticks


def crafted_retreat() -> tuple[Simulator, int]:
    """An explorer ordered to retreat while it perceives an alien (no policies; the
    alien holds), and the config's ``retreat_clear_ticks``."""
    cfg = ExploreConfig.explore_v0(n_explorers=1, n_aliens=1, alien_sensing_range=1.0)
    sim = Simulator(cfg, None, None, 0)
    sim.state.pos[0] = (60.0, 56.0)
    sim.state.pos[1] = (70.0, 56.0)
    assert sim.step(10) == 0 and sim.needs_explorer_decision  # the first sighting
    one = np.ones(1, dtype=np.int64)
    orders = ExplorerOrders(
        formation=one * PATROL, target=-one, group=0 * one, comm_rounds=0 * one, move=one * RETREAT
    )
    sim.apply_explorer_orders(orders)
    sim.step(1)
    return sim, retreat_clear_ticks(cfg)
