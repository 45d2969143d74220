"""`ExploreConfig`: every constant of the Explore domain simulator, in one frozen record.

Defaults come from the paper (Experiments section, appendix "Experiment Setting" and
"The Definitions in Experiments") and from ``docs/reference.md`` (the
authors' code and Unity prototype). Every field, its source and every choice made where
the paper is silent are listed in ``docs/explore-domain.md``; the free time scales
(``step_length``, ``attack_period``) are set by ``docs/calibration.md``.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from gutree.errors import ConfigError, check_known_keys
from gutree.limits import ALIENS, EXPLORERS

#: Team sizes and their limits (``gutree.limits``, shared with config files and flags).
_TEAMS = (("n_explorers", EXPLORERS), ("n_aliens", ALIENS))
#: The disengagement rules (rules/disengage.py): ``never`` - explore_v0's fight to the end;
#: ``survivors`` - once the living explorers are no more than the aliens holding a target;
#: ``fraction`` - once they are no more than ``disengage_fraction`` of the team.
DISENGAGE = ("never", "survivors", "fraction")
#: How an attack range is measured (rules/combat.py): ``centre`` - between the two bodies'
#: centres (explore_v0); ``surface`` - between their surfaces, so the centre distance may
#: reach range + both body radii (explore_v1: a range beyond a collider's surface).
REACH = ("centre", "surface")
#: The knowledge readings of GUT (NC) and of QMIX-greedy / GUT (PC) (gutree.policies.readings;
#: docs/policies.md, "Knowledge readings"); the first of each is explore_v0's and v1's.
NC_READINGS = ("neighbours-perceived", "neighbours-engaging", "self-perceived", "self-engaging")
LOCAL_READINGS = (
    "neighbours-shared",
    "neighbours-own",
    "neighbours-engaging",
    "self-shared",
    "self-own",
    "self-engaging",
)
#: When GUT (NC) and QMIX-greedy / GUT (PC) decide (gutree.policies.timing): at every team
#: event (explore_v0's and explore_v1's), or at the events of the explorer's own knowledge.
EVENTS = ("team", "own")
#: The world versions: explore_v0 (every explore_v1 rule off) and explore_v1.
WORLDS = ("explore_v0", "explore_v1", "explore_v2")
#: The Unity prototype's layout at scale 1 (docs/reference.md: start about 200 units from
#: the treasure, map 240 x 160); explore_v0's map is it scaled by 0.7 (docs/calibration.md).
UNITY_LAYOUT: dict[str, float] = {
    "map_width": 240.0,
    "map_height": 160.0,
    "start_x": 20.0,
    "start_y": 80.0,
    "treasure_x": 220.0,
    "treasure_y": 80.0,
    "alien_zone_x_min": 60.0,
    "alien_zone_x_max": 190.0,
    "alien_zone_margin": 15.0,
}
#: explore_v1, the default world: the Unity layout at scale 1 (one scale for the map and
#: the ranges), formation neighbours two body radii and a margin apart, its rules on, and
#: the free scales frozen by ``gutree calibrate`` (docs/calibration.md, "Frozen fit").
V1: dict[str, Any] = {
    **UNITY_LAYOUT,
    "formation_spacing": 7.0,
    "bodies": True,
    "disengage": "fraction",
    "needs_events": True,
    "patrol_arm": 3,
    "reach": "surface",
    "step_length": 0.2964,
    "attack_period": 2,
    "disengage_fraction": 0.072,
}
#: explore_v0, the first world (gutree 0.1): the Unity layout scaled by 0.7 and the free
#: scales calibrated then, every explore_v1 rule off (:meth:`ExploreConfig.explore_v0`).
V0: dict[str, Any] = {
    **{name: round(value * 0.7, 6) for name, value in UNITY_LAYOUT.items()},
    "formation_spacing": 4.0,
    "bodies": False,
    "disengage": "never",
    "needs_events": False,
    "patrol_arm": 0,
    "reach": "centre",
    "step_length": 0.075,
    "attack_period": 8,
    "disengage_fraction": 0.2,
}
#: explore_v2 (prototype; the declaration moves to the registry): the authors' world as
#: their video and the dissertation show it (docs/explore-domain.md, "explore_v2").
V2: dict[str, Any] = {
    **V1,
    "map_width": 330.0,
    "start_x": 50.0,
    "treasure_x": 310.0,
    "alien_zone_x_min": 150.0,
    "alien_zone_x_max": 280.0,
    "patrol_arm": 0,
    "alien_guard": True,
    "alien_reaction_range": 28.0,
    "alien_leash": 14.0,
    "attack_band": True,
    "defend_away": True,
    "body_passes": 6,
}
V2_RULES = ("alien_guard", "attack_band", "defend_away", "body_passes")
#: The rules whose values make a world explore_v1 (any one differing from explore_v0).
V1_RULES = ("bodies", "disengage", "needs_events", "reach")
#: The layout's lengths, scaled together by :meth:`ExploreConfig.for_teams`.
LAYOUT_FIELDS = tuple(UNITY_LAYOUT)
#: Times :meth:`ExploreConfig.for_teams` may grow its scale by 5% when the arrows of
#: explorers still reach the alien zone (a team much larger than the aliens).
_MAX_GROWTH = 40
#: The team size of the paper's reference cell: for_teams keeps its density of aliens.
REFERENCE_TEAM = 25

#: Fields that must be integers >= 1.
_POSITIVE_INT = ("attack_period", "step_limit", "mountain_sides")
#: Fields that must be integers >= 0.
_NONNEGATIVE_INT = (
    "n_mountains",
    "redecision_period",
    "trace_every",
    "edge_tie_wait",
    "body_passes",
)
#: Fields that must be finite floats > 0.
_POSITIVE = (
    "map_width",
    "map_height",
    "initial_hp",
    "initial_energy",
    "step_length",
    "explorer_sensing_range",
    "alien_sensing_range",
    "communication_range",
    "explorer_attack_range",
    "alien_attack_range",
    "explorer_body_radius",
    "alien_body_radius",
    "explorer_gamma",
    "explorer_delta",
    "alien_gamma",
    "alien_delta",
    "strong_modifier",
    "weak_modifier",
    "formation_spacing",
    "circling_radius",
    "mountain_radius",
    "alien_reaction_range",
)
#: Fields that must be finite floats >= 0.
_NONNEGATIVE = (
    "explorer_move_cost",
    "alien_move_cost",
    "communication_cost",
    "explorer_attack_cost",
    "alien_attack_cost",
    "explorer_hp_per_hit",
    "alien_hp_per_hit",
    "mountain_gap",
    "disengage_fraction",
    "alien_leash",
)


@dataclass(frozen=True)
class ExploreConfig:
    """Constants of one Explore-domain trial (frozen; build with :meth:`from_dict`).

    Lengths are map units, durations are ticks (one tick = one world step), HP and
    energy are percentages starting at ``initial_hp`` / ``initial_energy``. Every field
    is documented, with its source, in ``docs/explore-domain.md``.
    """

    # teams
    n_explorers: int = 25
    n_aliens: int = 25
    # map and layout
    map_width: float = 240.0
    map_height: float = 160.0
    start_x: float = 20.0
    start_y: float = 80.0
    treasure_x: float = 220.0
    treasure_y: float = 80.0
    alien_zone_x_min: float = 60.0
    alien_zone_x_max: float = 190.0
    alien_zone_margin: float = 15.0
    # agents
    initial_hp: float = 100.0
    initial_energy: float = 100.0
    step_length: float = 0.2964
    explorer_sensing_range: float = 15.0
    alien_sensing_range: float = 30.0
    communication_range: float = 40.0
    explorer_attack_range: float = 12.0
    alien_attack_range: float = 10.0
    explorer_body_radius: float = 3.0
    alien_body_radius: float = 5.0
    # costs (paper, Experiments section)
    explorer_move_cost: float = 0.015
    alien_move_cost: float = 0.015
    communication_cost: float = 0.006
    explorer_attack_cost: float = 0.01
    alien_attack_cost: float = 0.03
    explorer_hp_per_hit: float = 0.15
    alien_hp_per_hit: float = 0.05
    # abilities t = gamma * e, r = delta * e (authors' code)
    explorer_gamma: float = 0.0111
    explorer_delta: float = 0.0222
    alien_gamma: float = 0.0107
    alien_delta: float = 0.0143
    min_defence_fraction: float = 0.1
    # combat and formations
    attack_period: int = 2
    strong_modifier: float = 4.0 / 3.0
    weak_modifier: float = 2.0 / 3.0
    formation_spacing: float = 7.0
    circling_radius: float = 18.0
    # mountains (convex regular polygons)
    n_mountains: int = 0
    mountain_radius: float = 22.0
    mountain_sides: int = 6
    mountain_gap: float = 24.0
    mountain_position: float = 0.5
    edge_tie_wait: int = 20
    # the rules of explore_v1, off in explore_v0 (docs/explore-domain.md, "World versions")
    bodies: bool = True
    disengage: str = "fraction"
    disengage_fraction: float = 0.072
    needs_events: bool = True
    patrol_arm: int = 3
    reach: str = "surface"
    # the rules of explore_v2, off in explore_v0 and explore_v1 (docs/explore-domain.md)
    alien_guard: bool = False
    alien_reaction_range: float = 30.0
    alien_leash: float = 0.0
    attack_band: bool = False
    defend_away: bool = False
    body_passes: int = 0
    nc_reading: str = "neighbours-perceived"
    local_reading: str = "neighbours-shared"
    nc_events: str = "team"
    local_events: str = "team"
    # timing
    step_limit: int = 60_000
    redecision_period: int = 0
    trace_every: int = 0

    def __post_init__(self) -> None:
        _validate(self)

    @classmethod
    def from_dict(cls, mapping: Mapping[str, Any]) -> ExploreConfig:
        """Build a config from a mapping; an unknown key or a bad value is a ConfigError.

        Parameters
        ----------
        mapping
            Field names to values; missing fields keep their defaults.

        Raises
        ------
        ConfigError
            Naming the field and the allowed range, e.g.
            ``ExploreConfig.explorer_sensing_range: must be > 0, got -1``.
        """
        check_known_keys("ExploreConfig", mapping, (f.name for f in dataclasses.fields(cls)))
        return cls(**dict(mapping))

    def to_dict(self) -> dict[str, Any]:
        """Return the fields as a plain dict (round-trips through :meth:`from_dict`)."""
        return dataclasses.asdict(self)

    def replace(self, **changes: Any) -> ExploreConfig:
        """Return a copy with ``changes`` applied (validated like :meth:`from_dict`)."""
        return ExploreConfig.from_dict({**self.to_dict(), **changes})

    @classmethod
    def explore_v1(cls, **changes: Any) -> ExploreConfig:
        """The explore_v1 world (the defaults, :data:`V1`), with ``changes`` applied."""
        return cls.from_dict({**V1, **changes})

    @classmethod
    def explore_v2(cls, **changes: Any) -> ExploreConfig:
        """The explore_v2 world (:data:`V2` over the defaults), with ``changes`` applied."""
        return cls.from_dict({**V2, **changes})

    @classmethod
    def explore_v0(cls, **changes: Any) -> ExploreConfig:
        """The explore_v0 world (:data:`V0` over the defaults), with ``changes`` applied."""
        return cls.from_dict({**V0, **changes})

    @classmethod
    def for_teams(cls, n_explorers: int, n_aliens: int, **changes: Any) -> ExploreConfig:
        """A sensible world for any team sizes (issue "start layouts that make sense").

        The default layout when it holds the teams (every paper cell keeps today's map);
        otherwise the layout's lengths (:data:`LAYOUT_FIELDS`) scaled by ``s = sqrt(max(n_e,
        n_a) / 25)``, so that the alien zone holds the aliens at the density of the 25v25
        cell, and the explorers in Patrol arrows of ten (``patrol_arm = 3``: bounded
        arms, more arrows and rows for larger teams); if the arrows still reach the alien
        zone (many explorers against few aliens), the scale grows by 5% until they do not.
        ``changes`` apply on top (before scaling, a changed layout field is scaled too).
        """
        base = {**changes, "n_explorers": n_explorers, "n_aliens": n_aliens}
        with contextlib.suppress(LayoutError):  # the teams outgrow it; other errors stand
            return cls.from_dict(base)
        scale = max(1.0, math.sqrt(max(n_explorers, n_aliens) / REFERENCE_TEAM))
        defaults = cls.__dataclass_fields__
        arm = base.get("patrol_arm") or 3
        for _ in range(_MAX_GROWTH):  # deep arrows (wide spacing, few aliens): grow by 5%
            lengths = {f: float(base.get(f, defaults[f].default)) * scale for f in LAYOUT_FIELDS}
            try:
                return cls.from_dict({**base, **lengths, "patrol_arm": arm})
            except LayoutError:
                scale *= 1.05
        return cls.from_dict({**base, **lengths, "patrol_arm": arm})  # raises the last error

    @property
    def map_scale(self) -> float:
        """The map's width against the default map's (1 for the default layout)."""
        return self.map_width / _DEFAULT_MAP_WIDTH

    @property
    def world(self) -> str:
        """``explore_v0`` if every rule of :data:`V1_RULES` has its explore_v0 value, else
        ``explore_v1``."""
        if any(getattr(self, f) != V1[f] for f in V2_RULES if f in V1) or any(
            bool(getattr(self, f)) for f in V2_RULES
        ):
            return WORLDS[2]
        v1 = any(getattr(self, f) != V0[f] for f in V1_RULES)
        return WORLDS[1] if v1 else WORLDS[0]

    @property
    def n_agents(self) -> int:
        """Explorers plus aliens (explorers are indices ``0 .. n_explorers - 1``)."""
        return self.n_explorers + self.n_aliens


_DEFAULT_MAP_WIDTH = ExploreConfig.map_width


class LayoutError(ConfigError):
    """The start layout makes no sense for the teams (``sim.world.layout_problem``)."""


def _fail(name: str, rule: str, value: object) -> ConfigError:
    return ConfigError(f"ExploreConfig.{name}: must be {rule}, got {value!r}")


def _validate(cfg: ExploreConfig) -> None:
    for name, limit in _TEAMS:
        limit.check(f"ExploreConfig.{name}", getattr(cfg, name))
    for name in _POSITIVE_INT + _NONNEGATIVE_INT:
        value = getattr(cfg, name)
        low = 1 if name in _POSITIVE_INT else 0
        if isinstance(value, bool) or not isinstance(value, int):
            raise _fail(name, f"an integer >= {low}", value)
        if value < low:
            raise _fail(name, f">= {low}", value)
    floats = _POSITIVE + _NONNEGATIVE + (
        "start_x", "start_y", "treasure_x", "treasure_y",
        "alien_zone_x_min", "alien_zone_x_max", "alien_zone_margin", "min_defence_fraction",
    )  # fmt: skip
    for name in floats:
        value = getattr(cfg, name)
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise _fail(name, "a finite number", value)
        if not math.isfinite(value):
            raise _fail(name, "finite", value)
        if name in _POSITIVE and value <= 0:
            raise _fail(name, "> 0", value)
        if name in _NONNEGATIVE and value < 0:
            raise _fail(name, ">= 0", value)
    _validate_relations(cfg)


def _validate_relations(cfg: ExploreConfig) -> None:
    if cfg.communication_range <= cfg.explorer_sensing_range:
        raise _fail(
            "communication_range",
            f"> explorer_sensing_range = {cfg.explorer_sensing_range} (paper, appendix A)",
            cfg.communication_range,
        )
    for name, upper in (
        ("start_x", cfg.map_width),
        ("treasure_x", cfg.map_width),
        ("alien_zone_x_min", cfg.map_width),
        ("alien_zone_x_max", cfg.map_width),
    ):
        value = getattr(cfg, name)
        if not 0 <= value <= upper:
            raise _fail(name, f"in [0, map_width = {upper}]", value)
    for name in ("start_y", "treasure_y"):
        value = getattr(cfg, name)
        if not 0 <= value <= cfg.map_height:
            raise _fail(name, f"in [0, map_height = {cfg.map_height}]", value)
    if cfg.alien_zone_x_max < cfg.alien_zone_x_min:
        raise _fail(
            "alien_zone_x_max", f">= alien_zone_x_min = {cfg.alien_zone_x_min}",
            cfg.alien_zone_x_max,
        )  # fmt: skip
    if not 0 <= cfg.alien_zone_margin < cfg.map_height / 2:
        raise _fail("alien_zone_margin", f"in [0, map_height / 2 = {cfg.map_height / 2})",
                    cfg.alien_zone_margin)  # fmt: skip
    if not 0 < cfg.min_defence_fraction <= 1:
        raise _fail("min_defence_fraction", "in (0, 1]", cfg.min_defence_fraction)
    if cfg.weak_modifier > cfg.strong_modifier:
        raise _fail("weak_modifier", f"<= strong_modifier = {cfg.strong_modifier}",
                    cfg.weak_modifier)  # fmt: skip
    if cfg.bodies and cfg.formation_spacing < 2 * cfg.explorer_body_radius:
        raise _fail("formation_spacing", f">= 2 * explorer_body_radius = "
                    f"{2 * cfg.explorer_body_radius} with bodies (neighbours must not overlap)",
                    cfg.formation_spacing)  # fmt: skip
    for name in ("bodies", "needs_events", "alien_guard", "attack_band", "defend_away"):
        if not isinstance(getattr(cfg, name), bool):
            raise _fail(name, "true or false", getattr(cfg, name))
    if (
        isinstance(cfg.patrol_arm, bool)
        or not isinstance(cfg.patrol_arm, int)
        or not (0 <= cfg.patrol_arm <= 10)
    ):
        raise _fail("patrol_arm", "an integer in [0, 10] (0: one arrow, arms of a third of "
                    "the team)", cfg.patrol_arm)  # fmt: skip
    if not 0 <= cfg.disengage_fraction < 1:
        raise _fail("disengage_fraction", "in [0, 1)", cfg.disengage_fraction)
    for name, allowed in (("nc_reading", NC_READINGS), ("local_reading", LOCAL_READINGS),
                          ("nc_events", EVENTS), ("local_events", EVENTS)):  # fmt: skip
        if getattr(cfg, name) not in allowed:
            raise _fail(name, f"one of {', '.join(allowed)}", getattr(cfg, name))
    if cfg.body_passes > 64:
        raise _fail("body_passes", "an integer in [0, 64] (0: passes until no overlap is left, "
                    "at most 64)", cfg.body_passes)  # fmt: skip
    if cfg.reach not in REACH:
        raise _fail("reach", f"one of {', '.join(REACH)}", cfg.reach)
    if cfg.disengage not in DISENGAGE:
        raise _fail("disengage", f"one of {', '.join(DISENGAGE)}", cfg.disengage)
    if cfg.mountain_sides < 3:
        raise _fail("mountain_sides", ">= 3", cfg.mountain_sides)
    if cfg.n_mountains > 2:
        raise _fail("n_mountains", "0, 1 or 2 (the paper's scenarios)", cfg.n_mountains)
    if not (isinstance(cfg.mountain_position, float | int) and 0 < cfg.mountain_position < 1):
        raise _fail("mountain_position", "in (0, 1) (a fraction of the start-to-treasure line)",
                    cfg.mountain_position)  # fmt: skip
    _validate_layout(cfg)


def _validate_layout(cfg: ExploreConfig) -> None:
    from gutree.domain.explore.sim.world import layout_problem  # the layout lives there

    dist = math.hypot(cfg.treasure_x - cfg.start_x, cfg.treasure_y - cfg.start_y)
    if dist <= cfg.circling_radius:
        raise _fail(
            "circling_radius",
            f"< start-to-treasure distance = {dist:.6g} (else the trial is won at tick 0)",
            cfg.circling_radius,
        )
    problem = layout_problem(cfg)
    if problem is not None:
        raise LayoutError(problem)
