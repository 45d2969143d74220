"""Perception and the observation / communication graphs; the views handed to policies.

- Explorer i perceives living alien j when their distance is at most
  ``explorer_sensing_range``; alien j perceives living explorer i within
  ``alien_sensing_range`` (paper: aliens "notice" explorers within their sensing range).
- Observation graph: living explorers within sensing range of each other.
  Communication graph: living explorers within ``communication_range`` (larger than the
  sensing range, paper appendix A). No self loops. Which graph a policy uses (none,
  observation, complete) is its communication mode (``gutree.policies``).
- The explorers' view carries the truth about every alien perceived by at least one
  explorer (shared perception); information models decide what a policy may use.
"""

from __future__ import annotations

import numpy as np

from gutree.domain.explore.codes import BoolArray, FloatArray
from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.contract import AlienView, ExplorerView
from gutree.domain.explore.sim.state import ExploreState


def within(a: FloatArray, alive_a: BoolArray, b: FloatArray, alive_b: BoolArray,
           radius: float) -> BoolArray:  # fmt: skip
    """``(len(a), len(b))`` bool: living pairs at distance ``<= radius``."""
    d2 = ((a[:, None, :] - b[None, :, :]) ** 2).sum(axis=2)
    out: BoolArray = (d2 <= radius * radius) & alive_a[:, None] & alive_b[None, :]
    return out


def graph(pos: FloatArray, alive: BoolArray, radius: float) -> BoolArray:
    """Symmetric proximity graph of living agents, no self loops."""
    g = within(pos, alive, pos, alive, radius)
    np.fill_diagonal(g, False)
    return g


def _ro(a: np.ndarray) -> np.ndarray:
    a = np.array(a, copy=True)
    a.setflags(write=False)
    return a


def explorer_view(s: ExploreState, c: ExploreConfig) -> ExplorerView:
    """The explorers' view of ``s`` (read-only copies)."""
    n_e = s.n_explorers
    e, a = slice(0, n_e), slice(n_e, None)
    perceived = within(s.pos[e], s.alive[e], s.pos[a], s.alive[a], c.explorer_sensing_range)
    seen: BoolArray = np.asarray(perceived.any(axis=0), dtype=np.bool_)
    mask: FloatArray = seen.astype(np.float64)
    hp_lost = c.initial_hp - s.hp[e]
    return ExplorerView(
        tick=s.tick,
        positions=_ro(s.pos[e]),
        hp=_ro(s.hp[e]),
        energy=_ro(s.energy[e]),
        alive=_ro(s.alive[e]),
        unit_attack_cost=_ro(np.full(n_e, c.explorer_attack_cost)),
        attack_ability=_ro(c.explorer_gamma * s.energy[e]),
        defence_ability=_ro(c.explorer_delta * s.energy[e]),
        formation=_ro(s.formation[e]),
        group=_ro(s.group[e]),
        target=_ro(s.target[e]),
        move=_ro(s.move[e]),
        perceived=_ro(perceived),
        alien_perceived=_ro(seen),
        alien_positions=_ro(s.pos[a] * mask[:, None]),
        alien_hp=_ro(s.hp[a] * mask),
        alien_energy=_ro(s.energy[a] * mask),
        alien_alive=_ro(seen & s.alive[a]),
        alien_unit_attack_cost=_ro(c.alien_attack_cost * mask),
        alien_attack_ability=_ro(c.alien_gamma * s.energy[a] * mask),
        alien_defence_ability=_ro(c.alien_delta * s.energy[a] * mask),
        new_aliens=_ro(s.new_pending),
        died=_ro(s.died_pending),
        hp_uc=_ro(s.hp_uc),
        hp_asc=float(hp_lost.mean()) if n_e else 0.0,
        observation=_ro(graph(s.pos[e], s.alive[e], c.explorer_sensing_range)),
        communication=_ro(graph(s.pos[e], s.alive[e], c.communication_range)),
        treasure=_ro(np.array([c.treasure_x, c.treasure_y])),
        alien_target=_ro(np.where(seen, s.target[a], -1)),
        alien_mode=_ro(np.where(seen, s.mode[a], 0)),
    )


def alien_view(s: ExploreState, c: ExploreConfig) -> AlienView:
    """The aliens' view of ``s`` (read-only copies)."""
    n_e = s.n_explorers
    e, a = slice(0, n_e), slice(n_e, None)
    perceived = within(s.pos[a], s.alive[a], s.pos[e], s.alive[e], c.alien_sensing_range)
    tgt = s.target[a]
    valid = (tgt >= 0) & perceived[np.arange(tgt.size), np.maximum(tgt, 0)]
    return AlienView(
        tick=s.tick,
        positions=_ro(s.pos[a]),
        hp=_ro(s.hp[a]),
        energy=_ro(s.energy[a]),
        alive=_ro(s.alive[a]),
        unit_attack_cost=_ro(np.full(s.n_aliens, c.alien_attack_cost)),
        attack_ability=_ro(c.alien_gamma * s.energy[a]),
        target=_ro(tgt),
        mode=_ro(s.mode[a]),
        perceived=_ro(perceived),
        explorer_positions=_ro(s.pos[e]),
        explorer_hp=_ro(s.hp[e]),
        explorer_energy=_ro(s.energy[e]),
        explorer_attack_ability=_ro(c.explorer_gamma * s.energy[e]),
        explorer_alive=_ro(s.alive[e]),
        neighbours=_ro(graph(s.pos[a], s.alive[a], c.alien_sensing_range)),
        needs_target=_ro(s.alive[a] & ~valid),
    )
