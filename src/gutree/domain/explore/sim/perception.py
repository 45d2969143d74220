"""Perception: who perceives whom, defined once, and the views handed to policies.

**The rule.** Agent ``a`` perceives agent ``b`` when both are alive and their Euclidean
distance is at most ``a``'s sensing range: ``dx**2 + dy**2 <= range**2``
(:func:`in_range`). Explorers perceive aliens within ``explorer_sensing_range``; aliens
notice explorers within ``alien_sensing_range`` (paper: aliens "notice" explorers within
their sensing range). The same predicate gives the two graphs of the explorers'
view: the observation graph (living explorers within sensing range of each other) and
the communication graph (within ``communication_range``, larger than the sensing range,
paper appendix A); no self loops. Which graph a policy uses is its communication mode
(``gutree.policies``). The graphs are adjacency lists (CSR arrays,
:class:`~gutree.domain.explore.contract.Adjacency`), never ``n x n`` matrices.

Every place that needs perception calls the compiled functions of this module:
:func:`contacts` (the tick loop's Algorithm 1 triggers, :mod:`.rules.sense`),
:func:`perceived_by_team` (the env's shared perception), :func:`within` (the views'
perception matrices) and :func:`graph` (the views' graphs). Each takes its candidates
from a uniform grid (:mod:`.grid`) and applies the predicate to them in index order,
so the results are those of a loop over every pair, bit for bit.

The explorers' view carries the truth about every alien perceived by at least one
explorer (shared perception); information models decide what a policy may use.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from gutree._jit import compiled
from gutree.domain.explore.codes import RETREAT, BoolArray, FloatArray
from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.contract import Adjacency, AlienView, ExplorerView
from gutree.domain.explore.sim.grid import MARGIN, build, span
from gutree.domain.explore.sim.params import alien_engage_range, retreat_clear_ticks
from gutree.domain.explore.sim.state import ExploreState


@compiled(inline="always")
def dist2(ax: float, ay: float, bx: float, by: float) -> float:
    """Squared Euclidean distance (the one metric of every range rule). Inlined (it and
    :func:`in_range`): a compiled function called from another is a call, about 3 ns,
    paid for every candidate pair of every query."""
    return (ax - bx) ** 2 + (ay - by) ** 2


@compiled(inline="always")
def in_range(ax: float, ay: float, bx: float, by: float, range2: float) -> bool:
    """The perception predicate: squared distance ``<= range2`` (inclusive)."""
    near: bool = dist2(ax, ay, bx, by) <= range2
    return near


#: At most this many pairs: :func:`contacts`, :func:`within` and :func:`graph` loop over
#: all of them (the same pairs in the same order as the grid gives, tested against the
#: same reference; building a grid costs more there).
SMALL_PAIRS = 1024


@compiled
def _contacts_pairs(pos, alive, n_e, e_range2, a_range2, seen, sees, now):  # type: ignore[no-untyped-def]
    """:func:`contacts` over every living pair (small teams). (The pair's flags are
    written out here and in :func:`_contacts_grid` on purpose: as one inlined helper they
    made a 25v25 tick 10% slower, 69 -> 77 us, measured 2026-12-19.)"""
    for j in range(n_e, pos.shape[0]):
        seen[j - n_e] = False
        sees[j - n_e] = False
        if not alive[j]:
            continue
        for i in range(n_e):
            if not alive[i]:
                continue
            d2 = dist2(pos[i, 0], pos[i, 1], pos[j, 0], pos[j, 1])
            if d2 <= e_range2:
                seen[j - n_e] = True
                now[i] = True
            if d2 <= a_range2:
                sees[j - n_e] = True


@compiled
def contacts(pos, alive, n_e, e_range2, a_range2, seen, sees, now):  # type: ignore[no-untyped-def]
    """One pass over the living explorer-alien pairs in range (the tick loop's
    perception; candidates from a grid of the explorers, :mod:`.grid`).

    Fills ``seen[j]`` (alien j perceived by some explorer), ``sees[j]`` (alien j
    perceives some explorer) and ``now[i]`` (explorer i perceives some alien).
    """
    now[:] = False
    if n_e * (pos.shape[0] - n_e) <= SMALL_PAIRS:
        _contacts_pairs(pos, alive, n_e, e_range2, a_range2, seen, sees, now)
    elif _apart(pos, alive, n_e, math.sqrt(max(e_range2, a_range2))):
        seen[:] = False  # no pair within range: a large world walking to the aliens
        sees[:] = False
    else:
        _contacts_grid(pos, alive, n_e, e_range2, a_range2, seen, sees, now)


@compiled
def _apart(pos, alive, n_e, reach):  # type: ignore[no-untyped-def]
    """Whether the bounding boxes of the living explorers and the living aliens are more
    than ``reach`` apart along an axis (widened by the grid's margin, more than the
    test's rounding error), so that no pair is within ``reach``: one pass over the agents
    instead of a grid and a query an alien (5,000 a side before the first contacts: 149
    -> about 20 us, measured on issue-22's base)."""
    ex0, ey0, ex1, ey1 = _box(pos, alive, 0, n_e)
    ax0, ay0, ax1, ay1 = _box(pos, alive, n_e, pos.shape[0])
    if ex0 > ex1 or ax0 > ax1:
        return True  # a side has nobody alive
    size = max(abs(ex0), abs(ey0), abs(ex1), abs(ey1), abs(ax0), abs(ay0), abs(ax1), abs(ay1))
    m = reach * (1.0 + MARGIN) + MARGIN * 4.0 * size
    return max(ax0 - ex1, ex0 - ax1) > m or max(ay0 - ey1, ey0 - ay1) > m


@compiled(inline="always")
def _box(pos, alive, lo, hi):  # type: ignore[no-untyped-def]
    """``(x0, y0, x1, y1)`` of the living agents ``lo <= k < hi`` (empty: x0 > x1)."""
    x0, y0, x1, y1 = np.inf, np.inf, -np.inf, -np.inf
    for k in range(lo, hi):
        if alive[k]:
            x0, x1 = min(x0, pos[k, 0]), max(x1, pos[k, 0])
            y0, y1 = min(y0, pos[k, 1]), max(y1, pos[k, 1])
    return x0, y0, x1, y1


@compiled
def _contacts_grid(pos, alive, n_e, e_range2, a_range2, seen, sees, now):  # type: ignore[no-untyped-def]
    """:func:`contacts` from a grid of the explorers. (Its own function: with the grid's
    code inside :func:`contacts`, a 25v25 tick ran 4% slower though it never took this
    path.)"""
    n = pos.shape[0]
    reach = math.sqrt(max(e_range2, a_range2))
    grid = build(pos, alive, 0, n_e, reach)
    starts, items, geom = grid[0], grid[1], grid[2]  # (once: see grid.span)
    nx = int(geom[3])
    for j in range(n_e, n):
        seen[j - n_e] = False
        sees[j - n_e] = False
        if not alive[j]:
            continue
        xa, xb, ya, yb = span(geom, pos[j, 0], pos[j, 1], reach)
        for cy in range(ya, yb + 1):  # flags only: the order of the pairs does not matter
            for t in range(starts[cy * nx + xa], starts[cy * nx + xb + 1]):
                i = items[t]
                d2 = dist2(pos[i, 0], pos[i, 1], pos[j, 0], pos[j, 1])
                if d2 <= e_range2:
                    seen[j - n_e] = True
                    now[i] = True
                if d2 <= a_range2:
                    sees[j - n_e] = True


@compiled
def perceived_by_team(pos, alive, n_e, range2):  # type: ignore[no-untyped-def]
    """``(n_a,)``: living aliens within ``range2`` of some living explorer."""
    n = pos.shape[0]
    out = np.zeros(n - n_e, dtype=np.bool_)
    reach = math.sqrt(range2)
    grid = build(pos, alive, 0, n_e, reach)
    starts, items, geom = grid[0], grid[1], grid[2]  # (once: see grid.span)
    nx = int(geom[3])
    for j in range(n_e, n):
        if not alive[j]:
            continue
        xa, xb, ya, yb = span(geom, pos[j, 0], pos[j, 1], reach)
        for cy in range(ya, yb + 1):  # a flag: the order of the candidates does not matter
            for t in range(starts[cy * nx + xa], starts[cy * nx + xb + 1]):
                i = items[t]
                if in_range(pos[i, 0], pos[i, 1], pos[j, 0], pos[j, 1], range2):
                    out[j - n_e] = True
                    break
            if out[j - n_e]:
                break
    return out


@compiled
def _within_pairs(a, alive_a, b, alive_b, range2, out):  # type: ignore[no-untyped-def]
    """:func:`_within` over every living pair (small teams)."""
    for i in range(a.shape[0]):
        if not alive_a[i]:
            continue
        for j in range(b.shape[0]):
            if alive_b[j] and in_range(a[i, 0], a[i, 1], b[j, 0], b[j, 1], range2):
                out[i, j] = True
    return out


@compiled
def _within(a, alive_a, b, alive_b, range2):  # type: ignore[no-untyped-def]
    out = np.zeros((a.shape[0], b.shape[0]), dtype=np.bool_)
    if a.shape[0] * b.shape[0] <= SMALL_PAIRS:
        return _within_pairs(a, alive_a, b, alive_b, range2, out)
    reach = math.sqrt(range2)
    grid = build(b, alive_b, 0, b.shape[0], reach)
    starts, items, geom = grid[0], grid[1], grid[2]  # (once: see grid.span)
    nx = int(geom[3])
    for i in range(a.shape[0]):
        if not alive_a[i]:
            continue
        xa, xb, ya, yb = span(geom, a[i, 0], a[i, 1], reach)
        for cy in range(ya, yb + 1):  # flags: the order does not matter
            for t in range(starts[cy * nx + xa], starts[cy * nx + xb + 1]):
                j = items[t]
                if in_range(a[i, 0], a[i, 1], b[j, 0], b[j, 1], range2):
                    out[i, j] = True
    return out


def within(a: FloatArray, alive_a: BoolArray, b: FloatArray, alive_b: BoolArray,
           radius: float) -> BoolArray:  # fmt: skip
    """``(len(a), len(b))`` bool: living pairs at distance ``<= radius`` (deciders x
    the other side's agents, e.g. the views' ``perceived``)."""
    out: BoolArray = _within(a, alive_a, b, alive_b, float(radius) * float(radius))
    return out


@compiled
def _neighbour_pairs(pos, alive, range2):  # type: ignore[no-untyped-def]
    """:func:`neighbour_lists` over every living pair (small teams)."""
    n = pos.shape[0]
    indptr = np.zeros(n + 1, dtype=np.int64)
    indices = np.empty(max(n * n, 1), dtype=np.int64)
    for i in range(n):
        indptr[i + 1] = indptr[i]
        if not alive[i]:
            continue
        for k in range(n):
            if k != i and alive[k] and in_range(pos[i, 0], pos[i, 1], pos[k, 0], pos[k, 1], range2):
                indices[indptr[i + 1]] = k
                indptr[i + 1] += 1
    return indptr, indices[: indptr[n]].copy()


@compiled
def neighbour_lists(pos, alive, range2):  # type: ignore[no-untyped-def]
    """The proximity graph of the living agents of ``pos`` (pairs within ``range2``, no
    self loops) as CSR arrays ``(indptr, indices)``: the neighbours of ``i`` are
    ``indices[indptr[i]:indptr[i + 1]]``, ascending; none for the dead."""
    n = pos.shape[0]
    if n * n <= SMALL_PAIRS:
        return _neighbour_pairs(pos, alive, range2)
    reach = math.sqrt(range2)
    grid = build(pos, alive, 0, n, reach)
    starts, items, geom = grid[0], grid[1], grid[2]  # (once: see grid.span)
    nx = int(geom[3])
    indptr = np.zeros(n + 1, dtype=np.int64)
    found = np.empty(max(8 * n, 16), dtype=np.int64)  # each row as the query finds it
    m = 0
    for i in range(n):
        indptr[i] = m
        if not alive[i]:
            continue
        xi, yi = pos[i, 0], pos[i, 1]
        xa, xb, ya, yb = span(geom, xi, yi, reach)
        for cy in range(ya, yb + 1):  # a row's cells at once: not in index order
            for t in range(starts[cy * nx + xa], starts[cy * nx + xb + 1]):
                k = items[t]
                if k == i or not in_range(xi, yi, pos[k, 0], pos[k, 1], range2):
                    continue
                if m == found.shape[0]:
                    grown = np.empty(2 * m, dtype=np.int64)
                    grown[:m] = found
                    found = grown
                found[m] = k
                m += 1
    indptr[n] = m
    # The graph is symmetric (the test is), so row k holds the i whose rows hold k:
    # writing each i into the rows of its neighbours, i ascending, gives every row
    # ascending, what the ordered query gave (sorting each row instead cost 1.3 ms for
    # the communication graph of 1,000 explorers in their arrows, 35 neighbours each)
    indices = np.empty(m, dtype=np.int64)
    cursor = indptr[:n].copy()
    for i in range(n):
        for q in range(indptr[i], indptr[i + 1]):
            k = found[q]
            indices[cursor[k]] = i
            cursor[k] += 1
    return indptr, indices


def graph(pos: FloatArray, alive: BoolArray, radius: float) -> Adjacency:
    """Symmetric proximity graph of living agents, no self loops, as CSR arrays."""
    indptr, indices = neighbour_lists(pos, alive, float(radius) * float(radius))
    return Adjacency(_frozen(indptr), _frozen(indices))  # (made for the view alone)


def _ro(a: np.ndarray) -> np.ndarray:
    a = np.array(a, copy=True)
    a.setflags(write=False)
    return a


def _frozen(a: np.ndarray) -> np.ndarray:
    """``a`` itself, read-only: for an array made for the view alone (no copy; the
    deciders x other side ``perceived`` matrix is the view's largest array). Only the
    views' fields that are the state's own arrays are copied (:func:`_ro`)."""
    a.setflags(write=False)
    return a


def _own(s: ExploreState, side: slice) -> dict[str, Any]:
    """The fields both views share: the tick and the side's own positions, HP, energy and
    alive flags (read-only copies)."""
    return {
        "tick": s.tick,
        "positions": _ro(s.pos[side]),
        "hp": _ro(s.hp[side]),
        "energy": _ro(s.energy[side]),
        "alive": _ro(s.alive[side]),
    }


@compiled
def _explorer_arrays(  # type: ignore[no-untyped-def]
    perceived, pos, hp, energy, alive, formation, group, target, move, mode, unseen, n_e,
    gamma, delta, a_cost, a_gamma, a_delta, clear,
):  # fmt: skip
    """The arrays of :func:`explorer_view` in one call, from the ``perceived`` matrix
    (:func:`within`): copies of the explorers' own
    fields and the derived ones, each computed with the float operations of its
    definition (``gamma * energy``; an alien's value times ``mask``, its perceived flag
    as 0.0 or 1.0, as ``(a_gamma * energy) * mask``)."""
    n = pos.shape[0]
    n_a = n - n_e
    seen = np.zeros(n_a, dtype=np.bool_)
    for i in range(n_e):
        for j in range(n_a):
            if perceived[i, j]:
                seen[j] = True
    attack, defence = np.empty(n_e), np.empty(n_e)
    retreating = np.empty(n_e, dtype=np.bool_)
    for i in range(n_e):
        attack[i] = gamma * energy[i]
        defence[i] = delta * energy[i]
        retreating[i] = move[i] == RETREAT and unseen[i] < clear
    a_pos, a_hp, a_energy = np.empty((n_a, 2)), np.empty(n_a), np.empty(n_a)
    a_alive = np.empty(n_a, dtype=np.bool_)
    a_costs, a_attack, a_defence = np.empty(n_a), np.empty(n_a), np.empty(n_a)
    a_target = np.empty(n_a, dtype=target.dtype)
    a_mode = np.empty(n_a, dtype=mode.dtype)
    for j in range(n_a):
        k = n_e + j
        mask = 1.0 if seen[j] else 0.0
        a_pos[j, 0], a_pos[j, 1] = pos[k, 0] * mask, pos[k, 1] * mask
        a_hp[j], a_energy[j] = hp[k] * mask, energy[k] * mask
        a_alive[j] = seen[j] and alive[k]
        a_costs[j] = a_cost * mask
        a_attack[j] = a_gamma * energy[k] * mask
        a_defence[j] = a_delta * energy[k] * mask
        a_target[j] = target[k] if seen[j] else -1
        a_mode[j] = mode[k] if seen[j] else 0
    own = (pos[:n_e].copy(), hp[:n_e].copy(), energy[:n_e].copy(), alive[:n_e].copy())
    orders = (formation[:n_e].copy(), group[:n_e].copy(), target[:n_e].copy(),
              move[:n_e].copy())  # fmt: skip
    aliens = (a_pos, a_hp, a_energy, a_alive, a_costs, a_attack, a_defence, a_target, a_mode)
    return own, (attack, defence, retreating), orders, seen, aliens


def _frozen_all(arrays: tuple[np.ndarray, ...]) -> tuple[np.ndarray, ...]:
    """:func:`_frozen` of each of ``arrays`` (a kernel's outputs, made for the view)."""
    for a in arrays:
        _frozen(a)
    return arrays


def explorer_view(s: ExploreState, c: ExploreConfig) -> ExplorerView:
    """The explorers' view of ``s`` (read-only copies; the arrays made in one compiled
    call, :func:`_explorer_arrays`)."""
    n_e = s.n_explorers
    e = slice(0, n_e)
    a = slice(n_e, None)
    perceived = within(s.pos[e], s.alive[e], s.pos[a], s.alive[a], c.explorer_sensing_range)
    own, mine, orders, seen, aliens = _explorer_arrays(
        perceived, s.pos, s.hp, s.energy, s.alive, s.formation, s.group, s.target, s.move,
        s.mode, s.unseen, n_e, c.explorer_gamma, c.explorer_delta, c.alien_attack_cost,
        c.alien_gamma, c.alien_delta, retreat_clear_ticks(c),
    )  # fmt: skip
    positions, hp, energy, alive = _frozen_all(own)
    attack, defence, retreating = _frozen_all(mine)
    formation, group, target, move = _frozen_all(orders)
    _frozen_all((perceived, seen))
    a_pos, a_hp, a_energy, a_alive, a_costs, a_attack, a_defence, a_target, a_mode = _frozen_all(
        aliens
    )
    return ExplorerView(
        tick=s.tick,
        positions=positions,
        hp=hp,
        energy=energy,
        alive=alive,
        unit_attack_cost=_frozen(np.full(n_e, c.explorer_attack_cost)),
        attack_ability=attack,
        defence_ability=defence,
        formation=formation,
        group=group,
        target=target,
        move=move,
        perceived=perceived,
        alien_perceived=seen,
        alien_positions=a_pos,
        alien_hp=a_hp,
        alien_energy=a_energy,
        alien_alive=a_alive,
        alien_unit_attack_cost=a_costs,
        alien_attack_ability=a_attack,
        alien_defence_ability=a_defence,
        new_aliens=_ro(s.new_pending),
        died=_ro(s.died_pending),
        hp_uc=_ro(s.hp_uc),
        hp_asc=float((c.initial_hp - s.hp[e]).mean()) if n_e else 0.0,
        observation_graph=graph(s.pos[e], s.alive[e], c.explorer_sensing_range),
        communication_graph=graph(s.pos[e], s.alive[e], c.communication_range),
        treasure=_frozen(np.array([c.treasure_x, c.treasure_y])),
        alien_target=a_target,
        alien_mode=a_mode,
        retreating=retreating,
    )


@compiled
def _alien_arrays(perceived, pos, hp, energy, alive, target, mode, n_e, a_gamma, e_gamma):  # type: ignore[no-untyped-def]
    """The arrays of :func:`alien_view` in one call, from the ``perceived`` matrix
    (:func:`within`): copies, and the derived ones with their definitions' float
    operations (``gamma * energy``)."""
    n = pos.shape[0]
    n_a = n - n_e
    attack = np.empty(n_a)
    needs = np.empty(n_a, dtype=np.bool_)
    for j in range(n_a):
        k = n_e + j
        attack[j] = a_gamma * energy[k]
        t = target[k]
        needs[j] = alive[k] and not (0 <= t < n_e and perceived[j, t])
    e_attack = np.empty(n_e)
    for i in range(n_e):
        e_attack[i] = e_gamma * energy[i]
    own = (pos[n_e:].copy(), hp[n_e:].copy(), energy[n_e:].copy(), alive[n_e:].copy())
    orders = (target[n_e:].copy(), mode[n_e:].copy())
    explorers = (pos[:n_e].copy(), hp[:n_e].copy(), energy[:n_e].copy(), e_attack,
                 alive[:n_e].copy())  # fmt: skip
    return own, (attack, needs), orders, explorers


def alien_view(s: ExploreState, c: ExploreConfig) -> AlienView:
    """The aliens' view of ``s`` (read-only copies; the arrays made in one compiled call,
    :func:`_alien_arrays`)."""
    n_e = s.n_explorers
    e, a = slice(0, n_e), slice(n_e, None)
    perceived = within(s.pos[a], s.alive[a], s.pos[e], s.alive[e], alien_engage_range(c))
    own, mine, orders, explorers = _alien_arrays(
        perceived, s.pos, s.hp, s.energy, s.alive, s.target, s.mode, n_e, c.alien_gamma,
        c.explorer_gamma,
    )  # fmt: skip
    positions, hp, energy, alive = _frozen_all(own)
    attack, needs = _frozen_all(mine)
    _frozen_all((perceived,))
    target, mode = _frozen_all(orders)
    e_pos, e_hp, e_energy, e_attack, e_alive = _frozen_all(explorers)
    return AlienView(
        tick=s.tick,
        positions=positions,
        hp=hp,
        energy=energy,
        alive=alive,
        unit_attack_cost=_frozen(np.full(s.n_aliens, c.alien_attack_cost)),
        attack_ability=attack,
        target=target,
        mode=mode,
        perceived=perceived,
        explorer_positions=e_pos,
        explorer_hp=e_hp,
        explorer_energy=e_energy,
        explorer_attack_ability=e_attack,
        explorer_alive=e_alive,
        neighbour_graph=graph(s.pos[n_e:], s.alive[n_e:], c.alien_sensing_range),
        needs_target=needs,
    )
