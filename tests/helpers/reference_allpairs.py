"""The all-pairs range queries, as the simulator had them before the grid: the reference
of ``test_grid_equality.py`` (a loop over every agent, in index order; the tests check
that the grid-based code of ``src`` gives the same results bit for bit).

Copied from the simulator's source as it was; only range queries are here: every other
rule is imported from ``src`` unchanged, and the tick loop is the simulator's own
(``sim/loop.py``), run with these neighbour sources in place of the grid's
(:func:`_with_phases`): a new phase of the loop is written once.
"""

from __future__ import annotations

import math
import types
from typing import Any

import numba
import numpy as np

from gutree.domain.explore import baselines_kernel
from gutree.domain.explore.codes import (
    ADVANCE,
    ATTACK,
    DEFEND,
    DEPENDENT,
    INDEPENDENT,
    PATROL,
    RETREAT,
)
from gutree.domain.explore.env.observations import N_ALLY, N_OWN, OWN, Q, others_block
from gutree.domain.explore.env.spaces import (
    A_ADVANCE,
    A_ATTACK,
    A_DEFEND,
    A_DEPENDENT,
    A_HOLD,
    A_RETREAT,
    A_TARGET,
    N_ALIEN_ACTIONS,
    N_EXPLORER_ACTIONS,
    N_RULES,
)
from gutree.domain.explore.sim import loop
from gutree.domain.explore.sim.params import INDEX as I
from gutree.domain.explore.sim.perception import _contacts_pairs, dist2, in_range
from gutree.domain.explore.sim.rules import sense as rules_sense
from gutree.domain.explore.sim.rules.bodies import SLOP, TOLERANCE, _radius, pass_limit
from gutree.domain.explore.sim.rules.edge import push_out
from gutree.domain.explore.sim.rules.units import _root
from gutree.domain.explore.targeting import NEAREST, pick, rule_key

compiled = numba.njit  # not cached: it calls src kernels that may change


def graph_dense(pos, alive, radius):  # type: ignore[no-untyped-def]
    """The ``(n, n)`` proximity graph (no self loops) the views had."""
    g = _within(pos, alive, pos, alive, float(radius) * float(radius))
    np.fill_diagonal(g, False)
    return g


@compiled
def contacts(pos, alive, n_e, e_range2, a_range2, seen, sees, now):  # type: ignore[no-untyped-def]
    """One pass over every living explorer-alien pair (the tick loop's perception): the
    simulator's own all-pairs loop, which it uses for small teams."""
    now[:] = False
    _contacts_pairs(pos, alive, n_e, e_range2, a_range2, seen, sees, now)


@compiled
def perceived_by_team(pos, alive, n_e, range2):  # type: ignore[no-untyped-def]
    """``(n_a,)``: living aliens within ``range2`` of some living explorer."""
    n = pos.shape[0]
    out = np.zeros(n - n_e, dtype=np.bool_)
    for j in range(n_e, n):
        if not alive[j]:
            continue
        for i in range(n_e):
            if alive[i] and in_range(pos[i, 0], pos[i, 1], pos[j, 0], pos[j, 1], range2):
                out[j - n_e] = True
                break
    return out


@compiled
def _within(a, alive_a, b, alive_b, range2):  # type: ignore[no-untyped-def]
    out = np.zeros((a.shape[0], b.shape[0]), dtype=np.bool_)
    for i in range(a.shape[0]):
        if not alive_a[i]:
            continue
        for j in range(b.shape[0]):
            if alive_b[j] and in_range(a[i, 0], a[i, 1], b[j, 0], b[j, 1], range2):
                out[i, j] = True
    return out


@compiled
def formation_units(  # type: ignore[no-untyped-def]
    pos, alive, group, target, move, n_e, sense_range, unit
):  # fmt: skip
    """Fill ``unit[:n_e]`` with the explorers' formation units (module docstring).

    Living ADVANCE explorers with equal ``group`` and ``target`` that are connected in
    the observation graph (pairs within ``sense_range``, transitively, among those
    explorers) form one unit; units are numbered 0, 1, ... in order of their lowest
    member index. Other explorers (dead, RETREAT, HOLD) get -1.
    """
    parent = np.arange(n_e)
    r2 = sense_range * sense_range
    for i in range(n_e):
        if not alive[i] or move[i] != ADVANCE:
            continue
        for k in range(i + 1, n_e):
            if not alive[k] or move[k] != ADVANCE:
                continue
            if group[k] != group[i] or target[k] != target[i]:
                continue
            if in_range(pos[i, 0], pos[i, 1], pos[k, 0], pos[k, 1], r2):
                a = _root(parent, i)
                b = _root(parent, k)
                if a != b:
                    parent[max(a, b)] = min(a, b)
    label = np.full(n_e, -1, dtype=np.int64)
    n_units = 0
    for i in range(n_e):
        unit[i] = -1
        if not alive[i] or move[i] != ADVANCE:
            continue
        r = _root(parent, i)
        if label[r] < 0:
            label[r] = n_units
            n_units += 1
        unit[i] = label[r]
    return n_units


@compiled
def _pair_within(i, j, r, pos):  # type: ignore[no-untyped-def]
    dx = pos[j, 0] - pos[i, 0]
    dy = pos[j, 1] - pos[i, 1]
    return dx * dx + dy * dy < r * r


@compiled
def _overlapping(i, j, reach, pos):  # type: ignore[no-untyped-def]
    return _pair_within(i, j, reach - SLOP, pos)


@compiled
def _push(i, j, reach, pos, p, polys_e, polys_a, n_e):  # type: ignore[no-untyped-def]
    """The simulator's push of an overlapping pair as it was written before the passes
    inlined it (2026-12-21); which moved: bit 1 for i, bit 2 for j."""
    xi, yi, xj, yj = pos[i, 0], pos[i, 1], pos[j, 0], pos[j, 1]
    dx, dy = xj - xi, yj - yi
    d = math.sqrt(dx * dx + dy * dy)
    ux, uy = (dx / d, dy / d) if d > 1e-12 else (1.0, 0.0)
    half = 0.5 * (reach - d) + TOLERANCE
    _place(i, pos[i, 0] - ux * half, pos[i, 1] - uy * half, pos, p, polys_e, polys_a, n_e)
    _place(j, pos[j, 0] + ux * half, pos[j, 1] + uy * half, pos, p, polys_e, polys_a, n_e)
    _finish(i, j, reach, ux, uy, pos, p, polys_e, polys_a, n_e)
    return int(pos[i, 0] != xi or pos[i, 1] != yi) + 2 * int(pos[j, 0] != xj or pos[j, 1] != yj)


@compiled
def _finish(i, j, reach, ux, uy, pos, p, polys_e, polys_a, n_e):  # type: ignore[no-untyped-def]
    for k, sign in ((j, 1.0), (i, -1.0)):
        dx, dy = pos[j, 0] - pos[i, 0], pos[j, 1] - pos[i, 1]
        if dx * dx + dy * dy >= reach * reach * (1.0 + 1e-12):
            return
        d = math.hypot(dx, dy)
        rest = reach - d + TOLERANCE
        if rest <= TOLERANCE:
            return
        _place(k, pos[k, 0] + sign * ux * rest, pos[k, 1] + sign * uy * rest, pos, p,
               polys_e, polys_a, n_e)  # fmt: skip


@compiled
def _place(k, x, y, pos, p, polys_e, polys_a, n_e):  # type: ignore[no-untyped-def]
    polys = polys_e if k < n_e else polys_a
    if polys.shape[0] > 0:
        x, y = push_out(x, y, polys)
    pos[k, 0] = min(max(x, 0.0), p[I.map_width])
    pos[k, 1] = min(max(y, 0.0), p[I.map_height])


@compiled
def _one_pass_all(pos, alive, p, polys_e, polys_a, n_e):  # type: ignore[no-untyped-def]
    """One pass over every pair, in index order (the simulator's pass before its contact
    lists); whether it moved a body. A pair's test and push are the simulator's as they
    were before the passes inlined them (above)."""
    e_body, a_body = p[I.explorer_body_radius], p[I.alien_body_radius]
    n = pos.shape[0]
    moved = False
    for i in range(n):
        if not alive[i]:
            continue
        r_i = _radius(i, n_e, e_body, a_body)
        for j in range(i + 1, n):
            if not alive[j]:
                continue
            reach = r_i + _radius(j, n_e, e_body, a_body)
            if _overlapping(i, j, reach, pos) and _push(i, j, reach, pos, p, polys_e,
                                                        polys_a, n_e):  # fmt: skip
                moved = True
    return moved


@compiled
def separate(pos, alive, p, polys_e, polys_a, n_e):  # type: ignore[no-untyped-def]
    """Push overlapping bodies apart, every pass over every pair (the loop the contact
    lists' passes must equal), at most the world's passes (``bodies.pass_limit``)."""
    limit = pass_limit(p)
    for k in range(limit):
        if not _one_pass_all(pos, alive, p, polys_e, polys_a, n_e):
            return k
    return limit


@compiled
def separate_listed(pos, alive, p, polys_e, polys_a, n_e, first, others, home, meta):  # type: ignore[no-untyped-def]
    """:func:`separate` in the place of the tick loop's ``bodies.separate_listed`` (the
    kept contact lists are not read: every pass goes over every pair)."""
    return separate(pos, alive, p, polys_e, polys_a, n_e), others


def _with_phases(function: Any, **phases: Any) -> Any:
    """The source of ``function`` (a compiled ``src`` function, or a plain one) run with
    ``phases`` in place of the functions of those names it calls: compiled anew (not
    cached) when it was compiled. So the tick loop and the sense phase below are the
    simulator's own code, with the all-pairs neighbour source switched in."""
    py = getattr(function, "py_func", function)
    scope = {**py.__globals__, **phases}
    clone = types.FunctionType(py.__code__, scope, py.__name__, py.__defaults__, py.__closure__)
    return compiled(clone) if hasattr(function, "py_func") else clone


#: The sense phase with the all-pairs perception (:func:`contacts`).
sense = _with_phases(rules_sense.sense, contacts=contacts)
#: One tick with the all-pairs body separation (:func:`separate_listed`).
tick = _with_phases(loop.tick, separate_listed=separate_listed)


@compiled
def neighbour_lists(pos, alive, range2):  # type: ignore[no-untyped-def]
    """The proximity graph of :func:`graph_dense` as CSR arrays ``(indptr, indices)``
    (rows ascending): what ``perception.neighbour_lists`` must equal."""
    g = _within(pos, alive, pos, alive, range2)
    n = pos.shape[0]
    indptr = np.zeros(n + 1, dtype=np.int64)
    indices = np.empty(max(n * n, 1), dtype=np.int64)
    for i in range(n):
        indptr[i + 1] = indptr[i]
        for k in range(n):
            if k != i and g[i, k]:
                indices[indptr[i + 1]] = k
                indptr[i + 1] += 1
    return indptr, indices[: indptr[n]].copy()


#: The decisions the tick loop makes itself (``baselines_kernel``), with the all-pairs
#: range queries and units.
aliens_needing = _with_phases(baselines_kernel.aliens_needing, _within=_within)
decide_aliens = _with_phases(baselines_kernel.decide_aliens, neighbour_lists=neighbour_lists)
decide_explorers = _with_phases(
    baselines_kernel.decide_explorers,
    nearest_target=_with_phases(baselines_kernel.nearest_target, _within=_within),
    formation_units=formation_units,
)
#: The tick loop of ``src`` over those.
run_ticks = _with_phases(loop.run_ticks, sense=sense, tick=tick,
                         aliens_needing=aliens_needing, decide_aliens=decide_aliens,
                         decide_explorers=decide_explorers)  # fmt: skip
#: ``loop.run_state`` over that loop (what the simulator calls).
run_state = _with_phases(loop.run_state, run_ticks=run_ticks)


@compiled
def explorer_target(i, rule, pos, energy, hp, alive, n_e, sense2, team, seen):  # type: ignore[no-untyped-def]
    """The alien (local index) that explorer ``i``'s rule ranks first among the aliens
    it perceives (own sensing range, or the team's shared perception ``seen``), ties to
    the lower index; -1 if none."""
    best_key, t = np.inf, -1
    for j in range(n_e, pos.shape[0]):
        if not alive[j]:
            continue
        d2 = dist2(pos[i, 0], pos[i, 1], pos[j, 0], pos[j, 1])
        if seen[j - n_e] if team else d2 <= sense2:  # (own range: in_range's test)
            best_key, t = pick(rule_key(rule, d2, energy[j], hp[j]), best_key, t, j - n_e)
    return t


@compiled
def explorer_orders(  # type: ignore[no-untyped-def]
    actions, pos, energy, hp, alive, n_e, sense2, team, formation, target, group, move,
):  # fmt: skip
    """Fill the explorers' order arrays from their actions.

    Returns 1 if an order changed, 0 if none did, -1 if an action is outside the table.
    Attack / Defend members are groups 1 / 2 (advance and retreat: group 0), their
    target :func:`explorer_target` under the action's rule; a dead explorer patrols.
    """
    seen = perceived_by_team(pos, alive, n_e, sense2) if team else np.zeros(0, np.bool_)
    for i in range(n_e):
        if actions[i] < 0 or actions[i] >= N_EXPLORER_ACTIONS:
            return -1
    changed = 0
    for i in range(n_e):
        a = actions[i]
        f, t, g, m = PATROL, -1, 0, ADVANCE
        if alive[i] and a == A_RETREAT:
            m = RETREAT
        elif alive[i] and a != A_ADVANCE:
            f, g = (ATTACK, 1) if a < A_DEFEND else (DEFEND, 2)
            rule = (a - A_ATTACK) % N_RULES
            t = explorer_target(i, rule, pos, energy, hp, alive, n_e, sense2, team, seen)
        if formation[i] != f or target[i] != t or group[i] != g or move[i] != m:
            changed = 1
        formation[i], target[i], group[i], move[i] = f, t, g, m
    return changed


@compiled
def neighbours_target(j, pos, alive, n_e, sense2, cur_target, counts):  # type: ignore[no-untyped-def]
    """Dependent alien ``j``'s target: the most common current target among the living
    aliens it perceives, if it perceives that explorer too (ties: lower index); -1 if
    none. ``counts`` is scratch of length ``n_e``."""
    counts[:] = 0
    for o in range(n_e, pos.shape[0]):
        c = cur_target[o]
        if o == j or not alive[o] or c < 0 or not alive[c]:
            continue
        if not in_range(pos[o, 0], pos[o, 1], pos[j, 0], pos[j, 1], sense2):
            continue
        if in_range(pos[c, 0], pos[c, 1], pos[j, 0], pos[j, 1], sense2):
            counts[c] += 1
    top = int(np.argmax(counts))
    return top if counts[top] > 0 else -1


@compiled
def alien_target(j, rule, pos, energy, hp, alive, n_e, sense2):  # type: ignore[no-untyped-def]
    """The explorer within alien ``j``'s sensing range that ``rule`` ranks first (ties:
    lower index); -1 if none."""
    best_key, t = np.inf, -1
    for i in range(n_e):
        if not alive[i]:
            continue
        d2 = dist2(pos[i, 0], pos[i, 1], pos[j, 0], pos[j, 1])
        if d2 <= sense2:  # (in_range's test)
            best_key, t = pick(rule_key(rule, d2, energy[i], hp[i]), best_key, t, i)
    return t


@compiled
def alien_orders(actions, pos, energy, hp, alive, n_e, sense2, cur_target, target, mode):  # type: ignore[no-untyped-def]
    """Fill the aliens' order arrays (local indices) from their actions.

    Hold (or dead): no target. Target actions: :func:`alien_target` under the action's
    rule. Dependent: :func:`neighbours_target`, else its nearest explorer. Returns 1 if
    an order changed, 0 if none did, -1 if an action is outside the table.
    """
    n = pos.shape[0]
    for k in range(n - n_e):
        if actions[n_e + k] < 0 or actions[n_e + k] >= N_ALIEN_ACTIONS:
            return -1
    changed = 0
    counts = np.zeros(n_e, dtype=np.int64)
    for j in range(n_e, n):
        k = j - n_e
        a = actions[j]
        t0, m0 = target[k], mode[k]
        t, md = -1, INDEPENDENT
        if alive[j] and a != A_HOLD:
            rule = NEAREST if a == A_DEPENDENT else a - A_TARGET
            t = alien_target(j, rule, pos, energy, hp, alive, n_e, sense2)
        if alive[j] and a == A_DEPENDENT:
            md = DEPENDENT
            top = neighbours_target(j, pos, alive, n_e, sense2, cur_target, counts)
            t = top if top >= 0 else t
        target[k], mode[k] = t, md
        changed |= t0 != t or m0 != md
    return changed


@compiled
def nearest_k(g, enemies, k, pos, alive, n_e, rng, team, seen, d2s, idx):  # type: ignore[no-untyped-def]
    """The ``k`` nearest living allies (``enemies`` False) or enemies of agent ``g``
    within its sensing range ``rng`` (or, for an explorer with team perception, any
    enemy the team perceives), nearest first (ties: lower index): written to ``idx``
    (their squared distances to ``d2s``); returns how many."""
    explorer = g < n_e
    lo, hi = (0, n_e) if explorer != enemies else (n_e, pos.shape[0])  # the wanted side
    m = 0  # top-k by insertion (k is small): d2s / idx sorted ascending
    for o in range(lo, hi):
        if o == g or not alive[o]:
            continue
        d2 = dist2(pos[o, 0], pos[o, 1], pos[g, 0], pos[g, 1])
        if d2 > rng * rng and not (enemies and team and explorer and seen[o - n_e]):
            continue
        if m == k and (k == 0 or d2 >= d2s[k - 1]):
            continue
        p_ = min(m, k - 1)
        while p_ > 0 and d2s[p_ - 1] > d2:
            d2s[p_], idx[p_] = d2s[p_ - 1], idx[p_ - 1]
            p_ -= 1
        d2s[p_], idx[p_] = d2, o
        m = min(m + 1, k)
    return m


@compiled
def build_obs(  # type: ignore[no-untyped-def]
    out, agents, pos, hp, energy, alive, formation, move, target, n_e, q, time_frac, k_a,
    k_e, team,
):  # fmt: skip
    """Write one observation row per entry of ``agents`` (global indices) into ``out``:
    the own block, then ``k_a`` ally and ``k_e`` enemy slots (:func:`nearest_k`,
    :func:`others_block`; zeros when dead or absent). (The own block is written here,
    not in a function: a call with this many array arguments per agent costs more than
    the block.)
    """
    n = pos.shape[0]
    out[:] = 0.0
    e_range = q[Q.explorer_sensing_range]
    seen = perceived_by_team(pos, alive, n_e, e_range**2) if team else np.zeros(0, np.bool_)
    d2s = np.empty(n)
    idx = np.empty(n, dtype=np.int64)
    for r in range(agents.shape[0]):
        g = agents[r]
        if not alive[g]:
            continue
        side = 0 if g < n_e else 1
        rng = e_range if side == 0 else q[Q.alien_sensing_range]
        row = out[r]  # the own block (OWN_FIELDS), then the others
        row[OWN.x], row[OWN.y] = pos[g, 0] / q[Q.map_width], pos[g, 1] / q[Q.map_height]
        row[OWN.hp], row[OWN.energy] = hp[g] / q[Q.initial_hp], energy[g] / q[Q.initial_energy]
        row[OWN.treasure_dx] = (q[Q.treasure_x] - pos[g, 0]) / q[Q.map_width]
        row[OWN.treasure_dy] = (q[Q.treasure_y] - pos[g, 1]) / q[Q.map_height]
        if side == 0:
            f = formation[g]
            row[OWN.patrol], row[OWN.attack] = f == PATROL, f == ATTACK
            row[OWN.defend], row[OWN.retreat] = f == DEFEND, move[g] == RETREAT
        t = target[g]
        tg = -1 if t < 0 else (t + n_e if side == 0 else t)
        row[OWN.has_target] = tg >= 0 and alive[tg]
        row[OWN.time] = time_frac
        row[OWN.side] = side
        m = nearest_k(g, False, k_a, pos, alive, n_e, rng, team, seen, d2s, idx)
        others_block(row, N_OWN, g, False, m, idx, tg, pos, hp, energy, q, rng)
        m = nearest_k(g, True, k_e, pos, alive, n_e, rng, team, seen, d2s, idx)
        others_block(row, N_OWN + k_a * N_ALLY, g, True, m, idx, tg, pos, hp, energy, q, rng)
