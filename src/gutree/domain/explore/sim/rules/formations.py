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
- **Circle**: a ring of radius ``circle_ring * circling_radius`` around the treasure
  (``coverage.png``), see :func:`circle_slots`.

The offsets are relative to the formation's *front point* (largest x); the kernels place
that point at a stand-off from the target (see ``docs/explore-domain.md``). Who forms a
formation with whom is :mod:`.units`. The shapes depend on nothing but their arguments
(no perception, no config), so the start layout (``domain/explore/layout.py``) and its
checks, run when a config is made, use them.
"""

from __future__ import annotations

import math

import numpy as np

from gutree._jit import compiled
from gutree.domain.explore.codes import ATTACK, DEFEND, FloatArray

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
    treasure once it is reached (the trial is won at that tick), at ``radius =
    circle_ring * circling_radius`` (``ExploreConfig``)."""
    theta = 2.0 * np.pi * np.arange(n) / max(n, 1)
    points: FloatArray = np.asarray(centre, dtype=np.float64) + radius * np.stack(
        [np.cos(theta), np.sin(theta)], axis=1
    )
    return points
