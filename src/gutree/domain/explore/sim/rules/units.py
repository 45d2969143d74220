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


__all__ = ["engaged_by_formation", "formation_units"]
