"""Formation units: who forms one formation with whom (compiled).

A formation is laid out per *unit*, not per group index: the living ADVANCE explorers that
share their group, their target and their cluster of the observation graph (explorers
within sensing range, transitively) at the decision (:func:`formation_units`, fixed by
``Simulator.apply_explorer_orders``). Explorers of different clusters or with different
targets never share one formation centre, even when a policy gives them the same group
index. The shapes themselves are :mod:`.formations`.
"""

from __future__ import annotations

import numpy as np

from gutree._jit import compiled
from gutree.domain.explore.codes import ADVANCE, ATTACK, DEFEND, IntArray
from gutree.domain.explore.sim.grid import build, gather, one_cell, scratch
from gutree.domain.explore.sim.perception import in_range
from gutree.domain.explore.sim.state import (
    C_A_DECISIONS,
    C_A_EVENT,
    C_ATTACK_ORDERS,
    C_COMM,
    C_DECISIONS,
    C_DEFEND_ORDERS,
    C_E_ENERGY,
    C_E_EVENT,
    C_LAST_DEC,
    C_TICK,
)
from gutree.domain.explore.sim.sums import numpy_sum


@compiled
def _root(parent: IntArray, i: int) -> int:
    while parent[i] != i:
        parent[i] = parent[parent[i]]
        i = parent[i]
    return i


@compiled
def formation_units(  # type: ignore[no-untyped-def]
    pos, alive, group, target, move, n_e, sense_range, unit
):  # fmt: skip
    """Fill ``unit[:n_e]`` with the explorers' formation units (module docstring).

    Living ADVANCE explorers with equal ``group`` and ``target`` that are connected in
    the observation graph (pairs within ``sense_range``, transitively, among those
    explorers) form one unit; units are numbered 0, 1, ... in order of their lowest
    member index. Other explorers (dead, RETREAT, HOLD) get -1. The pairs come from a
    grid of those explorers (:mod:`..grid`), in the order of the loop over all pairs.
    """
    parent = np.arange(n_e)
    r2 = sense_range * sense_range
    free = np.zeros(n_e, dtype=np.bool_)
    for i in range(n_e):
        free[i] = alive[i] and move[i] == ADVANCE
    grid = build(pos, free, 0, n_e, sense_range)  # candidates in index order
    every, one = grid[1], one_cell(grid)
    near = every if one else scratch(grid)  # (one cell: no query, no buffer)
    t = 0  # free explorers up to i (one cell: every[t - 1] == i, the later ones follow)
    for i in range(n_e):
        if not free[i]:
            continue
        t += 1
        for k in every[t:] if one else gather(grid, pos[i, 0], pos[i, 1], sense_range, near):
            if k <= i or group[k] != group[i] or target[k] != target[i]:
                continue
            if in_range(pos[i, 0], pos[i, 1], pos[k, 0], pos[k, 1], r2):
                a = _root(parent, i)
                b = _root(parent, k)
                if a != b:
                    parent[max(a, b)] = min(a, b)
    label = np.full(n_e, -1, dtype=np.int64)
    n_units = 0
    for i in range(n_e):
        unit[i] = -1
        if not alive[i] or move[i] != ADVANCE:
            continue
        r = _root(parent, i)
        if label[r] < 0:
            label[r] = n_units
            n_units += 1
        unit[i] = label[r]
    return n_units


@compiled
def engaged_by_formation(alive, target, formation, n_e):  # type: ignore[no-untyped-def]
    """``(attack, defend)``: living explorers whose orders give them a target, in Attack
    and in Defend formation (the decision counts of ``TrialResult``), as floats."""
    attack = 0.0
    defend = 0.0
    for i in range(n_e):
        if alive[i] and target[i] >= 0:
            if formation[i] == ATTACK:
                attack += 1.0
            elif formation[i] == DEFEND:
                defend += 1.0
    return attack, defend


__all__ = ["charge_communication", "engaged_by_formation", "formation_units", "put_alien_orders",
           "put_explorer_orders"]  # fmt: skip


@compiled
def put_explorer_orders(  # type: ignore[no-untyped-def]
    group, target, move, formation, n_e, o_formation, o_target, o_group, o_move, counted,
    counters, new_pending, died_pending,
):  # fmt: skip
    """Most of ``Simulator.apply_explorer_orders`` in one call: the orders (validated by
    the caller) written into the explorers' rows, the decision counted (one decision; the
    living explorers of ``counted`` given a target, by formation:
    :func:`engaged_by_formation`), the tick of the last decision, and the explorers'
    event and pending news cleared. (The formation units are the caller's next call.)"""
    for i in range(n_e):
        formation[i] = o_formation[i]
        target[i] = o_target[i]
        group[i] = o_group[i]
        move[i] = o_move[i]
    counters[C_DECISIONS] += 1.0
    attack, defend = engaged_by_formation(counted, o_target, o_formation, n_e)
    counters[C_ATTACK_ORDERS] += attack
    counters[C_DEFEND_ORDERS] += defend
    counters[C_LAST_DEC] = float(int(counters[C_TICK]))
    counters[C_E_EVENT] = 0.0
    new_pending[:] = False
    died_pending[:] = False


@compiled
def charge_communication(alive, energy, comm_rounds, cost, counters, n_e):  # type: ignore[no-untyped-def]
    """The communication rounds of an explorer decision charged (the rest of
    ``Simulator.apply_explorer_orders``; nothing when no explorer has a round): each living
    explorer with energy left pays its rounds times ``cost``, its energy floored at 0 as
    numpy's ``maximum(0.0, e - rounds * cost)`` floors it (``e - rounds * cost`` itself when
    equal), the energy spent counted, summed as numpy sums it (:func:`..sums.numpy_sum`),
    and the rounds."""
    talks = False
    for i in range(n_e):
        talks = talks or comm_rounds[i] != 0
    if not talks:
        return
    spent = np.empty(n_e)
    rounds = 0
    for i in range(n_e):
        r = comm_rounds[i] if alive[i] and energy[i] > 0 else 0
        x = energy[i] - r * cost
        after = 0.0 if x < 0.0 else x
        spent[i] = energy[i] - after
        energy[i] = after
        rounds += r
    counters[C_E_ENERGY] += 0.0 + numpy_sum(spent, 0, n_e)
    counters[C_COMM] += float(rounds)


@compiled
def put_alien_orders(target, mode, n_e, o_target, o_mode, counters):  # type: ignore[no-untyped-def]
    """``Simulator.apply_alien_orders`` after its checks: the orders written into the
    aliens' rows, the decision counted, the aliens' event cleared."""
    target[n_e:] = o_target
    mode[n_e:] = o_mode
    counters[C_A_DECISIONS] += 1.0
    counters[C_A_EVENT] = 0.0
