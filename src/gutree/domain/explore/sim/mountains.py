"""Mountains: static convex obstacles (regular polygons) between start and treasure.

Placement rule (the paper shows two mountains the explorers must pass between; it gives
no coordinates): with ``n_mountains = 1`` one mountain centred on the start-treasure line;
with ``n_mountains = 2`` two mountains side by side across that line, leaving a pass
``mountain_gap`` wide on the line; in both cases at the fraction ``mountain_position`` of
the way from the start to the treasure (0.5, the midpoint, by default). Each is a regular
``mountain_sides``-gon of circumradius ``mountain_radius`` with a flat edge facing the
start. Vertices are counter-clockwise.

For collision an agent is a point and the mountain is inflated by the agent's body
radius: a regular polygon of circumradius ``R + body / cos(pi / k)`` contains the
Minkowski sum of the mountain and the body disc, so a point outside it keeps the body
clear of the mountain.
"""

from __future__ import annotations

import math

import numpy as np

from gutree.domain.explore.codes import FloatArray
from gutree.domain.explore.registry.fields import ConfigFields


def mountain_centres(config: ConfigFields) -> FloatArray:
    """Centres ``(n_mountains, 2)`` by the placement rule above."""
    sx, sy, tx, ty = config.start_x, config.start_y, config.treasure_x, config.treasure_y
    f = config.mountain_position
    mx, my = sx + f * (tx - sx), sy + f * (ty - sy)
    if config.n_mountains == 0:
        return np.zeros((0, 2))
    if config.n_mountains == 1:
        return np.array([[mx, my]])
    length = math.hypot(tx - sx, ty - sy)
    nx, ny = -(ty - sy) / length, (tx - sx) / length  # left normal of the route
    half = config.mountain_gap / 2.0 + config.mountain_radius
    return np.array([[mx + nx * half, my + ny * half], [mx - nx * half, my - ny * half]])


def regular_polygon(centre: FloatArray, radius: float, sides: int) -> FloatArray:
    """Counter-clockwise vertices ``(sides, 2)``, a flat edge facing -x and +x (even k)."""
    theta = math.pi / sides + 2.0 * math.pi * np.arange(sides) / sides
    points: FloatArray = np.asarray(centre, dtype=np.float64) + radius * np.stack(
        [np.cos(theta), np.sin(theta)], axis=1
    )
    return points


def mountain_polygons(config: ConfigFields, inflate: float = 0.0) -> FloatArray:
    """Polygons ``(n_mountains, mountain_sides, 2)``, inflated for a body of ``inflate``."""
    k = config.mountain_sides
    radius = config.mountain_radius + inflate / math.cos(math.pi / k)
    centres = mountain_centres(config)
    out = np.zeros((centres.shape[0], k, 2))
    for m in range(centres.shape[0]):
        out[m] = regular_polygon(centres[m], radius, k)
    return out
