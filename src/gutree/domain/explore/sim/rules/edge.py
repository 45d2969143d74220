"""Adapting The Edge (paper, appendix "Unintentional Adversaries Decision", Algorithm 2).

Compiled helpers over convex polygons ``(M, K, 2)`` (counter-clockwise vertices, already
inflated by the body radius, see :mod:`mountains`):

- :func:`ray_hit`: the nearest collision point ``c`` on an agent's route and the tangent
  (edge direction) there.
- :func:`edge_side`: the algorithm's choice. The line ``l`` passes through ``c``
  perpendicular to the tangent; the agents whose own route is collision-free are counted
  on each side of ``l`` (``n`` on the +tangent side, ``m`` on the -tangent side; explorers
  share what they perceive, so every explorer's route status is known). The agent moves
  one step along the tangent towards the larger side and stops on a tie.
- Tie-break (the paper is silent; a persistent tie must not deadlock): after
  ``edge_tie_wait`` ticks stopped on a tie, the agent takes the tangent direction closer
  to the direction of its goal (the shorter detour), +tangent if both are equally close.
- Hysteresis (our choice): once a side is chosen the agent keeps it until its route is
  clear, so the group does not oscillate as counts change.
- :func:`push_out`: a safety projection, so no agent is ever inside a mountain; and
  :func:`on_map`, the clamp that keeps it on the map.
"""

from __future__ import annotations

import math

import numpy as np

from gutree._jit import compiled
from gutree.domain.explore.codes import FloatArray


@compiled
def ray_hit(
    px: float, py: float, ux: float, uy: float, maxlen: float, polys: FloatArray
) -> tuple[float, float, float]:
    """Nearest hit ``t`` of the ray ``p + t u`` (``0 <= t <= maxlen``) with any polygon
    edge, and that edge's unit direction ``(ex, ey)``; ``t = inf`` when none."""
    best = math.inf
    bex = 0.0
    bey = 0.0
    for m in range(polys.shape[0]):
        k = polys.shape[1]
        for e in range(k):
            ax = polys[m, e, 0]
            ay = polys[m, e, 1]
            dx = polys[m, (e + 1) % k, 0] - ax
            dy = polys[m, (e + 1) % k, 1] - ay
            denom = ux * dy - uy * dx
            if abs(denom) < 1e-12:
                continue
            wx = ax - px
            wy = ay - py
            t = (wx * dy - wy * dx) / denom
            s = (wx * uy - wy * ux) / denom
            if 0.0 <= t <= maxlen and 0.0 <= s <= 1.0 and t < best:
                norm = math.hypot(dx, dy)
                best = t
                bex = dx / norm
                bey = dy / norm
    return best, bex, bey


@compiled
def inside(px: float, py: float, polys: FloatArray) -> int:
    """Index of the polygon strictly containing ``p``, or -1."""
    for m in range(polys.shape[0]):
        k = polys.shape[1]
        ok = True
        for e in range(k):
            ax = polys[m, e, 0]
            ay = polys[m, e, 1]
            dx = polys[m, (e + 1) % k, 0] - ax
            dy = polys[m, (e + 1) % k, 1] - ay
            if dx * (py - ay) - dy * (px - ax) <= 0.0:
                ok = False
                break
        if ok:
            return m
    return -1


@compiled
def push_out(px: float, py: float, polys: FloatArray) -> tuple[float, float]:
    """Project ``p`` out of any polygon containing it, across the nearest edge."""
    for _ in range(4):
        m = inside(px, py, polys)
        if m < 0:
            return px, py
        k = polys.shape[1]
        best = math.inf
        nx = 0.0
        ny = 0.0
        for e in range(k):
            ax = polys[m, e, 0]
            ay = polys[m, e, 1]
            dx = polys[m, (e + 1) % k, 0] - ax
            dy = polys[m, (e + 1) % k, 1] - ay
            norm = math.hypot(dx, dy)
            depth = (dx * (py - ay) - dy * (px - ax)) / norm
            if depth < best:
                best = depth
                nx = dy / norm
                ny = -dx / norm
        px += nx * (best + 1e-7)
        py += ny * (best + 1e-7)
    return px, py


@compiled(inline="always")
def on_map(x: float, y: float, w: float, h: float) -> tuple[float, float]:
    """``(x, y)`` clamped onto the map ``[0, w] x [0, h]`` (every move and push ends so)."""
    return min(max(x, 0.0), w), min(max(y, 0.0), h)


@compiled
def edge_side(
    cx: float,
    cy: float,
    ex: float,
    ey: float,
    pos: FloatArray,
    clear: np.ndarray,
    me: int,
) -> int:
    """+1 / -1: the tangent side holding more collision-free agents; 0 on a tie.

    ``clear[k]`` is True for living agents whose route is collision-free; ``me`` is
    excluded from the count.
    """
    n_plus = 0
    n_minus = 0
    for k in range(pos.shape[0]):
        if k == me or not clear[k]:
            continue
        side = (pos[k, 0] - cx) * ex + (pos[k, 1] - cy) * ey
        if side > 0.0:
            n_plus += 1
        elif side < 0.0:
            n_minus += 1
    if n_plus > n_minus:
        return 1
    if n_minus > n_plus:
        return -1
    return 0


@compiled
def tie_break(ex: float, ey: float, gx: float, gy: float) -> int:
    """The tangent direction closer to the goal direction ``g``; +1 when equal."""
    return -1 if ex * gx + ey * gy < -1e-12 else 1
