"""The worlds of the Explore domain, one declaration each (:class:`~.world.World`).

explore_v0 is the first world (gutree 0.1) and explore_v1 the default one; each lists the
values it changes from the registry's defaults (``parameters.py``), with one line of
provenance a change, and its free scales. A new world is one more declaration here, added
to :data:`DECLARED` (``docs/extending.md``, "Add a world"), e.g.::

    EXPLORE_V2 = World("explore_v2", "explore_v1 plus ...", base=EXPLORE_V1,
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

#: The declared worlds, in order of versions.
DECLARED: tuple[World, ...] = (EXPLORE_V0, EXPLORE_V1)
#: The world ``ExploreConfig()`` is.
DEFAULT_WORLD = EXPLORE_V1.name

__all__ = ["DECLARED", "DEFAULT_WORLD", "EXPLORE_V0", "EXPLORE_V1", "MAP_SCALE"]
