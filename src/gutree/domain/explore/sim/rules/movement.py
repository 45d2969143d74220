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
from gutree.domain.explore.sim.rules.edge import edge_side, push_out, ray_hit, tie_break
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
    """Members, slots and centroid of every formation unit, counting only explorers that
    can still move (alive, energy left, in a unit): a stalled member neither holds a slot
    nor drags the centre, so the others never wait for it."""
    cnt = np.zeros(max(n_e, 1), dtype=np.int64)
    cen = np.zeros((max(n_e, 1), 2))
    for i in range(n_e):
        u = unit[i]
        if alive[i] and energy[i] > 0.0 and u >= 0:
            slot[i] = cnt[u]
            cnt[u] += 1
            cen[u, 0] += pos[i, 0]
            cen[u, 1] += pos[i, 1]
    for u in range(cnt.shape[0]):
        if cnt[u] > 0:
            cen[u, 0] /= cnt[u]
            cen[u, 1] /= cnt[u]
    return cnt, cen


@compiled
def _mean_offset(formation: int, n: int, spacing: float, arm: int) -> tuple[float, float]:
    mx = 0.0
    my = 0.0
    for s in range(n):
        ox, oy = slot_offset(formation, s, n, spacing, arm)
        mx += ox
        my += oy
    return mx / max(n, 1), my / max(n, 1)


@compiled(inline="always")
def _unit_frame(mean, g, formation, n, spacing, arm, cx, cy, tx, ty):  # type: ignore[no-untyped-def]
    """:func:`_mean_offset` of unit ``g`` and the unit direction from its centroid
    ``(cx, cy)`` to the treasure ``(tx, ty)``, computed once a tick per unit and formation
    (``mean[g] = (formation, mx, my, fx, fy)``, formation -1 when not yet computed): the
    same floats as computing them for every member, without the cost of the unit's size
    (the direction's ``hypot`` was a fifth of an explorer's move)."""
    if mean[g, 0] != formation:
        mean[g, 1], mean[g, 2] = _mean_offset(formation, n, spacing, arm)
        fx, fy, d = _unit(tx - cx, ty - cy)
        if d == 0.0:
            fx, fy = 1.0, 0.0
        mean[g, 3], mean[g, 4] = fx, fy
        mean[g, 0] = formation
    return mean[g, 1], mean[g, 2], mean[g, 3], mean[g, 4]


@compiled(inline="always")
def _desired(i, pos, alive, unit, target, formation, slot, move, cnt, cen, p, n_e, free, mean):  # type: ignore[no-untyped-def]
    """Point explorer i heads for and the route length checked for mountains; ``free``:
    the team has disengaged (every moving explorer heads for the treasure); ``mean``:
    the units' mean slot offsets and directions (:func:`_unit_frame`)."""
    if move[i] == HOLD:
        return pos[i, 0], pos[i, 1], 0.0
    if move[i] == RETREAT and not free:
        return p[I.start_x], p[I.start_y], p[I.explorer_sensing_range]
    g = unit[i]
    if g < 0 and free:
        return p[I.treasure_x], p[I.treasure_y], p[I.explorer_sensing_range]
    if g < 0:
        return pos[i, 0], pos[i, 1], 0.0
    sp = p[I.formation_spacing]
    arm = int(p[I.patrol_arm])
    ox, oy = slot_offset(formation[i], slot[i], cnt[g], sp, arm)
    t = target[i]
    if t >= 0 and alive[t + n_e] and not free:
        tx, ty = pos[t + n_e, 0], pos[t + n_e, 1]
        if formation[i] == DEFEND and p[I.defend_away] > 0:
            return _defend_away(i, pos, formation, slot, cnt, cen, p, g, tx, ty, mean)
        if (tx - pos[i, 0]) ** 2 + (ty - pos[i, 1]) ** 2 <= p[I.explorer_reach] ** 2:
            return pos[i, 0], pos[i, 1], 0.0
        if formation[i] == ATTACK and p[I.attack_band] > 0:
            return _band_point(i, pos, p, tx, ty, cen[g, 0], cen[g, 1])
        fx, fy, d = _unit(tx - cen[g, 0], ty - cen[g, 1])
        if d == 0.0:
            fx, fy, d = _unit(tx - pos[i, 0], ty - pos[i, 1])
        if d == 0.0:
            fx, fy = 1.0, 0.0
        stand = p[I.formation_stand_off] * p[I.explorer_reach]
        dx = tx - fx * stand + ox * fx - oy * fy
        dy = ty - fy * stand + ox * fy + oy * fx
        vx, vy, r = _unit(dx - tx, dy - ty)
        rmax = p[I.slot_reach] * p[I.explorer_reach]
        rmin = p[I.explorer_body_radius] + p[I.alien_body_radius]
        if r == 0.0:
            vx, vy = -fx, -fy
        if r > rmax:
            r = rmax
        if r < rmin:
            r = rmin
        dx = tx + vx * r
        dy = ty + vy * r
        route = math.hypot(dx - pos[i, 0], dy - pos[i, 1])
        return dx, dy, min(p[I.explorer_sensing_range], route)
    mx, my, fx, fy = _unit_frame(mean, g, formation[i], cnt[g], sp, arm, cen[g, 0], cen[g, 1],
                                p[I.treasure_x], p[I.treasure_y])  # fmt: skip
    ox -= mx
    oy -= my
    dx = cen[g, 0] + ox * fx - oy * fy + fx * sp
    dy = cen[g, 1] + ox * fy + oy * fx + fy * sp
    return dx, dy, p[I.explorer_sensing_range]


@compiled(inline="always")
def _band_point(i, pos, p, tx, ty, cx, cy):  # type: ignore[no-untyped-def]
    """Attack toward, as a band (``attack_band``, explore_v2): an attacking explorer out of
    reach of its target closes in along the line from the target to itself, to
    ``slot_reach * explorer_reach`` from it; the unit's members arrive side by side on
    the near side, the bodies keeping them apart, and none waits in a rear slot."""
    vx, vy, r = _unit(pos[i, 0] - tx, pos[i, 1] - ty)
    if r == 0.0:
        vx, vy, r = _unit(cx - tx, cy - ty)
    if r == 0.0:
        vx, vy = -1.0, 0.0
    stand = max(
        p[I.slot_reach] * p[I.explorer_reach], p[I.explorer_body_radius] + p[I.alien_body_radius]
    )
    dx, dy = tx + vx * stand, ty + vy * stand
    route = math.hypot(dx - pos[i, 0], dy - pos[i, 1])
    return dx, dy, min(p[I.explorer_sensing_range], route)


@compiled(inline="always")
def _defend_away(i, pos, formation, slot, cnt, cen, p, g, ax, ay, mean):  # type: ignore[no-untyped-def]
    """Defend away (``defend_away``, explore_v2): a defending unit keeps its polygon and
    moves straight away from the alien it defends against (its target) until the whole
    polygon is out of that alien's reach (``alien_reach``), then heads for the treasure
    again, sliding along the edge of the alien's reach (its tangent) while the treasure
    lies behind the alien."""
    sp = p[I.formation_spacing]
    arm = int(p[I.patrol_arm])
    n = cnt[g]
    cx, cy = cen[g, 0], cen[g, 1]
    mx, my, fx, fy = _unit_frame(mean, g, formation[i], n, sp, arm, cx, cy,
                                p[I.treasure_x], p[I.treasure_y])  # fmt: skip
    radius = 0.0
    if n == 2:
        radius = 0.5 * sp
    elif n > 2:
        radius = sp / (2.0 * math.sin(math.pi / n))
    safe = p[I.alien_reach] + radius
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
    ox, oy = slot_offset(formation[i], slot[i], n, sp, arm)
    ox -= mx
    oy -= my
    dx = cx + ox * fx - oy * fy + fx * sp
    dy = cy + ox * fy + oy * fx + fy * sp
    return dx, dy, p[I.explorer_sensing_range]


@compiled
def move_explorers(  # type: ignore[no-untyped-def]
    pos, heading, energy, alive, unit, target, formation, slot, move, edge_dir, edge_wait,
    moves, counters, p, polys, n_e,
):  # fmt: skip
    """Move every living explorer with energy one tick (Adapting The Edge included)."""
    cnt, cen = _group_stats(pos, alive, energy, unit, slot, n_e)
    step = p[I.step_length]
    pay = p[I.bodies] <= 0  # with bodies the net displacement is paid after separation
    free = counters[C_DISENGAGED] > 0
    want = np.zeros(n_e, dtype=np.bool_)
    clear = np.zeros(n_e, dtype=np.bool_)
    u = np.zeros((n_e, 2))
    dist = np.zeros(n_e)
    hit = np.full((n_e, 3), np.inf)
    mean = np.full((max(n_e, 1), 5), -1.0)
    for i in range(n_e):
        if not alive[i]:
            continue
        clear[i] = True
        if energy[i] <= 0.0:
            continue
        dx, dy, route = _desired(i, pos, alive, unit, target, formation, slot, move, cnt,
                                 cen, p, n_e, free, mean)  # fmt: skip
        ux, uy, d = _unit(dx - pos[i, 0], dy - pos[i, 1])
        if d < 1e-9:
            continue
        want[i] = True
        u[i, 0], u[i, 1], dist[i] = ux, uy, d
        if polys.shape[0] > 0 and route > 0.0:
            t, ex, ey = ray_hit(pos[i, 0], pos[i, 1], ux, uy, max(route, step), polys)
            if t < np.inf:
                clear[i] = False
                hit[i, 0], hit[i, 1], hit[i, 2] = t, ex, ey
    new = pos[:n_e].copy()
    for i in range(n_e):
        if not want[i]:
            continue
        if clear[i]:
            edge_dir[i] = 0
            edge_wait[i] = 0
            mx, my, length = u[i, 0], u[i, 1], min(step, dist[i])
        else:
            ex, ey = hit[i, 1], hit[i, 2]
            if edge_dir[i] == 0:
                cx = pos[i, 0] + u[i, 0] * hit[i, 0]
                cy = pos[i, 1] + u[i, 1] * hit[i, 0]
                side = edge_side(cx, cy, ex, ey, pos[:n_e], clear, i)
                if side == 0:
                    edge_wait[i] += 1
                    if edge_wait[i] <= p[I.edge_tie_wait]:
                        continue
                    side = tie_break(ex, ey, u[i, 0], u[i, 1])
                edge_dir[i] = side
                edge_wait[i] = 0
            mx, my, length = edge_dir[i] * ex, edge_dir[i] * ey, step
        nx, ny = push_out(pos[i, 0] + mx * length, pos[i, 1] + my * length, polys)
        new[i, 0] = min(max(nx, 0.0), p[I.map_width])
        new[i, 1] = min(max(ny, 0.0), p[I.map_height])
    for i in range(n_e):
        if want[i]:
            _commit(i, new[i, 0], new[i, 1], pos, heading, energy, moves, counters, step,
                    p[I.explorer_move_cost], C_E_ENERGY, C_E_MOVES, pay)  # fmt: skip


@compiled
def _commit(i, nx, ny, pos, heading, energy, moves, counters, step, cost, c_energy, c_moves, pay):  # type: ignore[no-untyped-def]
    """Move agent i to (nx, ny), and pay for it if ``pay``; with bodies the tick's net
    displacement is paid after the bodies are separated instead (:func:`pay_moves`)."""
    dx = nx - pos[i, 0]
    dy = ny - pos[i, 1]
    length = math.hypot(dx, dy)
    if length <= 1e-12:
        return
    if not pay:
        heading[i] = math.atan2(dy, dx)
        pos[i, 0] = nx
        pos[i, 1] = ny
        return
    frac = length / step
    new_e = max(0.0, energy[i] - cost * frac)
    counters[c_energy] += energy[i] - new_e
    energy[i] = new_e
    moves[i] += frac
    counters[c_moves] += frac
    heading[i] = math.atan2(dy, dx)
    pos[i, 0] = nx
    pos[i, 1] = ny


@compiled
def move_aliens(pos, heading, energy, alive, target, moves, counters, p, polys, post, n_e):  # type: ignore[no-untyped-def]
    """Aliens close in on their target to ``alien_stand_off * alien_reach``; else stay.
    Guarding aliens (``alien_guard``, explore_v2) never leave the disc of radius
    ``alien_leash`` around their post, and one without a target walks back to its post."""
    n = pos.shape[0]
    step = p[I.step_length]
    pay = p[I.bodies] <= 0
    stop = p[I.alien_stand_off] * p[I.alien_reach]
    guard = p[I.alien_guard] > 0
    for j in range(n_e, n):
        t = target[j]
        if not alive[j] or energy[j] <= 0.0:
            continue
        if guard:
            gx, gy = _guarded_point(j, t, pos, alive, post, step, stop, p[I.alien_leash], n_e)
            ux, uy, d = _unit(gx - pos[j, 0], gy - pos[j, 1])
            if d <= 1e-9:
                continue
            length = min(step, d)
        else:
            if t < 0 or not alive[t]:
                continue
            ux, uy, d = _unit(pos[t, 0] - pos[j, 0], pos[t, 1] - pos[j, 1])
            if d <= stop:
                continue
            length = min(step, d - stop)
        nx, ny = push_out(pos[j, 0] + ux * length, pos[j, 1] + uy * length, polys)
        nx = min(max(nx, 0.0), p[I.map_width])
        ny = min(max(ny, 0.0), p[I.map_height])
        _commit(j, nx, ny, pos, heading, energy, moves, counters, step,
                p[I.alien_move_cost], C_A_ENERGY, C_A_MOVES, pay)  # fmt: skip


@compiled(inline="always")
def _guarded_point(j, t, pos, alive, post, step, stop, leash, n_e):  # type: ignore[no-untyped-def]
    """Where guarding alien j heads this tick: one step towards its living target (to
    ``stop`` from it) but never beyond ``leash`` from its post, or its post when it has
    no living target (``docs/explore-domain.md``, "The rules of explore_v2")."""
    hx, hy = post[j - n_e, 0], post[j - n_e, 1]
    if t < 0 or not alive[t]:
        return hx, hy
    ux, uy, d = _unit(pos[t, 0] - pos[j, 0], pos[t, 1] - pos[j, 1])
    if d <= stop:
        qx, qy = pos[j, 0], pos[j, 1]
    else:
        length = min(step, d - stop)
        qx, qy = pos[j, 0] + ux * length, pos[j, 1] + uy * length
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
    for k in range(pos.shape[0]):
        length = math.hypot(pos[k, 0] - start[k, 0], pos[k, 1] - start[k, 1])
        if length <= 1e-12 or energy[k] <= 0.0:
            continue
        frac = length / step
        cost = p[I.explorer_move_cost] if k < n_e else p[I.alien_move_cost]
        new_e = max(0.0, energy[k] - cost * frac)
        counters[C_E_ENERGY if k < n_e else C_A_ENERGY] += energy[k] - new_e
        energy[k] = new_e
        moves[k] += frac
        counters[C_E_MOVES if k < n_e else C_A_MOVES] += frac
