"""The registry: every parameter of the Explore domain, one :class:`Parameter` each.

This tuple is the one place a parameter is written. ``ExploreConfig``'s fields, their
defaults and checks, the kernels' vectors (``Params`` / ``INDEX``, ``EnvParams`` / ``Q``),
the calibration's free scales and the parameter tables of ``docs/explore-domain.md`` and
``docs/calibration.md`` are made from it (``python -m gutree.domain.explore.registry.generate``
rewrites the generated files; a test fails when one is stale). A world (``worlds.py``)
changes some values; every other value is the default given here. Adding a parameter:
``docs/extending.md``, "Add a rule parameter".

Sources, abbreviated as in ``docs/explore-domain.md``: **P-Exp** the paper's Experiments
section, **P-Impl** "Explore Domain Implementation", **P-App-A** appendix "Relative
Definitions", **P-App-Def** appendix "The Definitions in Experiments", **P-Edge**
appendix "Unintentional Adversaries Decision", **Alg1** Algorithm 1, **PM** the authors'
code and Unity prototype (``docs/reference.md``), **Cal** ``docs/calibration.md``, **Ours**
a choice where the paper is silent (reason given).
"""

# jit-folded: compiled code folds these values in (gutree._jit keys its cache on this file)
from __future__ import annotations

import math

from gutree.domain.explore.registry.parameter import Box, Parameter, Ref, Values
from gutree.limits import ALIENS, EXPLORERS
from gutree.needs.config import NeedsConfig

TEAMS, AGENTS, COSTS, COMBAT, RULES = (
    "Teams and map",
    "Agents",
    "Costs and abilities",
    "Combat, formations, mountains, timing",
    "Rule switches",
)
#: The docs tables, in order.
SECTIONS = (TEAMS, AGENTS, COSTS, COMBAT, RULES)
MU, TICKS, POINTS = "map units", "ticks", "percentage points"
ENERGY = "energy points"


def _zone_order(v: Values) -> str | None:
    if float(v["alien_zone_x_max"]) < float(v["alien_zone_x_min"]):
        return f">= alien_zone_x_min = {v['alien_zone_x_min']}"
    return None


def _spacing_with_bodies(v: Values) -> str | None:
    body = float(v["explorer_body_radius"])
    if v["bodies"] and float(v["formation_spacing"]) < 2 * body:
        return f">= 2 * explorer_body_radius = {2 * body} with bodies (neighbours must not overlap)"
    return None


def _circling_before_start(v: Values) -> str | None:
    dx = float(v["treasure_x"]) - float(v["start_x"])
    dy = float(v["treasure_y"]) - float(v["start_y"])
    dist = math.hypot(dx, dy)
    if dist <= float(v["circling_radius"]):
        return f"< start-to-treasure distance = {dist:.6g} (else the trial is won at tick 0)"
    return None


def _length(name: str, default: float, source: str, **extra: object) -> Parameter:
    """A length of the start layout (the Unity prototype's layout at scale 1)."""
    return Parameter(name, float, default, MU, source, TEAMS, layout=True, **extra)  # type: ignore[arg-type]


_IN_MAP_X = {"low": 0.0, "high": Ref("map_width")}
_IN_MAP_Y = {"low": 0.0, "high": Ref("map_height")}
_ZONE = "world.initial_state (the aliens' draw)"
_VIEWS = "the views' abilities"
_MOUNTAINS = "mountains.mountain_polygons"
#: The ability coefficients are the needs layer's (the utilities read them too; that layer
#: sits below the domain, so the value is written there and read here).
_ABILITY = NeedsConfig()
_PER_E = "ability per energy"

PARAMETERS: tuple[Parameter, ...] = (
    # ------------------------------------------------------------------ teams and map
    Parameter("n_explorers", int, 25, "explorers", "P-Exp (20, 25, 30 in the tables)", TEAMS,
              low=EXPLORERS.low, high=EXPLORERS.high, read_by="array sizes"),
    Parameter("n_aliens", int, 25, "aliens", "P-Exp (20, 25, 30)", TEAMS,
              low=ALIENS.low, high=ALIENS.high, read_by="array sizes"),
    _length("map_width", 240.0, "PM: the Unity prototype's layout at scale 1 (start ~200 "
            "units from the treasure, map 240 x 160), the same scale as its ranges",
            low=0.0, open_low=True, vectors=("sim", "env")),
    _length("map_height", 160.0, "PM; room for the aliens to be scattered across the route",
            low=0.0, open_low=True, vectors=("sim", "env")),
    _length("start_x", 20.0, "PM; explorers start at one end (P-Impl)", **_IN_MAP_X,
            vectors=("sim",)),
    _length("start_y", 80.0, "Ours: the map's centre line", **_IN_MAP_Y, vectors=("sim",)),
    _length("treasure_x", 220.0, "PM (start-treasure distance 200); the treasure is at the "
            "other end", **_IN_MAP_X, vectors=("sim", "env")),
    _length("treasure_y", 80.0, "Ours: the centre line", **_IN_MAP_Y, vectors=("sim", "env")),
    _length("alien_zone_x_min", 60.0, "Ours: aliens are \"randomly distributed\" (paper, "
            "Problem Statement) between start and treasure, blocking the route; a clearance "
            "of 40 around the start", **_IN_MAP_X, read_by=_ZONE),
    _length("alien_zone_x_max", 190.0, "Ours: ends 30 units before the treasure", **_IN_MAP_X,
            checks=(_zone_order,), read_by=_ZONE),
    _length("alien_zone_margin", 15.0, "Ours: keeps aliens off the map's edges", low=0.0,
            high=Ref("map_height", 0.5, "map_height / 2"), open_high=True, read_by=_ZONE),
    # ------------------------------------------------------------------------ agents
    Parameter("initial_hp", float, 100.0, POINTS, "P-Exp (\"HP and energy are "
              "percentages\"); same for both sides (PM)", AGENTS, low=0.0, open_low=True,
              vectors=("env",), read_by="world.initial_state, the views"),
    Parameter("initial_energy", float, 100.0, POINTS, "P-Exp; same for both sides", AGENTS,
              low=0.0, open_low=True, vectors=("sim", "env")),
    Parameter("step_length", float, 0.075, "map units a tick", "Cal (explore_v0's "
              "calibration; docs/calibration.md, \"explore_v0\"): the time step (distance a "
              "tick); both sides move at the same speed (P-App-Def)", AGENTS, low=0.0,
              open_low=True, vectors=("sim",),
              free=Box(0.03, 0.4, why="the paper gives per-step costs, not a step's length; "
                       "it sets the energy a distance costs (0.015 a step)")),
    Parameter("explorer_sensing_range", float, 15.0, MU, "PM (Unity prototype)", AGENTS,
              low=0.0, open_low=True, vectors=("sim", "env")),
    Parameter("alien_sensing_range", float, 30.0, MU, "PM (Unity prototype); aliens "
              "\"notice\" explorers within it", AGENTS, low=0.0, open_low=True,
              vectors=("sim", "env")),
    Parameter("communication_range", float, 40.0, MU, "Ours: the paper only requires it to "
              "exceed the sensing range (P-App-A)", AGENTS,
              low=Ref("explorer_sensing_range"), open_low=True, note="paper, appendix A",
              read_by="the views' communication graph"),
    Parameter("explorer_attack_range", float, 12.0, MU, "PM; the kernels read the reach "
              "it gives (explorer_reach: plus both body radii with reach = \"surface\")",
              AGENTS, low=0.0, open_low=True, read_by="sim/params.py, as explorer_reach"),
    Parameter("alien_attack_range", float, 10.0, MU, "PM (alien_reach likewise)", AGENTS,
              low=0.0, open_low=True, read_by="sim/params.py, as alien_reach"),
    Parameter("explorer_body_radius", float, 3.0, MU, "PM; used against mountains and for "
              "the closest approach to an alien", AGENTS, low=0.0, open_low=True,
              vectors=("sim",)),
    Parameter("alien_body_radius", float, 5.0, MU, "PM", AGENTS, low=0.0, open_low=True,
              vectors=("sim",)),
    # ----------------------------------------------------------- costs and abilities
    Parameter("explorer_move_cost", float, 0.015, "energy a step", "P-Exp: energy per "
              "movement step", COSTS, low=0.0, vectors=("sim",)),
    Parameter("alien_move_cost", float, 0.015, "energy a step", "PM: not given; the same "
              "rule as explorers is the fair default", COSTS, low=0.0, vectors=("sim",)),
    Parameter("communication_cost", float, 0.006, "energy a round", "P-Exp: energy per "
              "communication round (explorers only; aliens do not communicate)", COSTS,
              low=0.0, read_by="Simulator.apply_explorer_orders"),
    Parameter("explorer_attack_cost", float, 0.01, "energy an attack", "P-Exp: energy per "
              "attack", COSTS, low=0.0, vectors=("sim",)),
    Parameter("alien_attack_cost", float, 0.03, "energy an attack", "P-Exp: energy per "
              "alien attack", COSTS, low=0.0, vectors=("sim",)),
    Parameter("explorer_hp_per_hit", float, 0.15, "HP a hit", "P-Exp: HP an explorer loses "
              "per hit received (aliens are 3x as capable), at full energy, neutral "
              "formation", COSTS, low=0.0, vectors=("sim",)),
    Parameter("alien_hp_per_hit", float, 0.05, "HP a hit", "P-Exp / PM: HP an alien loses "
              "per hit received, same conditions", COSTS, low=0.0, vectors=("sim",)),
    Parameter("explorer_gamma", float, _ABILITY.explorer_gamma, _PER_E, "PM (authors' "
              "code): attack ability t = gamma * e", COSTS, low=0.0, open_low=True,
              read_by=_VIEWS),
    Parameter("explorer_delta", float, _ABILITY.explorer_delta, _PER_E, "PM: defence "
              "ability r = delta * e", COSTS, low=0.0, open_low=True, read_by=_VIEWS),
    Parameter("alien_gamma", float, _ABILITY.alien_gamma, _PER_E, "PM", COSTS, low=0.0,
              open_low=True, read_by=_VIEWS),
    Parameter("alien_delta", float, _ABILITY.alien_delta, _PER_E, "PM", COSTS, low=0.0,
              open_low=True, read_by=_VIEWS),
    Parameter("min_defence_fraction", float, 0.1, "", "Ours: the damage rule divides by the "
              "defender's relative defence r / r0; it is floored at 0.1 so an agent near 0 "
              "energy takes at most 10x damage (no division by zero, no inf)", COSTS,
              low=0.0, high=1.0, open_low=True, vectors=("sim",)),
    # ---------------------------------------------- combat, formations, mountains, timing
    Parameter("attack_period", int, 8, TICKS, "Cal (explore_v0's calibration): the hit "
              "rate (ticks between two attacks of one agent)", COMBAT, low=1,
              vectors=("sim",),
              free=Box(2, 24, grid=(2, 4, 8), why="the hit rate against the speed; the "
                       "paper gives the damage of a hit, not how often")),
    Parameter("strong_modifier", float, 4.0 / 3.0, "", "PM / P-App-Def (utility model): "
              "Attack multiplies attack by 4/3, Defend multiplies defence by 4/3", COMBAT,
              low=0.0, open_low=True, vectors=("sim",)),
    Parameter("weak_modifier", float, 2.0 / 3.0, "", "PM: Attack multiplies defence by 2/3, "
              "Defend multiplies attack by 2/3", COMBAT, low=0.0, open_low=True,
              high=Ref("strong_modifier"), vectors=("sim",)),
    Parameter("formation_spacing", float, 4.0, MU, "Ours: neighbour distance in the "
              "formations (figure 1 shows loose shapes)", COMBAT, low=0.0, open_low=True,
              checks=(_spacing_with_bodies,), vectors=("sim",)),
    Parameter("formation_stand_off", float, 0.75, "of explorer_reach", "Ours: a unit's "
              "formation closing on its target puts its front point this fraction of the "
              "explorers' reach from the target, inside the reach, so its front row hits",
              COMBAT, low=0.0, high=1.0, open_low=True, vectors=("sim",)),
    Parameter("slot_reach", float, 0.9, "of explorer_reach", "Ours: a formation slot farther "
              "than this fraction of the explorers' reach from the target is pulled "
              "radially into that disc, so that everyone in the group can reach the target "
              "(a margin inside the reach: a member does not stop on its edge)", COMBAT,
              low=0.0, high=1.0, open_low=True, vectors=("sim",)),
    Parameter("alien_stand_off", float, 0.9, "of alien_reach", "Ours (\"guarding\"): an "
              "alien closes in on its target until within this fraction of its reach, then "
              "stays (the same margin inside the reach)", COMBAT, low=0.0, high=1.0,
              open_low=True, vectors=("sim",)),
    Parameter("circling_radius", float, 18.0, MU, "PM (Unity prototype): the trial is won "
              "when a living explorer is this close to the treasure", COMBAT, low=0.0,
              open_low=True, checks=(_circling_before_start,), vectors=("sim",)),
    Parameter("circle_ring", float, 0.8, "of circling_radius", "Ours: the Circle "
              "formation's ring around the treasure (coverage.png), taken at the win, this "
              "fraction of the circling radius", COMBAT, low=0.0, high=1.0, open_low=True,
              read_by="formations.circle_slots: its radius is circle_ring * circling_radius"),
    Parameter("n_mountains", int, 0, "mountains", "P-Exp: 0 (no obstacles) or 2 (the "
              "obstacle scenario); 1 is allowed for tests", COMBAT, low=0, high=2,
              rule="0, 1 or 2 (the paper's scenarios)", read_by=_MOUNTAINS),
    Parameter("mountain_radius", float, 22.0, MU, "Ours: circumradius of a mountain; large "
              "enough that a 25-explorer Patrol formation cannot pass the gap without "
              "steering", COMBAT, low=0.0, open_low=True, read_by=_MOUNTAINS),
    Parameter("mountain_sides", int, 6, "sides", "Ours: mountains are convex regular "
              "polygons (hexagons by default)", COMBAT, low=3, read_by=_MOUNTAINS),
    Parameter("mountain_gap", float, 24.0, MU, "Ours: width of the pass between the two "
              "mountains, on the start-treasure line", COMBAT, low=0.0, read_by=_MOUNTAINS),
    Parameter("mountain_position", float, 0.5, "of the route", "Ours: where the mountains "
              "stand, as a fraction of the way from the start to the treasure (the paper "
              "gives no coordinates, its figure shows them mid-route)", COMBAT, low=0.0,
              high=1.0, open_low=True, open_high=True,
              note="a fraction of the start-to-treasure line", read_by=_MOUNTAINS),
    Parameter("edge_tie_wait", int, 20, TICKS, "Ours: ticks an explorer stays stopped on an "
              "Adapting-The-Edge tie before the tie-break", COMBAT, low=0, vectors=("sim",)),
    Parameter("step_limit", int, 60_000, TICKS, "Ours: a trial not won in 60,000 ticks is "
              "lost; 2.7x the mean won calibration trial (22,200 ticks) and 2x the longest "
              "of 100 (30,700), none of which timed out: a timed-out trial is a real loss",
              COMBAT, low=1, vectors=("sim",)),
    Parameter("redecision_period", int, 0, TICKS, "Alg1 has no period; optional (0 = off): "
              "the explorers also decide every k ticks", COMBAT, low=0, vectors=("sim",)),
    Parameter("trace_every", int, 0, TICKS, "Ours: default trace interval of a Simulator "
              "(0 = no trace)", COMBAT, low=0, read_by="Simulator (the trace recorder)"),
    # ------------------------------------------- rule switches (off: the rule is not played)
    Parameter("bodies", bool, False, "", "PM (Unity colliders; explorer radius 3, alien 5): "
              "living bodies do not overlap (sim/rules/bodies.py)", RULES, switch=True,
              vectors=("sim",)),
    Parameter("disengage", str, "never", "", "P-Impl (\"after tackling various threats ... "
              "they always choose the shortest path to the goal point\"): never (fight to "
              "the end), survivors (once the living explorers are no more than the aliens "
              "holding a target; parameter-free) or fraction (once no more than "
              "disengage_fraction of the team lives) (sim/rules/disengage.py)", RULES,
              choices=("never", "survivors", "fraction"), switch=True,
              read_by="sim/params.py, as its code disengage_rule"),
    Parameter("disengage_fraction", float, 0.2, "of the team", "Ours (a first guess, before "
              "the fit): with disengage = fraction the team heads for the treasure once at "
              "most this fraction of it lives", RULES, low=0.0, high=1.0, open_high=True,
              vectors=("sim",),
              free=Box(0.0, 0.6, digits=3, why="the paper says the team takes the shortest "
                       "path to the goal \"after tackling\" the threats, not when; the "
                       "parameter-free rule (survivors) fires at the first loss with equal "
                       "teams: the living explorers are then fewer than the aliens")),
    Parameter("needs_events", bool, False, "", "P (robot needs hierarchy) and PM (the Unity "
              "prototype's explorers retreat at HP <= 10): the tick a living explorer's need "
              "becomes unmet (the policy's needs_watch levels) is a decision event", RULES,
              switch=True, read_by="Simulator (sets watch_hp / watch_energy from the policy)"),
    Parameter("reach", str, "centre", "", "PM (Unity colliders: a range query such as a "
              "sphere overlap meets a collider's surface, not its centre) and consistency "
              "with bodies: centre measures an attack range between the two centres; "
              "surface between the surfaces, so the centre distance may reach range + both "
              "body radii (explorers 20, aliens 18); measured (25v25, 8 trials a policy, "
              "seeds 1000-1007, step_length 0.2, the other explore_v1 rules on): GUT (FC) "
              "kills 0.9 -> 11.2 aliens a trial, QMIX 3.0 -> 13.0, GUT (NC) 6.2 -> 6.6 "
              "(authors: 15.3, 10.1, 9.5)", RULES, choices=("centre", "surface"),
              switch=True, read_by="sim/params.py, into explorer_reach and alien_reach"),
    Parameter("patrol_arm", int, 0, "members", "PM (patroling.png: an arrow of ten, arms of "
              "three): 0 is one arrow whose arms hold a third of the team; k >= 1 is arrows "
              "of 1 + 3k abreast (bounded arms, more arrows for larger teams)", RULES, low=0,
              high=10, note="0: one arrow, arms of a third of the team", switch=True,
              vectors=("sim",)),
    Parameter("start_outside_zone", bool, False, "", "PM (the Unity scenes: the team starts "
              "away from the aliens): no explorer of one arrow (patrol_arm 0) may start "
              "inside the alien zone, as none of the arrows of ten ever may; off in "
              "explore_v0, whose calibrated arrow starts inside it from 18 explorers on",
              RULES, switch=True, read_by="layout.py"),
    # -------------------------------- explore_v2's rules (docs/explore-domain.md, evidence)
    Parameter("alien_guard", bool, False, "", "Video facts 3, 5, 8 (aliens wait at their "
              "posts, engage one or two at a time, do not join a neighbour's fight, stay as "
              "the team walks on) and the dissertation's Robotarium text (\"guarding the "
              "corresponding areas\", pp. 132-136): an alien takes and keeps as its target "
              "only an explorer within alien_reaction_range, never goes farther than "
              "alien_leash from its post (its start) and walks back to it without a target "
              "(sim/rules/movement.py, sense.py)", RULES, switch=True, vectors=("sim",)),
    Parameter("alien_reaction_range", float, 30.0, MU, "Cal, a free scale (with alien_guard): "
              "the range within which a guarding alien reacts to an explorer, centre to "
              "centre (unused without alien_guard: aliens react within their sensing range)",
              RULES, low=0.0, open_low=True,
              read_by="sim/params.py, as alien_engage_range (with alien_guard)",
              free=Box(14.0, 35.0, digits=2, why="2 to 5 patrol spacings of 7: the alien in a "
                       "fight is within 3 explorer spacings of the team, those 5 or more "
                       "away never react (video fact 5); the explorers switch to attack at "
                       "2-2.5 spacings (fact 4), so a later reaction is hit before it reacts")),
    Parameter("alien_leash", float, 0.0, MU, "Cal, a free scale (with alien_guard): how far "
              "from its post a guarding alien may follow its target", RULES, low=0.0,
              vectors=("sim",),
              free=Box(0.0, 21.0, digits=2, why="0 to 3 patrol spacings: no pursuit, the "
                       "alien nearest the team stays as it walks away (video fact 8); "
                       "aliens do close in on explorers in the NC and QMIX trials "
                       "(dissertation p. 124); 3 spacings is the engaged alien's distance "
                       "to the team (fact 5)")),
    Parameter("attack_band", bool, False, "", "Video fact 6 (the team tightens into a "
              "shallow band on the near side of the alien, never around it) and the "
              "dissertation p. 128 (attacking drones move towards the alien): an attacking "
              "explorer out of reach closes in along the line from its target to itself to "
              "slot_reach * explorer_reach; the bodies keep the band apart, no member waits "
              "in a rear slot", RULES, switch=True, vectors=("sim",)),
    Parameter("defend_away", bool, False, "", "The dissertation p. 128 (defending drones, "
              "grouped in an ellipse, move away from the aliens): a defending unit keeps its "
              "polygon and moves away from the alien it defends against until the polygon "
              "is out of its reach, then heads for the treasure, sliding along the edge of "
              "that reach while the treasure lies behind it (the route: Ours)", RULES,
              switch=True, vectors=("sim",)),
    Parameter("body_passes", int, 0, "passes", "Unity's physics resolves contacts with a "
              "fixed number of solver iterations a step (its documented default, 6) and "
              "tolerates the penetration left over: with bodies, at most this many passes a "
              "tick; 0 is passes until no overlap is left (at most 64)", RULES, low=0,
              high=64, note="0: passes until settled", switch=True, vectors=("sim",)),
    Parameter("nc_reading", str, "neighbours-perceived", "", "Ours, a pick of the fit among "
              "the readings the paper's text allows (docs/policies.md, \"Knowledge "
              "readings\"): what GUT (NC) counts as its n (itself and the explorers it "
              "perceives, or itself) and m (the aliens it perceives, or those engaging it)",
              RULES, choices=("neighbours-perceived", "neighbours-engaging", "self-perceived",
                              "self-engaging"),
              read_by="the GUT (NC) policy (gutree.policies.readings)"),
    Parameter("local_reading", str, "neighbours-shared", "", "Ours, a pick of the fit "
              "(docs/policies.md): what QMIX-greedy and GUT (PC) count as their n and m "
              "(m: the aliens any explorer it observes perceives, those it perceives, or "
              "those engaging it)", RULES,
              choices=("neighbours-shared", "neighbours-own", "neighbours-engaging",
                       "self-shared", "self-own", "self-engaging"),
              read_by="the QMIX-greedy and GUT (PC) policies (gutree.policies.readings)"),
    Parameter("nc_events", str, "team", "", "Ours, a pick of the fit (docs/policies.md): GUT "
              "(NC) decides at every team event (team) or only at the events of its own "
              "knowledge (own: Algorithm 1 for an explorer that does not communicate)",
              RULES, choices=("team", "own"),
              read_by="the GUT (NC) policy (gutree.policies.timing)"),
    Parameter("local_events", str, "team", "", "Ours, a pick of the fit: the same for "
              "QMIX-greedy and GUT (PC) (own: the events of what it and the explorers it "
              "observes know)", RULES, choices=("team", "own"),
              read_by="the QMIX-greedy and GUT (PC) policies (gutree.policies.timing)"),
)  # fmt: skip

#: Slots of the tick loop's vector that no parameter fills as it is: ``sim/params.py``
#: computes them from the config (``derived_slots``), or the simulator sets them.
SIM_DERIVED: tuple[tuple[str, str], ...] = (
    ("explorer_reach", "the centre distance within which an explorer hits: "
     "explorer_attack_range, plus both body radii with reach = surface"),
    ("alien_reach", "the same for an alien (alien_attack_range)"),
    ("retreat_clear_ticks", "ticks without perceiving any living alien after which a "
     "retreat is over: ceil(explorer_sensing_range / step_length)"),
    ("disengage_rule", "disengage's code (its index in DISENGAGE)"),
    ("watch_hp", "the explorer policy's needs level for HP (its needs_watch), set by the "
     "simulator; -1 = not watched"),
    ("watch_energy", "the same for energy"),
    ("alien_engage_range", "the range within which an alien takes and keeps its target: "
     "alien_sensing_range, or alien_reaction_range with alien_guard"),
)  # fmt: skip

#: The records by name.
PARAMETER: dict[str, Parameter] = {p.name: p for p in PARAMETERS}
#: The layout's lengths, scaled together (``ExploreConfig.for_teams``, explore_v0's map).
LAYOUT_FIELDS: tuple[str, ...] = tuple(p.name for p in PARAMETERS if p.layout)
#: The Unity prototype's layout at scale 1 (the defaults of the layout's lengths).
UNITY_LAYOUT: dict[str, float] = {n: float(PARAMETER[n].default) for n in LAYOUT_FIELDS}
#: The disengagement rules (``disengage``'s choices; its code is the index).
DISENGAGE: tuple[str, ...] = PARAMETER["disengage"].choices
#: How an attack range is measured (``reach``'s choices).
REACH: tuple[str, ...] = PARAMETER["reach"].choices
#: The knowledge readings of GUT (NC) and of QMIX-greedy / GUT (PC), and when they decide
#: (``gutree.policies.readings``, ``gutree.policies.timing``; the first of each is the
#: default, explore_v0's and explore_v1's).
NC_READINGS: tuple[str, ...] = PARAMETER["nc_reading"].choices
LOCAL_READINGS: tuple[str, ...] = PARAMETER["local_reading"].choices
EVENTS: tuple[str, ...] = PARAMETER["nc_events"].choices


__all__ = ["DISENGAGE", "EVENTS", "LAYOUT_FIELDS", "LOCAL_READINGS", "NC_READINGS",
           "PARAMETER", "PARAMETERS", "REACH", "SECTIONS", "SIM_DERIVED",
           "UNITY_LAYOUT"]  # fmt: skip
