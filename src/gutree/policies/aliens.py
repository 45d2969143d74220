"""Alien policies: ``self`` and ``qmix-greedy``.

- ``self``: :class:`~gutree.domain.explore.baselines.SelfInterestedAliens` (the simulator's
  default, reused, not duplicated): each alien on its own, its mode drawn from the trial's
  Generator (Dependent: follow the neighbours' most common target; Independent: its own
  nearest explorer). The paper's aliens "act based on their self-interests" with a random
  action strategy.
- ``qmix-greedy`` (:class:`QmixGreedyAliens`): the explorers' baseline rule applied per
  alien, for the paper's obstacle scenario ("aliens adopting the QMIX to make their
  individual decision"). Aliens do not communicate; an alien that needs a target counts
  itself and the aliens within its sensing range (n, mean energy) and the explorers it
  perceives (m, mean energy), computes the paper's W with the aliens as the deciding side
  (alien gamma, delta), and if ``W >= attack_threshold`` attacks the perceived explorer
  with the lowest HP, otherwise defends by engaging its nearest perceived explorer (the
  closest threat; aliens have no formations). Mode INDEPENDENT (individual decisions).
  Aliens with a valid target keep it. Deterministic and vectorised.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from gutree.domain.explore.baselines import SelfInterestedAliens
from gutree.domain.explore.codes import INDEPENDENT
from gutree.domain.explore.contract import AlienOrders, AlienView
from gutree.needs.config import NeedsConfig
from gutree.needs.winning import winning_probability
from gutree.policies.communication import closed_lists
from gutree.policies.knowledge import ENERGY_FLOOR, member_sums
from gutree.policies.qmix_greedy import ATTACK_THRESHOLD

if TYPE_CHECKING:
    from gutree.domain.explore.config import ExploreConfig

__all__ = ["QmixGreedyAliens", "SelfInterestedAliens"]


@dataclass
class QmixGreedyAliens:
    """``qmix-greedy`` aliens (module docstring)."""

    attack_threshold: float = ATTACK_THRESHOLD
    needs_config: NeedsConfig = field(default_factory=NeedsConfig)

    def __post_init__(self) -> None:
        if not (np.isfinite(self.attack_threshold) and self.attack_threshold >= 0):
            raise ValueError(
                f"QmixGreedyAliens.attack_threshold: must be >= 0, got {self.attack_threshold!r}"
            )

    @property
    def name(self) -> str:
        """``"qmix-greedy"``."""
        return "qmix-greedy"

    def reset(self, config: ExploreConfig, rng: np.random.Generator) -> None:
        """Stateless."""
        del config, rng

    def decide(self, view: AlienView, rng: np.random.Generator) -> AlienOrders:
        """Keep valid targets; others attack the weakest or engage the nearest."""
        del rng
        target = np.array(view.target, dtype=np.int64)
        mode = np.array(view.mode, dtype=np.int64)
        seen = np.asarray(view.perceived, dtype=bool)
        need = np.flatnonzero(np.asarray(view.needs_target, dtype=bool))
        target[need] = -1
        need = need[seen[need].any(axis=1)]
        if need.size == 0:
            return AlienOrders(target, mode)
        cfg = self.needs_config
        alive = np.asarray(view.alive, dtype=bool)
        own = closed_lists(view.neighbour_graph, alive).take(need)  # itself + living neighbours
        n = own.sizes.astype(np.float64)
        e_own = np.maximum(member_sums(np.asarray(view.energy, dtype=np.float64), own) / n,
                           ENERGY_FLOOR)  # fmt: skip
        sj = seen[need].astype(np.float64)
        m = sj.sum(axis=1)
        e_exp = np.maximum(
            (sj @ np.asarray(view.explorer_energy, dtype=np.float64)) / m, ENERGY_FLOOR
        )
        w = winning_probability(
            cfg.alien_gamma * e_own,
            cfg.alien_delta * e_own,
            cfg.explorer_gamma * e_exp,
            cfg.explorer_delta * e_exp,
            n,
            m,
            cfg,
        )
        hp = np.where(seen[need], np.asarray(view.explorer_hp)[None, :], np.inf)
        diff = (
            np.asarray(view.explorer_positions)[None, :, :]
            - np.asarray(view.positions)[need][:, None, :]
        )
        dist = np.where(seen[need], np.einsum("ijk,ijk->ij", diff, diff), np.inf)
        target[need] = np.where(
            w >= self.attack_threshold, np.argmin(hp, axis=1), np.argmin(dist, axis=1)
        )
        mode[need] = INDEPENDENT
        return AlienOrders(target, mode)
