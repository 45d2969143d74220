"""Phase 1 of a tick: perception and Algorithm 1's decision triggers (compiled).

Explorer events (``EV_EXPLORER``): an alien perceived for the first time; a pending
target death (``C_E_EVENT``); the optional re-decision period; and two per-explorer edge
triggers on ``unseen`` (consecutive ticks without perceiving a living alien): a RETREAT
explorer that has perceived no alien for ``retreat_clear_ticks`` ticks (its retreat is
over: Algorithm 1's ``beta == 0`` branch; the delay is the time to cross its own sensing
range, so that it does not chatter at the edge of that range), and an ADVANCE explorer
without a living target that starts perceiving one (``beta != 0`` again, e.g. a known
alien met after a retreat). Edge triggers fire once per change, so they cannot repeat
while nothing changes.

A needs event (explore_v1): a living explorer whose HP falls below the explorer policy's
safety level or whose energy falls below its basic level (``needs_watch`` of the policy
contract), at the first sense after it happened.

Alien events (``EV_ALIEN``): a living alien whose target is missing, dead or out of its
sensing range perceives an explorer (an alien that perceives none drops its target), or
a pending explorer death (``C_A_EVENT``).
"""

from __future__ import annotations

from gutree._jit import compiled
from gutree.domain.explore.codes import ADVANCE, RETREAT
from gutree.domain.explore.sim.params import EV_ALIEN, EV_EXPLORER
from gutree.domain.explore.sim.params import INDEX as I
from gutree.domain.explore.sim.perception import contacts, in_range
from gutree.domain.explore.sim.state import C_A_EVENT, C_E_EVENT, C_LAST_DEC, C_TICK


@compiled
def sense(  # type: ignore[no-untyped-def]
    pos, hp, energy, alive, target, move, need, unseen, known, new_pending, counters, p, n_e,
    seen, sees, now,
):  # fmt: skip
    """Perceive, update the aliens' knowledge and targets; return the event bits.

    ``seen``, ``sees`` (n_a,) and ``now`` (max(n_e, 1),) are the tick loop's scratch
    buffers (:func:`contacts` overwrites them), allocated once a call of the loop."""
    contacts(pos, alive, n_e, p[I.explorer_sensing_range] ** 2, p[I.alien_engage_range] ** 2,
             seen, sees, now)  # fmt: skip
    ev = _first_sightings(seen, known, new_pending)
    ev |= _alien_targets(pos, alive, target, sees, p[I.alien_engage_range] ** 2, n_e)
    ev |= _explorer_edges(alive, target, move, unseen, now, p[I.retreat_clear_ticks], n_e)
    if p[I.watch_hp] >= 0 or p[I.watch_energy] >= 0:  # a policy watches the needs
        ev |= _needs_edges(hp, energy, alive, need, p[I.watch_hp], p[I.watch_energy], n_e)
    if counters[C_E_EVENT] > 0:
        ev |= EV_EXPLORER
    if counters[C_A_EVENT] > 0:
        ev |= EV_ALIEN
    period = p[I.redecision_period]
    if period > 0 and counters[C_TICK] - counters[C_LAST_DEC] >= period:
        ev |= EV_EXPLORER
    return ev


@compiled
def _first_sightings(seen, known, new_pending):  # type: ignore[no-untyped-def]
    """Aliens perceived for the first time become known and pending (a new alien)."""
    ev = 0
    for k in range(seen.shape[0]):
        if seen[k] and not known[k]:
            known[k] = True
            new_pending[k] = True
            ev |= EV_EXPLORER
    return ev


@compiled
def _alien_targets(pos, alive, target, sees, range2, n_e):  # type: ignore[no-untyped-def]
    """A living alien without a valid target (missing, dead or out of its sensing range)
    decides if it perceives an explorer, else drops its target."""
    ev = 0
    for j in range(n_e, pos.shape[0]):
        if not alive[j]:
            continue
        t = target[j]
        if t >= 0 and alive[t] and in_range(pos[t, 0], pos[t, 1], pos[j, 0], pos[j, 1], range2):
            continue
        if sees[j - n_e]:
            ev |= EV_ALIEN
        else:
            target[j] = -1
    return ev


@compiled
def _explorer_edges(alive, target, move, unseen, now, clear_ticks, n_e):  # type: ignore[no-untyped-def]
    """The per-explorer edge triggers on ``unseen`` (module docstring); updates it."""
    ev = 0
    for i in range(n_e):
        if alive[i]:
            if move[i] == RETREAT and not now[i] and unseen[i] + 1 == clear_ticks:
                ev |= EV_EXPLORER
            t = target[i]
            free = t < 0 or not alive[t + n_e]
            if move[i] == ADVANCE and free and now[i] and unseen[i] > 0:
                ev |= EV_EXPLORER
        unseen[i] = 0 if now[i] else unseen[i] + 1
    return ev


@compiled
def _needs_edges(hp, energy, alive, need, watch_hp, watch_energy, n_e):  # type: ignore[no-untyped-def]
    """A living explorer whose needs level rose since the last sense (its HP fell below
    the policy's safety level, or its energy below the basic level) triggers a decision
    at once (explore_v1; the policy's needs gating then applies). ``need`` is updated."""
    ev = 0
    for i in range(n_e):
        level = 0
        if hp[i] < watch_hp:
            level = 2
        elif energy[i] < watch_energy:
            level = 1
        if alive[i] and level > need[i]:
            ev |= EV_EXPLORER
        need[i] = level
    return ev
