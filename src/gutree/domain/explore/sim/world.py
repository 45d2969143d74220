"""Initial layout of a trial, drawn from the trial's Generator.

- Explorers start in Patrol formation (``formation_spacing`` apart) centred on the start
  point, facing the treasure (paper: "the explorers group as Patrol formation"); if the
  formation sticks out of the map (bodies included) it is translated, as a whole, inside
  (``domain/explore/layout.py``, beside the checks that a config's layout makes sense).
- Aliens are scattered uniformly at random in the band ``alien_zone_x_min <= x <=
  alien_zone_x_max``, ``alien_zone_margin <= y <= map_height - alien_zone_margin``
  between start and treasure, blocking the route (paper: "randomly distributed"); a draw
  inside a mountain is redrawn (up to 100 times, then pushed out of it).
- Everyone starts with ``initial_hp`` and ``initial_energy``; no targets.
"""

from __future__ import annotations

import math

import numpy as np

from gutree.domain.explore.codes import PATROL
from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.layout import start_positions
from gutree.domain.explore.sim.mountains import mountain_polygons
from gutree.domain.explore.sim.rules.edge import inside, push_out
from gutree.domain.explore.sim.state import ExploreState, empty_state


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
