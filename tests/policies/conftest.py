"""Crafted ExplorerView / AlienView objects for the policy tests, and a policy registered
here only (``two-groups``): the tests parametrised over the registries and the checker
must pick it up without any list being edited."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import pytest

from gutree.domain.explore import ExploreConfig, ExplorerView, NearestExplorers
from gutree.domain.explore.sim.perception import graph, within
from gutree.policies import EXPLORER_POLICIES, register_explorer_policy

CFG = ExploreConfig()
#: The name of the policy this conftest registers (a test of the registration API).
TEST_POLICY = "two-groups"


@dataclass(frozen=True)
class TwoGroups(NearestExplorers):
    """The ``nearest`` baseline split in two groups, each on its own alien."""

    n_groups: int = 2

    @property
    def name(self) -> str:
        return TEST_POLICY


def two_groups(info: Any = None, needs_config: Any = None, **options: Any) -> TwoGroups:
    """Factory contract: ``info`` and ``needs_config`` are passed, and ignored here."""
    del info, needs_config
    return TwoGroups(**options)


if TEST_POLICY not in EXPLORER_POLICIES:
    register_explorer_policy(TEST_POLICY, two_groups)


@pytest.fixture(scope="session")
def test_policy() -> str:
    """The name of the policy registered by this conftest."""
    return TEST_POLICY


def build_view(
    positions: Any,
    alien_positions: Any,
    alien_hp: Any = None,
    hp: Any = None,
    energy: Any = None,
    alien_energy: Any = None,
    hp_uc: Any = None,
    hp_asc: float = 0.0,
    alive: Any = None,
    alien_alive: Any = None,
) -> ExplorerView:
    """A view built like the simulator's (perception and graphs from the positions)."""
    pos = np.asarray(positions, dtype=float).reshape(-1, 2)
    apos = np.asarray(alien_positions, dtype=float).reshape(-1, 2)
    n_e, n_a = pos.shape[0], apos.shape[0]
    live = np.ones(n_e, bool) if alive is None else np.asarray(alive, bool)
    alive_a = np.ones(n_a, bool) if alien_alive is None else np.asarray(alien_alive, bool)
    e = np.full(n_e, 100.0) if energy is None else np.asarray(energy, float)
    perceived = within(pos, live, apos, alive_a, CFG.explorer_sensing_range)
    seen = perceived.any(axis=0)
    mask = seen.astype(float)
    a_hp = np.full(n_a, 100.0) if alien_hp is None else np.asarray(alien_hp, float)
    a_en = np.full(n_a, 100.0) if alien_energy is None else np.asarray(alien_energy, float)
    return ExplorerView(
        tick=0,
        positions=pos,
        hp=np.full(n_e, 100.0) if hp is None else np.asarray(hp, float),
        energy=e,
        alive=live,
        unit_attack_cost=np.full(n_e, CFG.explorer_attack_cost),
        attack_ability=CFG.explorer_gamma * e,
        defence_ability=CFG.explorer_delta * e,
        formation=np.zeros(n_e, np.int64),
        group=np.zeros(n_e, np.int64),
        target=np.full(n_e, -1, np.int64),
        move=np.zeros(n_e, np.int64),
        perceived=perceived,
        alien_perceived=seen,
        alien_positions=apos * mask[:, None],
        alien_hp=a_hp * mask,
        alien_energy=a_en * mask,
        alien_alive=seen & alive_a,
        alien_unit_attack_cost=CFG.alien_attack_cost * mask,
        alien_attack_ability=CFG.alien_gamma * a_en * mask,
        alien_defence_ability=CFG.alien_delta * a_en * mask,
        new_aliens=seen.copy(),
        died=np.zeros(n_a, bool),
        hp_uc=np.zeros((n_e, n_a)) if hp_uc is None else np.asarray(hp_uc, float),
        hp_asc=float(hp_asc),
        observation_graph=graph(pos, live, CFG.explorer_sensing_range),
        communication_graph=graph(pos, live, CFG.communication_range),
        treasure=np.array([CFG.treasure_x, CFG.treasure_y]),
    )


@pytest.fixture(scope="session")
def make_view() -> Callable[..., ExplorerView]:
    """The :func:`build_view` factory."""
    return build_view
