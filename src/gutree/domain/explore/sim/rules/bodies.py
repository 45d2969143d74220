"""Bodies that do not overlap (explore_v1), phase 2c of a tick (compiled).

Every agent is a disc (explorers ``explorer_body_radius`` 3, aliens ``alien_body_radius``
5; the Unity prototype's colliders). With ``ExploreConfig.bodies`` on, after both sides
have moved, every pair of living bodies that overlaps is pushed apart along the line of
their centres, each by half the overlap (a position-based collision response: no energy
is charged, no movement step counted), pairs in index order; a pushed agent is kept on
the map and out of the mountains. A pass pushes only pairs that overlap by more than
:data:`SLOP` (0.005 map units, 0.08% of an explorer's diameter); passes repeat until no
pair does, at most :data:`MAX_PASSES` times, so a tick that ends before the last pass
leaves no overlap above :data:`SLOP`, half the overlap the test allows
(:data:`STATED_OVERLAP`). A tick moves an agent at most one ``step_length``, so in open
ground one or two passes suffice; in a crowd pressed towards one point (a team converging
on its target) pushes propagate along chains of contacts. The first version pushed every
overlap above 1e-9 and so ran all 64 passes in every crowded tick: a GUT (FC) trial took
686 us a tick against 55 now (25v25, seeds 100-102), with a measured residual of 0.003
then. So a crowd limits who can reach a target, as colliders do: around an alien, only
the explorers of the ring of bodies within attack range can hit it.

The pairs of a pass come from a uniform grid (:mod:`..grid`) built at the start of the
pass, in index order. Pushes move agents during the pass, so a query's radius is widened
by how far any agent has moved since the grid was built (``drift``), and the row of
agent ``i`` is gathered again once ``i`` itself has moved more than :data:`SLACK` from
where its row was gathered (the grid is rebuilt once ``drift`` exceeds two body radii):
every pair that overlaps when the loop over all pairs would test it is a candidate then,
so the passes push the same pairs in the same order as that loop, bit for bit. From the
second pass on, a pair of which neither agent has moved since the pass before is skipped
(that pass tested the same two positions and moved neither), so agents that have settled
cost a look at the per-cell counts of agents that moved. A pass counts as made when it
moves a body; a push that the map's edge or the mountains cancel for both agents moves
nothing (the positions are the same as when such pushes counted: a pass that moves nothing
is followed by identical passes). Before the first pass of a world above
:data:`SMALL_BODIES`, :func:`_any_overlap` looks for one pair that overlaps by more than
:data:`SLOP`; when there is none the first pass would push nothing, so no pass runs (the
result is the same; the test costs less than half a pass).

Cost (measured 2026-12-18, explore_v1; both passes on the same crowd, the state of a
NearestExplorers trial at tick 300 jolted by one step, passes run to the end): all pairs
206 us at 50 a side, 584 at 75, 1,059 at 100, 4,098 at 200; the grid 303, 670, 1,026 and
2,086 us. Early (tick 30): all pairs 50, 101, 174 and 444 us at 50, 75, 100 and 150 a
side, the grid 57, 88, 105 and 173. Hence :data:`SMALL_BODIES` 160, between the two
crossovers (about 130 bodies early, 200 in a crowd; on 2026-12-15, before the grid's pass
read a row of cells at once, they were about 300 and 480). At 1,000 a side a team pressed
on its target is a crowd some 30 bodies across; pushes travel about one body a pass, so
such ticks run all :data:`MAX_PASSES` passes and leave overlaps of up to 0.07 (measured at
tick 600 of seed 1): the stated 0.01 holds at the paper's sizes, not in crowds of that
size.
"""

from __future__ import annotations

import math

import numpy as np

from gutree._jit import compiled
from gutree.domain.explore.sim.grid import build, cell_at, scratch, span
from gutree.domain.explore.sim.params import INDEX as I
from gutree.domain.explore.sim.rules.edge import push_out

#: Overlap (map units) below which two bodies count as touching, not overlapping.
TOLERANCE = 1e-9
#: Overlap (map units) a pass leaves alone: the passes end once no pair overlaps by more.
SLOP = 0.005
#: Passes a tick at most.
MAX_PASSES = 64
#: The overlap two living bodies may keep after a tick (map units; see above).
STATED_OVERLAP = 0.01
#: Agents in all up to which a pass loops over every pair (building a grid every pass
#: costs more than the pairs of a small world; both give the same pushes, tested; where
#: the two cost the same, see above).
SMALL_BODIES = 160
#: How far (map units) an agent may be pushed before its candidates are gathered again.
SLACK = 2.0


@compiled(inline="always")
def _radius(k: int, n_e: int, e_body: float, a_body: float) -> float:
    return e_body if k < n_e else a_body


@compiled
def separate(pos, alive, p, polys_e, polys_a, n_e):  # type: ignore[no-untyped-def]
    """Push overlapping bodies apart (module docstring; the loop calls it with bodies
    on only); returns the passes that moved a body."""
    if pos.shape[0] <= SMALL_BODIES:
        for k in range(MAX_PASSES):
            if not _one_pass_all(pos, alive, p, polys_e, polys_a, n_e):
                return k
        return MAX_PASSES
    if not _any_overlap(pos, alive, p, n_e):
        return 0  # the first pass would push nothing: it is not needed
    before = np.ones(pos.shape[0], dtype=np.bool_)  # moved in the pass before: all, at first
    now = np.zeros(pos.shape[0], dtype=np.bool_)
    for k in range(MAX_PASSES):
        now[:] = False
        if not _one_pass(pos, alive, p, polys_e, polys_a, n_e, before, now):
            return k
        before, now = now, before
    return MAX_PASSES


@compiled
def _one_pass_all(pos, alive, p, polys_e, polys_a, n_e):  # type: ignore[no-untyped-def]
    """One pass over every pair, in index order (small teams: no grid to build each
    pass); whether it moved a body."""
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
def _one_pass(pos, alive, p, polys_e, polys_a, n_e, before, now):  # type: ignore[no-untyped-def]
    """:func:`_one_pass_all`'s pushes, bit for bit, from the grid (module docstring).

    ``before[k]``: agent k moved in the pass before this one; ``now[k]`` (all False on
    entry) is set once it moves in this one. A pair of which neither agent has moved
    since the pass before is skipped: its test in that pass saw the same two positions
    and moved neither, so it would move neither again. An agent that has not moved
    (clean) therefore looks only at agents that have (``hot`` counts them per cell)."""
    e_body, a_body = p[I.explorer_body_radius], p[I.alien_body_radius]
    n = pos.shape[0]
    reach_max = 2.0 * max(e_body, a_body)
    grid = build(pos, alive, 0, n, reach_max + SLACK)
    starts, items, geom = grid[0], grid[1], grid[2]  # (once: a look into the tuple costs)
    near = scratch(grid)
    home = pos.copy()  # the positions the grid holds
    hot = _hot(geom, home, alive, before, now)
    drift = 0.0  # the farthest any agent has been pushed from its home since
    moved = False
    for i in range(n):
        if not alive[i]:
            continue
        r_i = _radius(i, n_e, e_body, a_body)
        ax, ay = pos[i, 0], pos[i, 1]
        clean = not (before[i] or now[i])
        m = _row(starts, items, geom, pos, i, ax, ay, reach_max + drift + SLACK, r_i, n_e,
                 e_body, a_body, clean, hot, before, now, near)  # fmt: skip
        q = 0
        while q < m:
            j = near[q]
            q += 1
            reach = r_i + _radius(j, n_e, e_body, a_body)
            if not _overlapping(i, j, reach, pos):
                continue
            change = _push(i, j, reach, pos, p, polys_e, polys_a, n_e)
            if not change:
                continue
            moved = True
            for k, bit in ((i, 1), (j, 2)):
                if change & bit and not now[k]:
                    now[k] = True
                    if not before[k]:
                        hot[cell_at(geom, home[k, 0], home[k, 1])] += 1
                drift = max(drift, math.hypot(pos[k, 0] - home[k, 0], pos[k, 1] - home[k, 1]))
            if drift > reach_max:  # the grid is stale: rebuild it where the agents are
                grid = build(pos, alive, 0, n, reach_max + SLACK)
                starts, items, geom = grid[0], grid[1], grid[2]
                home[:] = pos
                hot = _hot(geom, home, alive, before, now)
                drift = 0.0
            elif not (clean and now[i]) and math.hypot(pos[i, 0] - ax, pos[i, 1] - ay) <= SLACK:
                continue
            clean = False  # i moved (or the grid changed): the rest of its row from here
            ax, ay = pos[i, 0], pos[i, 1]
            m = _row(starts, items, geom, pos, j, ax, ay, reach_max + drift + SLACK, r_i, n_e,
                     e_body, a_body, False, hot, before, now, near)  # fmt: skip
            q = 0
    return moved


@compiled
def _any_overlap(pos, alive, p, n_e):  # type: ignore[no-untyped-def]
    """Whether any pair of living bodies overlaps by more than SLOP (the passes' test).
    If none does, a pass pushes nothing, so :func:`separate` runs none: in open ground
    most ticks of a large world are such ticks, and this test costs less than half an
    ordered pass (cells one body diameter wide, rows tested unordered, the first overlap
    ends it; 2,000 settled bodies: separate 217 -> 94 us)."""
    e_body, a_body = p[I.explorer_body_radius], p[I.alien_body_radius]
    n = pos.shape[0]
    reach_max = 2.0 * max(e_body, a_body)
    grid = build(pos, alive, 0, n, reach_max)
    starts, items, geom = grid[0], grid[1], grid[2]
    nx = int(geom[3])
    for i in range(n):
        if not alive[i]:
            continue
        r_i = _radius(i, n_e, e_body, a_body)
        xa, xb, ya, yb = span(geom, pos[i, 0], pos[i, 1], reach_max)
        for cy in range(ya, yb + 1):  # a row's cells at once (grid.span)
            for t in range(starts[cy * nx + xa], starts[cy * nx + xb + 1]):
                j = items[t]
                if j > i and _overlapping(i, j, r_i + _radius(j, n_e, e_body, a_body), pos):
                    return True
    return False


@compiled
def _hot(geom, home, alive, before, now):  # type: ignore[no-untyped-def]
    """Per cell of the grid of ``geom``, the agents it holds that have moved (``before``
    or ``now``)."""
    hot = np.zeros(int(geom[3]) * int(geom[4]), dtype=np.int64)
    for k in range(home.shape[0]):
        if alive[k] and (before[k] or now[k]):
            hot[cell_at(geom, home[k, 0], home[k, 1])] += 1
    return hot


@compiled(inline="always")
def _row(  # type: ignore[no-untyped-def]
    starts, items, geom, pos, after, ax, ay, r, r_i, n_e, e_body, a_body, clean, hot, before,
    now, out,
):  # fmt: skip
    """Write to ``out``, in increasing index order, the agents ``j > after`` of the cells
    within ``r`` of ``(ax, ay)`` that lie within ``r_i + r_j + SLACK`` of it (every ``j``
    that can overlap agent ``i`` while ``i`` stays within SLACK of ``(ax, ay)``: the
    triangle inequality), only those that have moved if ``clean``; return their number.
    Testing before ordering keeps the sort to the few bodies in contact instead of
    merging every cell's agents."""
    nx = int(geom[3])
    xa, xb, ya, yb = span(geom, ax, ay, r)
    if clean:
        warm = 0
        for cy in range(ya, yb + 1):
            for cx in range(xa, xb + 1):
                warm += hot[cy * nx + cx]
        if warm == 0:
            return 0
    m = 0
    for cy in range(ya, yb + 1):  # a row's cells at once (grid.span): sorted below
        for t in range(starts[cy * nx + xa], starts[cy * nx + xb + 1]):
            j = items[t]
            if j <= after or (clean and not (before[j] or now[j])):
                continue
            lim = r_i + _radius(j, n_e, e_body, a_body) + SLACK
            dx, dy = pos[j, 0] - ax, pos[j, 1] - ay
            if dx * dx + dy * dy >= lim * lim:
                continue
            w = m  # insertion into the ascending prefix
            while w > 0 and out[w - 1] > j:
                out[w] = out[w - 1]
                w -= 1
            out[w] = j
            m += 1
    return m


@compiled(inline="always")
def _overlapping(i, j, reach, pos):  # type: ignore[no-untyped-def]
    """Whether bodies i and j (radii summing to ``reach``) overlap by more than SLOP.

    Inlined into the passes' loops: tested by a call to :func:`_push` instead, a pair cost
    about 50 ns (the call), 30x the test itself (2,000 agents, one all-pairs pass: 103 ms
    against 3.5 ms)."""
    dx = pos[j, 0] - pos[i, 0]
    dy = pos[j, 1] - pos[i, 1]
    return dx * dx + dy * dy < (reach - SLOP) * (reach - SLOP)


@compiled
def _push(i, j, reach, pos, p, polys_e, polys_a, n_e):  # type: ignore[no-untyped-def]
    """Push the overlapping pair (i, j) apart (:func:`_overlapping` said they overlap);
    return which moved: bit 1 for i, bit 2 for j (0 if the edge or mountains held both)."""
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
    """If the map's edge or a mountain held one of the pair, the other takes the rest of
    the overlap (first j, then i)."""
    for k, sign in ((j, 1.0), (i, -1.0)):
        d = math.hypot(pos[j, 0] - pos[i, 0], pos[j, 1] - pos[i, 1])
        rest = reach - d + TOLERANCE
        if rest <= TOLERANCE:
            return
        _place(k, pos[k, 0] + sign * ux * rest, pos[k, 1] + sign * uy * rest, pos, p,
               polys_e, polys_a, n_e)  # fmt: skip


@compiled
def _place(k, x, y, pos, p, polys_e, polys_a, n_e):  # type: ignore[no-untyped-def]
    """Put agent k at (x, y), out of the mountains and on the map."""
    x, y = push_out(x, y, polys_e if k < n_e else polys_a)
    pos[k, 0] = min(max(x, 0.0), p[I.map_width])
    pos[k, 1] = min(max(y, 0.0), p[I.map_height])
