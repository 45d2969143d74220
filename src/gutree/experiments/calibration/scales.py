"""The worlds' free scales, made from the registry: one :class:`FreeScale` each.

A :class:`FreeScale` names the value the calibration varies, the ``ExploreConfig`` fields
it sets, its bounds and its default (the world's value). A scale sets each of its fields
to ``value * unit`` (``per_unit``; a scale named after one field with unit 1 sets that
field to its value). An integer scale (``integer=True``) takes only integer values; the
optimiser tries the values of its ``grid`` (an outer loop) and never interpolates it.

The scales are not written here: a world's declaration lists its free scales
(``domain/explore/registry/worlds.py``) and each parameter's record holds its box
(``registry/parameters.py``, ``free=Box(...)``); :func:`world_scales` makes them. A new
free scale is its box in its parameter's record and ``Free("name")`` in a world.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.registry.parameters import UNITY_LAYOUT
from gutree.domain.explore.registry.registry import REGISTRY, Registry
from gutree.domain.explore.registry.world import FIELD_DECIMALS, Free, World
from gutree.errors import ConfigError

#: The Unity prototype's layout at scale 1 (the registry's layout defaults).
LAYOUT: dict[str, float] = UNITY_LAYOUT

Value = float | int


@dataclass(frozen=True)
class FreeScale:
    """One free scale of the world.

    Parameters
    ----------
    name
        The scale's name (CLI, records, docs).
    low, high
        Bounds of the fit (inclusive).
    default
        Today's value (the ``ExploreConfig`` defaults; where a fit starts).
    integer
        Integer values only.
    grid
        The values an integer scale's outer loop tries (default: its default alone).
    per_unit
        ``(field, unit)`` pairs: the scale sets ``field = value * unit``; default
        ``((name, 1.0),)``.
    digits
        A continuous value is rounded to this many decimals before it is evaluated.
    """

    name: str
    low: float
    high: float
    default: float
    integer: bool = False
    grid: tuple[int, ...] = ()
    per_unit: tuple[tuple[str, float], ...] = field(default=())
    digits: int = 4

    def __post_init__(self) -> None:
        if not self.per_unit:
            object.__setattr__(self, "per_unit", ((self.name, 1.0),))
        if self.integer and not self.grid:
            object.__setattr__(self, "grid", (int(self.default),))
        if not self.low <= self.default <= self.high:
            raise ConfigError(f"free scale {self.name}: default outside [{self.low}, {self.high}]")
        if any(not self.low <= g <= self.high for g in self.grid):
            raise ConfigError(f"free scale {self.name}: grid outside [{self.low}, {self.high}]")

    @property
    def fields(self) -> tuple[str, ...]:
        """The ``ExploreConfig`` fields this scale sets."""
        return tuple(name for name, _ in self.per_unit)

    def check(self, value: float, flag: str = "scales") -> Value:
        """``value`` as this scale's type, or a ConfigError naming ``flag`` and the range."""
        kind = "an integer" if self.integer else "a number"
        rule = f"{flag}: {self.name} must be {kind} in [{self.low:g}, {self.high:g}]"
        if not math.isfinite(value) or not self.low <= value <= self.high:
            raise ConfigError(f"{rule}, got {value:g}")
        if self.integer:
            if value != int(value):
                raise ConfigError(f"{rule}, got {value:g}")
            return int(value)
        return round(float(value), self.digits)

    def config_fields(self, value: Value) -> dict[str, Value]:
        """The fields this scale sets at ``value``."""
        if self.integer:
            return {name: int(value) * int(unit) for name, unit in self.per_unit}
        return {name: round(value * unit, FIELD_DECIMALS) for name, unit in self.per_unit}


Scales = dict[str, Value]


@dataclass(frozen=True)
class FittedWorld:
    """A world the calibration fits: its fixed fields (its name: ``{"world": name}``) and
    the free scales on top of them."""

    name: str
    fields: Mapping[str, object]
    scales: tuple[FreeScale, ...]
    #: the objective its fit minimises (``objective.OBJECTIVES``)
    objective: str = "sum-z2"
    #: per policy, the readings the fit picks from (each a dict of the world's fields,
    #: e.g. ``{"nc_reading": ..., "nc_events": ...}``): at every candidate each policy
    #: plays each of its readings and keeps the one of least objective on its own six
    #: statistics (docs/calibration.md, "Readings picked by the fit"); none: no choice
    readings: Mapping[str, tuple[Mapping[str, object], ...]] = field(default_factory=dict)

    def base(self) -> ExploreConfig:
        """The world's config (its scales at their defaults)."""
        return ExploreConfig.from_dict(dict(self.fields))


def free_scale(scale: Free, world: World, registry: Registry = REGISTRY) -> FreeScale:
    """The :class:`FreeScale` of one of ``world``'s free scales: its box from the world or
    the parameter's record, its default the world's value."""
    box = registry.box(scale)
    if box is None:
        raise ConfigError(f"free scale {scale.name}: no box")
    values = world.resolved(registry.parameters)
    if scale.per_unit:
        first, unit = scale.per_unit[0]
        default = round(float(values[first]) / unit, box.digits)
        return FreeScale(scale.name, box.low, box.high, default, per_unit=scale.per_unit,
                         digits=box.digits)  # fmt: skip
    integer = registry.by_name[scale.name].kind is int
    value = values[scale.name]
    assert isinstance(value, int | float)  # the registry holds a box for numbers only
    return FreeScale(scale.name, box.low, box.high, value, integer=integer, grid=box.grid,
                     digits=box.digits)  # fmt: skip


def world_scales(world: World, registry: Registry = REGISTRY) -> tuple[FreeScale, ...]:
    """Every free scale of ``world``, in its declaration's order."""
    return tuple(free_scale(s, world, registry) for s in world.free_scales())


#: The worlds ``gutree calibrate --world`` knows, by version name: every declared world.
FITTED_WORLDS: dict[str, FittedWorld] = {
    w.name: FittedWorld(
        w.name,
        {"world": w.name},
        world_scales(w),
        w.objective,
        {p: tuple(dict(c) for c in cs) for p, cs in w.readings},
    )
    for w in REGISTRY.worlds
}
#: The free scales of explore_v0 (docs/calibration.md, "explore_v0").
V0_SCALES: tuple[FreeScale, ...] = FITTED_WORLDS["explore_v0"].scales
#: The free scales of explore_v1: the time scales and the disengagement threshold.
V1_SCALES: tuple[FreeScale, ...] = FITTED_WORLDS["explore_v1"].scales
#: The free scales of the default world.
FREE_SCALES: tuple[FreeScale, ...] = FITTED_WORLDS[REGISTRY.default_world].scales


def parse_fields(text: str, flag: str = "--set") -> dict[str, object]:
    """``"alien_guard=false,body_passes=0"`` -> ``{"alien_guard": False, "body_passes": 0}``
    (each value read as a YAML scalar); a malformed item is a ConfigError naming ``flag``."""
    import yaml

    out: dict[str, object] = {}
    for item in (x.strip() for x in text.split(",")):
        name, sep, raw = item.partition("=")
        name = name.strip()
        if not sep or not name or not raw.strip():
            raise ConfigError(f"{flag}: must be comma-separated field=value items, got {text!r}")
        if name in out:
            raise ConfigError(f"{flag}: {name} given twice")
        out[name] = yaml.safe_load(raw.strip())
    return out


def changed_world(world: FittedWorld, changes: Mapping[str, object]) -> FittedWorld:
    """``world`` with some of its fixed fields changed (an ablation: one rule switched off);
    an unknown field or a bad value is the config's ConfigError, naming it; a field that is
    one of the world's free scales is refused (give it as a scale)."""
    scaled = sorted(set(changes) & {f for s in world.scales for f in s.fields})
    if scaled:
        raise ConfigError(f"--set: {', '.join(scaled)} is a free scale of {world.name}; "
                          "give it with --evaluate")  # fmt: skip
    fields = {**world.fields, **changes}
    ExploreConfig.from_dict(fields)  # names the bad field
    return FittedWorld(world.name, fields, world.scales, world.objective, world.readings)


def fitted_world(name: str, flag: str = "--world") -> FittedWorld:
    """The world called ``name``, or a ConfigError naming ``flag`` and the choices."""
    if name not in FITTED_WORLDS:
        raise ConfigError(f"{flag}: must be one of {', '.join(FITTED_WORLDS)}, got {name!r}")
    return FITTED_WORLDS[name]


def scale_table(scales: Sequence[FreeScale] = FREE_SCALES) -> dict[str, FreeScale]:
    """The scales by name (a duplicate name is an error)."""
    table = {s.name: s for s in scales}
    if len(table) != len(scales):
        raise ConfigError("free scales: duplicate names")
    return table


def default_scales(scales: Sequence[FreeScale] = FREE_SCALES) -> Scales:
    """Every scale at its default."""
    return {s.name: s.check(s.default) for s in scales}


def complete_scales(
    given: Mapping[str, float], scales: Sequence[FreeScale] = FREE_SCALES, flag: str = "scales"
) -> Scales:
    """``given`` checked and completed with the defaults, in table order."""
    table = scale_table(scales)
    unknown = sorted(set(given) - set(table))
    if unknown:
        raise ConfigError(f"{flag}: unknown scale {', '.join(unknown)}; known: {', '.join(table)}")
    return {
        s.name: s.check(given[s.name], flag) if s.name in given else s.check(s.default)
        for s in scales
    }


def overrides_for(values: Mapping[str, Value], scales: Sequence[FreeScale] = FREE_SCALES) -> Scales:
    """The ``ExploreConfig`` fields set by ``values`` (every scale of ``scales`` needed)."""
    out: Scales = {}
    for s in scales:
        out.update(s.config_fields(values[s.name]))
    return out


def config_for(
    values: Mapping[str, Value],
    base: ExploreConfig | None = None,
    scales: Sequence[FreeScale] = FREE_SCALES,
) -> ExploreConfig:
    """The candidate world: ``base`` (default ``ExploreConfig()``) with the scales set."""
    return (base or ExploreConfig()).replace(**overrides_for(values, scales))


def parse_scales(
    text: str, scales: Sequence[FreeScale] = FREE_SCALES, flag: str = "--evaluate"
) -> Scales:
    """``"step_length=0.075,attack_period=8"`` -> checked scales, defaults for the rest."""
    given: dict[str, float] = {}
    for item in (x.strip() for x in text.split(",")):
        name, sep, raw = item.partition("=")
        name = name.strip()
        if not sep or not name:
            raise ConfigError(f"{flag}: must be comma-separated name=value items, got {text!r}")
        if name in given:
            raise ConfigError(f"{flag}: {name} given twice")
        try:
            given[name] = float(raw)
        except ValueError:
            raise ConfigError(f"{flag}: {name} must be a number, got {raw.strip()!r}") from None
    return complete_scales(given, scales, flag)


def started_at(values: Mapping[str, Value], scales: Sequence[FreeScale]) -> tuple[FreeScale, ...]:
    """``scales`` with their defaults (where a fit starts) set to ``values`` (checked, as
    :func:`parse_scales` gives them): a fit made before its result was frozen into the
    defaults is rerun from the values it started from (``gutree calibrate --start``). An
    integer scale's start joins its grid if it is not on it, so the screen tries it first."""
    out = []
    for s in scales:
        v = values[s.name]
        grid = tuple(sorted({*s.grid, int(v)})) if s.integer else s.grid
        out.append(replace(s, default=v, grid=grid))
    return tuple(out)
