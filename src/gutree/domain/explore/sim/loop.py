"""The compiled tick loop (numba ``@compiled``) over an :class:`ExploreState`.

One tick is the phases of :mod:`.rules`, in order::

    sense      perception and Algorithm 1's triggers       (rules/sense.py)
    disengage  the team breaks off the fight               (rules/disengage.py)
    move       explorers, then aliens                      (rules/movement.py)
    separate   bodies pushed apart                         (rules/bodies.py)
    fight      attacks, damage, deaths                     (rules/combat.py)
    outcome    won, lost, timed out                        (rules/outcome.py)

:func:`run_ticks` loops over ticks and returns to Python only when a policy must decide
(before acting on that tick) or the trial ends, so the hot path never touches Python
objects. The constants arrive as the float vector of :func:`~.params.pack_params`, read by
name (``p[I.step_length]``, indices from :data:`~.params.INDEX`); the state arrays arrive
one by one. (A ``NamedTuple`` of the state arrays reads better but costs here: numba
reference-counts every array taken out of a tuple, and the dispatcher types a tuple
argument field by field: measured, 25% fewer world-steps a second at 25 vs 25.)
Movement and combat are resolved simultaneously (buffers, then
commit), so the result does not depend on agent order.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from gutree._jit import compiled
from gutree.domain.explore.baselines_kernel import (
    P_A_ON,
    P_E_ON,
    PLAN_SLOTS,
    aliens_needing,
    decide_aliens,
    decide_explorers,
)
from gutree.domain.explore.codes import FloatArray
from gutree.domain.explore.sim.params import EV_ALIEN, EV_DONE, EV_EXPLORER
from gutree.domain.explore.sim.params import INDEX as I
from gutree.domain.explore.sim.rules.bodies import contact_scratch, separate_listed
from gutree.domain.explore.sim.rules.combat import fight
from gutree.domain.explore.sim.rules.disengage import disengage
from gutree.domain.explore.sim.rules.movement import (
    move_aliens,
    move_explorers,
    offsets_scratch,
    pay_moves,
    set_headings,
)
from gutree.domain.explore.sim.rules.outcome import outcome
from gutree.domain.explore.sim.rules.sense import sense
from gutree.domain.explore.sim.state import C_DONE, C_TICK, ExploreState


@compiled
def tick(  # type: ignore[no-untyped-def]
    pos, turn, turned, hp, energy, alive, unit, target, formation, slot, move, cooldown,
    edge_dir, edge_wait, moves, hits, attacks, died_pending, hp_uc, counters, p,
    polys_e, polys_a, post, n_e, start, first, others, home, meta, offsets, table,
):  # fmt: skip
    """One tick after sensing: the phases in order (``start``: a scratch buffer for the
    positions before the moves; ``first, others, home, meta``: the bodies' contact lists,
    kept from tick to tick, :func:`~.rules.bodies.contact_scratch`; with bodies only;
    ``turn, turned``: the movers' displacements, :func:`~.rules.movement.set_headings`;
    ``offsets, table``: the units' slot offsets, :func:`~.rules.movement.offsets_scratch`;
    ``post``: the aliens' posts, their start positions, read by guarding aliens).
    Returns ``others`` (grown when the lists needed more room)."""
    bodies = p[I.bodies] > 0
    disengage(alive, target, counters, p, n_e)
    if bodies:
        start[:] = pos
    move_explorers(pos, turn, turned, energy, alive, unit, target, formation, slot, move,
                   edge_dir, edge_wait, moves, counters, p, polys_e, n_e, offsets,
                   table)  # fmt: skip
    move_aliens(pos, turn, turned, energy, alive, target, moves, counters, p, polys_a, post,
                n_e)  # fmt: skip
    if bodies:
        _, others = separate_listed(pos, alive, p, polys_e, polys_a, n_e, first, others, home,
                                    meta)  # fmt: skip
        pay_moves(start, pos, energy, moves, counters, p, n_e)
    fight(pos, hp, energy, alive, target, formation, move, cooldown, hits, attacks,
          died_pending, hp_uc, counters, p, n_e)  # fmt: skip
    counters[C_TICK] += 1
    outcome(pos, energy, alive, formation, counters, p, n_e)
    return others


@compiled
def run_ticks(  # type: ignore[no-untyped-def]
    pos, heading, hp, energy, alive, unit, target, formation, slot, move, cooldown,
    edge_dir, edge_wait, moves, hits, attacks, need, unseen, known, new_pending, died_pending,
    hp_uc, counters, p, polys_e, polys_a, post, n_e, max_ticks, skip_sense, stop_mask,
    first, others, home, meta, group, mode, plan, draws, drawn,
):  # fmt: skip
    """Run up to ``max_ticks`` ticks; return at an event in ``stop_mask`` (before acting
    on that tick, so the caller decides and resumes with ``skip_sense=True``) or at the
    end of the trial (EV_DONE). ``first, others, home, meta``: the bodies' contact lists
    (:func:`~.rules.bodies.contact_scratch`), kept by the caller from call to call (they
    check themselves against the positions and the living, so a decision between two
    calls, which moves no one, keeps them). ``plan``: the sides the loop decides itself
    (:mod:`~gutree.domain.explore.baselines_kernel`; their events are left out of
    ``stop_mask``), with ``draws``, the trial Generator's doubles drawn ahead for the
    aliens, ``drawn[0]`` of them used (updated; a decision they do not cover returns
    as an event in ``stop_mask`` does). A tick with an event in ``stop_mask`` returns
    before any side decides, so the caller decides for both sides in their order.
    Returns ``(event_bits, ticks_run, others)`` (``others`` grown when the lists needed
    more room)."""
    ran = 0
    skip = skip_sense
    n_a = pos.shape[0] - n_e  # scratch buffers, allocated once a call
    seen, sees = np.zeros(n_a, dtype=np.bool_), np.zeros(n_a, dtype=np.bool_)
    now, start = np.zeros(max(n_e, 1), dtype=np.bool_), np.empty_like(pos)
    turn, turned = np.empty_like(pos), np.zeros(pos.shape[0], dtype=np.bool_)
    offsets, table = offsets_scratch(n_e)
    perceived, needing = np.zeros((0, 0), dtype=np.bool_), np.zeros(0, dtype=np.int64)
    stop = 0  # the events that end the call before a tick (none: the ticks ran out)
    while ran < max_ticks and counters[C_DONE] == 0:
        if not skip:
            ev = sense(pos, hp, energy, alive, target, move, need, unseen, known, new_pending,
                       counters, p, n_e, seen, sees, now)  # fmt: skip
            if ev & stop_mask:
                stop = ev
                break
            aliens = ev & EV_ALIEN and plan[P_A_ON] > 0
            if aliens:  # (who needs a target: an explorer decision does not change it)
                perceived, needing = aliens_needing(pos, alive, target, n_e, plan)
                if drawn[0] + needing.shape[0] > draws.shape[0]:
                    stop = ev  # the draws ahead do not cover them: Python decides
                    break
            if ev & EV_EXPLORER and plan[P_E_ON] > 0:
                decide_explorers(pos, hp, energy, alive, unit, group, target, move, formation,
                                 counters, new_pending, died_pending, n_e, plan)  # fmt: skip
            if aliens:
                decide_aliens(pos, alive, target, mode, counters, n_e, plan, perceived,
                              needing, draws, drawn)  # fmt: skip
        skip = False
        others = tick(pos, turn, turned, hp, energy, alive, unit, target, formation, slot, move,
                      cooldown, edge_dir, edge_wait, moves, hits, attacks, died_pending, hp_uc,
                      counters, p, polys_e, polys_a, post, n_e, start, first, others, home,
                      meta, offsets, table)  # fmt: skip
        ran += 1
    set_headings(heading, turn, turned)  # (the one way out: the headings seen outside)
    if stop:
        return stop, ran, others
    if counters[C_DONE] > 0:
        return EV_DONE, ran, others
    return 0, ran, others


def run_state(
    s: ExploreState,
    p: FloatArray,
    polys_e: FloatArray,
    polys_a: FloatArray,
    post: FloatArray,
    max_ticks: int,
    skip_sense: bool,
    stop_mask: int,
    contacts: list[Any] | None = None,
    plan: FloatArray | None = None,
    draws: FloatArray | None = None,
    drawn: npt.NDArray[np.int64] | None = None,
) -> tuple[int, int]:
    """:func:`run_ticks` on the arrays of ``s`` (in place); ``post`` holds the aliens'
    posts (``(n_a, 2)``, their start positions); ``contacts``: the bodies' contact lists
    kept from call to call, ``[first, others, home, meta]`` of
    :func:`~.rules.bodies.contact_scratch` (updated in place; fresh ones when None).

    ``plan``: the sides the loop decides itself (``baselines.loop_plan``; None: neither,
    and ``stop_mask`` must then hold every event a policy answers); ``draws``: the trial
    Generator's doubles drawn ahead for the aliens' decisions, ``drawn[0]`` of them used
    (updated in place; the simulator lends and settles them,
    :func:`~..baselines_kernel.draw_ahead`); an aliens' decision they do not cover (none,
    when None) returns as an event of ``stop_mask`` does."""
    if contacts is None:
        contacts = list(contact_scratch(s.pos.shape[0]))
    if plan is None:
        plan = np.zeros(len(PLAN_SLOTS))
    if draws is None:
        draws = np.zeros(0)
    if drawn is None:
        drawn = np.zeros(1, dtype=np.int64)
    first, others, home, meta = contacts
    ev, ran, contacts[1] = run_ticks(
        s.pos, s.heading, s.hp, s.energy, s.alive, s.unit, s.target, s.formation, s.slot,
        s.move, s.cooldown, s.edge_dir, s.edge_wait, s.moves, s.hits_received, s.attacks,
        s.need, s.unseen, s.known, s.new_pending, s.died_pending, s.hp_uc, s.counters, p,
        polys_e, polys_a, post,
        s.n_explorers, max_ticks, skip_sense, stop_mask, first, others, home, meta, s.group,
        s.mode, plan, draws, drawn,
    )  # fmt: skip
    return int(ev), int(ran)


__all__ = ["EV_ALIEN", "EV_DONE", "EV_EXPLORER", "run_state"]
