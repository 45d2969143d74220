"""An example gutree extension, installed as a distribution of its own.

Three factories, each named by an entry point in ``pyproject.toml``; gutree imports this
module the first time one of the names is used, in whichever process uses it:

- ``first-seen`` (``gutree.explorer_policies``): the whole team engages the perceived
  alien of lowest index;
- ``all-dependent`` (``gutree.alien_policies``): self-interested aliens that always
  coordinate (Dependent);
- ``full-energy`` (``gutree.information_models``): the aliens' unit attack costs as
  perceived, their energy assumed full.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from gutree.domain.explore import ExploreConfig, ExplorerView, SelfInterestedAliens
from gutree.domain.explore.codes import ATTACK
from gutree.domain.explore.contract import ExplorerOrders
from gutree.policies import AlienEstimates


class FirstSeen:
    """The whole team engages the perceived alien of lowest index."""

    name = "first-seen"

    def reset(self, config: ExploreConfig, rng: np.random.Generator) -> None:
        """Stateless."""

    def decide(self, view: ExplorerView, rng: np.random.Generator) -> ExplorerOrders:
        """Attack formation on the first perceived alien, else patrol on."""
        orders = ExplorerOrders.patrol(view.n_explorers)
        seen = np.flatnonzero(view.alien_alive)
        if seen.size:
            orders.formation[view.alive] = ATTACK
            orders.target[view.alive] = seen[0]
        return orders


def first_seen(info: Any = None, needs_config: Any = None) -> FirstSeen:
    """The explorer-policy factory: gutree passes ``info`` and ``needs_config``, which a
    policy that reads neither accepts and ignores."""
    del info, needs_config
    return FirstSeen()


class AllDependent(SelfInterestedAliens):
    """Self-interested aliens that always choose Dependent (follow the neighbours)."""

    @property
    def name(self) -> str:
        """``"all-dependent"``."""
        return "all-dependent"


def all_dependent() -> AllDependent:
    """The alien-policy factory (called with the policy's options, none here)."""
    return AllDependent(dependent_prob=1.0)


class FullEnergy:
    """An information model: perceived unit attack costs, energy assumed full."""

    name = "full-energy"

    def __init__(self) -> None:
        self._full = 0.0

    def reset(self, config: ExploreConfig, rng: np.random.Generator) -> None:
        """Remember the world's full energy."""
        self._full = float(config.initial_energy)

    def observe(self, view: ExplorerView) -> None:
        """Nothing to learn."""

    def estimate(
        self, view: ExplorerView, hp_uc: np.ndarray, rng: np.random.Generator
    ) -> AlienEstimates:
        """One row a decider: the perceived costs and a full energy for every alien."""
        shape = (np.shape(hp_uc)[0], view.n_aliens)
        costs = np.broadcast_to(np.asarray(view.alien_unit_attack_cost, dtype=float), shape)
        return AlienEstimates(costs, np.full(shape, self._full))
