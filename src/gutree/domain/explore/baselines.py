"""The simple policies: the explorer baselines :class:`NearestExplorers` (``nearest``) and
:class:`RushExplorers` (``rush``), and the paper's self-interested aliens
:class:`SelfInterestedAliens` (``self``). They implement the protocols of
:mod:`gutree.domain.explore.contract`; the baselines stand beside the paper's policies in
the interaction table, so that a reader sees whether the GUT beats the obvious answers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from gutree._jit import compiled
from gutree.domain.explore.codes import ADVANCE, ATTACK, DEPENDENT, INDEPENDENT, PATROL
from gutree.domain.explore.contract import AlienOrders, AlienView, ExplorerOrders, ExplorerView
from gutree.domain.explore.groups import assign_groups
from gutree.domain.explore.targeting import RULES, rank_targets_single

if TYPE_CHECKING:
    from gutree.domain.explore.config import ExploreConfig


class _Stateless:
    """A policy with no per-trial state: ``reset`` has nothing to prepare."""

    def reset(self, config: ExploreConfig, rng: np.random.Generator) -> None:
        """Stateless: nothing to prepare."""
        del config, rng


@dataclass(frozen=True)
class NearestExplorers(_Stateless):
    """Default explorer policy: the whole team engages the perceived alien ranked first by
    ``rule`` (default "nearest": smallest mean distance to the living explorers; also
    "lowest", "highest" attack ability, "lowest-hp"; ranking by
    :mod:`gutree.domain.explore.targeting`), one group, in one formation; Patrol when no
    living alien is perceived (Algorithm 1's ``beta == 0`` branch).

    With ``n_groups`` = 2 or 3 the ``n_groups`` first-ranked perceived aliens are engaged, one
    a group, members assigned by :func:`gutree.domain.explore.groups.assign_groups`.
    Every living explorer spends ``comm_rounds`` communication rounds a decision (one
    round of full communication shares every perception, as GUT (FC) assumes).

    This is the simulator's stand-in for a cooperative, fully communicating team and the
    team used by the calibration (``docs/calibration.md``).
    """

    formation: int = ATTACK
    n_groups: int = 1
    comm_rounds: int = 1
    rule: str = "nearest"

    def __post_init__(self) -> None:
        if self.formation not in (PATROL, ATTACK, 2):
            raise ValueError(f"NearestExplorers.formation: must be 0, 1 or 2, got {self.formation}")
        if self.n_groups not in (1, 2, 3):
            raise ValueError(f"NearestExplorers.n_groups: must be 1, 2 or 3, got {self.n_groups}")
        if self.rule not in RULES:
            raise ValueError(f"NearestExplorers.rule: must be one of {RULES}, got {self.rule!r}")
        if self.comm_rounds < 0:
            raise ValueError(f"NearestExplorers.comm_rounds: must be >= 0, got {self.comm_rounds}")

    @property
    def name(self) -> str:
        """The targeting rule (``"nearest"`` by default)."""
        return self.rule

    def decide(self, view: ExplorerView, rng: np.random.Generator) -> ExplorerOrders:
        """Nearest perceived alien(s) to the team centroid; Patrol if none."""
        del rng
        n_e = view.n_explorers
        orders = ExplorerOrders.patrol(n_e)
        comm = np.where(view.alive, self.comm_rounds, 0).astype(np.int64)
        candidates = np.flatnonzero(view.alien_alive)
        if candidates.size == 0 or not view.alive.any():
            return ExplorerOrders(orders.formation, orders.target, orders.group, comm,
                                  orders.move)  # fmt: skip
        order = rank_targets_single(
            self.rule,
            view.positions[view.alive],
            view.alien_positions[candidates],
            view.alien_attack_ability[candidates],
            view.alien_hp[candidates],
        )
        ranked = candidates[order][: self.n_groups]
        group = assign_groups(view.positions, view.alive, view.alien_positions[ranked])
        target = np.where(view.alive, ranked[np.minimum(group, ranked.size - 1)], -1)
        formation = np.full(n_e, self.formation, dtype=np.int64)
        return ExplorerOrders(formation, target.astype(np.int64), group, comm,
                              np.full(n_e, ADVANCE, dtype=np.int64))  # fmt: skip


@dataclass(frozen=True)
class RushExplorers(_Stateless):
    """Baseline ``rush``: every explorer advances to the treasure in Patrol formation and
    never engages (no target, so no attack; no communication). The obvious answer to a
    domain that is won by reaching the treasure: it measures what fighting is worth."""

    @property
    def name(self) -> str:
        """``"rush"``."""
        return "rush"

    def decide(self, view: ExplorerView, rng: np.random.Generator) -> ExplorerOrders:
        """Patrol, no target, advance: the same orders whatever it perceives."""
        del rng
        return ExplorerOrders.patrol(view.n_explorers)


@dataclass(frozen=True)
class SelfInterestedAliens(_Stateless):
    """Default alien policy ("self"): self-interested, no communication.

    An alien keeps a valid target (alive and within its sensing range). An alien that
    needs one draws its mode: DEPENDENT with probability ``dependent_prob`` (follow the
    neighbours: the most common target among the aliens it perceives, ties to the lower
    explorer index, provided it perceives that explorer), else INDEPENDENT (its own
    nearest perceived explorer). A Dependent alien with no usable neighbour target falls
    back to its nearest explorer. The draw is the random element (paper: aliens choose
    Independent or Dependent; level 3 column strategies).
    """

    dependent_prob: float = 0.5

    def __post_init__(self) -> None:
        if not 0.0 <= self.dependent_prob <= 1.0:
            raise ValueError(
                f"SelfInterestedAliens.dependent_prob: must be in [0, 1], got {self.dependent_prob}"
            )

    @property
    def name(self) -> str:
        """``"self"``."""
        return "self"

    def decide(self, view: AlienView, rng: np.random.Generator) -> AlienOrders:
        """Keep valid targets; otherwise nearest (Independent) or neighbours' (Dependent)."""
        target = view.target.astype(np.int64)  # (copies)
        mode = view.mode.astype(np.int64)
        needing = np.flatnonzero(view.needs_target)
        draws = rng.random(needing.size)
        graph = view.neighbour_graph
        _choose(needing, draws, self.dependent_prob, view.perceived, view.positions,
                view.explorer_positions, view.target, graph.indptr, graph.indices, target,
                mode)  # fmt: skip
        return AlienOrders(target, mode)


@compiled
def _choose(  # type: ignore[no-untyped-def]
    needing, draws, dependent_prob, perceived, positions, explorers, current, indptr,
    indices, target, mode,
):  # fmt: skip
    """:meth:`SelfInterestedAliens.decide` for every alien of ``needing`` (in order; the
    k-th uses ``draws[k]``), writing ``target`` and ``mode``: one compiled loop instead of
    numpy calls an alien (at 1,000 a side those calls cost more than the ticks). Ties go
    as in numpy's ``argmin`` / ``argmax``: the first, so the lower explorer index."""
    n_e = explorers.shape[0]
    counts = np.zeros(n_e, dtype=np.int64)
    for k in range(needing.shape[0]):
        j = needing[k]
        nearest, best = -1, np.inf
        for i in range(n_e):
            if perceived[j, i]:
                d = math.hypot(explorers[i, 0] - positions[j, 0], explorers[i, 1] - positions[j, 1])
                if d < best or nearest < 0:
                    nearest, best = i, d
        if nearest < 0:
            target[j] = -1
            continue
        choice = nearest
        mode[j] = INDEPENDENT
        if draws[k] < dependent_prob:
            mode[j] = DEPENDENT
            top, top_count = -1, 0  # the most common target the alien perceives
            for q in range(indptr[j], indptr[j + 1]):
                t = current[indices[q]]
                if t >= 0 and perceived[j, t]:
                    counts[t] += 1
                    if counts[t] > top_count or (counts[t] == top_count and t < top):
                        top, top_count = t, counts[t]
            for q in range(indptr[j], indptr[j + 1]):  # reset for the next alien
                t = current[indices[q]]
                if t >= 0:
                    counts[t] = 0
            if top >= 0:
                choice = top
        target[j] = choice


__all__ = ["NearestExplorers", "RushExplorers", "SelfInterestedAliens"]
