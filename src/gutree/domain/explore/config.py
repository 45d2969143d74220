"""`ExploreConfig`: every parameter of one Explore-domain trial, in one frozen record.

The fields are made from the parameter registry (``registry/parameters.py``: one record
per parameter, with its type, bounds, unit and source) and a config is made from a world
declared over it (``registry/worlds.py``): ``ExploreConfig()`` is the default world
(explore_v2), ``ExploreConfig.from_world("explore_v0", ...)`` or ``from_dict({"world":
"explore_v0", ...})`` another. A field not given takes its world's value; the config
knows its world by name (:attr:`ExploreConfig.world`) and lists what differs from it
(:meth:`ExploreConfig.differences`). Every field, its source and every choice made where
the paper is silent are in ``docs/explore-domain.md`` (its tables are generated from the
registry).
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

from gutree.domain.explore.layout import layout_problem
from gutree.domain.explore.registry.build import FROM_WORLD
from gutree.domain.explore.registry.fields import ConfigFields
from gutree.domain.explore.registry.parameters import (
    DISENGAGE,
    EVENTS,
    LAYOUT_FIELDS,
    LOCAL_READINGS,
    NC_READINGS,
    REACH,
    UNITY_LAYOUT,
)
from gutree.domain.explore.registry.registry import REGISTRY, Registry
from gutree.errors import ConfigError, check_known_keys

#: The declared worlds' names, in order of versions.
WORLDS: tuple[str, ...] = tuple(w.name for w in REGISTRY.worlds)
#: Times :meth:`ExploreConfig.for_teams` may grow its scale by 5% when the arrows of
#: explorers still reach the alien zone (a team much larger than the aliens).
_MAX_GROWTH = 40
#: The team size of the paper's reference cell: for_teams keeps its density of aliens.
REFERENCE_TEAM = 25
#: The Unity prototype's map width: :attr:`ExploreConfig.map_scale` is 1 at it.
_UNITY_MAP_WIDTH = UNITY_LAYOUT["map_width"]


@dataclass(frozen=True)
class ExploreConfig(ConfigFields):
    """Parameters of one Explore-domain trial (frozen; build with :meth:`from_dict`).

    Lengths are map units, durations are ticks (one tick = one world step), HP and
    energy are percentages starting at ``initial_hp`` / ``initial_energy``. The field
    ``world`` names the world the other fields come from (module docstring); every field
    is documented, with its source, in ``docs/explore-domain.md``.
    """

    #: The parameters and worlds this class is made from.
    registry: ClassVar[Registry] = REGISTRY

    def __post_init__(self) -> None:
        values = self.registry.values(self.world)  # a bad world name fails here
        for p in self.registry.parameters:
            if getattr(self, p.name) is FROM_WORLD:
                object.__setattr__(self, p.name, values[p.name])
        self.registry.check({p.name: getattr(self, p.name) for p in self.registry.parameters})
        _validate_layout(self)

    @classmethod
    def from_dict(cls, mapping: Mapping[str, Any]) -> ExploreConfig:
        """Build a config from a mapping; an unknown key or a bad value is a ConfigError.

        Parameters
        ----------
        mapping
            Field names to values; ``world`` names the world (default: explore_v2) whose
            values the missing fields take.

        Raises
        ------
        ConfigError
            Naming the field and the allowed range, e.g.
            ``ExploreConfig.explorer_sensing_range: must be > 0, got -1``.
        """
        check_known_keys("ExploreConfig", mapping, (f.name for f in dataclasses.fields(cls)))
        return cls(**dict(mapping))

    @classmethod
    def from_world(cls, world: str, **changes: Any) -> ExploreConfig:
        """The world called ``world`` (a declared name), with ``changes`` applied."""
        return cls.from_dict({**changes, "world": world})

    @classmethod
    def explore_v1(cls, **changes: Any) -> ExploreConfig:
        """The explore_v1 world (the default until 2026-12-21), with ``changes`` applied."""
        return cls.from_world("explore_v1", **changes)

    @classmethod
    def explore_v2(cls, **changes: Any) -> ExploreConfig:
        """The explore_v2 world (the authors' world as their video and dissertation show
        it), with ``changes`` applied."""
        return cls.from_world("explore_v2", **changes)

    @classmethod
    def explore_v0(cls, **changes: Any) -> ExploreConfig:
        """The explore_v0 world (the first), with ``changes`` applied."""
        return cls.from_world("explore_v0", **changes)

    def to_dict(self) -> dict[str, Any]:
        """The fields as a plain dict, ``world`` first (round-trips through
        :meth:`from_dict`)."""
        return dataclasses.asdict(self)

    def replace(self, **changes: Any) -> ExploreConfig:
        """A copy with ``changes`` applied (validated like :meth:`from_dict`; the world's
        name stays unless ``changes`` gives another, and the other values stay)."""
        return type(self).from_dict({**self.to_dict(), **changes})

    def differences(self) -> dict[str, Any]:
        """Every field whose value differs from its world's (empty for the world itself)."""
        values = self.registry.values(self.world)
        return {
            p.name: getattr(self, p.name)
            for p in self.registry.parameters
            if getattr(self, p.name) != values[p.name]
        }

    @classmethod
    def for_teams(cls, n_explorers: int, n_aliens: int, **changes: Any) -> ExploreConfig:
        """A sensible world for any team sizes.

        The world's layout when it holds the teams (every paper cell keeps today's map);
        otherwise the layout's lengths (:data:`LAYOUT_FIELDS`) scaled by ``s = sqrt(max(n_e,
        n_a) / 25)``, so that the alien zone holds the aliens at the density of the 25v25
        cell, and the explorers in Patrol arrows of ten (``patrol_arm = 3``: bounded
        arms, more arrows and rows for larger teams); if the arrows still reach the alien
        zone (many explorers against few aliens), the scale grows by 5% until they do not.
        ``changes`` apply on top (before scaling, a changed layout field is scaled too;
        ``world`` picks the world, default the registry's default world).
        """
        base = {**changes, "n_explorers": n_explorers, "n_aliens": n_aliens}
        with contextlib.suppress(LayoutError):  # the teams outgrow it; other errors stand
            return cls.from_dict(base)
        world = cls.registry.values(base.get("world", cls.registry.default_world))
        scale = max(1.0, math.sqrt(max(n_explorers, n_aliens) / REFERENCE_TEAM))
        arm = base.get("patrol_arm") or 3
        for _ in range(_MAX_GROWTH):  # deep arrows (wide spacing, few aliens): grow by 5%
            lengths = {f: float(base.get(f, world[f])) * scale for f in LAYOUT_FIELDS}
            try:
                return cls.from_dict({**base, **lengths, "patrol_arm": arm})
            except LayoutError:
                scale *= 1.05
        return cls.from_dict({**base, **lengths, "patrol_arm": arm})  # raises the last error

    @property
    def map_scale(self) -> float:
        """The map's width against the Unity prototype's (1 for explore_v1's layout)."""
        return self.map_width / _UNITY_MAP_WIDTH

    @property
    def layout_scale(self) -> float:
        """The map's width against its world's (1 unless :meth:`for_teams` or a changed
        ``map_width`` scaled it)."""
        return self.map_width / float(self.registry.values(self.world)["map_width"])

    @property
    def n_agents(self) -> int:
        """Explorers plus aliens (explorers are indices ``0 .. n_explorers - 1``)."""
        return self.n_explorers + self.n_aliens


def config_class(registry: Registry) -> type[ExploreConfig]:
    """An :class:`ExploreConfig` made from another registry: the same methods and checks,
    plus a field for each parameter of ``registry`` that gutree's lacks (a parameter or a
    world in the making, before ``python -m gutree.domain.explore.registry.generate``
    writes it into the generated files; ``docs/extending.md``)."""
    known = {f.name for f in dataclasses.fields(ExploreConfig)}
    new = [(p.name, p.kind, dataclasses.field(default=FROM_WORLD))
           for p in registry.parameters if p.name not in known]  # fmt: skip
    cls = dataclasses.make_dataclass("ExploreConfig", new, bases=(ExploreConfig,), frozen=True,
                                     namespace={"registry": registry})  # fmt: skip
    return cls


class LayoutError(ConfigError):
    """The start layout makes no sense for the teams (:func:`.layout.layout_problem`)."""


def _validate_layout(cfg: ExploreConfig) -> None:
    problem = layout_problem(cfg)
    if problem is not None:
        raise LayoutError(problem)


__all__ = ["DISENGAGE", "EVENTS", "LAYOUT_FIELDS", "LOCAL_READINGS", "NC_READINGS", "REACH",
           "REFERENCE_TEAM", "UNITY_LAYOUT", "WORLDS", "ExploreConfig", "LayoutError",
           "config_class"]  # fmt: skip
