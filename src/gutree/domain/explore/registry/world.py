"""A world version as a declaration: :class:`World`, :class:`Change`, :class:`Free`.

A :class:`World` is a base (another world, or the registry's defaults), the rule switches
it turns on, the other values it sets, one line of provenance for each change, and its
free scales (what ``gutree calibrate`` may vary). It is plain data: the registry
(:mod:`.registry`) checks it against the parameters and resolves its values. The
declarations themselves are in :mod:`.worlds`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from types import MappingProxyType

from gutree.domain.explore.registry.parameter import Box, Parameter, Value

#: Decimals of a layout length scaled by a map scale (so that 0.7 x 240 is exactly 168.0).
FIELD_DECIMALS = 6


@dataclass(frozen=True)
class Change:
    """A value a world sets, and why (one line: its source, as in the registry)."""

    name: str
    value: Value
    why: str


@dataclass(frozen=True)
class Free:
    """A free scale of a world: a parameter the calibration varies within ``box`` (None:
    the parameter's own box, ``Parameter.free``), or a scale that sets several parameters
    at once, ``field = value * unit`` for each ``(field, unit)`` of ``per_unit``
    (explore_v0's map scale)."""

    name: str
    box: Box | None = None
    per_unit: tuple[tuple[str, float], ...] = ()


@dataclass(frozen=True)
class World:
    """A world version (module docstring).

    Parameters
    ----------
    name
        Its version name (records, ``run.json``, ``gutree calibrate --world``).
    card
        What it is and what it changed, in a sentence or two (the docs' world table).
    base
        The world it changes; None: the registry's defaults.
    rules
        The rule switches it turns on (parameters with ``switch=True``).
    values
        The other values it sets.
    free
        Its free scales, added to its base's (one of the same name replaces the base's).
    objective
        The objective its fit minimises (``sum-z2`` or ``count``,
        ``gutree.experiments.calibration.objective``; not inherited).
    readings
        Per policy, the knowledge readings its fit picks from: ``(policy, (choice, ...))``
        with each choice a tuple of ``(field, value)`` pairs (not inherited; none: the
        policies play the world's own readings).
    """

    name: str
    card: str
    base: World | None = None
    rules: tuple[Change, ...] = ()
    values: tuple[Change, ...] = ()
    free: tuple[Free, ...] = ()
    objective: str = "sum-z2"
    readings: tuple[tuple[str, tuple[tuple[tuple[str, Value], ...], ...]], ...] = ()

    def own_changes(self) -> tuple[Change, ...]:
        """The changes this declaration writes (its rules, then its values)."""
        return (*self.rules, *self.values)

    def changes(self) -> tuple[Change, ...]:
        """Every change from the registry's defaults: its base's (those it does not
        change again), then its own."""
        own = {c.name for c in self.own_changes()}
        inherited = self.base.changes() if self.base else ()
        return (*(c for c in inherited if c.name not in own), *self.own_changes())

    def free_scales(self) -> tuple[Free, ...]:
        """Its free scales: its base's (those it does not declare again), then its own."""
        own = {s.name for s in self.free}
        inherited = self.base.free_scales() if self.base else ()
        return (*(s for s in inherited if s.name not in own), *self.free)

    def resolved(self, parameters: Sequence[Parameter]) -> Mapping[str, Value]:
        """Every parameter's value in this world: the defaults of ``parameters``, then
        :meth:`changes` (read-only)."""
        return _resolved(self, tuple(parameters))


@cache
def _resolved(world: World, parameters: tuple[Parameter, ...]) -> Mapping[str, Value]:
    values = {p.name: p.default for p in parameters}
    values.update((c.name, c.value) for c in world.changes())
    return MappingProxyType(values)


def scaled_layout(layout: Mapping[str, float], scale: float, why: str) -> tuple[Change, ...]:
    """The layout's lengths at ``scale`` times ``layout`` (each length at scale 1), each
    rounded to :data:`FIELD_DECIMALS` and with the provenance line ``why``."""
    return tuple(
        Change(name, round(length * scale, FIELD_DECIMALS), why) for name, length in layout.items()
    )


__all__ = ["FIELD_DECIMALS", "Change", "Free", "World", "scaled_layout"]
