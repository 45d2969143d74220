"""Turning decisions into :class:`ExplorerOrders`: formations, groups, needs gating.

Needs gating (paper, Robot Needs Hierarchy; :mod:`gutree.needs.hierarchy`): an engaged
explorer (one with a target) whose safety need is unmet retreats (Defend formation, move
RETREAT, no attack); one whose basic need is unmet defends (Defend formation); the others
follow their decision. Patrolling explorers (no alien known) are not gated: Algorithm 1
prescribes Patrol, and with no adversary there is nothing to retreat from.

A retreat lasts until it is over (``ExplorerView.retreating``: the explorer has perceived
no living alien for the time it takes to cross its own sensing range, the simulator's
retreat-over trigger). An explorer whose retreat is not over keeps the orders in force
(RETREAT, its formation, target and group) when another explorer's event re-decides it,
whatever the new decision says. Without this hold, an explorer that had just walked out of
its threat's sensing range perceived nothing, was given Patrol (ungated), walked back into
range, and was gated to retreat again at its contact event: two such explorers out of phase
re-triggered each other on consecutive ticks (GUT (NC), 25v25 seed 2006: 714 decisions, 479
of them within 2 ticks of the one before, one run of 166).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from gutree._jit import compiled
from gutree.domain.explore.codes import ADVANCE, ATTACK, DEFEND, PATROL, RETREAT
from gutree.domain.explore.contract import ExplorerOrders, ExplorerView
from gutree.domain.explore.groups import assign_groups
from gutree.domain.explore.gut.levels import BatchChoices
from gutree.needs.config import NeedsConfig
from gutree.needs.hierarchy import BASIC_UNMET, SAFETY_UNMET, needs_levels
from gutree.policies.communication import Lists

IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]
#: ExploreDecision.formation -> formation code.
FORMATION_CODE = {"attack": ATTACK, "defend": DEFEND, "patrol": PATROL}


#: BatchChoices.formation (0 Attack, 1 Defend) -> formation code.
CHOICE_CODE = np.array([ATTACK, DEFEND], dtype=np.int64)


def formation_codes(choices: BatchChoices) -> IntArray:
    """``(B,)`` formation codes of the choices."""
    out: IntArray = CHOICE_CODE[choices.formation]
    return out


def choice_targets(choices: BatchChoices, alien_ids: IntArray) -> IntArray:
    """``(B, 3)`` alien ids of the groups' targets (-1 past a state's groups), from the
    choices' alien slots and each state's alien ids (:func:`batched_summary`)."""
    slots = choices.group_targets
    ids = np.take_along_axis(np.asarray(alien_ids, dtype=np.int64), np.maximum(slots, 0), 1)
    out: IntArray = np.where(slots >= 0, ids, -1)
    return out


def member_groups(view: ExplorerView, members: IntArray, target_ids: IntArray) -> IntArray:
    """Groups (0..g-1) of ``members`` for the ``g`` ranked targets (group i engages target
    i), by :func:`~gutree.domain.explore.groups.assign_groups` (balanced sizes, each
    group the unassigned members nearest to its target)."""
    if target_ids.size <= 1:
        return np.zeros(members.size, dtype=np.int64)
    pos = np.asarray(view.positions, dtype=np.float64)[members]
    return assign_groups(
        pos,
        np.ones(members.size, dtype=bool),
        np.asarray(view.alien_positions, dtype=np.float64)[target_ids],
    )


@compiled
def _assign_rows(indptr, n_groups, dist, group):  # type: ignore[no-untyped-def]
    """:func:`assign_groups` for every row of member lists at once: row b's members
    (``indptr[b]:indptr[b + 1]``, ascending) split into ``n_groups[b]`` groups of balanced
    sizes, group i taking the unassigned members nearest its target (``dist[p, i]``,
    ties to the lower index: a stable sort)."""
    for b in range(indptr.shape[0] - 1):
        lo, hi = indptr[b], indptr[b + 1]
        n, g = hi - lo, n_groups[b]
        group[lo:hi] = 0
        if g <= 1:
            continue
        free = np.ones(n, dtype=np.bool_)
        for i in range(g):
            size = n // g + (1 if i < n % g else 0)
            cand = np.flatnonzero(free)
            if cand.size == 0:
                break
            keys = np.empty(cand.size)
            for c in range(cand.size):
                keys[c] = dist[lo + cand[c], i]
            order = np.argsort(keys, kind="mergesort")
            for c in range(min(size, cand.size)):
                group[lo + cand[order[c]]] = i
                free[cand[order[c]]] = False


def row_groups(view: ExplorerView, members: Lists, targets: IntArray) -> IntArray:
    """:func:`member_groups` of every row at once: the group (0..g-1) of each entry of
    ``members`` for its row's ranked ``targets (B, 3)`` (alien ids, -1 past the row's
    g), aligned with ``members.indices``."""
    t = np.asarray(targets, dtype=np.int64)
    n_groups = (t >= 0).sum(axis=1).astype(np.int64)
    row = np.repeat(np.arange(members.n_rows), members.sizes)
    pos = np.asarray(view.positions, dtype=np.float64)[members.indices]
    apos = np.asarray(view.alien_positions, dtype=np.float64)[np.maximum(t, 0)]  # (B, 3, 2)
    diff = pos[:, None, :] - apos[row]
    dist = np.hypot(diff[..., 0], diff[..., 1])
    group = np.zeros(members.indices.shape[0], dtype=np.int64)
    _assign_rows(members.indptr, n_groups, dist, group)
    return group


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

    def engage_rows(self, members: Lists, formation: IntArray, targets: IntArray) -> None:
        """:meth:`engage` for every row of ``members`` (rows hold distinct explorers):
        ``formation`` per entry of ``members.indices``, ``targets (B, 3)`` the row's
        ranked alien ids (-1 past its number of groups)."""
        groups = row_groups(self.view, members, targets)
        row = np.repeat(np.arange(members.n_rows), members.sizes)
        idx = members.indices
        self.formation[idx] = formation
        self.group[idx] = groups
        self.target[idx] = np.asarray(targets, dtype=np.int64)[row, groups]

    def keep(self, explorers: BoolArray) -> None:
        """``explorers`` keep the orders in force (formation, target, group): they did not
        decide now (:mod:`gutree.policies.timing`)."""
        v = self.view
        self.formation[explorers] = np.asarray(v.formation)[explorers]
        self.target[explorers] = np.asarray(v.target)[explorers]
        self.group[explorers] = np.asarray(v.group)[explorers]

    def build(self, needs: NeedsConfig, decided: BoolArray | None = None) -> ExplorerOrders:
        """Gate engaged explorers by their needs, zero the dead, return valid orders
        (``decided``: who decided now, ``ExplorerOrders.decided``; None: everyone). The
        rule, explorer by explorer, in :func:`_gate`."""
        v = self.view
        move = np.empty(v.n_explorers, dtype=np.int64)
        held = v.retreating is not None
        _gate(
            np.asarray(v.alive, dtype=bool), needs_levels(v.hp, v.energy, needs),
            np.asarray(v.retreating if held else v.alive, dtype=bool), held,
            np.asarray(v.formation, dtype=np.int64), np.asarray(v.target, dtype=np.int64),
            np.asarray(v.group, dtype=np.int64), self.formation, self.target, self.group,
            self.comm, move,
        )  # fmt: skip
        orders = ExplorerOrders(self.formation, self.target, self.group, self.comm, move, decided)
        orders.validate(v.n_explorers, v.n_aliens)
        return orders


@compiled
def _gate(  # type: ignore[no-untyped-def]
    alive, level, retreating, held, in_force_formation, in_force_target, in_force_group,
    formation, target, group, comm, move,
):  # fmt: skip
    """The gating of :meth:`OrderBuilder.build` in place, explorer by explorer: an
    engaged explorer (living, with a target) whose safety need is unmet (``level``, of
    :func:`~gutree.needs.hierarchy.needs_levels`) takes Defend and RETREAT, one whose
    basic need is unmet Defend; with ``held``, a
    living explorer whose retreat is not over (``retreating``) and whose safety need is
    met keeps the orders in force and RETREAT; the dead patrol, with no target, group 0
    and no communication round; every other explorer ADVANCEs."""
    for i in range(alive.shape[0]):
        engaged = alive[i] and target[i] >= 0
        safety = engaged and level[i] == SAFETY_UNMET
        basic = engaged and level[i] == BASIC_UNMET
        if safety or basic:
            formation[i] = DEFEND
        move[i] = RETREAT if safety else ADVANCE
        if held and alive[i] and retreating[i] and not safety:
            formation[i] = in_force_formation[i]
            target[i] = in_force_target[i]
            group[i] = in_force_group[i]
            move[i] = RETREAT
        if not alive[i]:
            formation[i] = PATROL
            target[i] = -1
            group[i] = 0
            comm[i] = 0


def majority(values: IntArray, minlength: int) -> int:
    """Most common value (ties to the smallest)."""
    return int(np.argmax(np.bincount(values, minlength=minlength)))
