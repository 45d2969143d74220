"""The compiled tick loop (numba ``@njit(cache=True)``) over :class:`ExploreState` arrays.

One tick = *sense* (Algorithm 1's decision triggers) then *act* (movement with Adapting
The Edge, combat, deaths, outcome). :func:`run_ticks` loops over ticks and returns to
Python only when a policy must decide or the trial ends, so the hot path never touches
Python objects. Constants arrive as the float vector built by :func:`pack_params`.
Movement and combat are resolved simultaneously (buffers, then commit), so the result
does not depend on agent order.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from gutree.domain.explore.codes import ADVANCE, CIRCLE, RETREAT, FloatArray
from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.sim.rules import combat, movement
from gutree.domain.explore.sim.state import (
    C_A_EVENT,
    C_DONE,
    C_E_EVENT,
    C_LAST_DEC,
    C_TICK,
    C_TIMED_OUT,
    C_WIN_TICK,
    C_WON,
    ExploreState,
)

# indices of the parameter vector
P_STEP, P_E_SENSE, P_A_SENSE, P_E_RANGE, P_A_RANGE, P_E_BODY, P_A_BODY = 0, 1, 2, 3, 4, 5, 6
P_E_MOVE, P_A_MOVE, P_E_ATT, P_A_ATT, P_E_HIT, P_A_HIT, P_E0 = 7, 8, 9, 10, 11, 12, 13
P_MIN_DEF, P_PERIOD, P_STRONG, P_WEAK, P_SPACING, P_CIRCLE = 14, 15, 16, 17, 18, 19
P_TX, P_TY, P_SX, P_SY, P_TIE_WAIT, P_STEP_LIMIT, P_REDECIDE = 20, 21, 22, 23, 24, 25, 26
P_W, P_H, P_CLEAR = 27, 28, 29
N_PARAMS = 30

#: Event bits returned by :func:`run_ticks`.
EV_EXPLORER, EV_ALIEN, EV_DONE = 1, 2, 4


def retreat_clear_ticks(c: ExploreConfig) -> int:
    """Ticks without perceiving any living alien after which a retreat is over: the time
    an explorer needs to cross its own sensing range (a hysteresis, no free constant)."""
    return max(1, math.ceil(c.explorer_sensing_range / c.step_length))


def pack_params(c: ExploreConfig) -> FloatArray:
    """The config as the kernels' float64 parameter vector."""
    p = np.zeros(N_PARAMS)
    p[P_STEP] = c.step_length
    p[P_E_SENSE], p[P_A_SENSE] = c.explorer_sensing_range, c.alien_sensing_range
    p[P_E_RANGE], p[P_A_RANGE] = c.explorer_attack_range, c.alien_attack_range
    p[P_E_BODY], p[P_A_BODY] = c.explorer_body_radius, c.alien_body_radius
    p[P_E_MOVE], p[P_A_MOVE] = c.explorer_move_cost, c.alien_move_cost
    p[P_E_ATT], p[P_A_ATT] = c.explorer_attack_cost, c.alien_attack_cost
    p[P_E_HIT], p[P_A_HIT] = c.explorer_hp_per_hit, c.alien_hp_per_hit
    p[P_E0], p[P_MIN_DEF], p[P_PERIOD] = c.initial_energy, c.min_defence_fraction, c.attack_period
    p[P_STRONG], p[P_WEAK], p[P_SPACING] = c.strong_modifier, c.weak_modifier, c.formation_spacing
    p[P_CIRCLE] = c.circling_radius
    p[P_TX], p[P_TY], p[P_SX], p[P_SY] = c.treasure_x, c.treasure_y, c.start_x, c.start_y
    p[P_TIE_WAIT], p[P_STEP_LIMIT] = c.edge_tie_wait, c.step_limit
    p[P_REDECIDE], p[P_W], p[P_H] = c.redecision_period, c.map_width, c.map_height
    p[P_CLEAR] = retreat_clear_ticks(c)
    return p


@njit(cache=True)
def sense(s_pos, alive, target, move, unseen, known, new_pending, counters, p, n_e):  # type: ignore[no-untyped-def]
    """Algorithm 1 triggers; returns event bits (EV_EXPLORER, EV_ALIEN).

    Explorer events: an alien perceived for the first time; a pending target death
    (``C_E_EVENT``); the optional re-decision period; and two per-explorer edge triggers
    on ``unseen`` (consecutive ticks without perceiving a living alien): a RETREAT
    explorer that has perceived no alien for ``P_CLEAR`` ticks (its retreat is over:
    Algorithm 1's ``beta == 0`` branch; the delay is the time to cross its own sensing
    range, so that it does not chatter at the edge of that range), and an ADVANCE
    explorer without a living target that starts perceiving one (``beta != 0`` again,
    e.g. a known alien met after a retreat). Edge triggers fire once per change, so they
    cannot repeat while nothing changes.
    """
    n = s_pos.shape[0]
    ev = 0
    es2 = p[P_E_SENSE] ** 2
    as2 = p[P_A_SENSE] ** 2
    now = np.zeros(max(n_e, 1), dtype=np.bool_)
    for j in range(n_e, n):
        if not alive[j]:
            continue
        seen_by_e = False
        sees_e = False
        for i in range(n_e):
            if not alive[i]:
                continue
            d2 = (s_pos[i, 0] - s_pos[j, 0]) ** 2 + (s_pos[i, 1] - s_pos[j, 1]) ** 2
            if d2 <= es2:
                seen_by_e = True
                now[i] = True
            if d2 <= as2:
                sees_e = True
        if seen_by_e and not known[j - n_e]:
            known[j - n_e] = True
            new_pending[j - n_e] = True
            ev |= EV_EXPLORER
        t = target[j]
        valid = False
        if t >= 0 and alive[t]:
            d2 = (s_pos[t, 0] - s_pos[j, 0]) ** 2 + (s_pos[t, 1] - s_pos[j, 1]) ** 2
            valid = d2 <= as2
        if not valid:
            if sees_e:
                ev |= EV_ALIEN
            else:
                target[j] = -1
    for i in range(n_e):
        if alive[i]:
            if move[i] == RETREAT and not now[i] and unseen[i] + 1 == p[P_CLEAR]:
                ev |= EV_EXPLORER
            t = target[i]
            free = t < 0 or not alive[t + n_e]
            if move[i] == ADVANCE and free and now[i] and unseen[i] > 0:
                ev |= EV_EXPLORER
        unseen[i] = 0 if now[i] else unseen[i] + 1
    if counters[C_E_EVENT] > 0:
        ev |= EV_EXPLORER
    if counters[C_A_EVENT] > 0:
        ev |= EV_ALIEN
    period = p[P_REDECIDE]
    if period > 0 and counters[C_TICK] - counters[C_LAST_DEC] >= period:
        ev |= EV_EXPLORER
    return ev


@njit(cache=True)
def act(  # type: ignore[no-untyped-def]
    pos, heading, hp, energy, alive, unit, target, formation, slot, move, cooldown,
    edge_dir, edge_wait, moves, hits, attacks, died_pending, hp_uc, counters, p,
    polys_e, polys_a, n_e,
):  # fmt: skip
    """One tick of movement, combat, deaths and outcome."""
    movement.move_explorers(
        pos,
        heading,
        energy,
        alive,
        unit,
        target,
        formation,
        slot,
        move,
        edge_dir,
        edge_wait,
        moves,
        counters,
        p,
        polys_e,
        n_e,
    )
    movement.move_aliens(pos, heading, energy, alive, target, moves, counters, p, polys_a, n_e)
    combat.fight(pos, hp, energy, alive, target, formation, move, cooldown, hits, attacks,
                 died_pending, hp_uc, counters, p, n_e)  # fmt: skip
    counters[C_TICK] += 1
    _outcome(pos, energy, alive, formation, counters, p, n_e)


@njit(cache=True)
def _outcome(pos, energy, alive, formation, counters, p, n_e):  # type: ignore[no-untyped-def]
    """Won at the first tick a living explorer is within the circling radius; lost when
    no living explorer can move any more (all dead, or the survivors out of energy: the
    treasure is out of reach for good); timed out at the step limit."""
    r2 = p[P_CIRCLE] ** 2
    any_alive = False
    for i in range(n_e):
        if not alive[i]:
            continue
        if energy[i] > 0.0:
            any_alive = True
        if (pos[i, 0] - p[P_TX]) ** 2 + (pos[i, 1] - p[P_TY]) ** 2 <= r2:
            counters[C_WON] = 1.0
    if counters[C_WON] > 0:
        counters[C_DONE] = 1.0
        counters[C_WIN_TICK] = counters[C_TICK]
        for i in range(n_e):
            formation[i] = CIRCLE
    elif not any_alive:
        counters[C_DONE] = 1.0
    elif counters[C_TICK] >= p[P_STEP_LIMIT]:
        counters[C_DONE] = 1.0
        counters[C_TIMED_OUT] = 1.0


@njit(cache=True)
def run_ticks(  # type: ignore[no-untyped-def]
    pos, heading, hp, energy, alive, unit, target, formation, slot, move, cooldown,
    edge_dir, edge_wait, moves, hits, attacks, unseen, known, new_pending, died_pending, hp_uc,
    counters, p, polys_e, polys_a, n_e, max_ticks, skip_sense, stop_mask,
):  # fmt: skip
    """Run up to ``max_ticks`` ticks; return at an event in ``stop_mask`` (before acting
    on that tick, so the caller decides and resumes with ``skip_sense=True``) or at the
    end of the trial (EV_DONE). Returns ``(event_bits, ticks_run)``."""
    ran = 0
    skip = skip_sense
    while ran < max_ticks:
        if counters[C_DONE] > 0:
            return EV_DONE, ran
        if not skip:
            ev = sense(pos, alive, target, move, unseen, known, new_pending, counters, p, n_e)
            if ev & stop_mask:
                return ev, ran
        skip = False
        act(pos, heading, hp, energy, alive, unit, target, formation, slot, move, cooldown,
            edge_dir, edge_wait, moves, hits, attacks, died_pending, hp_uc, counters, p,
            polys_e, polys_a, n_e)  # fmt: skip
        ran += 1
    if counters[C_DONE] > 0:
        return EV_DONE, ran
    return 0, ran


def run_state(
    s: ExploreState,
    p: FloatArray,
    polys_e: FloatArray,
    polys_a: FloatArray,
    max_ticks: int,
    skip_sense: bool,
    stop_mask: int,
) -> tuple[int, int]:
    """:func:`run_ticks` on the arrays of ``s`` (in place)."""
    ev, ran = run_ticks(
        s.pos, s.heading, s.hp, s.energy, s.alive, s.unit, s.target, s.formation, s.slot,
        s.move, s.cooldown, s.edge_dir, s.edge_wait, s.moves, s.hits_received, s.attacks,
        s.unseen, s.known, s.new_pending, s.died_pending, s.hp_uc, s.counters, p, polys_e, polys_a,
        s.n_explorers, max_ticks, skip_sense, stop_mask,
    )  # fmt: skip
    return int(ev), int(ran)


__all__ = ["EV_ALIEN", "EV_DONE", "EV_EXPLORER", "pack_params", "retreat_clear_ticks", "run_state"]
