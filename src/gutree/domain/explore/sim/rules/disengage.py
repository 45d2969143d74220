"""Phase 2a of a tick (explore_v1): the team breaks off the fight (compiled).

Paper (Explore Domain Implementation): "After tackling various threats and adversaries,
they always choose the shortest path to the goal point". With ``disengage = "survivors"``
the team disengages at the first tick at which the living explorers are no more than the
aliens holding a living explorer as their target (``0 < n_alive <= n_engaged``): every
alien engaged could take one explorer, so staying in the fight cannot be won by numbers.
No threshold is chosen: the rule compares two counts (measured: with equal teams it fires
at the first loss, since every alien that perceives an explorer holds one as target).
With ``disengage = "fraction"`` it fires once ``n_alive <= disengage_fraction *
n_explorers`` (a threshold, fitted by ``gutree calibrate``). From then on (it is not undone)
every moving explorer, advancing or retreating, heads for the treasure (in its formation
unit if it has one, else straight); it still hits its target when that target is within
its attack range, and a retreating explorer still does not attack. Policies keep being
called on Algorithm 1's events (their formations and targets still decide the hits).
``disengage = "never"`` is explore_v0's fight to the end.
"""

from __future__ import annotations

from gutree._jit import compiled
from gutree.domain.explore.sim.params import INDEX as I
from gutree.domain.explore.sim.state import C_DISENGAGE_TICK, C_DISENGAGED, C_TICK

#: Codes of ``ExploreConfig.disengage`` (its index in ``config.DISENGAGE``).
NEVER, SURVIVORS, FRACTION = 0.0, 1.0, 2.0


@compiled
def disengage(alive, target, counters, p, n_e):  # type: ignore[no-untyped-def]
    """Latch the team's disengagement (module docstring)."""
    rule = p[I.disengage_rule]
    if rule == NEVER or counters[C_DISENGAGED] > 0:
        return
    living = 0
    for i in range(n_e):
        if alive[i]:
            living += 1
    engaged = 0
    for j in range(n_e, alive.shape[0] if rule == SURVIVORS else n_e):
        t = target[j]
        if alive[j] and t >= 0 and alive[t]:
            engaged += 1
    limit = engaged if rule == SURVIVORS else p[I.disengage_fraction] * n_e
    if 0 < living <= limit:
        counters[C_DISENGAGED] = 1.0
        counters[C_DISENGAGE_TICK] = counters[C_TICK]
