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

A pass is the loop over every pair ``i < j`` in index order; it reads only the
**contact lists**: for each living ``i``, the living ``j > i`` within ``r_i + r_j +``
:data:`SKIN` of it (``2 SKIN`` for an explorer and an alien), ascending, made from a
uniform grid (:mod:`..grid`; one cell, every pair in index order, for a few agents). A
pair that is not listed was at least its margin from touching, so it cannot overlap
while the two have not closed that much. The tick loop keeps the lists from tick to tick
(:func:`separate_listed`): a tick reuses them while no agent has died and no unlisted pair
can have closed its margin (:func:`_lists_hold`: each side's moves since are measured
against the move of its first living agent, so a team walking as one, which moves
``step_length`` a tick, keeps its lists while it walks, until it has come ``2 SKIN``
nearer the other side), and makes them again otherwise. Once a push breaks that within
a tick, the lists are made again where the agents are, with twice the margin (so a tick
makes only a few, even where bodies start on one point), and the pass goes on from the
pair it stopped at. A listed pair that does not overlap is not pushed, so lists made
some ticks ago push the same pairs in the same order as the loop over all pairs, bit
for bit (tested against it on random worlds, crowds and walks of many ticks). From the
second pass on, a pair of which neither agent has moved since the pass before is skipped
(that pass tested the same two positions and moved neither). A pass counts as made when
it moves a body; a push that the map's edge or the mountains cancel for both agents
moves nothing (the positions are the same as when such pushes counted: a pass that moves
nothing is followed by identical passes). Before the first pass, :func:`_any_overlap`
looks in the lists for one pair that overlaps by more than :data:`SLOP`; when there is
none the first pass would push nothing, so no pass runs (the result is the same).

Kept lists (2026-12-21; the inputs below, ticks in order, CPU time of the phase, A/B in
one process on the shared machine): 0.71x the time of lists made every tick at 1,000 a
side, 0.48x at 5,000 (ticks 5-25, before the first fights: the overlap test over a grid
of each tick cost 57 ns a body there), the same within noise from 25 to 250 a side,
where the passes are the cost. Then the push written out in the pass loop, with helpers
of scalars only (numba reference-counts the array arguments of an inlined helper at
every call: the push had cost 66 ns, 25 ns now): 0.55x at 25, 50 and 100 a side, 0.70x at
250, against the lists made every tick (the same positions bit for bit; the all-pairs
reference keeps the push as it was written before, as an oracle).

Cost (measured 2026-12-19, explore_v1; this phase's inputs recorded from
NearestExplorers trials of seed 1: whole trials at 25 and 50 a side, ticks 5-505 at 100,
5-205 at 250, 5-105 at 1,000; best of three runs interleaved with aca668d, whose passes
gathered each row's candidates from the grid again every pass): 31, 89, 495, 369 and 280
us a tick at 25, 50, 100, 250 and 1,000 a side, against 66, 264, 2,084, 2,269 and 1,386
(2.1x, 3.0x, 4.2x, 6.1x and 5.0x less), the same positions bit for bit. A pass is now
mostly its pushes (at 100 a side about 3,400 a tick over 36 passes on average, about 65
ns each): the lists leave a few pair tests per body. At 1,000 a side a team pressed on
its target is a crowd some 30 bodies across; pushes travel about one body a pass, so
such ticks run all :data:`MAX_PASSES` passes and leave overlaps of up to 0.07 (measured
at tick 600 of seed 1): the stated 0.01 holds at the paper's sizes, not in crowds of
that size.
"""

from __future__ import annotations

import math

import numpy as np

from gutree._jit import compiled
from gutree.domain.explore.sim.grid import build, geometry, sort_row, span_of
from gutree.domain.explore.sim.params import INDEX as I
from gutree.domain.explore.sim.rules.edge import on_map, push_out

#: Overlap (map units) below which two bodies count as touching, not overlapping.
TOLERANCE = 1e-9
#: Overlap (map units) a pass leaves alone: the passes end once no pair overlaps by more.
SLOP = 0.005
#: Passes a tick at most.
MAX_PASSES = 64
#: The overlap two living bodies may keep after a tick (map units; see above).
STATED_OVERLAP = 0.01
#: explore_v2 (a fixed number of passes, ``body_passes`` 6): the overlap two living bodies
#: may keep after a tick, as a fraction of their two radii, and the mean over a trial's
#: ticks of each tick's largest overlap, at the paper's sizes (measured 2026-12-21 on
#: GUT (FC), QMIX-greedy and GUT (NC) trials at 25v25, 20v30 and 30v20, seed 1: at most
#: 0.033 and 0.006; Unity tolerates the penetration its solver iterations leave).
STATED_OVERLAP_FRACTION = 0.05
STATED_MEAN_OVERLAP_FRACTION = 0.01
#: How far beyond touching (map units) a pair is kept in a tick's first contact lists;
#: they are made again, with twice the margin, once two agents may have closed the gap
#: (one has moved half the margin).
SKIN = 2.0
#: Cells an agent the contact lists' grid may use (:func:`..grid.build`'s ``spread``).
LIST_SPREAD = 16.0
#: Slots of the contact lists' ``meta`` (:func:`contact_scratch`): made or not, their
#: margin, the living agents they were made over (how many, and the sum of their indices:
#: the lists are kept from one run of ticks to the next, and only deaths change ``alive``
#: inside a run).
M_MADE, M_SKIN, M_LIVING, M_NAMES = 0, 1, 2, 3


@compiled(inline="always")
def _radius(k: int, n_e: int, e_body: float, a_body: float) -> float:
    return e_body if k < n_e else a_body


@compiled
def separate(pos, alive, p, polys_e, polys_a, n_e):  # type: ignore[no-untyped-def]
    """Push overlapping bodies apart (module docstring); returns the passes that moved a
    body. One tick's separation with lists of its own (:func:`separate_listed` with
    fresh :func:`contact_scratch`)."""
    first, others, home, meta = contact_scratch(pos.shape[0])
    passes, _ = separate_listed(pos, alive, p, polys_e, polys_a, n_e, first, others, home, meta)
    return passes


@compiled
def contact_scratch(n):  # type: ignore[no-untyped-def]
    """Empty contact lists for ``n`` agents, ``(first, others, home, meta)``: row ``i`` is
    ``others[0, first[i]:first[i + 1]]`` (``others[1]`` holds each entry's row, ``i``, so
    a loop over the pairs need not visit the empty rows), made at the positions ``home``
    with the margin ``meta[M_SKIN]`` over ``meta[M_LIVING]`` living agents (indices
    summing to ``meta[M_NAMES]``);
    ``meta[M_MADE]`` is 0 until they are made (:func:`separate_listed` makes them)."""
    first, others = np.empty(n + 1, dtype=np.int64), np.empty((2, 8 * n + 16), dtype=np.int64)
    return first, others, np.empty((n, 2)), np.zeros(4)


@compiled
def separate_listed(pos, alive, p, polys_e, polys_a, n_e, first, others, home, meta):  # type: ignore[no-untyped-def]
    """:func:`separate` on contact lists that stay valid over several ticks (the tick
    loop keeps them, :func:`contact_scratch`); returns ``(passes, others)`` (``others``
    is grown when a longer list is made: keep the returned array).

    The lists are reused while they hold every pair that may overlap: no agent has died
    since they were made (deaths are the only change of ``alive`` inside the tick loop;
    a dead body is never pushed), and no pair not listed can have closed its margin
    (:func:`_lists_hold`: the agents' moves since, each side's measured against the move
    of its first living agent, so a team that walks as one keeps its lists). Otherwise
    they are made again here, with the margin :data:`SKIN`. The test for an overlap above
    :data:`SLOP` and the passes then read the lists only.

    Each pass pushes what a loop over every pair ``i < j`` in index order pushes, bit
    for bit (a listed pair that does not overlap is not pushed, so a longer list pushes
    the same pairs). ``before[k]``: agent k moved in the pass before (all True at
    first); ``now[k]``: it has moved in this one. A pair of which neither agent has
    moved since the pass before is skipped: its test in that pass saw the same two
    positions and moved neither, so it would move neither again."""
    e_body, a_body = p[I.explorer_body_radius], p[I.alien_body_radius]
    n = pos.shape[0]
    # Moves since the lists were made: each side's reference move (its first living
    # agent's, ``ref[side]``) and the square of the farthest any of its agents is from
    # home plus that move (``far[side]``); see _lists_hold.
    ref, far = np.zeros((2, 2)), np.zeros(2)
    living, names = 0, 0.0  # the living: how many, and the sum of their indices
    for side in range(2):
        lo, hi = (0, n_e) if side == 0 else (n_e, n)
        rx, ry, f, seen = 0.0, 0.0, 0.0, False
        for k in range(lo, hi):
            if alive[k]:
                living += 1
                names += k
                dx, dy = pos[k, 0] - home[k, 0], pos[k, 1] - home[k, 1]
                if not seen:
                    seen, rx, ry = True, dx, dy
                f = max(f, _d2(dx, dy, rx, ry))
        ref[side, 0], ref[side, 1], far[side] = rx, ry, f
    skin = SKIN  # (lists a tick widened are made again: longer lists, slower passes)
    made = meta[M_MADE] > 0.0 and meta[M_SKIN] == skin
    made = made and meta[M_LIVING] == living and meta[M_NAMES] == names
    if not made or not _lists_hold(far, ref, skin):
        others = _contact_lists(pos, alive, n_e, e_body, a_body, skin, first, others)
        home[:] = pos
        ref[:], far[:] = 0.0, 0.0
        meta[M_MADE], meta[M_SKIN], meta[M_LIVING], meta[M_NAMES] = 1.0, skin, living, names
    if not _any_overlap(pos, n, n_e, e_body, a_body, first, others):
        return 0, others  # the first pass would push nothing: it is not needed
    w, h = p[I.map_width], p[I.map_height]
    mountains = polys_e.shape[0] > 0 or polys_a.shape[0] > 0
    before = np.ones(n, dtype=np.bool_)
    now = np.zeros(n, dtype=np.bool_)
    limit = pass_limit(p)
    for k in range(limit):
        moved = False
        for i in range(n):
            r_i = _radius(i, n_e, e_body, a_body)
            q = first[i]
            while q < first[i + 1]:
                j = others[0, q]
                q += 1
                if not (before[i] or now[i] or before[j] or now[j]):
                    continue
                reach = r_i + _radius(j, n_e, e_body, a_body)
                xi, yi, xj, yj = pos[i, 0], pos[i, 1], pos[j, 0], pos[j, 1]
                if not _overlap(xi, yi, xj, yj, reach):
                    continue
                # The push (module docstring), written out here: as inlined helpers of the
                # arrays it cost 66 ns a push, 25 ns like this (their arrays were reference-
                # counted at every call; measured 2026-12-21).
                ux, uy, half = _apart(xi, yi, xj, yj, reach)
                ax, ay, bx, by = xi - ux * half, yi - uy * half, xj + ux * half, yj + uy * half
                if mountains:
                    ax, ay = _out_of_mountains(i, ax, ay, polys_e, polys_a, n_e)
                    bx, by = _out_of_mountains(j, bx, by, polys_e, polys_a, n_e)
                ax, ay = on_map(ax, ay, w, h)
                bx, by = on_map(bx, by, w, h)
                rest = _rest(ax, ay, bx, by, reach)  # the edge or a mountain held one of the
                if rest > TOLERANCE:  # pair: the other takes the rest (first j, then i)
                    bx, by = bx + ux * rest, by + uy * rest
                    if mountains:
                        bx, by = _out_of_mountains(j, bx, by, polys_e, polys_a, n_e)
                    bx, by = on_map(bx, by, w, h)
                    rest = _rest(ax, ay, bx, by, reach)
                    if rest > TOLERANCE:
                        ax, ay = ax - ux * rest, ay - uy * rest
                        if mountains:
                            ax, ay = _out_of_mountains(i, ax, ay, polys_e, polys_a, n_e)
                        ax, ay = on_map(ax, ay, w, h)
                pos[i, 0], pos[i, 1], pos[j, 0], pos[j, 1] = ax, ay, bx, by
                moved_i, moved_j = ax != xi or ay != yi, bx != xj or by != yj
                if not (moved_i or moved_j):
                    continue
                moved = True
                grew = False  # (the lists are tested again only when an agent went farther)
                if moved_i:
                    now[i] = True
                    si = 0 if i < n_e else 1
                    d2 = _d2(ax - home[i, 0], ay - home[i, 1], ref[si, 0], ref[si, 1])
                    if d2 > far[si]:
                        far[si], grew = d2, True
                if moved_j:
                    now[j] = True
                    sj = 0 if j < n_e else 1
                    d2 = _d2(bx - home[j, 0], by - home[j, 1], ref[sj, 0], ref[sj, 1])
                    if d2 > far[sj]:
                        far[sj], grew = d2, True
                if grew and not _lists_hold(far, ref, skin):  # an unlisted pair may overlap
                    skin *= 2.0  # (with a wider margin: a few lists a tick, at most)
                    others = _contact_lists(pos, alive, n_e, e_body, a_body, skin, first,
                                            others)  # fmt: skip
                    home[:] = pos
                    ref[:], far[:] = 0.0, 0.0
                    meta[M_SKIN] = skin
                    q = first[i]  # the rest of row i: its agents after j
                    while q < first[i + 1] and others[0, q] <= j:
                        q += 1
        if not moved:
            return k, others
        before, now = now, before
        now[:] = False
    return limit, others


@compiled(inline="always")
def pass_limit(p):  # type: ignore[no-untyped-def]
    """Passes a tick at most: ``body_passes`` (explore_v2: a fixed number, as Unity's
    solver iterations), or :data:`MAX_PASSES` when it is 0 (passes until settled)."""
    k = int(p[I.body_passes])
    return MAX_PASSES if k <= 0 else k


@compiled(inline="always")
def _lists_hold(far, ref, skin):  # type: ignore[no-untyped-def]
    """Whether lists made with the margin ``skin`` (:func:`_contact_lists`: ``skin`` for
    two agents of one side, ``2 * skin`` for an explorer and an alien) still hold every
    pair that may overlap. Each side's agents have moved by ``d_k`` since; ``ref[side]``
    is the move of its first living agent and ``far[side]`` the square of the largest
    ``|d_k - ref[side]|``. A pair not listed was at least the sum of its radii plus its
    margin apart and has closed by at most ``|d_i - d_j|``, which is at most
    ``2 sqrt(far[side])`` for one side and ``sqrt(far[0]) + |ref[0] - ref[1]| +
    sqrt(far[1])`` across: while those are within the margins, it cannot touch. (With
    ``ref = 0`` this is the usual test, no agent more than half the margin from home; a
    team that walks as one keeps its lists for as long as it walks, and its gap to the
    other side is the margin of the pairs across.)"""
    quarter = 0.25 * skin * skin
    if far[0] > quarter or far[1] > quarter:
        return False
    gap = math.sqrt(_d2(ref[0, 0], ref[0, 1], ref[1, 0], ref[1, 1]))
    return math.sqrt(far[0]) + gap + math.sqrt(far[1]) <= 2.0 * skin


@compiled
def _contact_lists(pos, alive, n_e, e_body, a_body, skin, first, others):  # type: ignore[no-untyped-def]
    """Row by row, the living ``j > i`` within ``r_i + r_j + skin`` of each living ``i``
    (``2 * skin`` for an explorer and an alien: see :func:`_lists_hold`), ascending, into
    ``others`` (grown if it is too short: the array is returned) with row ``i`` at
    ``others[0, first[i]:first[i + 1]]`` (``others[1]``: the entries' rows), from a grid
    of cells as wide as the longest such reach (one cell, in index order, for a few agents), at most
    :data:`LIST_SPREAD` cells an agent. The candidates' coordinates are read from a copy
    in the grid's order (``gx, gy``: a cell's agents side by side in memory), and a row
    is sorted in place (:func:`..grid.sort_row`, no view made): 0.75x the time of reading
    them from ``pos`` and sorting a view by a call, 1,000 a side (measured 2026-12-21)."""
    n = pos.shape[0]
    m = 0
    reach_max = max(2.0 * max(e_body, a_body) + skin, e_body + a_body + 2.0 * skin)
    grid = build(pos, alive, 0, n, reach_max, LIST_SPREAD)
    starts, items = grid[0], grid[1]  # (once: a look into the tuple costs)
    x0, y0, c, nx, ny = geometry(grid[2])
    gx, gy = np.empty(items.shape[0]), np.empty(items.shape[0])
    for t in range(items.shape[0]):
        gx[t], gy[t] = pos[items[t], 0], pos[items[t], 1]
    js = others[0]  # (a view taken once, again when the lists grow)
    for i in range(n):
        first[i] = m
        if not alive[i]:
            continue
        r_i = _radius(i, n_e, e_body, a_body)
        xi, yi = pos[i, 0], pos[i, 1]
        xa, xb, ya, yb = span_of(x0, y0, c, nx, ny, xi, yi, reach_max)
        for cy in range(ya, yb + 1):  # a row's cells at once (grid.span): sorted below
            for t in range(starts[cy * nx + xa], starts[cy * nx + xb + 1]):
                j = items[t]
                if j <= i:
                    continue
                margin = skin if (i < n_e) == (j < n_e) else 2.0 * skin
                if not _near(xi, yi, gx[t], gy[t], r_i + _radius(j, n_e, e_body, a_body) + margin):
                    continue
                if m == others.shape[1]:
                    others = _grown(others)
                    js = others[0]
                others[0, m], others[1, m] = j, i
                m += 1
        sort_row(js, first[i], m)
    first[n] = m
    return others


@compiled(inline="always")
def _d2(ax, ay, bx, by):  # type: ignore[no-untyped-def]
    """Squared distance of two points (helpers of scalars only: an inlined helper's array
    arguments are reference-counted at every call)."""
    dx = bx - ax
    dy = by - ay
    return dx * dx + dy * dy


@compiled(inline="always")
def _near(ax, ay, bx, by, r):  # type: ignore[no-untyped-def]
    """Whether the points are nearer than ``r``."""
    return _d2(ax, ay, bx, by) < r * r


@compiled
def _grown(a):  # type: ignore[no-untyped-def]
    """``a`` (the lists' two rows) in an array twice as long."""
    out = np.empty((2, 2 * a.shape[1]), dtype=a.dtype)
    out[:, : a.shape[1]] = a
    return out


@compiled
def _any_overlap(pos, n, n_e, e_body, a_body, first, others):  # type: ignore[no-untyped-def]
    """Whether a listed pair overlaps by more than SLOP (the passes' test; the lists hold
    every pair that may). If none does, a pass pushes nothing, so :func:`separate_listed`
    runs none: in open ground most ticks of a large world are such ticks. The pairs are
    read in one run (``others[1]``: their rows), not row by row: a world in open ground
    has more empty rows than pairs (the grid of each tick it replaced had cost 57 ns a
    body at 5,000 a side)."""
    for q in range(first[n]):
        i, j = others[1, q], others[0, q]
        reach = _radius(i, n_e, e_body, a_body) + _radius(j, n_e, e_body, a_body)
        if _overlap(pos[i, 0], pos[i, 1], pos[j, 0], pos[j, 1], reach):
            return True
    return False


@compiled(inline="always")
def _overlap(xi, yi, xj, yj, reach):  # type: ignore[no-untyped-def]
    """Whether bodies at ``(xi, yi)`` and ``(xj, yj)`` (radii summing to ``reach``) overlap
    by more than SLOP. (Inlined: tested by a call instead, a pair cost about 50 ns, 30x
    the test itself.)"""
    return _near(xi, yi, xj, yj, reach - SLOP)


@compiled(inline="always")
def _apart(xi, yi, xj, yj, reach):  # type: ignore[no-untyped-def]
    """The unit vector from i to j (``(1, 0)`` on one point) and half the overlap (plus
    TOLERANCE): each body of an overlapping pair moves that far along it."""
    dx, dy = xj - xi, yj - yi
    d = math.sqrt(dx * dx + dy * dy)
    ux, uy = (dx / d, dy / d) if d > 1e-12 else (1.0, 0.0)
    return ux, uy, 0.5 * (reach - d) + TOLERANCE


@compiled(inline="always")
def _rest(ax, ay, bx, by, reach):  # type: ignore[no-untyped-def]
    """What is left of the overlap once both bodies are placed (plus TOLERANCE; at most
    TOLERANCE when nothing is)."""
    dx, dy = bx - ax, by - ay
    if dx * dx + dy * dy >= reach * reach * (1.0 + 1e-12):
        return 0.0  # d >= reach for sure, so the rest <= TOLERANCE: no hypot needed
    return reach - math.hypot(dx, dy) + TOLERANCE


@compiled
def _out_of_mountains(k, x, y, polys_e, polys_a, n_e):  # type: ignore[no-untyped-def]
    """``(x, y)`` pushed out of the mountains of agent k's side (called with mountains
    only)."""
    return push_out(x, y, polys_e if k < n_e else polys_a)
