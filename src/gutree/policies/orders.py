"""Turning decisions into :class:`ExplorerOrders`: formations, groups, needs gating.

Needs gating (paper, Robot Needs Hierarchy; :mod:`gutree.needs.hierarchy`): an engaged
explorer (one with a target) whose safety need is unmet retreats (Defend formation, move
RETREAT, no attack); one whose basic need is unmet defends (Defend formation); the others
follow their decision. Patrolling explorers (no alien known) are not gated: Algorithm 1
prescribes Patrol, and with no adversary there is nothing to retreat from.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from gutree.domain.explore.codes import ADVANCE, ATTACK, DEFEND, PATROL, RETREAT
from gutree.domain.explore.contract import ExplorerOrders, ExplorerView
from gutree.domain.explore.sim.rules.formations import assign_groups
from gutree.needs.config import NeedsConfig
from gutree.needs.hierarchy import BASIC_UNMET, SAFETY_UNMET, needs_levels

IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]
#: ExploreDecision.formation -> formation code.
FORMATION_CODE = {"attack": ATTACK, "defend": DEFEND, "patrol": PATROL}


def member_groups(view: ExplorerView, members: IntArray, target_ids: IntArray) -> IntArray:
    """Groups (0..g-1) of ``members`` for the ``g`` ranked targets (group i engages target
    i), by :func:`~gutree.domain.explore.formations.assign_groups` (balanced sizes, each
    group the unassigned members nearest to its target)."""
    if target_ids.size <= 1:
        return np.zeros(members.size, dtype=np.int64)
    pos = np.asarray(view.positions, dtype=np.float64)[members]
    return assign_groups(
        pos,
        np.ones(members.size, dtype=bool),
        np.asarray(view.alien_positions, dtype=np.float64)[target_ids],
    )


class OrderBuilder:
    """Mutable per-decision buffers; :meth:`build` applies the gating and validates."""

    def __init__(self, view: ExplorerView) -> None:
        n = view.n_explorers
        self.view = view
        self.formation = np.full(n, PATROL, dtype=np.int64)
        self.target = np.full(n, -1, dtype=np.int64)
        self.group = np.zeros(n, dtype=np.int64)
        self.comm = np.zeros(n, dtype=np.int64)

    def engage(self, members: IntArray, formation: int | IntArray, target_ids: IntArray) -> None:
        """``members`` engage ``target_ids`` (one group a target) in ``formation``."""
        groups = member_groups(self.view, members, target_ids)
        self.formation[members] = formation
        self.group[members] = groups
        self.target[members] = target_ids[groups]

    def build(self, needs: NeedsConfig) -> ExplorerOrders:
        """Gate engaged explorers by their needs, zero the dead, return valid orders."""
        v = self.view
        alive = np.asarray(v.alive, dtype=bool)
        move = np.full(v.n_explorers, ADVANCE, dtype=np.int64)
        level = needs_levels(v.hp, v.energy, needs)
        engaged = alive & (self.target >= 0)
        safety = engaged & (level == SAFETY_UNMET)
        basic = engaged & (level == BASIC_UNMET)
        self.formation[safety | basic] = DEFEND
        move[safety] = RETREAT
        dead = ~alive
        self.formation[dead] = PATROL
        self.target[dead] = -1
        self.group[dead] = 0
        self.comm[dead] = 0
        orders = ExplorerOrders(self.formation, self.target, self.group, self.comm, move)
        orders.validate(v.n_explorers, v.n_aliens)
        return orders


def majority(values: IntArray, minlength: int) -> int:
    """Most common value (ties to the smallest)."""
    return int(np.argmax(np.bincount(values, minlength=minlength)))
