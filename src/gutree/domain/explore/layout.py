"""The start layout of the explorers, and the checks that it makes sense.

:func:`start_positions` places the explorers (the Patrol formation centred on the start
point, facing the treasure, translated inside the map if it sticks out);
:func:`layout_problem` says why a layout makes no sense (an explorer outside the map,
inside a mountain, within the treasure's circling radius, or inside the alien zone), in
one line naming the fields. ``ExploreConfig`` runs the check when a config is made (a
``LayoutError``), so a layout that cannot be played is refused before any trial; the
simulator's start (``sim/world.py::initial_state``) uses the same positions. The module
reads a config through its fields (``registry/fields.py``), so it imports neither the
config nor the simulator.
"""

from __future__ import annotations

import math

import numpy as np

from gutree.domain.explore.codes import PATROL, BoolArray, FloatArray
from gutree.domain.explore.registry.fields import ConfigFields
from gutree.domain.explore.sim.mountains import mountain_polygons
from gutree.domain.explore.sim.rules.edge import inside
from gutree.domain.explore.sim.rules.formations import formation_offsets


def start_positions(config: ConfigFields) -> FloatArray:
    """The explorers' start: the Patrol formation centred on the start point, facing the
    treasure, translated (as a whole) inside the map if it sticks out. No randomness."""
    c = config
    n_e = c.n_explorers
    fx, fy = c.treasure_x - c.start_x, c.treasure_y - c.start_y
    norm = math.hypot(fx, fy)
    fx, fy = fx / norm, fy / norm
    off = formation_offsets(PATROL, n_e, c.formation_spacing, c.patrol_arm)
    off -= off.mean(axis=0)
    pos = np.empty((n_e, 2))
    pos[:, 0] = c.start_x + off[:, 0] * fx - off[:, 1] * fy
    pos[:, 1] = c.start_y + off[:, 0] * fy + off[:, 1] * fx
    body = c.explorer_body_radius
    for axis, size in ((0, c.map_width), (1, c.map_height)):
        low, high = pos[:, axis].min() - body, pos[:, axis].max() + body
        if high - low <= size:  # translate the whole formation inside the map
            pos[:, axis] += max(0.0, -low) - max(0.0, high - size)
    return pos


def layout_problem(config: ConfigFields) -> str | None:
    """Why the start layout makes no sense (None if it does): an explorer would start
    outside the map, inside a mountain, within the treasure's circling radius or inside
    the alien zone (arrows of ten always; one arrow where ``start_outside_zone`` says so:
    explore_v0, kept as it played, lets its arrow reach into the zone from 18 explorers
    on). The message names the fields involved."""
    c = config
    pos = start_positions(c)
    body = c.explorer_body_radius
    sizes = "n_explorers, formation_spacing"
    checks = (
        (_outside_map(pos, body, c), f"{sizes}, map_width, map_height", "outside the map"),
        (_in_mountain(pos, c), f"{sizes}, start_x, start_y, n_mountains, mountain_*",
         "inside a mountain"),
        (_near_treasure(pos, c), f"{sizes}, start_x, treasure_x, circling_radius",
         f"within circling_radius = {c.circling_radius} of the treasure (won at tick 0)"),
        (_in_alien_zone(pos, c) & (c.patrol_arm > 0 or c.start_outside_zone),
         f"{sizes}, start_x, alien_zone_x_min, alien_zone_margin",
         f"inside the alien zone (x in [{c.alien_zone_x_min}, {c.alien_zone_x_max}])"),
    )  # fmt: skip
    for bad, fields, where in checks:
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            return (f"ExploreConfig.{{{fields}}}: explorer {i} would start at "
                    f"({pos[i, 0]:.1f}, {pos[i, 1]:.1f}), {where}; {int(bad.sum())} of "
                    f"{len(pos)} explorers do (a larger map: ExploreConfig.for_teams)")  # fmt: skip
    return None


def _outside_map(pos: FloatArray, body: float, c: ConfigFields) -> BoolArray:
    out: BoolArray = (
        (pos[:, 0] < body) | (pos[:, 0] > c.map_width - body)
        | (pos[:, 1] < body) | (pos[:, 1] > c.map_height - body)
    )  # fmt: skip
    return out


def _in_mountain(pos: FloatArray, c: ConfigFields) -> BoolArray:
    polys = mountain_polygons(c, c.explorer_body_radius)
    return np.array([inside(x, y, polys) >= 0 for x, y in pos], dtype=np.bool_)


def _near_treasure(pos: FloatArray, c: ConfigFields) -> BoolArray:
    d2 = (pos[:, 0] - c.treasure_x) ** 2 + (pos[:, 1] - c.treasure_y) ** 2
    out: BoolArray = d2 <= c.circling_radius**2
    return out


def _in_alien_zone(pos: FloatArray, c: ConfigFields) -> BoolArray:
    y_low, y_high = c.alien_zone_margin, c.map_height - c.alien_zone_margin
    out: BoolArray = (
        (pos[:, 0] >= c.alien_zone_x_min) & (pos[:, 0] <= c.alien_zone_x_max)
        & (pos[:, 1] >= y_low) & (pos[:, 1] <= y_high)
    )  # fmt: skip
    return out


__all__ = ["layout_problem", "start_positions"]
