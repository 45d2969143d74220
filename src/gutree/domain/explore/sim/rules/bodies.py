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
so the passes push the same pairs in the same order as that loop, bit for bit.
"""

from __future__ import annotations

import math

from gutree._jit import compiled
from gutree.domain.explore.sim.grid import build, gather, scratch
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
#: costs more than the pairs of a small world; both give the same pushes, tested).
SMALL_BODIES = 512
#: How far (map units) an agent may be pushed before its candidates are gathered again.
SLACK = 2.0


@compiled
def _radius(k: int, n_e: int, e_body: float, a_body: float) -> float:
    return e_body if k < n_e else a_body


@compiled
def separate(pos, alive, p, polys_e, polys_a, n_e):  # type: ignore[no-untyped-def]
    """Push overlapping bodies apart (module docstring; the loop calls it with bodies
    on only); returns the passes made."""
    small = pos.shape[0] <= SMALL_BODIES
    for k in range(MAX_PASSES):
        if small:
            pushed = _one_pass_all(pos, alive, p, polys_e, polys_a, n_e)
        else:
            pushed = _one_pass(pos, alive, p, polys_e, polys_a, n_e)
        if not pushed:
            return k
    return MAX_PASSES


@compiled
def _one_pass_all(pos, alive, p, polys_e, polys_a, n_e):  # type: ignore[no-untyped-def]
    """:func:`_one_pass` over every pair (small teams: no grid to build each pass)."""
    e_body, a_body = p[I.explorer_body_radius], p[I.alien_body_radius]
    n = pos.shape[0]
    pushed = False
    for i in range(n):
        if not alive[i]:
            continue
        r_i = _radius(i, n_e, e_body, a_body)
        for j in range(i + 1, n):
            if not alive[j]:
                continue
            if not _push(i, j, r_i + _radius(j, n_e, e_body, a_body), pos, p, polys_e,
                         polys_a, n_e):  # fmt: skip
                continue
            pushed = True
    return pushed


@compiled
def _one_pass(pos, alive, p, polys_e, polys_a, n_e):  # type: ignore[no-untyped-def]
    """One pass over the overlapping pairs, in index order (module docstring)."""
    e_body, a_body = p[I.explorer_body_radius], p[I.alien_body_radius]
    n = pos.shape[0]
    reach_max = 2.0 * max(e_body, a_body)
    grid = build(pos, alive, 0, n, reach_max + SLACK)
    near = scratch(grid)
    home = pos.copy()  # the positions the grid holds
    drift = 0.0  # the farthest any agent has been pushed from its home since
    pushed = False
    for i in range(n):
        if not alive[i]:
            continue
        r_i = _radius(i, n_e, e_body, a_body)
        ax, ay = pos[i, 0], pos[i, 1]
        m = gather(grid, ax, ay, reach_max + drift + SLACK, near)
        q = 0
        while q < m:
            j = near[q]
            q += 1
            if j <= i:
                continue
            if not _push(i, j, r_i + _radius(j, n_e, e_body, a_body), pos, p, polys_e,
                         polys_a, n_e):  # fmt: skip
                continue
            pushed = True
            for k in (i, j):
                drift = max(drift, math.hypot(pos[k, 0] - home[k, 0], pos[k, 1] - home[k, 1]))
            if drift > reach_max:  # the grid is stale: rebuild it where the agents are
                grid = build(pos, alive, 0, n, reach_max + SLACK)
                home[:] = pos
                drift = 0.0
            elif math.hypot(pos[i, 0] - ax, pos[i, 1] - ay) <= SLACK:
                continue
            ax, ay = pos[i, 0], pos[i, 1]  # i moved: the rest of its row from here
            m = gather(grid, ax, ay, reach_max + drift + SLACK, near)
            q = 0
            while q < m and near[q] <= j:
                q += 1
    return pushed


@compiled
def _push(i, j, reach, pos, p, polys_e, polys_a, n_e):  # type: ignore[no-untyped-def]
    """Push the pair (i, j) apart if they overlap by more than SLOP; True if pushed."""
    dx = pos[j, 0] - pos[i, 0]
    dy = pos[j, 1] - pos[i, 1]
    d2 = dx * dx + dy * dy
    if d2 >= (reach - SLOP) * (reach - SLOP):
        return False
    d = math.sqrt(d2)
    ux, uy = (dx / d, dy / d) if d > 1e-12 else (1.0, 0.0)
    half = 0.5 * (reach - d) + TOLERANCE
    _place(i, pos[i, 0] - ux * half, pos[i, 1] - uy * half, pos, p, polys_e, polys_a, n_e)
    _place(j, pos[j, 0] + ux * half, pos[j, 1] + uy * half, pos, p, polys_e, polys_a, n_e)
    _finish(i, j, reach, ux, uy, pos, p, polys_e, polys_a, n_e)
    return True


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
