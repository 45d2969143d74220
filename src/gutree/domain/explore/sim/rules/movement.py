"""Movement of both sides (compiled); see ``docs/explore-domain.md``.

Explorers (per order ``move``):

Formations are laid out per *formation unit* (:func:`units.formation_units`: living
ADVANCE explorers sharing group, target and observation-graph cluster at the decision);
a unit's slots and centroid count only members that can still move (energy left), so a
member without energy never stalls the others.

- ADVANCE with a living target: an explorer within its reach of its target (``explorer_reach``:
  the attack range, plus both body radii with ``reach = "surface"``) holds its position and
  fights; one out of reach closes in on its slot. The unit's formation is laid out towards
  the target (forward axis from the unit centroid to the target), its front point at a
  stand-off of ``formation_stand_off * explorer_reach`` from the target; a slot farther
  than ``slot_reach * explorer_reach`` from the target is pulled radially into that disc
  (everyone in the group can reach the target) and one nearer than the two body radii
  is pushed out.
- ADVANCE without a living target: shortest path to the treasure in formation: the
  unit's slots are laid around its centroid (mean offset removed), facing the treasure,
  and shifted ``formation_spacing`` ahead, so the formation advances and re-forms.
- RETREAT: straight back towards the start, no attacks. HOLD: stay.

Every explorer moves at most ``step_length`` a tick towards its point; the route is
checked against the mountains within its sensing range and *Adapting The Edge*
(:mod:`edge`) steers it. Aliens move towards their target until within
``alien_stand_off * alien_reach`` and stay put otherwise; they slide along a mountain they
run into (projection). Movement is resolved simultaneously for explorers. A move of
length ``x`` costs ``move_cost * x / step_length`` energy (a full step costs the paper's
0.015) and counts ``x / step_length`` movement steps. Agents with no energy do not move.
"""

from __future__ import annotations

import math

import numpy as np

from gutree._jit import compiled
from gutree.domain.explore.codes import ATTACK, DEFEND, HOLD, RETREAT
from gutree.domain.explore.sim.params import INDEX as I
from gutree.domain.explore.sim.rules.edge import edge_side, on_map, push_out, ray_hit, tie_break
from gutree.domain.explore.sim.rules.formations import slot_offset
from gutree.domain.explore.sim.state import (
    C_A_ENERGY,
    C_A_MOVES,
    C_DISENGAGED,
    C_E_ENERGY,
    C_E_MOVES,
)


@compiled
def _unit(x: float, y: float) -> tuple[float, float, float]:
    d = math.hypot(x, y)
    if d < 1e-12:
        return 0.0, 0.0, 0.0
    return x / d, y / d, d


@compiled
def _group_stats(pos, alive, energy, unit, slot, n_e):  # type: ignore[no-untyped-def]
    """Members, slots, centroid and first row in the slot table (:func:`_fill_slots`) of
    every formation unit, counting only explorers that
    can still move (alive, energy left, in a unit): a stalled member neither holds a slot
    nor drags the centre, so the others never wait for it. The arrays hold one row a unit
    number up to the largest in use (not one an explorer: at 5,000 a side a tick's
    scratch had been some 700 kB)."""
    units = 1
    for i in range(n_e):
        units = max(units, unit[i] + 1)
    cnt = np.zeros(units, dtype=np.int64)
    cen = np.zeros((units, 2))
    for i in range(n_e):
        u = unit[i]
        if alive[i] and energy[i] > 0.0 and u >= 0:
            slot[i] = cnt[u]
            cnt[u] += 1
            cen[u, 0] += pos[i, 0]
            cen[u, 1] += pos[i, 1]
    base = np.empty(units, dtype=np.int64)  # the units' first rows in the slot table
    rows = 0
    for u in range(cnt.shape[0]):
        base[u] = rows
        rows += cnt[u]
        if cnt[u] > 0:
            cen[u, 0] /= cnt[u]
            cen[u, 1] /= cnt[u]
    return cnt, cen, base


@compiled
def _heading_to(head, g, cx, cy, tx, ty):  # type: ignore[no-untyped-def]
    """The unit direction from unit ``g``'s centroid ``(cx, cy)`` to the treasure ``(tx,
    ty)`` into ``head[g] = (1, fx, fy)`` (``head[g, 0]`` is 0 until computed this tick):
    once a tick per unit, the same floats as for every member, without the cost of the
    unit's size (the direction's ``hypot`` was a fifth of an explorer's move)."""
    fx, fy, d = _unit(tx - cx, ty - cy)
    if d == 0.0:
        fx, fy = 1.0, 0.0
    head[g, 0], head[g, 1], head[g, 2] = 1.0, fx, fy


@compiled
def offsets_scratch(n_e):  # type: ignore[no-untyped-def]
    """The units' slot offsets kept over the ticks of a loop, ``(offsets, table)``:
    ``offsets[g] = (formation, n, base, mx, my)``, the key of unit ``g``'s slots in
    ``table`` and their mean (:func:`_fill_slots`); none computed yet."""
    return np.full((max(n_e, 1), 5), -1.0), np.empty((max(n_e, 1), 2))


@compiled
def _fill_slots(offsets, table, g, formation, n, base, spacing, arm):  # type: ignore[no-untyped-def]
    """Unit ``g``'s ``n`` slot offsets (:func:`~.formations.slot_offset`, ``formation``)
    written to ``table[base:base + n]`` (``base``: the units before it hold the rows
    before), their mean to ``offsets[g, 3:5]`` and the key ``offsets[g, :3] = (formation,
    n, base)``. The loop reads a slot and the mean from here while its unit's key is the
    one it has this tick: the same floats as a call a slot and a sum over the unit a tick
    (spacing and arms are constants of the world); a Patrol slot of ``patrol_arm`` 3 costs
    about 16 ns, the look-up 1-2 (units are stable between decisions)."""
    mx = 0.0
    my = 0.0
    for k in range(n):
        ox, oy = slot_offset(formation, k, n, spacing, arm)
        table[base + k, 0], table[base + k, 1] = ox, oy
        mx += ox
        my += oy
    offsets[g, 3], offsets[g, 4] = mx / max(n, 1), my / max(n, 1)
    offsets[g, 0], offsets[g, 1], offsets[g, 2] = formation, n, base


@compiled(inline="always")
def _attack_point(x, y, tx, ty, cx, cy, ox, oy, stand, rmax, rmin, sense):  # type: ignore[no-untyped-def]
    """The slot of an explorer at ``(x, y)`` in its unit's formation laid out towards the
    target ``(tx, ty)`` (unit centroid ``(cx, cy)``, slot offset ``(ox, oy)``): the front
    point at ``stand`` from the target, the slot pulled into the disc of radius ``rmax``
    around it and pushed out of the one of ``rmin``; and the route to check."""
    fx, fy, d = _unit(tx - cx, ty - cy)
    if d == 0.0:
        fx, fy, d = _unit(tx - x, ty - y)
    if d == 0.0:
        fx, fy = 1.0, 0.0
    dx = tx - fx * stand + ox * fx - oy * fy
    dy = ty - fy * stand + ox * fy + oy * fx
    vx, vy, r = _unit(dx - tx, dy - ty)
    if r == 0.0:
        vx, vy = -fx, -fy
    if r > rmax:
        r = rmax
    if r < rmin:
        r = rmin
    dx = tx + vx * r
    dy = ty + vy * r
    route = math.hypot(dx - x, dy - y)
    return dx, dy, min(sense, route)


@compiled(inline="always")
def _band_point(x, y, tx, ty, cx, cy, stand, sense):  # type: ignore[no-untyped-def]
    """Attack toward, as a band (``attack_band``, explore_v2): an attacking explorer out of
    reach of its target closes in along the line from the target to itself, to
    ``stand = max(slot_reach * explorer_reach, both body radii)`` from it; the unit's
    members arrive side by side on the near side, the bodies keeping them apart, and none
    waits in a rear slot."""
    vx, vy, r = _unit(x - tx, y - ty)
    if r == 0.0:
        vx, vy, r = _unit(cx - tx, cy - ty)
    if r == 0.0:
        vx, vy = -1.0, 0.0
    dx, dy = tx + vx * stand, ty + vy * stand
    route = math.hypot(dx - x, dy - y)
    return dx, dy, min(sense, route)


@compiled(inline="always")
def _away_point(cx, cy, ax, ay, ox, oy, fx, fy, n, sp, alien_reach):  # type: ignore[no-untyped-def]
    """Defend away (``defend_away``, explore_v2): a defending unit (centroid ``(cx, cy)``,
    ``n`` members, the slot's offset ``(ox, oy)`` less the unit's mean, ``(fx, fy)`` the
    direction to the treasure) keeps its polygon and moves straight away from the alien
    ``(ax, ay)`` it defends against until the whole polygon is out of that alien's reach
    (``alien_reach``), then heads for the treasure again, sliding along the edge of the
    alien's reach (its tangent) while the treasure lies behind the alien."""
    radius = 0.0
    if n == 2:
        radius = 0.5 * sp
    elif n > 2:
        radius = sp / (2.0 * math.sin(math.pi / n))
    safe = alien_reach + radius
    vx, vy, d = _unit(cx - ax, cy - ay)
    if d == 0.0:
        vx, vy = -fx, -fy
    if d < safe:
        fx, fy = vx, vy
    elif d < safe + sp and fx * vx + fy * vy < 0.0:
        along = fx * vx + fy * vy
        fx, fy, k = _unit(fx - along * vx, fy - along * vy)
        if k == 0.0:
            fx, fy = -vy, vx
    dx = cx + ox * fx - oy * fy + fx * sp
    dy = cy + ox * fy + oy * fx + fy * sp
    return dx, dy


@compiled
def move_explorers(  # type: ignore[no-untyped-def]
    pos, turn, turned, energy, alive, unit, target, formation, slot, move, edge_dir, edge_wait,
    moves, counters, p, polys, n_e, offsets, table,
):  # fmt: skip
    """Move every living explorer with energy one tick (Adapting The Edge included); a
    mover's displacement goes to ``turn`` (``turned`` set), whose angle
    :func:`set_headings` writes to the headings when the loop returns; ``offsets,
    table``: the units' slot offsets, kept by the loop (:func:`offsets_scratch`).

    The point each heads for (module docstring) is written in the loop, with its geometry
    in helpers of scalars only: numba reference-counts the arrays handed to an inlined
    helper at every call and passes a called one their structs (the same arithmetic as a
    helper of eleven arrays cost about 40 ns more an explorer, 5,000 a side)."""
    cnt, cen, base = _group_stats(pos, alive, energy, unit, slot, n_e)
    step = p[I.step_length]
    pay = p[I.bodies] <= 0  # with bodies the net displacement is paid after separation
    free = counters[C_DISENGAGED] > 0
    mountains = polys.shape[0] > 0
    want = np.zeros(n_e, dtype=np.bool_)
    clear = np.zeros(n_e, dtype=np.bool_)
    # A mover's row (written before it is read, so not cleared): its unit direction and
    # distance to its point, where its route meets a mountain (t, edge direction), and
    # where it ends the tick.
    row = np.empty((n_e, 8))
    head = np.zeros((cnt.shape[0], 3))  # the units' directions to the treasure (_heading_to)
    sense, sp, arm = p[I.explorer_sensing_range], p[I.formation_spacing], int(p[I.patrol_arm])
    reach = p[I.explorer_reach]
    reach2 = reach**2
    stand = p[I.formation_stand_off] * p[I.explorer_reach]
    rmax = p[I.slot_reach] * p[I.explorer_reach]
    rmin = p[I.explorer_body_radius] + p[I.alien_body_radius]
    band, away = p[I.attack_band] > 0, p[I.defend_away] > 0
    band_stand = max(rmax, rmin)
    tx0, ty0 = p[I.treasure_x], p[I.treasure_y]
    for i in range(n_e):
        if not alive[i]:
            continue
        clear[i] = True
        if energy[i] <= 0.0:
            continue
        x, y, m, g = pos[i, 0], pos[i, 1], move[i], unit[i]
        dx, dy, route = x, y, 0.0  # HOLD, or no formation unit before disengaging
        if m == HOLD:
            pass
        elif m == RETREAT and not free:
            dx, dy, route = p[I.start_x], p[I.start_y], sense
        elif g < 0:
            if free:
                dx, dy, route = tx0, ty0, sense
        else:
            f, n, b = formation[i], cnt[g], base[g]
            if offsets[g, 0] != f or offsets[g, 1] != n or offsets[g, 2] != b:
                _fill_slots(offsets, table, g, f, n, b, sp, arm)
            ox, oy = table[b + slot[i], 0], table[b + slot[i], 1]
            cx, cy = cen[g, 0], cen[g, 1]
            t = target[i]
            if t >= 0 and alive[t + n_e] and not free:
                tx, ty = pos[t + n_e, 0], pos[t + n_e, 1]
                if f == DEFEND and away:
                    if head[g, 0] == 0.0:
                        _heading_to(head, g, cx, cy, tx0, ty0)
                    dx, dy = _away_point(cx, cy, tx, ty, ox - offsets[g, 3], oy - offsets[g, 4],
                                         head[g, 1], head[g, 2], n, sp,
                                         p[I.alien_reach])  # fmt: skip
                    route = sense
                elif (tx - x) ** 2 + (ty - y) ** 2 <= reach2:
                    pass  # within reach: hold and fight
                elif f == ATTACK and band:
                    dx, dy, route = _band_point(x, y, tx, ty, cx, cy, band_stand, sense)
                else:
                    dx, dy, route = _attack_point(x, y, tx, ty, cx, cy, ox, oy, stand, rmax,
                                                  rmin, sense)  # fmt: skip
            else:
                if head[g, 0] == 0.0:
                    _heading_to(head, g, cx, cy, tx0, ty0)
                ox -= offsets[g, 3]
                oy -= offsets[g, 4]
                fx, fy = head[g, 1], head[g, 2]
                dx = cx + ox * fx - oy * fy + fx * sp
                dy = cy + ox * fy + oy * fx + fy * sp
                route = sense
        ux, uy, d = _unit(dx - x, dy - y)
        if d < 1e-9:
            continue
        want[i] = True
        row[i, 0], row[i, 1], row[i, 2] = ux, uy, d
        if mountains and route > 0.0:
            t, ex, ey = ray_hit(x, y, ux, uy, max(route, step), polys)
            if t < np.inf:
                clear[i] = False
                row[i, 3], row[i, 4], row[i, 5] = t, ex, ey
    w, h = p[I.map_width], p[I.map_height]
    for i in range(n_e):
        if not want[i]:
            continue
        x, y, ux, uy = pos[i, 0], pos[i, 1], row[i, 0], row[i, 1]
        if clear[i]:
            edge_dir[i] = 0
            edge_wait[i] = 0
            mx, my, length = ux, uy, min(step, row[i, 2])
        else:
            ex, ey = row[i, 4], row[i, 5]
            if edge_dir[i] == 0:
                cx = x + ux * row[i, 3]
                cy = y + uy * row[i, 3]
                side = edge_side(cx, cy, ex, ey, pos[:n_e], clear, i)
                if side == 0:
                    edge_wait[i] += 1
                    if edge_wait[i] <= p[I.edge_tie_wait]:
                        row[i, 6], row[i, 7] = x, y  # waits: no move
                        continue
                    side = tie_break(ex, ey, ux, uy)
                edge_dir[i] = side
                edge_wait[i] = 0
            mx, my, length = edge_dir[i] * ex, edge_dir[i] * ey, step
        nx, ny = x + mx * length, y + my * length
        if mountains:
            nx, ny = push_out(nx, ny, polys)
        row[i, 6], row[i, 7] = on_map(nx, ny, w, h)
    cost = p[I.explorer_move_cost]
    for i in range(n_e):  # the moves, all at once (simultaneous), each paid unless bodies
        if not want[i]:
            continue
        x, y, nx, ny = pos[i, 0], pos[i, 1], row[i, 6], row[i, 7]
        if pay:
            length, frac, new_e, spent = _commit(x, y, nx, ny, energy[i], cost, step)
            if length <= 1e-12:
                continue
            counters[C_E_ENERGY] += spent
            energy[i] = new_e
            moves[i] += frac
            counters[C_E_MOVES] += frac
        elif not _moved(x, y, nx, ny):
            continue
        turn[i, 0], turn[i, 1], turned[i] = nx - x, ny - y, True
        pos[i, 0], pos[i, 1] = nx, ny


@compiled(inline="always")
def _commit(x, y, nx, ny, energy, cost, step):  # type: ignore[no-untyped-def]
    """A move from ``(x, y)`` to ``(nx, ny)``: its length (none at most 1e-12), its
    fraction of a ``step_length``, the energy left after paying ``cost`` per step (floored
    at 0) and the energy spent. The caller moves the agent and, unless bodies are on
    (their tick's net displacement is paid after the separation, :func:`pay_moves`), pays.
    (Helpers of scalars only: as a call given the six arrays, a move cost about 40 ns
    more.)"""
    length = math.hypot(nx - x, ny - y)
    frac = length / step
    new_e = max(0.0, energy - cost * frac)
    return length, frac, new_e, energy - new_e


@compiled(inline="always")
def _moved(x, y, nx, ny):  # type: ignore[no-untyped-def]
    """Whether a move from ``(x, y)`` to ``(nx, ny)`` is longer than 1e-12, as
    :func:`_commit`'s length says, with no ``hypot`` unless both legs are that small (a
    hypotenuse is never shorter than either leg)."""
    dx, dy = nx - x, ny - y
    if abs(dx) > 1e-12 or abs(dy) > 1e-12:
        return True
    return math.hypot(dx, dy) > 1e-12


@compiled
def set_headings(heading, turn, turned):  # type: ignore[no-untyped-def]
    """Every agent that moved since the last call faces its last move: ``heading =
    atan2(dy, dx)`` of ``turn``, ``turned`` cleared. Only the last move of a run of ticks
    is seen from outside the loop (the rules never read a heading), so the loop calls this
    when it returns: the same floats as after every move, without an ``atan2`` a move
    (about 25 ns)."""
    for k in range(heading.shape[0]):
        if turned[k]:
            heading[k] = math.atan2(turn[k, 1], turn[k, 0])
            turned[k] = False


@compiled
def move_aliens(pos, turn, turned, energy, alive, target, moves, counters, p, polys, post, n_e):  # type: ignore[no-untyped-def]
    """Aliens close in on their target to ``alien_stand_off * alien_reach``; else stay.
    Guarding aliens (``alien_guard``, explore_v2) never leave the disc of radius
    ``alien_leash`` around their post, and one without a target walks back to its post.
    A mover's displacement goes to ``turn`` (``turned`` set), as for explorers."""
    n = pos.shape[0]
    step = p[I.step_length]
    pay = p[I.bodies] <= 0
    stop = p[I.alien_stand_off] * p[I.alien_reach]
    guard = p[I.alien_guard] > 0
    leash, cost = p[I.alien_leash], p[I.alien_move_cost]
    mountains = polys.shape[0] > 0
    w, h = p[I.map_width], p[I.map_height]
    for j in range(n_e, n):
        t = target[j]
        if not alive[j] or energy[j] <= 0.0:
            continue
        x, y = pos[j, 0], pos[j, 1]
        has = t >= 0 and alive[t]
        tx, ty = (pos[t, 0], pos[t, 1]) if has else (x, y)
        if guard:
            gx, gy = _guarded_point(x, y, tx, ty, has, post[j - n_e, 0], post[j - n_e, 1],
                                    step, stop, leash)  # fmt: skip
            if gx == x and gy == y:
                continue  # at its post (or held by its leash): no move, no hypot
            ux, uy, d = _unit(gx - x, gy - y)
            if d <= 1e-9:
                continue
            length = min(step, d)
        else:
            if not has:
                continue
            ux, uy, d = _unit(tx - x, ty - y)
            if d <= stop:
                continue
            length = min(step, d - stop)
        nx, ny = x + ux * length, y + uy * length
        if mountains:
            nx, ny = push_out(nx, ny, polys)
        nx, ny = on_map(nx, ny, w, h)
        if pay:
            length, frac, new_e, spent = _commit(x, y, nx, ny, energy[j], cost, step)
            if length <= 1e-12:
                continue
            counters[C_A_ENERGY] += spent
            energy[j] = new_e
            moves[j] += frac
            counters[C_A_MOVES] += frac
        elif not _moved(x, y, nx, ny):
            continue
        turn[j, 0], turn[j, 1], turned[j] = nx - x, ny - y, True
        pos[j, 0], pos[j, 1] = nx, ny


@compiled(inline="always")
def _guarded_point(x, y, tx, ty, has, hx, hy, step, stop, leash):  # type: ignore[no-untyped-def]
    """Where a guarding alien at ``(x, y)`` heads this tick: one step towards its living
    target ``(tx, ty)`` (``has``; to ``stop`` from it) but never beyond ``leash`` from its
    post ``(hx, hy)``, or its post when it has no living target (``docs/explore-domain.md``,
    "The rules of explore_v2")."""
    if not has:
        return hx, hy
    ux, uy, d = _unit(tx - x, ty - y)
    if d <= stop:
        qx, qy = x, y
    else:
        length = min(step, d - stop)
        qx, qy = x + ux * length, y + uy * length
    vx, vy, r = _unit(qx - hx, qy - hy)
    if r > leash:
        qx, qy = hx + vx * leash, hy + vy * leash
    return qx, qy


@compiled
def pay_moves(start, pos, energy, moves, counters, p, n_e):  # type: ignore[no-untyped-def]
    """With bodies: every agent pays ``move_cost`` per ``step_length`` of its net
    displacement this tick (its own move, then the pushes of the crowd), energy floored
    at 0; jostling in place costs nothing."""
    step = p[I.step_length]
    cost_e, cost_a = p[I.explorer_move_cost], p[I.alien_move_cost]
    for k in range(pos.shape[0]):
        if energy[k] <= 0.0 or (pos[k, 0] == start[k, 0] and pos[k, 1] == start[k, 1]):
            continue  # (standing still: a length of 0, without its hypot)
        cost = cost_e if k < n_e else cost_a
        length, frac, new_e, spent = _commit(start[k, 0], start[k, 1], pos[k, 0], pos[k, 1],
                                             energy[k], cost, step)  # fmt: skip
        if length <= 1e-12:
            continue
        counters[C_E_ENERGY if k < n_e else C_A_ENERGY] += spent
        energy[k] = new_e
        moves[k] += frac
        counters[C_E_MOVES if k < n_e else C_A_MOVES] += frac
