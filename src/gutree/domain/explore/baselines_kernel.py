"""The simple policies decided inside the tick loop (compiled): ``nearest`` with one group
and ``self``, each decision with its orders put in force, as the simulator does in Python.

Between two decisions the tick loop (:mod:`.sim.loop`) runs in compiled code; a decision
by a Python policy returns to Python, which builds the side's view, calls ``decide`` and
applies the orders (``Simulator.apply_*_orders``). For the two policies that every sweep
runs most, :class:`~.baselines.NearestExplorers` (one group, any targeting rule) and
:class:`~.baselines.SelfInterestedAliens`, the loop makes the decision itself
(:func:`decide_explorers`, :func:`decide_aliens`): the same orders from the same state,
with the float operations of the views, the policies and the orders' application in
their order (numpy's sums included: :func:`~.sim.sums.numpy_sum`), and the same draws from the
trial's Generator, so a trial is the same bit for bit either way
(``tests/domain/explore/test_baselines_kernel.py`` runs trials both ways). What a
decision costs in Python is mostly the interpreter coming back cold to the view, the
policy and the orders after tens of compiled ticks (a 25v25 ``nearest`` view took 123 us
in a trial against 66 us called twice in a row).

The simulator chooses (:func:`~.baselines.loop_plan`): an exact ``NearestExplorers``
with ``n_groups == 1`` and no trace being recorded, an exact ``SelfInterestedAliens``;
any other policy (a subclass too) decides in Python. The *plan* is the float vector of
what the loop needs, its slots :data:`PLAN_SLOTS` (``P_*`` indices); a side whose
``P_*_ON`` slot is 0 is decided in Python.
"""

from __future__ import annotations

import math
from typing import Any, cast

import numpy as np
import numpy.typing as npt

from gutree._jit import compiled
from gutree.domain.explore.codes import ADVANCE, DEPENDENT, INDEPENDENT
from gutree.domain.explore.sim.perception import _within, neighbour_lists
from gutree.domain.explore.sim.rules.units import (
    charge_communication,
    formation_units,
    put_alien_orders,
    put_explorer_orders,
)
from gutree.domain.explore.sim.state import C_A_EVENT, C_E_EVENT
from gutree.domain.explore.targeting import LOWEST, LOWEST_HP, NEAREST

FloatArray = npt.NDArray[np.float64]

#: The plan's slots (module docstring): the explorers' side (on, the targeting rule's
#: code, formation, communication rounds, sensing range and its square, the cost of a
#: round, the aliens' gamma) and the aliens' (on, the Dependent probability, the squares
#: of their engage and sensing ranges).
PLAN_SLOTS: tuple[str, ...] = (
    "explorers_on", "rule", "formation", "comm_rounds", "sensing_range", "sensing2",
    "comm_cost", "alien_gamma", "aliens_on", "dependent_prob", "engage2", "neighbour2",
)  # fmt: skip
(P_E_ON, P_RULE, P_FORMATION, P_COMM, P_SENSE, P_SENSE2, P_COMM_COST, P_A_GAMMA, P_A_ON,
 P_DEPENDENT, P_ENGAGE2, P_NEIGHBOUR2) = range(len(PLAN_SLOTS))  # fmt: skip


@compiled
def target_keys(rule, pos, hp, energy, living, candidates, n_e, alien_gamma):  # type: ignore[no-untyped-def]
    """The sort keys of ``rank_targets_single`` (``targeting.rule_keys``) for the aliens
    ``candidates`` (local indices, two or more) and the seekers ``living``: "nearest" the
    mean over the seekers of ``sqrt(dx * dx + dy * dy)``, summed in index order as numpy
    sums over the seekers' axis of a ``(1, N, M)`` array (one running sum a target: the
    targets' axis is the inner one), then divided by ``N``; "lowest" / "highest" the
    attack ability ``gamma * energy`` (negated), "lowest-hp" the HP."""
    m, n = candidates.shape[0], living.shape[0]
    keys = np.empty(m)
    for c in range(m):
        k = n_e + candidates[c]
        if rule == NEAREST:
            total = 0.0
            for q in range(n):
                i = living[q]
                dx, dy = pos[i, 0] - pos[k, 0], pos[i, 1] - pos[k, 1]
                d = math.sqrt(dx * dx + dy * dy)
                total = d if q == 0 else total + d
            keys[c] = total / n
        elif rule == LOWEST:
            keys[c] = alien_gamma * energy[k]
        elif rule == LOWEST_HP:
            keys[c] = hp[k]
        else:
            keys[c] = -(alien_gamma * energy[k])
    return keys


@compiled
def nearest_target(rule, pos, hp, energy, alive, n_e, sensing2, alien_gamma):  # type: ignore[no-untyped-def]
    """The alien (local index) :meth:`~.baselines.NearestExplorers.decide` engages with
    one group: the first of ``rank_targets_single`` (:func:`target_keys`, ties to the
    lower index) over the living aliens the living explorers perceive; -1 when there is
    none or no explorer lives (one is first whatever its key)."""
    n_a = pos.shape[0] - n_e
    living = np.flatnonzero(alive[:n_e])
    perceived = _within(pos[:n_e], alive[:n_e], pos[n_e:], alive[n_e:], sensing2)
    m = 0
    candidates = np.empty(n_a, dtype=np.int64)
    for j in range(n_a):
        for i in range(n_e):
            if perceived[i, j]:
                candidates[m] = j
                m += 1
                break
    if m == 0 or living.shape[0] == 0:
        return -1
    if m == 1:
        return candidates[0]
    keys = target_keys(rule, pos, hp, energy, living, candidates[:m], n_e, alien_gamma)
    best = 0
    for c in range(1, m):
        if keys[c] < keys[best]:
            best = c
    return candidates[best]


@compiled
def decide_explorers(  # type: ignore[no-untyped-def]
    pos, hp, energy, alive, unit, group, target, move, formation, counters, new_pending,
    died_pending, n_e, plan,
):  # fmt: skip
    """``NearestExplorers(n_groups=1)`` deciding and its orders put in force
    (``Simulator._serve`` and ``apply_explorer_orders``): the living explorers engage
    :func:`nearest_target` in the plan's formation, advancing (Patrol, no target when it
    is -1), group 0; the decision counted, the formation units fixed, each living
    explorer charged the plan's communication rounds (:func:`~.sim.rules.units.
    charge_communication`, as ``apply_explorer_orders`` charges them)."""
    counters[C_E_EVENT] = 0.0
    t = nearest_target(int(plan[P_RULE]), pos, hp, energy, alive, n_e, plan[P_SENSE2],
                       plan[P_A_GAMMA])  # fmt: skip
    comm = int(plan[P_COMM])
    o_formation = np.zeros(n_e, dtype=np.int64)
    o_target = np.full(n_e, -1, dtype=np.int64)
    o_group = np.zeros(n_e, dtype=np.int64)
    o_move = np.full(n_e, ADVANCE, dtype=np.int64)
    o_comm = np.zeros(n_e, dtype=np.int64)
    for i in range(n_e):
        o_comm[i] = comm if alive[i] else 0
        if t >= 0:
            o_formation[i] = int(plan[P_FORMATION])
            o_target[i] = t if alive[i] else -1
    put_explorer_orders(group, target, move, formation, n_e, o_formation, o_target, o_group,
                        o_move, alive, counters, new_pending, died_pending)  # fmt: skip
    formation_units(pos, alive, group, target, move, n_e, plan[P_SENSE], unit)
    charge_communication(alive, energy, o_comm, plan[P_COMM_COST], counters, n_e)


@compiled
def choose_targets(  # type: ignore[no-untyped-def]
    needing, draws, dependent_prob, perceived, positions, explorers, current, indptr,
    indices, target, mode,
):  # fmt: skip
    """:meth:`~.baselines.SelfInterestedAliens.decide` for every alien of ``needing`` (in
    order; the k-th uses ``draws[k]``), writing ``target`` and ``mode``: one compiled
    loop instead of numpy calls an alien (at 1,000 a side those calls cost more than the
    ticks). Ties go as in numpy's ``argmin`` / ``argmax``: the first, so the lower
    explorer index."""
    n_e = explorers.shape[0]
    counts = np.zeros(n_e, dtype=np.int64)
    for k in range(needing.shape[0]):
        j = needing[k]
        nearest, best = -1, np.inf
        for i in range(n_e):
            if perceived[j, i]:
                d = math.hypot(explorers[i, 0] - positions[j, 0], explorers[i, 1] - positions[j, 1])
                if d < best or nearest < 0:
                    nearest, best = i, d
        if nearest < 0:
            target[j] = -1
            continue
        choice = nearest
        mode[j] = INDEPENDENT
        if draws[k] < dependent_prob:
            mode[j] = DEPENDENT
            top, top_count = -1, 0  # the most common target the alien perceives
            for q in range(indptr[j], indptr[j + 1]):
                t = current[indices[q]]
                if t >= 0 and perceived[j, t]:
                    counts[t] += 1
                    if counts[t] > top_count or (counts[t] == top_count and t < top):
                        top, top_count = t, counts[t]
            for q in range(indptr[j], indptr[j + 1]):  # reset for the next alien
                t = current[indices[q]]
                if t >= 0:
                    counts[t] = 0
            if top >= 0:
                choice = top
        target[j] = choice


@compiled
def aliens_needing(pos, alive, target, n_e, plan):  # type: ignore[no-untyped-def]
    """``(perceived, needing)`` of an aliens' decision: who perceives whom within the
    engage range (the view's ``perceived``) and, ascending, the aliens that need a target
    (living, their target missing or not perceived: the view's ``needs_target``)."""
    n_a = pos.shape[0] - n_e
    a_alive = alive[n_e:]
    perceived = _within(pos[n_e:], a_alive, pos[:n_e], alive[:n_e], plan[P_ENGAGE2])
    needing = np.empty(n_a, dtype=np.int64)
    m = 0
    for j in range(n_a):
        t = target[n_e + j]
        if a_alive[j] and not (0 <= t < n_e and perceived[j, t]):
            needing[m] = j
            m += 1
    return perceived, needing[:m]


@compiled
def decide_aliens(  # type: ignore[no-untyped-def]
    pos, alive, target, mode, counters, n_e, plan, perceived, needing, draws, drawn
):  # fmt: skip
    """``SelfInterestedAliens`` deciding and its orders put in force (``Simulator._serve``
    and ``apply_alien_orders``), from :func:`aliens_needing`: one draw for each alien of
    ``needing``, in order, :func:`choose_targets` with the neighbour graph of the aliens'
    sensing range; the decision counted. The draws are the next of ``draws`` (the trial
    Generator's, drawn ahead: :func:`draw_ahead`; the caller checked that they cover
    ``needing``), ``drawn[0]`` of them used so far (updated)."""
    counters[C_A_EVENT] = 0.0
    first, m = drawn[0], needing.shape[0]
    drawn[0] = first + m
    a_pos = pos[n_e:]
    indptr, indices = neighbour_lists(a_pos, alive[n_e:], plan[P_NEIGHBOUR2])
    current = target[n_e:].copy()
    new_target, new_mode = current.copy(), mode[n_e:].copy()
    choose_targets(needing, draws[first : first + m], plan[P_DEPENDENT], perceived, a_pos,
                   pos[:n_e], current, indptr, indices, new_target, new_mode)  # fmt: skip
    put_alien_orders(target, mode, n_e, new_target, new_mode, counters)


#: Bit generators whose ``advance`` is as many doubles drawn (one 64-bit output each).
_ADVANCEABLE = (np.random.PCG64, np.random.PCG64DXSM)


def draws_ahead_possible(rng: np.random.Generator) -> bool:
    """Whether :func:`draw_ahead` can give back what the loop leaves unused: a PCG64 or
    PCG64DXSM generator (``default_rng``'s); with another, the aliens decide in Python."""
    return type(rng.bit_generator) in _ADVANCEABLE


def draw_ahead(rng: np.random.Generator, n: int) -> tuple[tuple[int, int], FloatArray]:
    """``n`` doubles of ``rng.random`` for the tick loop, and the generator's buffered 32-bit
    half before them (``(has_uint32, uinteger)``: :func:`give_back` keeps it)."""
    state = rng.bit_generator.state
    return (int(state["has_uint32"]), int(state["uinteger"])), rng.random(n)


def give_back(rng: np.random.Generator, half: tuple[int, int], used: int, taken: int) -> None:
    """Put ``rng``, from which :func:`draw_ahead` took ``taken`` doubles, where ``used``
    draws of ``rng.random`` leave it: moved back by the ``taken - used`` outputs unused (a
    double takes one; ``advance`` by a negative count goes back, the generator being a
    linear congruential one), with the buffered 32-bit half ``half`` of before (doubles
    never touch it; ``advance`` clears it)."""
    bits = rng.bit_generator
    if not isinstance(bits, _ADVANCEABLE):
        raise ValueError(f"give_back: rng must draw from PCG64 or PCG64DXSM, got "
                         f"{type(bits).__name__}")  # fmt: skip
    if used == taken:
        return
    bits.advance(used - taken)
    if half[0]:
        state = dict(bits.state)
        state["has_uint32"], state["uinteger"] = half
        bits.state = cast(Any, state)


__all__ = ["PLAN_SLOTS", "aliens_needing", "choose_targets", "decide_aliens", "decide_explorers",
           "draw_ahead", "draws_ahead_possible", "give_back",
           "target_keys"]  # fmt: skip
