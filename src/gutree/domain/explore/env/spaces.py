"""Configuration, action table and observation layout of the PettingZoo env (:mod:`.parallel`).

Everything a learner needs to interpret a vector is a constant of this module and is
documented in ``docs/env.md``.

Explorer actions (discrete, ``N_EXPLORER_ACTIONS = 10``; the tree's choices):

====  ==========================================================
0     advance / patrol: Patrol formation, no target, head for the treasure
1-4   Attack formation, target by rule nearest / lowest attack ability /
      highest attack ability / lowest HP
5-8   Defend formation, same four rules
9     retreat: back towards the start, no attacks
====  ==========================================================

Alien actions (``N_ALIEN_ACTIONS = 6``, only when aliens are learnable): 0 hold (no
target), 1-4 target the perceived explorer ranked first by the four rules (1 = nearest =
the paper's Independent), 5 Dependent (the neighbours' most common target).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np
from gymnasium import spaces

from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.targeting import RULES
from gutree.errors import ConfigError, check_known_keys

#: Rule order of both sides' targeting actions: a view of the one list
#: (:data:`gutree.domain.explore.targeting.RULES`; a rule's code is its index).
RULE_NAMES: tuple[str, ...] = RULES
N_RULES = len(RULE_NAMES)
EXPLORER_ACTIONS = (
    "advance",
    *(f"attack-{r}" for r in RULE_NAMES),
    *(f"defend-{r}" for r in RULE_NAMES),
    "retreat",
)
ALIEN_ACTIONS = ("hold", *(f"target-{r}" for r in RULE_NAMES), "dependent")
N_EXPLORER_ACTIONS = len(EXPLORER_ACTIONS)
N_ALIEN_ACTIONS = len(ALIEN_ACTIONS)
#: Explorer actions: advance, then attack by rule code ``a - A_ATTACK``, defend by rule
#: code ``a - A_DEFEND``, retreat.
A_ADVANCE, A_ATTACK, A_DEFEND = 0, 1, 1 + N_RULES
A_RETREAT = N_EXPLORER_ACTIONS - 1
#: Alien actions: hold, target by rule code ``a - A_TARGET``, dependent.
A_HOLD, A_TARGET = 0, 1
A_DEPENDENT = N_ALIEN_ACTIONS - 1


class OwnFields(NamedTuple):
    """Own block of an observation (one float each; flags are 0 / 1)."""

    x: float
    y: float
    hp: float
    energy: float
    treasure_dx: float
    treasure_dy: float
    patrol: float
    attack: float
    defend: float
    retreat: float
    has_target: float
    time: float
    side: float


class OtherFields(NamedTuple):
    """One ally (the first five fields) or enemy (all six) slot of an observation."""

    present: float
    dx: float
    dy: float
    hp: float
    energy: float
    is_target: float


class StateFields(NamedTuple):
    """One agent's block of the centralised state."""

    x: float
    y: float
    hp: float
    energy: float
    alive: float
    attack: float
    defend: float
    retreat: float


#: Places of the fields in their blocks, read as ``row[OWN.hp]`` in compiled code
#: (numba folds a field of a global ``NamedTuple`` of ints into a constant).
OWN = OwnFields(*range(len(OwnFields._fields)))
OTHER = OtherFields(*range(len(OtherFields._fields)))
STATE = StateFields(*range(len(StateFields._fields)))
OWN_FIELDS: tuple[str, ...] = OwnFields._fields
ENEMY_FIELDS: tuple[str, ...] = OtherFields._fields
ALLY_FIELDS: tuple[str, ...] = tuple(f for f in ENEMY_FIELDS if f != "is_target")
STATE_FIELDS: tuple[str, ...] = StateFields._fields
N_OWN, N_ALLY, N_ENEMY, N_STATE = (
    len(OWN_FIELDS), len(ALLY_FIELDS), len(ENEMY_FIELDS), len(STATE_FIELDS)
)  # fmt: skip

LEARNABLE = ("explorers", "aliens", "both")
PERCEPTION = ("own", "team")
#: What one env step is: ``"fixed"`` (default), exactly ``ticks_per_step`` ticks, the
#: learners' decision events inside it served from the actions they hold;
#: ``"until-decision"``, the steps of the env's first version: at most ``ticks_per_step``
#: ticks, ending early at a learner's decision event.
STEP_MODES = ("fixed", "until-decision")


@dataclass(frozen=True)
class EnvConfig:
    """Options of the env (frozen; :meth:`from_dict` rejects unknown keys).

    Attributes
    ----------
    learnable
        Which side the agents are: ``"explorers"`` (default; aliens play
        :class:`~gutree.domain.explore.baselines.SelfInterestedAliens`), ``"aliens"``
        (explorers play :class:`~gutree.domain.explore.baselines.NearestExplorers`) or
        ``"both"``.
    k_allies, k_enemies
        Nearest allies / enemies in an observation (padded with zeros).
    ticks_per_step
        Simulator ticks per env step (the macro-action holds that long).
    step_mode
        ``"fixed"`` (default): every step runs exactly ``ticks_per_step`` ticks (fewer
        only in the step where the trial ends); a decision event of a learning side inside
        the step (an alien seen, an agent dead) is served at its tick by turning the
        actions the agents hold into orders again. ``"until-decision"``: a step ends at
        the next decision event of a learning side, after at most ``ticks_per_step``
        ticks (possibly none), as the env's first version did.
    max_cycles
        Env steps before truncation (0 = only the simulator's ``step_limit``).
    perception
        ``"own"``: an explorer sees (and targets) aliens within its own sensing range,
        no communication charged; ``"team"``: the explorers share perception (GUT (FC)'s
        assumption) and every living explorer is charged ``comm_rounds`` rounds each time
        the team's orders change.
    comm_rounds
        Communication rounds charged per order change with ``perception="team"``.
    win_reward, kill_reward, hp_cost, energy_cost
        Reward weights (see ``docs/env.md``).
    """

    learnable: str = "explorers"
    k_allies: int = 4
    k_enemies: int = 5
    ticks_per_step: int = 8
    step_mode: str = "fixed"
    max_cycles: int = 0
    perception: str = "own"
    comm_rounds: int = 1
    win_reward: float = 10.0
    kill_reward: float = 1.0
    hp_cost: float = 1.0
    energy_cost: float = 1.0

    def __post_init__(self) -> None:
        if self.learnable not in LEARNABLE:
            raise ConfigError(f"EnvConfig.learnable: must be one of {LEARNABLE}, "
                              f"got {self.learnable!r}")  # fmt: skip
        if self.step_mode not in STEP_MODES:
            raise ConfigError(f"EnvConfig.step_mode: must be one of {STEP_MODES}, "
                              f"got {self.step_mode!r}")  # fmt: skip
        if self.perception not in PERCEPTION:
            raise ConfigError(f"EnvConfig.perception: must be one of {PERCEPTION}, "
                              f"got {self.perception!r}")  # fmt: skip
        for name, low in (("k_allies", 0), ("k_enemies", 0), ("ticks_per_step", 1),
                          ("max_cycles", 0), ("comm_rounds", 0)):  # fmt: skip
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < low:
                raise ConfigError(f"EnvConfig.{name}: must be an integer >= {low}, got {value!r}")
        for name in ("win_reward", "kill_reward", "hp_cost", "energy_cost"):
            value = getattr(self, name)
            ok = isinstance(value, int | float) and not isinstance(value, bool)
            if not ok or not math.isfinite(value) or value < 0:
                raise ConfigError(f"EnvConfig.{name}: must be a finite number >= 0, got {value!r}")

    @classmethod
    def from_dict(cls, mapping: Mapping[str, Any]) -> EnvConfig:
        """Build from a mapping; an unknown key is a :class:`ConfigError`."""
        check_known_keys("EnvConfig", mapping, (f.name for f in dataclasses.fields(cls)))
        return cls(**dict(mapping))

    @property
    def obs_dim(self) -> int:
        """Length of one observation vector."""
        return N_OWN + self.k_allies * N_ALLY + self.k_enemies * N_ENEMY


def observation_bounds(cfg: EnvConfig, world: ExploreConfig) -> tuple[np.ndarray, np.ndarray]:
    """``(low, high)`` float32 vectors of the observation Box.

    Relative positions are divided by the observer's own sensing range (allies are
    within it: bound 1); with ``"team"`` perception an explorer's enemy may lie anywhere
    on the map, so the enemy bound is the map's extent over the smaller sensing range.
    """
    low = np.zeros(cfg.obs_dim, dtype=np.float32)
    high = np.ones(cfg.obs_dim, dtype=np.float32)
    low[OWN.treasure_dx : OWN.treasure_dy + 1] = -1.0
    sense = min(world.explorer_sensing_range, world.alien_sensing_range)
    reach = float(max(world.map_width, world.map_height) / sense)
    base = N_OWN
    for _ in range(cfg.k_allies):
        low[base + OTHER.dx : base + OTHER.dy + 1] = -1.0
        base += N_ALLY
    for _ in range(cfg.k_enemies):
        low[base + OTHER.dx : base + OTHER.dy + 1] = -reach
        high[base + OTHER.dx : base + OTHER.dy + 1] = reach
        base += N_ENEMY
    return low, high


def make_spaces(
    cfg: EnvConfig, world: ExploreConfig
) -> tuple[spaces.Box, spaces.Discrete, spaces.Discrete, spaces.Box]:
    """Observation Box, explorer and alien action spaces, and the state Box."""
    low, high = observation_bounds(cfg, world)
    obs = spaces.Box(low=low, high=high, dtype=np.float32)
    n_state = N_STATE * world.n_agents + 1
    state = spaces.Box(low=0.0, high=1.0, shape=(n_state,), dtype=np.float32)
    return obs, spaces.Discrete(N_EXPLORER_ACTIONS), spaces.Discrete(N_ALIEN_ACTIONS), state


__all__ = [
    "ALIEN_ACTIONS",
    "ALLY_FIELDS",
    "A_ADVANCE",
    "A_ATTACK",
    "A_DEFEND",
    "A_DEPENDENT",
    "A_HOLD",
    "A_RETREAT",
    "A_TARGET",
    "ENEMY_FIELDS",
    "EXPLORER_ACTIONS",
    "LEARNABLE",
    "N_ALIEN_ACTIONS",
    "N_EXPLORER_ACTIONS",
    "OTHER",
    "OWN",
    "OWN_FIELDS",
    "PERCEPTION",
    "RULE_NAMES",
    "STATE",
    "STATE_FIELDS",
    "STEP_MODES",
    "EnvConfig",
    "make_spaces",
    "observation_bounds",
]
