"""The simulator's parameters, named once: :class:`Params` lists them, :data:`INDEX` names
their places in the kernels' vector.

:func:`pack_params` copies the :class:`~gutree.domain.explore.config.ExploreConfig`
fields that the tick loop reads into a float64 vector, in the order of the fields of
:class:`Params`; a kernel reads one as ``p[I.step_length]`` with
``from gutree.domain.explore.sim.params import INDEX as I`` (numba folds ``I.step_length``,
a field of a global ``NamedTuple`` of ints, into a constant). A field of ``Params`` with
the name of a config field is copied from it; the others are derived here
(:func:`retreat_clear_ticks`). Adding a rule parameter is two edits: the field in
``ExploreConfig`` (with its validation and docs) and the same name in ``Params``; the
rule then reads ``p[I.<name>]``. (The vector itself, not a ``NamedTuple`` of floats,
crosses into numba: the dispatcher types a tuple argument field by field, which costs
about 1.6 us a call, and the PettingZoo env calls the loop once a step.)
``tests/domain/explore/sim/test_params.py`` holds the list of config fields the kernels do
not read; every other field must be in ``Params``.

Also here: the event bits the tick loop returns to Python.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from gutree.domain.explore.codes import FloatArray
from gutree.domain.explore.config import DISENGAGE, ExploreConfig

#: Event bits returned by the tick loop (:func:`gutree.domain.explore.sim.loop.run_ticks`).
EV_EXPLORER, EV_ALIEN, EV_DONE = 1, 2, 4


class Params(NamedTuple):
    """What the compiled rules read, all floats (durations in ticks): the names and the
    order of the kernels' parameter vector."""

    step_length: float
    explorer_sensing_range: float
    alien_sensing_range: float
    explorer_attack_range: float
    alien_attack_range: float
    explorer_body_radius: float
    alien_body_radius: float
    explorer_move_cost: float
    alien_move_cost: float
    explorer_attack_cost: float
    alien_attack_cost: float
    explorer_hp_per_hit: float
    alien_hp_per_hit: float
    initial_energy: float
    min_defence_fraction: float
    attack_period: float
    strong_modifier: float
    weak_modifier: float
    formation_spacing: float
    circling_radius: float
    treasure_x: float
    treasure_y: float
    start_x: float
    start_y: float
    edge_tie_wait: float
    step_limit: float
    redecision_period: float
    map_width: float
    map_height: float
    #: derived: :func:`retreat_clear_ticks`
    retreat_clear_ticks: float
    patrol_arm: float
    #: 1.0 when bodies may not overlap (``ExploreConfig.bodies``, a bool)
    bodies: float
    #: derived: ``ExploreConfig.disengage`` as its index in ``DISENGAGE``
    disengage_rule: float
    disengage_fraction: float
    #: set by the simulator from the explorer policy (contract: ``needs_watch``): an
    #: explorer whose HP (energy) falls below it triggers a decision; -1 = not watched
    watch_hp: float
    watch_energy: float
    #: 1.0 when aliens guard their posts (``ExploreConfig.alien_guard``, explore_v2)
    alien_guard: float
    #: derived: :func:`alien_engage_range`
    alien_engage_range: float
    alien_leash: float
    attack_band: float
    defend_away: float
    body_passes: float


#: Index of each field in the float vector the kernels take (``p[I.step_length]``).
INDEX = Params(*range(len(Params._fields)))

#: ``Params`` fields that are not config fields (computed by :func:`pack_params`).
DERIVED = (
    "retreat_clear_ticks",
    "disengage_rule",
    "watch_hp",
    "watch_energy",
    "alien_engage_range",
)


def retreat_clear_ticks(c: ExploreConfig) -> int:
    """Ticks without perceiving any living alien after which a retreat is over: the time
    an explorer needs to cross its own sensing range (a hysteresis, no free constant)."""
    return max(1, math.ceil(c.explorer_sensing_range / c.step_length))


def pack_params(c: ExploreConfig) -> FloatArray:
    """The config's simulator fields as the kernels' float vector (order: ``Params``)."""
    derived = {
        "retreat_clear_ticks": float(retreat_clear_ticks(c)),
        "disengage_rule": float(DISENGAGE.index(c.disengage)),
        "watch_hp": -1.0,
        "watch_energy": -1.0,
        "alien_engage_range": alien_engage_range(c),
    }
    values = {
        name: derived[name] if name in derived else float(getattr(c, name))
        for name in Params._fields
    }
    values.update(attack_reaches(c))
    return np.array([values[name] for name in Params._fields], dtype=np.float64)


def alien_engage_range(c: ExploreConfig) -> float:
    """The range within which an alien takes, and keeps, an explorer as its target: its
    sensing range, or with guarding aliens (``alien_guard``, explore_v2) its reaction
    range."""
    return float(c.alien_reaction_range if c.alien_guard else c.alien_sensing_range)


def attack_reaches(c: ExploreConfig) -> dict[str, float]:
    """The centre distances within which each side hits (``ExploreConfig.reach``): the
    attack ranges themselves (``centre``), or plus both body radii (``surface``: the range
    is measured from the attacker's surface to the target's). Every rule that reads an
    attack range (combat, the explorers' hold and slots, the aliens' stop) reads these."""
    radii = c.explorer_body_radius + c.alien_body_radius if c.reach == "surface" else 0.0
    return {
        "explorer_attack_range": c.explorer_attack_range + radii,
        "alien_attack_range": c.alien_attack_range + radii,
    }


def watch_needs(p: FloatArray, levels: tuple[float, float] | None) -> None:
    """Put the explorer policy's needs levels (HP, energy) into ``p`` (None: unwatched)."""
    hp, energy = levels if levels is not None else (-1.0, -1.0)
    p[int(INDEX.watch_hp)], p[int(INDEX.watch_energy)] = float(hp), float(energy)


__all__ = ["DERIVED", "EV_ALIEN", "EV_DONE", "EV_EXPLORER", "Params", "alien_engage_range",
           "attack_reaches",
           "pack_params", "retreat_clear_ticks"]  # fmt: skip
