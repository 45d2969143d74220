"""Compiled helpers of the PettingZoo env: actions to orders, observations, state.

Pure functions over the simulator's state arrays (numba ``@compiled``); the
layouts are the constants of :mod:`env_spaces` and ``docs/env.md``. Nothing here changes
the world: orders go through ``Simulator.apply_*_orders``.
"""

from __future__ import annotations

import numpy as np

from gutree._jit import compiled
from gutree.domain.explore.codes import (
    ADVANCE,
    ATTACK,
    DEFEND,
    DEPENDENT,
    INDEPENDENT,
    PATROL,
    RETREAT,
)

# the parameter vector of the env kernels
Q_W, Q_H, Q_TX, Q_TY, Q_E_SENSE, Q_A_SENSE, Q_HP0, Q_E0 = 0, 1, 2, 3, 4, 5, 6, 7
N_Q = 8


@compiled
def _best(key: float, best_key: float, best: int, j: int) -> tuple[float, int]:
    if key < best_key:
        return key, j
    return best_key, best


@compiled
def _rule_key(rule: int, d2: float, energy: float, hp: float) -> float:
    # attack ability t = gamma * e is monotone in energy (one gamma a side)
    if rule == 0:
        return d2
    if rule == 1:
        return energy
    if rule == 2:
        return -energy
    return hp


@compiled
def perceived_by_team(pos, alive, n_e, sense2):  # type: ignore[no-untyped-def]
    """``(n_a,)``: living aliens within sensing range of some living explorer."""
    n = pos.shape[0]
    out = np.zeros(n - n_e, dtype=np.bool_)
    for j in range(n_e, n):
        if not alive[j]:
            continue
        for i in range(n_e):
            if alive[i]:
                d2 = (pos[i, 0] - pos[j, 0]) ** 2 + (pos[i, 1] - pos[j, 1]) ** 2
                if d2 <= sense2:
                    out[j - n_e] = True
                    break
    return out


@compiled
def explorer_orders(  # type: ignore[no-untyped-def]
    actions, pos, energy, hp, alive, n_e, sense2, team, formation, target, group, move,
):  # fmt: skip
    """Fill the explorers' order arrays from their actions.

    Returns 1 if an order changed, 0 if none did, -1 if an action is outside [0, 9].

    Attack / Defend members are groups 1 / 2 (advance and retreat: group 0); a member's
    target is the alien its rule ranks first among the aliens it perceives (own sensing
    range, or the team's shared perception), ties to the lower index; -1 if none.
    """
    n = pos.shape[0]
    seen = perceived_by_team(pos, alive, n_e, sense2) if team else np.zeros(0, np.bool_)
    for i in range(n_e):
        if actions[i] < 0 or actions[i] > 9:
            return -1
    changed = 0
    for i in range(n_e):
        a = actions[i]
        f, t, g, m = PATROL, -1, 0, ADVANCE
        if alive[i] and a == 9:
            m = RETREAT
        elif alive[i] and 1 <= a <= 8:
            f = ATTACK if a <= 4 else DEFEND
            g = 1 if a <= 4 else 2
            rule = (a - 1) % 4
            best_key = np.inf
            for j in range(n_e, n):
                if not alive[j]:
                    continue
                d2 = (pos[i, 0] - pos[j, 0]) ** 2 + (pos[i, 1] - pos[j, 1]) ** 2
                if (seen[j - n_e]) if team else (d2 <= sense2):
                    best_key, t = _best(_rule_key(rule, d2, energy[j], hp[j]), best_key, t,
                                        j - n_e)  # fmt: skip
        if formation[i] != f or target[i] != t or group[i] != g or move[i] != m:
            changed = 1
        formation[i], target[i], group[i], move[i] = f, t, g, m
    return changed


@compiled
def alien_orders(actions, pos, energy, hp, alive, n_e, sense2, cur_target, target, mode):  # type: ignore[no-untyped-def]
    """Fill the aliens' order arrays (local indices) from their actions.

    Hold: no target. Rules 1-4: the explorer within the alien's sensing range ranked
    first. Dependent: the most common current target among the aliens within its sensing
    range, if it perceives that explorer (ties: lower index), else its nearest explorer.
    Returns 1 if an order changed, 0 if none did, -1 if an action is outside [0, 5].
    """
    n = pos.shape[0]
    for k in range(n - n_e):
        if actions[n_e + k] < 0 or actions[n_e + k] > 5:
            return -1
    changed = 0
    counts = np.zeros(n_e, dtype=np.int64)
    for j in range(n_e, n):
        k = j - n_e
        a = actions[j]
        t0, m0 = target[k], mode[k]
        target[k], mode[k] = -1, INDEPENDENT
        if not alive[j] or a == 0:
            changed |= t0 != -1 or m0 != INDEPENDENT
            continue
        rule = 0 if a == 5 else a - 1
        best_key = np.inf
        t = -1
        for i in range(n_e):
            if not alive[i]:
                continue
            d2 = (pos[i, 0] - pos[j, 0]) ** 2 + (pos[i, 1] - pos[j, 1]) ** 2
            if d2 <= sense2:
                best_key, t = _best(_rule_key(rule, d2, energy[i], hp[i]), best_key, t, i)
        if a == 5:
            mode[k] = DEPENDENT
            counts[:] = 0
            for o in range(n_e, n):
                c = cur_target[o]
                if o == j or not alive[o] or c < 0 or not alive[c]:
                    continue
                if (pos[o, 0] - pos[j, 0]) ** 2 + (pos[o, 1] - pos[j, 1]) ** 2 > sense2:
                    continue
                if (pos[c, 0] - pos[j, 0]) ** 2 + (pos[c, 1] - pos[j, 1]) ** 2 <= sense2:
                    counts[c] += 1
            top = int(np.argmax(counts))
            if counts[top] > 0:
                t = top
        target[k] = t
        changed |= t0 != t or m0 != mode[k]
    return changed


@compiled
def build_obs(  # type: ignore[no-untyped-def]
    out, agents, pos, hp, energy, alive, formation, move, target, n_e, q, time_frac, k_a,
    k_e, team,
):  # fmt: skip
    """Write one observation row per entry of ``agents`` (global indices) into ``out``."""
    n = pos.shape[0]
    out[:] = 0.0
    seen = perceived_by_team(pos, alive, n_e, q[Q_E_SENSE] ** 2) if team else np.zeros(0, np.bool_)
    d2s = np.empty(n)
    idx = np.empty(n, dtype=np.int64)
    for r in range(agents.shape[0]):
        g = agents[r]
        if not alive[g]:
            continue
        side = 0 if g < n_e else 1
        rng = q[Q_E_SENSE] if side == 0 else q[Q_A_SENSE]
        row = out[r]
        row[0], row[1] = pos[g, 0] / q[Q_W], pos[g, 1] / q[Q_H]
        row[2], row[3] = hp[g] / q[Q_HP0], energy[g] / q[Q_E0]
        row[4] = (q[Q_TX] - pos[g, 0]) / q[Q_W]
        row[5] = (q[Q_TY] - pos[g, 1]) / q[Q_H]
        if side == 0:
            f = formation[g]
            row[6], row[7], row[8] = f == PATROL, f == ATTACK, f == DEFEND
            row[9] = move[g] == RETREAT
        t = target[g]
        tg = -1 if t < 0 else (t + n_e if side == 0 else t)
        row[10] = tg >= 0 and alive[tg]
        row[11] = time_frac
        row[12] = side
        base = 13
        for block in range(2):
            k = k_a if block == 0 else k_e
            width = 5 if block == 0 else 6
            m = 0  # top-k by insertion (k is small): d2s / idx sorted ascending
            for o in range(n):
                if o == g or not alive[o] or ((o < n_e) == (side == 0)) != (block == 0):
                    continue
                d2 = (pos[o, 0] - pos[g, 0]) ** 2 + (pos[o, 1] - pos[g, 1]) ** 2
                if d2 > rng * rng and not (block == 1 and team and side == 0 and seen[o - n_e]):
                    continue
                if m == k and (k == 0 or d2 >= d2s[k - 1]):
                    continue
                p_ = min(m, k - 1)
                while p_ > 0 and d2s[p_ - 1] > d2:
                    d2s[p_], idx[p_] = d2s[p_ - 1], idx[p_ - 1]
                    p_ -= 1
                d2s[p_], idx[p_] = d2, o
                m = min(m + 1, k)
            for r_ in range(m):
                o = idx[r_]
                c = base + r_ * width
                row[c] = 1.0
                row[c + 1] = (pos[o, 0] - pos[g, 0]) / rng
                row[c + 2] = (pos[o, 1] - pos[g, 1]) / rng
                row[c + 3] = hp[o] / q[Q_HP0]
                row[c + 4] = energy[o] / q[Q_E0]
                if block == 1:
                    row[c + 5] = o == tg
            base += k * width


@compiled
def step_report(  # type: ignore[no-untyped-def]
    live, hp0, en0, alive0, hp, energy, alive, n_e, w, outcome, end, cut, reward, term, trunc,
):  # fmt: skip
    """Per living agent: reward, terminated, truncated (see ``docs/env.md``).

    ``w`` = (hp weight / initial HP, energy weight / initial energy, kill reward, win
    reward); ``outcome`` = 1 explorers won, -1 explorers lost, 0 not over. Returns the
    number of agents still in play.
    """
    n = hp.shape[0]
    kills_e = 0  # explorers killed this step
    kills_a = 0
    for g in range(n):
        if alive0[g] and not alive[g]:
            if g < n_e:
                kills_e += 1
            else:
                kills_a += 1
    keep = 0
    for r in range(live.shape[0]):
        g = live[r]
        x = -w[0] * (hp0[g] - hp[g]) - w[1] * (en0[g] - energy[g])
        if g < n_e:
            x += w[2] * kills_a + (w[3] if outcome > 0 else 0.0)
        else:
            x += w[2] * kills_e + (w[3] if outcome < 0 else 0.0)
        reward[r] = x
        term[r] = end or not alive[g]
        trunc[r] = cut and not term[r]
        if not (term[r] or trunc[r]):
            keep += 1
    return keep


@compiled
def build_state(out, pos, hp, energy, alive, formation, move, n_e, q, time_frac):  # type: ignore[no-untyped-def]
    """The centralised state: 8 values an agent (``STATE_FIELDS``) then the time."""
    n = pos.shape[0]
    for g in range(n):
        c = 8 * g
        out[c] = pos[g, 0] / q[Q_W]
        out[c + 1] = pos[g, 1] / q[Q_H]
        out[c + 2] = hp[g] / q[Q_HP0]
        out[c + 3] = energy[g] / q[Q_E0]
        out[c + 4] = alive[g]
        live_e = g < n_e and alive[g]
        out[c + 5] = live_e and formation[g] == ATTACK
        out[c + 6] = live_e and formation[g] == DEFEND
        out[c + 7] = live_e and move[g] == RETREAT
    out[8 * n] = time_frac


__all__ = [
    "alien_orders",
    "build_obs",
    "build_state",
    "explorer_orders",
    "perceived_by_team",
    "step_report",
]
