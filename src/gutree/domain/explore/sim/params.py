"""The tick loop's parameter vector: its slots are named once, in the registry.

:data:`Params` names the slots of the float64 vector the compiled rules read and
:data:`INDEX` their places: a kernel reads ``p[I.step_length]`` with ``from
gutree.domain.explore.sim.params import INDEX as I`` (numba folds ``I.step_length``, a
field of a global ``NamedTuple`` of ints, into a constant). Both are made from the
parameter registry (``registry/fields.py``): a parameter whose record lists the vector
``"sim"`` has its slot, followed by the derived slots (``registry/parameters.py``,
``SIM_DERIVED``) that :func:`derived_slots` computes here. Adding a rule parameter is its
record in the registry; the rule then reads ``p[I.<name>]`` (``docs/extending.md``). (The
vector itself, not a ``NamedTuple`` of floats, crosses into numba: the dispatcher types a
tuple argument field by field, which costs about 1.6 us a call, and the PettingZoo env
calls the loop once a step.)

Also here: the event bits the tick loop returns to Python.
"""

# jit-folded: compiled code folds these values in (gutree._jit keys its cache on this file)
from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from gutree.domain.explore.codes import FloatArray
from gutree.domain.explore.config import DISENGAGE, ExploreConfig
from gutree.domain.explore.registry.fields import INDEX, Params

#: Event bits returned by the tick loop (:func:`gutree.domain.explore.sim.loop.run_ticks`).
EV_EXPLORER, EV_ALIEN, EV_DONE = 1, 2, 4


def retreat_clear_ticks(c: ExploreConfig) -> int:
    """Ticks without perceiving any living alien after which a retreat is over: the time
    an explorer needs to cross its own sensing range (a hysteresis, no free constant)."""
    return max(1, math.ceil(c.explorer_sensing_range / c.step_length))


def attack_reaches(c: ExploreConfig) -> dict[str, float]:
    """The centre distances within which each side hits (``ExploreConfig.reach``): the
    attack ranges themselves (``centre``), or plus both body radii (``surface``: the range
    is measured from the attacker's surface to the target's). Every rule that reads an
    attack range (combat, the explorers' hold and slots, the aliens' stop) reads these."""
    radii = c.explorer_body_radius + c.alien_body_radius if c.reach == "surface" else 0.0
    return {
        "explorer_reach": c.explorer_attack_range + radii,
        "alien_reach": c.alien_attack_range + radii,
    }


def alien_engage_range(c: ExploreConfig) -> float:
    """The range within which an alien takes, and keeps, an explorer as its target: its
    sensing range, or with guarding aliens (``alien_guard``, explore_v2) its reaction
    range."""
    return float(c.alien_reaction_range if c.alien_guard else c.alien_sensing_range)


def derived_slots(c: ExploreConfig) -> dict[str, float]:
    """The vector's derived slots (``SIM_DERIVED``) for ``c``: the reaches, the retreat's
    hysteresis, the disengagement rule's code, and the needs levels unwatched (-1; the
    simulator sets them from the explorer policy, :func:`watch_needs`)."""
    return {
        **attack_reaches(c),
        "retreat_clear_ticks": float(retreat_clear_ticks(c)),
        "disengage_rule": float(DISENGAGE.index(c.disengage)),
        "watch_hp": -1.0,
        "watch_energy": -1.0,
        "alien_engage_range": alien_engage_range(c),
    }


def pack_params(c: ExploreConfig, slots: Sequence[str] = Params._fields) -> FloatArray:
    """The kernels' float vector of ``c`` (order: ``slots``, default :data:`Params`): each
    slot is the config field of its name, or a derived slot (:func:`derived_slots`)."""
    derived = derived_slots(c)
    values = [derived[name] if name in derived else float(getattr(c, name)) for name in slots]
    return np.array(values, dtype=np.float64)


def watch_needs(p: FloatArray, levels: tuple[float, float] | None) -> None:
    """Put the explorer policy's needs levels (HP, energy) into ``p`` (None: unwatched)."""
    hp, energy = levels if levels is not None else (-1.0, -1.0)
    p[int(INDEX.watch_hp)], p[int(INDEX.watch_energy)] = float(hp), float(energy)


__all__ = ["EV_ALIEN", "EV_DONE", "EV_EXPLORER", "INDEX", "Params", "alien_engage_range",
           "attack_reaches", "derived_slots", "pack_params", "retreat_clear_ticks",
           "watch_needs"]  # fmt: skip
