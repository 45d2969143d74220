"""The simple policies: the explorer baselines :class:`NearestExplorers` (``nearest``) and
:class:`RushExplorers` (``rush``), and the paper's self-interested aliens
:class:`SelfInterestedAliens` (``self``). They implement the protocols of
:mod:`gutree.domain.explore.contract`; the baselines stand beside the paper's policies in
the interaction table, so that a reader sees whether the GUT beats the obvious answers.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from gutree.domain.explore import baselines_kernel as K
from gutree.domain.explore.baselines_kernel import choose_targets
from gutree.domain.explore.codes import ADVANCE, ATTACK, PATROL
from gutree.domain.explore.contract import AlienOrders, AlienView, ExplorerOrders, ExplorerView
from gutree.domain.explore.groups import assign_groups
from gutree.domain.explore.sim.params import alien_engage_range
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
        choose_targets(needing, draws, self.dependent_prob, view.perceived, view.positions,
                       view.explorer_positions, view.target, graph.indptr, graph.indices,
                       target, mode)  # fmt: skip
        return AlienOrders(target, mode)


def loop_plan(
    config: ExploreConfig,
    explorer_policy: object,
    alien_policy: object,
    tracing: bool,
) -> npt.NDArray[np.float64]:
    """The tick loop's plan (:mod:`.baselines_kernel`): which sides it decides itself, and
    the values it needs, each computed as the views and the orders compute it.

    The explorers are decided in the loop when ``explorer_policy`` is exactly a
    :class:`NearestExplorers` with one group and no trace is recorded (a trace records
    each decision's orders in Python); the aliens when ``alien_policy`` is exactly a
    :class:`SelfInterestedAliens`. A subclass, or any other policy, decides in Python."""
    plan = np.zeros(len(K.PLAN_SLOTS))
    e, a = explorer_policy, alien_policy
    if type(e) is NearestExplorers and e.n_groups == 1 and not tracing:
        sense = float(config.explorer_sensing_range)
        plan[K.P_E_ON], plan[K.P_RULE] = 1.0, float(RULES.index(e.rule))
        plan[K.P_FORMATION], plan[K.P_COMM] = float(e.formation), float(e.comm_rounds)
        plan[K.P_SENSE], plan[K.P_SENSE2] = sense, sense * sense
        plan[K.P_COMM_COST] = float(config.communication_cost)
        plan[K.P_A_GAMMA] = float(config.alien_gamma)
    if type(a) is SelfInterestedAliens:
        engage, neighbour = alien_engage_range(config), float(config.alien_sensing_range)
        plan[K.P_A_ON], plan[K.P_DEPENDENT] = 1.0, float(a.dependent_prob)
        plan[K.P_ENGAGE2], plan[K.P_NEIGHBOUR2] = engage * engage, neighbour * neighbour
    return plan


__all__ = ["NearestExplorers", "RushExplorers", "SelfInterestedAliens", "loop_plan"]
