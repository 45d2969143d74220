"""Formation shapes, group splits and slot assignment.

Shapes (paper, figure 1: patrolling, attacking, defending, coverage), as slot offsets in the
group's frame (x forward, y to the left), ``spacing`` apart:

- **Patrol**: an arrow (``patroling.png``: a column ahead of a junction and two arms
  trailing back at 45 degrees). Slot 0 is the junction; slot ``s >= 1`` goes to depth
  ``(s - 1) // 3 + 1`` on the column (arm 0) or the left / right arm (arms 1, 2). In
  explore_v0 (``patrol_arm = 0``) there is one arrow, its arms a third of the team each
  (32 map units at 25 explorers). In explore_v1 (``patrol_arm = 3``, the figure's arrow
  of ten) the arms hold ``patrol_arm`` members and a larger team gets more arrows,
  standing side by side one arrow's span plus ``spacing`` apart, centred on the axis, at
  most ``max(3, ceil(sqrt(arrows)))`` to a row, further rows ``(patrol_arm + 2) *
  spacing`` behind: slot ``s`` is member ``s % (1 + 3 * patrol_arm)`` of arrow
  ``s // (1 + 3 * patrol_arm)``.
- **Attack**: a triangle with its apex towards the target; row ``r`` holds ``r + 1``
  members (``attacking.png``).
- **Defend**: a regular polygon, one member a vertex, edge length ``spacing``, the front
  vertex towards the target (``defending.png``).
- **Circle**: a ring of radius ``0.8 * circling_radius`` around the treasure
  (``coverage.png``), see :func:`circle_slots`.

The offsets are relative to the formation's *front point* (largest x); the kernels place
that point at a stand-off from the target (see ``docs/explore-domain.md``).

Formation units (:func:`formation_units`): a formation is laid out per *unit*, not per
group index: the living ADVANCE explorers that share their group, their target and their
cluster of the observation graph (explorers within sensing range, transitively) at the
decision. Explorers of different clusters or with different targets never share one
formation centre, even when a policy gives them the same group index.
"""

from __future__ import annotations

import math

import numpy as np

from gutree._jit import compiled
from gutree.domain.explore.codes import ADVANCE, ATTACK, DEFEND, FloatArray, IntArray
from gutree.domain.explore.sim.grid import build, gather, one_cell, scratch
from gutree.domain.explore.sim.perception import in_range

_SQRT3_2 = math.sqrt(3.0) / 2.0
_COS45 = math.sqrt(0.5)


@compiled
def slot_offset(
    formation: int, slot: int, n: int, spacing: float, arm: int = 0
) -> tuple[float, float]:
    """Offset ``(x, y)`` of ``slot`` in a formation of ``n`` members (front point at 0);
    ``arm`` is the Patrol arms' length in members (0: one arrow, explore_v0)."""
    if n <= 1:
        return 0.0, 0.0
    if formation == ATTACK:
        r = int((math.sqrt(8.0 * slot + 1.0) - 1.0) / 2.0)
        while (r + 1) * (r + 2) // 2 <= slot:
            r += 1
        while r * (r + 1) // 2 > slot:
            r -= 1
        c = slot - r * (r + 1) // 2
        return -r * spacing * _SQRT3_2, (c - r / 2.0) * spacing
    if formation == DEFEND:
        if n == 2:
            return 0.0, (slot - 0.5) * spacing
        radius = spacing / (2.0 * math.sin(math.pi / n))
        theta = 2.0 * math.pi * slot / n
        return -radius + radius * math.cos(theta), radius * math.sin(theta)
    if arm <= 0:
        ox, oy = _arrow_offset(slot, n, spacing)
    else:
        ox, oy = _patrol_offset(slot, n, spacing, arm)
    return ox, oy


@compiled
def _arrow_offset(slot: int, n: int, spacing: float) -> tuple[float, float]:
    """explore_v0's Patrol: one arrow whose arms hold a third of the team each."""
    depth_max = (n - 2) // 3 + 1
    front = depth_max * spacing
    if slot == 0:
        return -front, 0.0
    depth = (slot - 1) // 3 + 1
    arm = (slot - 1) % 3
    if arm == 0:
        return depth * spacing - front, 0.0
    side = 1.0 if arm == 1 else -1.0
    return -depth * spacing * _COS45 - front, side * depth * spacing * _COS45


@compiled
def _patrol_offset(slot: int, n: int, spacing: float, arm: int) -> tuple[float, float]:
    """explore_v1's Patrol: arrows of ``1 + 3 * arm`` members abreast (module docstring);
    the first arrow's column tip is the front point (largest x = 0)."""
    size = 1 + 3 * arm
    arrows = (n + size - 1) // size
    per_row = max(3, math.ceil(math.sqrt(arrows)))  # arrows abreast in a row
    cols = min(arrows, per_row)
    a = slot // size
    k = slot % size
    first = min(n, size)  # the first arrow is the fullest: its column is the longest
    front = ((first - 2) // 3 + 1) * spacing
    width = 2.0 * arm * spacing * _COS45 + spacing  # one arrow's span plus a gap
    stride = (arm + 2) * spacing  # rows behind: no member nearer than spacing
    row, col = a // per_row, a % per_row
    y0 = (col - (cols - 1) / 2.0) * width
    front += row * stride
    if k == 0:
        return -front, y0
    depth = (k - 1) // 3 + 1
    branch = (k - 1) % 3
    if branch == 0:
        return depth * spacing - front, y0
    side = 1.0 if branch == 1 else -1.0
    return -depth * spacing * _COS45 - front, y0 + side * depth * spacing * _COS45


def formation_offsets(formation: int, n: int, spacing: float, arm: int = 0) -> FloatArray:
    """All ``n`` slot offsets of a formation as an ``(n, 2)`` array (for tests, renders)."""
    out = np.zeros((n, 2))
    for s in range(n):
        out[s] = slot_offset(formation, s, n, spacing, arm)
    return out


def circle_slots(n: int, centre: FloatArray, radius: float) -> FloatArray:
    """``n`` evenly spaced points on a circle of ``radius`` around ``centre``: circling the
    treasure once it is reached (the trial is won at that tick; renders use this)."""
    theta = 2.0 * np.pi * np.arange(n) / max(n, 1)
    points: FloatArray = np.asarray(centre, dtype=np.float64) + radius * np.stack(
        [np.cos(theta), np.sin(theta)], axis=1
    )
    return points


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
