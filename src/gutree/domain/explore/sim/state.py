"""`ExploreState`: the mutable world state as a structure of numpy arrays.

Agents share one index space: explorers are ``0 .. n_e - 1`` and aliens ``n_e .. n - 1``
(``side`` is 0 for explorers and 1 for aliens). A ``target`` is an index into the
*opposing side's* local numbering (alien ``j`` is agent ``n_e + j``), or -1. No
per-agent Python object exists; the compiled tick loop (:mod:`.loop`) reads and writes these
arrays in place, so a state pickles as plain numpy arrays.
"""

# jit-folded: compiled code folds these values in (gutree._jit keys its cache on this file)
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from gutree.domain.explore.codes import ALIEN, BoolArray, FloatArray, IntArray

#: Indices of the counters vector ``ExploreState.counters``.
C_TICK = 0
C_E_ENERGY, C_A_ENERGY, C_E_HP, C_A_HP = 1, 2, 3, 4
C_E_MOVES, C_A_MOVES, C_E_ATTACKS, C_A_ATTACKS = 5, 6, 7, 8
C_DECISIONS, C_A_DECISIONS, C_COMM = 9, 10, 11
C_WON, C_DONE, C_WIN_TICK = 12, 13, 14
C_E_EVENT, C_A_EVENT, C_LAST_DEC, C_TIMED_OUT = 15, 16, 17, 18
C_ATTACK_ORDERS, C_DEFEND_ORDERS, C_DISENGAGED, C_DISENGAGE_TICK = 19, 20, 21, 22
N_COUNTERS = 23


@dataclass
class ExploreState:
    """All mutable arrays of one trial (length ``n = n_e + n_a`` unless stated).

    Attributes
    ----------
    pos : (n, 2) float64
        Positions (map units).
    heading : (n,) float64
        Heading angle (radians) of the last movement.
    hp, energy : (n,) float64
        Health and energy, percentages in ``[0, initial]``.
    alive : (n,) bool
        False once HP reached 0.
    side : (n,) int64
        0 explorer, 1 alien.
    group : (n,) int64
        Explorer group (0, 1, 2); 0 for aliens.
    target : (n,) int64
        Opposing-side local index or -1.
    formation : (n,) int64
        PATROL, ATTACK, DEFEND or CIRCLE (explorers).
    unit : (n,) int64
        Formation unit of an explorer (-1: not in a formation: dead, RETREAT or HOLD),
        fixed at each explorer decision by :func:`units.formation_units`: the living
        ADVANCE explorers sharing group, target and observation-graph cluster.
    slot : (n,) int64
        Slot of the agent inside its unit's formation.
    move : (n,) int64
        ADVANCE, RETREAT or HOLD (explorers' orders).
    mode : (n,) int64
        INDEPENDENT or DEPENDENT (aliens' orders).
    cooldown : (n,) int64
        Ticks until the agent may attack again.
    edge_dir : (n,) int64
        Adapting The Edge: current side (+1 left, -1 right, 0 none).
    edge_wait : (n,) int64
        Ticks spent stopped on an Edge tie.
    moves, hits_received, attacks : (n,) float64
        Per-agent movement steps (fractional), hits received and attacks made.
    need : (n_e,) int64
        The needs level last sensed for explorer i (0 met, 1 basic unmet, 2 safety unmet
        against the policy's ``needs_watch`` levels): a rise is a decision event.
    unseen : (n_e,) int64
        Consecutive ticks in which explorer i perceived no living alien (0 = it perceived
        one at the last sense; 1 at the start): the retreat-over and contact decision
        events, see :mod:`kernels`.
    known : (n_a,) bool
        Aliens perceived at least once by some explorer (Algorithm 1's "new alien").
    new_pending : (n_a,) bool
        Aliens first perceived since the explorers' last decision.
    died_pending : (n_a,) bool
        Aliens that died since the explorers' last decision.
    hp_uc : (n_e, n_a) float64
        HP lost by explorer i on the last hit it received from alien j (0 = never hit).
    counters : (N_COUNTERS,) float64
        Tick, energy / HP spent per side, moves, attacks, decisions, communication
        rounds, won, done, win tick, pending explorer / alien events, tick of the last
        explorer decision, timed out, attack / defend orders given, disengaged and the
        tick it happened (indices ``C_*`` in this module).
    """

    pos: FloatArray
    heading: FloatArray
    hp: FloatArray
    energy: FloatArray
    alive: BoolArray
    side: IntArray
    group: IntArray
    target: IntArray
    formation: IntArray
    unit: IntArray
    slot: IntArray
    move: IntArray
    mode: IntArray
    cooldown: IntArray
    edge_dir: IntArray
    edge_wait: IntArray
    moves: FloatArray
    hits_received: FloatArray
    attacks: FloatArray
    need: IntArray
    unseen: IntArray
    known: BoolArray
    new_pending: BoolArray
    died_pending: BoolArray
    hp_uc: FloatArray
    counters: FloatArray

    @property
    def n_explorers(self) -> int:
        """Number of explorers (``hp_uc.shape[0]``)."""
        return int(self.hp_uc.shape[0])

    @property
    def n_aliens(self) -> int:
        """Number of aliens (``hp_uc.shape[1]``)."""
        return int(self.hp_uc.shape[1])

    @property
    def tick(self) -> int:
        """Ticks simulated so far."""
        return int(self.counters[C_TICK])

    def copy(self) -> ExploreState:
        """Deep copy (every array copied)."""
        return ExploreState(
            **{f.name: getattr(self, f.name).copy() for f in dataclasses.fields(self)}
        )

    def equals(self, other: ExploreState) -> bool:
        """True when every array is bit-for-bit identical."""
        return all(
            np.array_equal(getattr(self, f.name), getattr(other, f.name))
            for f in dataclasses.fields(self)
        )


def empty_state(n_explorers: int, n_aliens: int) -> ExploreState:
    """Return a zeroed state for ``n_explorers`` vs ``n_aliens`` (sides filled in)."""
    n = n_explorers + n_aliens
    side = np.zeros(n, dtype=np.int64)
    side[n_explorers:] = ALIEN
    return ExploreState(
        pos=np.zeros((n, 2)),
        heading=np.zeros(n),
        hp=np.zeros(n),
        energy=np.zeros(n),
        alive=np.ones(n, dtype=np.bool_),
        side=side,
        group=np.zeros(n, dtype=np.int64),
        target=np.full(n, -1, dtype=np.int64),
        formation=np.zeros(n, dtype=np.int64),
        unit=np.where(side == ALIEN, -1, 0).astype(np.int64),
        slot=np.zeros(n, dtype=np.int64),
        move=np.zeros(n, dtype=np.int64),
        mode=np.zeros(n, dtype=np.int64),
        cooldown=np.zeros(n, dtype=np.int64),
        edge_dir=np.zeros(n, dtype=np.int64),
        edge_wait=np.zeros(n, dtype=np.int64),
        moves=np.zeros(n),
        hits_received=np.zeros(n),
        attacks=np.zeros(n),
        need=np.zeros(n_explorers, dtype=np.int64),
        unseen=np.ones(n_explorers, dtype=np.int64),
        known=np.zeros(n_aliens, dtype=np.bool_),
        new_pending=np.zeros(n_aliens, dtype=np.bool_),
        died_pending=np.zeros(n_aliens, dtype=np.bool_),
        hp_uc=np.zeros((n_explorers, n_aliens)),
        counters=np.zeros(N_COUNTERS),
    )
