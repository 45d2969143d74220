"""The registry as one object: the parameters, the worlds, and what is made from them.

:class:`Registry` holds the parameter records and the world declarations, checks them
against each other when it is built (a world may only change a parameter that exists, a
rule switch only in its ``rules``, a free scale needs a box inside the parameter's
bounds, every world's values must pass the checks), and answers what the rest of gutree
is made from: a world's values, the checks of a config's values, the slots of the
kernels' vectors. :data:`REGISTRY` is gutree's; a test or a docs example may build
another (a parameter in the making: ``docs/extending.md``).
"""

# jit-folded: compiled code folds these values in (gutree._jit keys its cache on this file)
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cached_property

from gutree.domain.explore.registry.parameter import VECTORS, Box, Parameter, Ref, Value, Values
from gutree.domain.explore.registry.parameters import PARAMETERS, SIM_DERIVED
from gutree.domain.explore.registry.world import Free, World
from gutree.domain.explore.registry.worlds import DECLARED, DEFAULT_WORLD
from gutree.errors import ConfigError


@dataclass(frozen=True)
class Registry:
    """Parameters and worlds (module docstring).

    Parameters
    ----------
    parameters
        The records, in the order of the config's fields and of the docs tables.
    worlds
        The declarations, in order of versions.
    default_world
        The name of the world a config is made from when it names none.
    sim_derived
        The tick loop vector's slots that no parameter fills as it is, ``(name, what
        it holds)`` (computed by ``sim/params.py``).
    owner
        The name errors start with (``ExploreConfig``).
    """

    parameters: tuple[Parameter, ...]
    worlds: tuple[World, ...]
    default_world: str
    sim_derived: tuple[tuple[str, str], ...] = ()
    owner: str = "ExploreConfig"

    def __post_init__(self) -> None:
        names = [p.name for p in self.parameters]
        if len(set(names)) != len(names) or "world" in names:
            raise TypeError("registry: parameter names must be unique (and not 'world')")
        for k, p in enumerate(self.parameters):
            for bound in (p.low, p.high):
                if isinstance(bound, Ref) and bound.name not in names[:k]:
                    raise TypeError(f"parameter {p.name}: a bound may name an earlier one only")
        if {n for n, _ in self.sim_derived} & set(names):
            raise TypeError("registry: a derived slot has the name of a parameter")
        world_names = [w.name for w in self.worlds]
        if len(set(world_names)) != len(world_names):
            raise TypeError("registry: world names must be unique")
        if self.default_world not in world_names:
            raise TypeError(f"registry: default world {self.default_world} is not declared")
        for world in self.worlds:
            self._check_world(world)

    # ----------------------------------------------------------------------- lookups
    @cached_property
    def by_name(self) -> Mapping[str, Parameter]:
        """The records by name."""
        return {p.name: p for p in self.parameters}

    @cached_property
    def by_world(self) -> Mapping[str, World]:
        """The worlds by name."""
        return {w.name: w for w in self.worlds}

    def world(self, name: object) -> World:
        """The world called ``name``, or a ConfigError naming ``<owner>.world``."""
        if not isinstance(name, str) or name not in self.by_world:
            raise ConfigError(f"{self.owner}.world: must be one of "
                              f"{', '.join(self.by_world)}, got {name!r}")  # fmt: skip
        return self.by_world[name]

    @cached_property
    def _world_values(self) -> Mapping[str, Mapping[str, Value]]:
        return {w.name: w.resolved(self.parameters) for w in self.worlds}

    def values(self, world: object) -> Mapping[str, Value]:
        """Every parameter's value in ``world`` (read-only; a ConfigError naming
        ``<owner>.world`` if no world has that name)."""
        return self._world_values[self.world(world).name]

    def slots(self, vector: str) -> tuple[str, ...]:
        """The slots of a kernel vector (``"sim"`` or ``"env"``), in order: the parameters
        it holds, then (``sim``) the derived slots."""
        if vector not in VECTORS:
            raise ValueError(f"vector: must be one of {VECTORS}, got {vector!r}")
        held = tuple(p.name for p in self.parameters if vector in p.vectors)
        return held + (tuple(n for n, _ in self.sim_derived) if vector == "sim" else ())

    def box(self, scale: Free) -> Box | None:
        """The calibration box of a world's free scale (its own, else its parameter's)."""
        if scale.box is not None:
            return scale.box
        p = self.by_name.get(scale.name)
        return p.free if p is not None else None

    # ------------------------------------------------------------------------ checks
    def fail(self, name: str, rule: str, value: object) -> ConfigError:
        """The one-line error ``<owner>.<name>: must be <rule>, got <value>``."""
        return ConfigError(f"{self.owner}.{name}: must be {rule}, got {value!r}")

    def check(self, values: Values) -> None:
        """Raise the first rule ``values`` (every parameter's) break, as a ConfigError:
        first the types of all, then their bounds, then the relations, each in the
        registry's order (so a bound that names another parameter reads a value of the
        right type, and one bad value is named, not a parameter whose bound it is)."""
        for p in self.parameters:
            broken = p.type_error(values[p.name])
            if broken is not None:
                raise self.fail(p.name, broken, values[p.name])
        for p in self.parameters:
            broken = p.range_error(values) if p.has_bounds else None
            if broken is not None:
                raise self.fail(p.name, broken, values[p.name])
        for p in self.parameters:
            broken = p.relation_error(values)
            if broken is not None:
                raise self.fail(p.name, broken, values[p.name])

    def _check_world(self, world: World) -> None:
        tagged = [(c, True) for c in world.rules] + [(c, False) for c in world.values]
        for change, is_rule in tagged:
            p = self.by_name.get(change.name)
            if p is None:
                raise TypeError(f"world {world.name}: {change.name} is not a parameter")
            if p.switch != is_rule:
                where = "rules" if p.switch else "values"
                raise TypeError(f"world {world.name}: {change.name} belongs in its {where}")
        own = [c.name for c in world.own_changes()]
        if len(set(own)) != len(own):
            raise TypeError(f"world {world.name}: a parameter is set twice")
        try:
            self.check(world.resolved(self.parameters))
        except ConfigError as exc:
            raise TypeError(f"world {world.name}: {exc}") from None
        for scale in world.free_scales():
            self._check_scale(world, scale)
        for policy, choices in world.readings:
            for choice in choices:
                try:
                    self.check({**world.resolved(self.parameters), **dict(choice)})
                except (ConfigError, KeyError) as exc:
                    raise TypeError(f"world {world.name}: a reading of {policy}: {exc}") from None

    def _check_scale(self, world: World, scale: Free) -> None:
        box = self.box(scale)
        where = f"world {world.name}: free scale {scale.name}"
        if box is None:
            raise TypeError(f"{where} has no box")
        targets = [name for name, _ in scale.per_unit] or [scale.name]
        for name in targets:
            if name not in self.by_name:
                raise TypeError(f"{where} sets {name}, not a parameter")
        if not scale.per_unit:
            p = self.by_name[scale.name]
            values = world.resolved(self.parameters)
            for edge in (box.low, box.high):
                if p.type_error(edge if p.kind is float else int(edge)) is not None or (
                    p.has_bounds and p.range_error({**values, p.name: edge}) is not None
                ):
                    raise TypeError(f"{where}: its box [{box.low}, {box.high}] leaves the "
                                    f"parameter's bounds ({p.range_rule(values)})")  # fmt: skip


#: gutree's registry: every parameter (``parameters.py``) and world (``worlds.py``).
REGISTRY = Registry(PARAMETERS, DECLARED, DEFAULT_WORLD, SIM_DERIVED)

__all__ = ["REGISTRY", "Registry"]
