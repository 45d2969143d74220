"""Phase 4 of a tick: the outcome (compiled).

Won at the first tick a living explorer is within the circling radius of the treasure
(every explorer then circles it); lost when no living explorer can move any more (all
dead, or the survivors out of energy: the treasure is out of reach for good); timed out
at the step limit.
"""

from __future__ import annotations

from gutree._jit import compiled
from gutree.domain.explore.codes import CIRCLE
from gutree.domain.explore.sim.params import INDEX as I
from gutree.domain.explore.sim.perception import in_range
from gutree.domain.explore.sim.state import C_DONE, C_TICK, C_TIMED_OUT, C_WIN_TICK, C_WON


@compiled
def outcome(pos, energy, alive, formation, counters, p, n_e):  # type: ignore[no-untyped-def]
    """Set the won / done / timed-out counters after a tick."""
    r2 = p[I.circling_radius] ** 2
    any_alive = False
    for i in range(n_e):
        if not alive[i]:
            continue
        if energy[i] > 0.0:
            any_alive = True
        if in_range(pos[i, 0], pos[i, 1], p[I.treasure_x], p[I.treasure_y], r2):
            counters[C_WON] = 1.0
    if counters[C_WON] > 0:
        counters[C_DONE] = 1.0
        counters[C_WIN_TICK] = counters[C_TICK]
        for i in range(n_e):
            formation[i] = CIRCLE
    elif not any_alive:
        counters[C_DONE] = 1.0
    elif counters[C_TICK] >= p[I.step_limit]:
        counters[C_DONE] = 1.0
        counters[C_TIMED_OUT] = 1.0
