"""The worlds of the Explore domain, one declaration each (:class:`~.world.World`).

explore_v0 is the first world (gutree 0.1), explore_v1 the second and explore_v2, the
authors' world as their video and dissertation show it, the default one; each lists the
values it changes from the registry's defaults (``parameters.py``), with one line of
provenance a change, and its free scales. A new world is one more declaration here, added
to :data:`DECLARED` (``docs/extending.md``, "Add a world"), e.g.::

    EXPLORE_V3 = World("explore_v3", "explore_v2 plus ...", base=EXPLORE_V2,
                       rules=(Change("new_rule", True, "why"),), free=(Free("new_scale"),))
"""

from __future__ import annotations

from gutree.domain.explore.registry.parameter import Box
from gutree.domain.explore.registry.parameters import UNITY_LAYOUT
from gutree.domain.explore.registry.world import Change, Free, World, scaled_layout

#: The map scale: the layout's lengths as multiples of the Unity prototype's.
MAP_SCALE = Free("map_scale", Box(0.5, 1.5, digits=3, why="the layout's scale against the "
                 "ranges (the Unity prototype's map and ranges share one scale)"),
                 per_unit=tuple(UNITY_LAYOUT.items()))  # fmt: skip

EXPLORE_V0 = World(
    "explore_v0",
    "The first world (gutree 0.1): the registry's values with the Unity layout scaled by "
    "0.7 and every rule switch off; kept for comparison and pinned by the golden records.",
    values=scaled_layout(UNITY_LAYOUT, 0.7, "Cal: explore_v0's map scale (0.7; "
                         "docs/calibration.md, \"explore_v0\")"),
    free=(
        MAP_SCALE,
        Free("step_length", Box(0.03, 0.2, why="as in explore_v1")),
        Free("attack_period", Box(2, 24, grid=(4, 6, 8, 12, 16), why="as in explore_v1")),
    ),
)  # fmt: skip

EXPLORE_V1 = World(
    "explore_v1",
    "The default world: the Unity layout at scale 1, bodies that cannot overlap, attack "
    "ranges between body surfaces, a disengagement rule, needs events and Patrol arrows of "
    "ten, with its free scales fitted to the authors' 25v25 records.",
    rules=(
        Change("bodies", True, "PM: Unity's colliders"),
        Change("disengage", "fraction", "P-Impl: the team takes the shortest path to the "
               "goal after the fight; fraction, a free scale (survivors fires at the first "
               "loss with equal teams)"),
        Change("needs_events", True, "P and PM: an unmet need is a decision event"),
        Change("reach", "surface", "PM: Unity's range queries meet a collider's surface"),
        Change("patrol_arm", 3, "PM: patroling.png's arrow of ten (arms of three)"),
        Change("start_outside_zone", True, "PM: the team starts away from the aliens"),
    ),
    values=(
        Change("formation_spacing", 7.0, "Ours: two explorer bodies (radius 3) and a margin, "
               "so that neighbours do not overlap with bodies"),
        Change("step_length", 0.2964, "Cal: the frozen fit (docs/calibration.md, \"Frozen "
               "fit\")"),
        Change("attack_period", 2, "Cal: the frozen fit"),
        Change("disengage_fraction", 0.072, "Cal: the frozen fit (1 of 25 explorers)"),
    ),
    free=(Free("step_length"), Free("attack_period"), Free("disengage_fraction")),
)  # fmt: skip

#: explore_v2's frozen fit (docs/calibration.md, "explore_v2: frozen fit").
STEP, PERIOD, DISENGAGE_AT, REACTION, LEASH = 0.2606, 2, 0.187, 26.91, 14.39

#: The video's and the dissertation's evidence, cited by explore_v2's changes.
_VIDEO = 'the authors\' video (docs/explore-domain.md, "The rules of explore_v2")'

EXPLORE_V2 = World(
    "explore_v2",
    "The authors' world as their video and the first author's dissertation show it: "
    "guarding aliens, attack toward the alien as a band, defend away from it, one patrol "
    "arrow, Unity-like contacts, and the knowledge readings picked by its fit; refitted to "
    "the authors' 25v25 records with the count objective.",
    base=EXPLORE_V1,
    rules=(
        Change("alien_guard", True, f"{_VIDEO}, facts 3, 5, 8; the dissertation pp. 132-136"),
        Change("attack_band", True, f"{_VIDEO}, fact 6; the dissertation p. 128"),
        Change("defend_away", True, "the dissertation p. 128: defending drones move away"),
        Change("patrol_arm", 0, f"{_VIDEO}, fact 2: one Y arrow, a third of the team an arm"),
        Change("body_passes", 6, "Unity: a fixed number of solver iterations a step (6)"),
    ),
    values=(
        Change("map_width", 330.0, "Ours: explore_v1's distances measured from the team's "
               "front, so that one Y arrow of 25 (about 95 long) starts 40 short of the "
               "alien zone (docs/explore-domain.md, \"explore_v2\")"),
        Change("start_x", 50.0, "Ours: the same (the team's centroid; its tip at x = 110)"),
        Change("treasure_x", 310.0, "Ours: the same (200 from a 25-explorer Y's tip)"),
        Change("alien_zone_x_min", 150.0, "Ours: the same (40 beyond the tip)"),
        Change("alien_zone_x_max", 280.0, "Ours: the same (130 wide, 30 short of the "
               "treasure)"),
        Change("step_length", STEP, "Cal: explore_v2's frozen fit (docs/calibration.md)"),
        Change("attack_period", PERIOD, "Cal: explore_v2's frozen fit"),
        Change("disengage_fraction", DISENGAGE_AT, "Cal: explore_v2's frozen fit"),
        Change("alien_reaction_range", REACTION, "Cal: explore_v2's frozen fit"),
        Change("alien_leash", LEASH, "Cal: explore_v2's frozen fit"),
        Change("local_reading", "neighbours-own", "Cal: the reading QMIX-greedy's fit picked "
               "(docs/calibration.md, \"Readings picked by the fit\")"),
    ),
    free=(Free("alien_reaction_range"), Free("alien_leash")),
    objective="count",
    readings=(
        ("gut-nc", tuple((("nc_reading", "neighbours-perceived"), ("nc_events", e))
                         for e in ("team", "own"))),
        ("qmix-greedy", tuple((("local_reading", r), ("local_events", e))
                              for r in ("neighbours-shared", "neighbours-own")
                              for e in ("team", "own"))),
    ),
)  # fmt: skip

#: The declared worlds, in order of versions.
DECLARED: tuple[World, ...] = (EXPLORE_V0, EXPLORE_V1, EXPLORE_V2)
#: The world ``ExploreConfig()`` is: explore_v2 since 2026-12-21, when it agreed with more
#: of the authors' records than explore_v1 (10 of 18 against 6; docs/calibration.md,
#: "explore_v2: frozen fit").
DEFAULT_WORLD = EXPLORE_V2.name

__all__ = ["DECLARED", "DEFAULT_WORLD", "EXPLORE_V0", "EXPLORE_V1", "EXPLORE_V2", "MAP_SCALE"]
