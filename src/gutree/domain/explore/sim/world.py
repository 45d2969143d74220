"""Initial layout of a trial, drawn from the trial's Generator.

- Explorers start in Patrol formation (``formation_spacing`` apart) centred on the start
  point, facing the treasure (paper: "the explorers group as Patrol formation"); if the
  formation sticks out of the map (bodies included) it is translated, as a whole, inside.
- Aliens are scattered uniformly at random in the band ``alien_zone_x_min <= x <=
  alien_zone_x_max``, ``alien_zone_margin <= y <= map_height - alien_zone_margin``
  between start and treasure, blocking the route (paper: "randomly distributed"); a draw
  inside a mountain is redrawn (up to 100 times, then pushed out of it).
- Everyone starts with ``initial_hp`` and ``initial_energy``; no targets.
"""

from __future__ import annotations

import math

import numpy as np

from gutree.domain.explore.codes import PATROL, BoolArray, FloatArray
from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.sim.mountains import mountain_polygons
from gutree.domain.explore.sim.rules.edge import inside, push_out
from gutree.domain.explore.sim.rules.formations import formation_offsets
from gutree.domain.explore.sim.state import ExploreState, empty_state


def start_positions(config: ExploreConfig) -> FloatArray:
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


def layout_problem(config: ExploreConfig) -> str | None:
    """Why the start layout makes no sense (None if it does): an explorer would start
    outside the map, inside a mountain, within the treasure's circling radius or inside
    the alien zone. The message names the fields involved."""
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
        (_in_alien_zone(pos, c) & (c.patrol_arm > 0),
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


def _outside_map(pos: FloatArray, body: float, c: ExploreConfig) -> BoolArray:
    out: BoolArray = (
        (pos[:, 0] < body) | (pos[:, 0] > c.map_width - body)
        | (pos[:, 1] < body) | (pos[:, 1] > c.map_height - body)
    )  # fmt: skip
    return out


def _in_mountain(pos: FloatArray, c: ExploreConfig) -> BoolArray:
    polys = mountain_polygons(c, c.explorer_body_radius)
    return np.array([inside(x, y, polys) >= 0 for x, y in pos], dtype=np.bool_)


def _near_treasure(pos: FloatArray, c: ExploreConfig) -> BoolArray:
    d2 = (pos[:, 0] - c.treasure_x) ** 2 + (pos[:, 1] - c.treasure_y) ** 2
    out: BoolArray = d2 <= c.circling_radius**2
    return out


def _in_alien_zone(pos: FloatArray, c: ExploreConfig) -> BoolArray:
    y_low, y_high = c.alien_zone_margin, c.map_height - c.alien_zone_margin
    out: BoolArray = (
        (pos[:, 0] >= c.alien_zone_x_min) & (pos[:, 0] <= c.alien_zone_x_max)
        & (pos[:, 1] >= y_low) & (pos[:, 1] <= y_high)
    )  # fmt: skip
    return out


def initial_state(config: ExploreConfig, rng: np.random.Generator) -> ExploreState:
    """Return the trial's starting state (draws ``2 * n_aliens`` uniforms or more)."""
    c = config
    s = empty_state(c.n_explorers, c.n_aliens)
    n_e = c.n_explorers
    fx, fy = c.treasure_x - c.start_x, c.treasure_y - c.start_y
    norm = math.hypot(fx, fy)
    fx, fy = fx / norm, fy / norm
    s.pos[:n_e] = start_positions(c)
    for axis, size in ((0, c.map_width), (1, c.map_height)):
        s.pos[:n_e, axis] = np.clip(s.pos[:n_e, axis], 0.0, size)
    s.heading[:n_e] = math.atan2(fy, fx)
    s.heading[n_e:] = math.atan2(-fy, -fx)
    _place_aliens(s, c, rng)
    s.hp[:] = c.initial_hp
    s.energy[:] = c.initial_energy
    s.formation[:] = PATROL
    return s


def _place_aliens(s: ExploreState, c: ExploreConfig, rng: np.random.Generator) -> None:
    """Aliens uniformly in the alien zone (a draw inside a mountain is redrawn, up to 100
    times, then pushed out; with bodies, a draw on another body is redrawn too)."""
    n_e = c.n_explorers
    polys = mountain_polygons(c, c.alien_body_radius)
    y_low, y_high = c.alien_zone_margin, c.map_height - c.alien_zone_margin
    for j in range(c.n_aliens):
        x = y = 0.0
        for _ in range(100):
            x = float(rng.uniform(c.alien_zone_x_min, c.alien_zone_x_max))
            y = float(rng.uniform(y_low, y_high))
            if inside(x, y, polys) < 0 and not (c.bodies and _on_a_body(s, c, n_e + j, x, y)):
                break
        x, y = push_out(x, y, polys)
        s.pos[n_e + j] = (x, y)


def _on_a_body(s: ExploreState, c: ExploreConfig, j: int, x: float, y: float) -> bool:
    """Alien ``j`` at (x, y) would overlap an explorer or an alien placed before it."""
    n_e = c.n_explorers
    reach = np.where(np.arange(j) < n_e, c.explorer_body_radius, c.alien_body_radius)
    reach = reach + c.alien_body_radius
    d2 = (s.pos[:j, 0] - x) ** 2 + (s.pos[:j, 1] - y) ** 2
    return bool((d2 < reach**2).any())
