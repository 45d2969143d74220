"""Compiled helpers of the PettingZoo env: actions to orders, observations, state, rewards.

Pure functions over the simulator's state arrays (numba ``@compiled``); the layouts are
the constants of :mod:`.spaces` and ``docs/env.md``. Nothing here changes the world:
orders go through ``Simulator.apply_*_orders``.

Defined elsewhere, once, and called here: perception (who perceives whom:
:func:`~gutree.domain.explore.sim.perception.perceived_by_team`,
:func:`~gutree.domain.explore.sim.perception.in_range` and its metric
:func:`~gutree.domain.explore.sim.perception.dist2`) and target ranking
(:func:`~gutree.domain.explore.targeting.rule_key` and
:func:`~gutree.domain.explore.targeting.pick`). Keys the env passes to the ranking: the
squared distance from the one seeker (the distance the range test computed), and the
energy for the attack ability (``t = gamma * e`` with one ``gamma`` a side: the same
order, the ties exact). The candidates of every range query come from a uniform grid
(:mod:`~gutree.domain.explore.sim.grid`) in index order, so rankings, ties and top-k
lists are those of the loop over every agent.

The config values the kernels read reach them as one float vector whose places are
named once, in the parameter registry (a record listing the vector ``"env"``):
:data:`EnvParams` lists them (config field names), :data:`Q` their places
(``q[Q.map_width]``; numba folds it to a constant), :func:`pack_env_params` fills it.
The reward weights likewise (:class:`RewardWeights`, :data:`RW`).
"""

from __future__ import annotations

import math
from typing import NamedTuple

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
    FloatArray,
)
from gutree.domain.explore.config import ExploreConfig
from gutree.domain.explore.env.spaces import (
    A_ADVANCE,
    A_ATTACK,
    A_DEFEND,
    A_DEPENDENT,
    A_HOLD,
    A_RETREAT,
    A_TARGET,
    N_ALIEN_ACTIONS,
    N_ALLY,
    N_ENEMY,
    N_EXPLORER_ACTIONS,
    N_OWN,
    N_RULES,
    N_STATE,
    OTHER,
    OWN,
    STATE,
    EnvConfig,
)
from gutree.domain.explore.registry.fields import EnvParams, Q
from gutree.domain.explore.sim.grid import build, gather, one_cell, scratch
from gutree.domain.explore.sim.params import pack_params
from gutree.domain.explore.sim.perception import dist2, in_range, perceived_by_team
from gutree.domain.explore.targeting import NEAREST, pick, rule_key


class RewardWeights(NamedTuple):
    """The reward's weights (``docs/env.md``), in the order of their vector."""

    #: ``hp_cost / initial_hp``
    hp: float
    #: ``energy_cost / initial_energy``
    energy: float
    kill: float
    win: float


#: Index of each :class:`RewardWeights` field in its vector.
RW = RewardWeights(*range(len(RewardWeights._fields)))


def pack_env_params(world: ExploreConfig) -> FloatArray:
    """The config's :data:`EnvParams` fields as the kernels' float vector (the simulator's
    packer, on the env's slots)."""
    return pack_params(world, EnvParams._fields)


def pack_reward_weights(cfg: EnvConfig, world: ExploreConfig) -> FloatArray:
    """The reward's :class:`RewardWeights` as a float vector."""
    weights = RewardWeights(hp=cfg.hp_cost / world.initial_hp,
                            energy=cfg.energy_cost / world.initial_energy,
                            kill=cfg.kill_reward, win=cfg.win_reward)  # fmt: skip
    return np.array(weights, dtype=np.float64)


# ---------------------------------------------------------------------------- orders
@compiled
def explorer_target(i, rule, pos, energy, hp, alive, n_e, sense2, team, seen, cand, m):  # type: ignore[no-untyped-def]
    """The alien (local index) that explorer ``i``'s rule ranks first among the aliens
    it perceives (own sensing range, or the team's shared perception ``seen``), ties to
    the lower index; -1 if none. ``cand[:m]``: the candidate aliens (global indices,
    ascending; :func:`_candidates`)."""
    best_key, t = np.inf, -1
    for q in range(m):
        j = cand[q]
        if not alive[j]:
            continue
        d2 = dist2(pos[i, 0], pos[i, 1], pos[j, 0], pos[j, 1])
        if seen[j - n_e] if team else d2 <= sense2:  # (own range: in_range's test)
            best_key, t = pick(rule_key(rule, d2, energy[j], hp[j]), best_key, t, j - n_e)
    return t


@compiled
def explorer_orders(  # type: ignore[no-untyped-def]
    actions, pos, energy, hp, alive, n_e, sense2, team, formation, target, group, move,
):  # fmt: skip
    """Fill the explorers' order arrays from their actions.

    Returns 1 if an order changed, 0 if none did, -1 if an action is outside the table.
    Attack / Defend members are groups 1 / 2 (advance and retreat: group 0), their
    target :func:`explorer_target` under the action's rule; a dead explorer patrols.
    """
    seen = perceived_by_team(pos, alive, n_e, sense2) if team else np.zeros(0, np.bool_)
    for i in range(n_e):
        if actions[i] < 0 or actions[i] >= N_EXPLORER_ACTIONS:
            return -1
    reach = math.sqrt(sense2)
    aliens = build(pos, alive, n_e, pos.shape[0], reach)
    all_a, one_a = aliens[1], one_cell(aliens)  # (as in build_obs)
    work = np.empty(2 * all_a.shape[0], dtype=np.int64)  # one allocation for both
    cand, seen_list = work[: all_a.shape[0]], work[all_a.shape[0] :]
    n_seen = _seen_list(seen, n_e, seen_list) if team else 0
    changed = 0
    for i in range(n_e):
        a = actions[i]
        f, t, g, m = PATROL, -1, 0, ADVANCE
        if alive[i] and a == A_RETREAT:
            m = RETREAT
        elif alive[i] and a != A_ADVANCE:
            f, g = (ATTACK, 1) if a < A_DEFEND else (DEFEND, 2)
            rule = (a - A_ATTACK) % N_RULES
            if team:
                near = seen_list[:n_seen]
            else:
                near = all_a if one_a else gather(aliens, pos[i, 0], pos[i, 1], reach, cand)
            t = explorer_target(i, rule, pos, energy, hp, alive, n_e, sense2, team, seen, near,
                                near.shape[0])  # fmt: skip
        if formation[i] != f or target[i] != t or group[i] != g or move[i] != m:
            changed = 1
        formation[i], target[i], group[i], move[i] = f, t, g, m
    return changed


@compiled
def _seen_list(seen, n_e, out):  # type: ignore[no-untyped-def]
    """The aliens of the team's shared perception (global indices, ascending) in
    ``out``; returns how many (an explorer's candidates with team perception: every
    alien within its own range is among them)."""
    m = 0
    for k in range(seen.shape[0]):
        if seen[k]:
            out[m] = n_e + k
            m += 1
    return m


@compiled
def _union(a, na, b, nb, out):  # type: ignore[no-untyped-def]
    """The ascending union of the ascending ``a[:na]`` and ``b[:nb]`` in ``out``; returns
    its length."""
    i, k, m = 0, 0, 0
    while i < na or k < nb:
        if k >= nb or (i < na and a[i] < b[k]):
            out[m] = a[i]
            i += 1
        elif i >= na or b[k] < a[i]:
            out[m] = b[k]
            k += 1
        else:
            out[m] = a[i]
            i += 1
            k += 1
        m += 1
    return m


@compiled
def neighbours_target(j, pos, alive, n_e, sense2, cur_target, counts, cand, m):  # type: ignore[no-untyped-def]
    """Dependent alien ``j``'s target: the most common current target among the living
    aliens it perceives, if it perceives that explorer too (ties: lower index); -1 if
    none. ``counts`` is scratch of length ``n_e``; ``cand[:m]`` the candidate aliens
    (global indices, ascending, from a grid of the aliens)."""
    counts[:] = 0
    for q in range(m):
        o = cand[q]
        c = cur_target[o]
        if o == j or not alive[o] or c < 0 or not alive[c]:
            continue
        if not in_range(pos[o, 0], pos[o, 1], pos[j, 0], pos[j, 1], sense2):
            continue
        if in_range(pos[c, 0], pos[c, 1], pos[j, 0], pos[j, 1], sense2):
            counts[c] += 1
    top = int(np.argmax(counts))
    return top if counts[top] > 0 else -1


@compiled
def alien_target(j, rule, pos, energy, hp, alive, n_e, sense2, cand, m):  # type: ignore[no-untyped-def]
    """The explorer within alien ``j``'s sensing range that ``rule`` ranks first (ties:
    lower index); -1 if none. ``cand[:m]``: the candidate explorers (ascending, from a
    grid of the explorers)."""
    best_key, t = np.inf, -1
    for q in range(m):
        i = cand[q]
        if not alive[i]:
            continue
        d2 = dist2(pos[i, 0], pos[i, 1], pos[j, 0], pos[j, 1])
        if d2 <= sense2:  # (in_range's test)
            best_key, t = pick(rule_key(rule, d2, energy[i], hp[i]), best_key, t, i)
    return t


@compiled
def alien_orders(actions, pos, energy, hp, alive, n_e, sense2, cur_target, target, mode):  # type: ignore[no-untyped-def]
    """Fill the aliens' order arrays (local indices) from their actions.

    Hold (or dead): no target. Target actions: :func:`alien_target` under the action's
    rule. Dependent: :func:`neighbours_target`, else its nearest explorer. Returns 1 if
    an order changed, 0 if none did, -1 if an action is outside the table.
    """
    n = pos.shape[0]
    for k in range(n - n_e):
        if actions[n_e + k] < 0 or actions[n_e + k] >= N_ALIEN_ACTIONS:
            return -1
    changed = 0
    counts = np.zeros(n_e, dtype=np.int64)
    reach = math.sqrt(sense2)
    explorers, aliens = build(pos, alive, 0, n_e, reach), build(pos, alive, n_e, n, reach)
    near_e, near_a = scratch(explorers), scratch(aliens)
    all_e, all_a = explorers[1], aliens[1]  # (as in build_obs)
    one_e, one_a = one_cell(explorers), one_cell(aliens)
    for j in range(n_e, n):
        k = j - n_e
        a = actions[j]
        t0, m0 = target[k], mode[k]
        t, md = -1, INDEPENDENT
        if alive[j] and a != A_HOLD:
            rule = NEAREST if a == A_DEPENDENT else a - A_TARGET
            near = all_e if one_e else gather(explorers, pos[j, 0], pos[j, 1], reach, near_e)
            t = alien_target(j, rule, pos, energy, hp, alive, n_e, sense2, near, near.shape[0])
        if alive[j] and a == A_DEPENDENT:
            md = DEPENDENT
            near = all_a if one_a else gather(aliens, pos[j, 0], pos[j, 1], reach, near_a)
            top = neighbours_target(j, pos, alive, n_e, sense2, cur_target, counts, near,
                                    near.shape[0])  # fmt: skip
            t = top if top >= 0 else t
        target[k], mode[k] = t, md
        changed |= t0 != t or m0 != md
    return changed


# ---------------------------------------------------------------------- observations
@compiled
def nearest_k(g, enemies, k, pos, alive, n_e, rng, team, seen, d2s, idx, cand, n_cand):  # type: ignore[no-untyped-def]
    """The ``k`` nearest living allies (``enemies`` False) or enemies of agent ``g``
    within its sensing range ``rng`` (or, for an explorer with team perception, any
    enemy the team perceives), nearest first (ties: lower index): written to ``idx``
    (their squared distances to ``d2s``); returns how many. ``cand[:n_cand]``: the
    candidates of the wanted side (global indices, ascending: a grid query, or the
    team's perceived aliens)."""
    explorer = g < n_e
    m = 0  # top-k by insertion (k is small): d2s / idx sorted ascending
    for q in range(n_cand):
        o = cand[q]
        if o == g or not alive[o]:
            continue
        d2 = dist2(pos[o, 0], pos[o, 1], pos[g, 0], pos[g, 1])
        if d2 > rng * rng and not (enemies and team and explorer and seen[o - n_e]):
            continue
        if m == k and (k == 0 or d2 >= d2s[k - 1]):
            continue
        p_ = min(m, k - 1)
        while p_ > 0 and d2s[p_ - 1] > d2:
            d2s[p_], idx[p_] = d2s[p_ - 1], idx[p_ - 1]
            p_ -= 1
        d2s[p_], idx[p_] = d2, o
        m = min(m + 1, k)
    return m


@compiled
def others_block(row, base, g, enemies, m, idx, tg, pos, hp, energy, q, rng):  # type: ignore[no-untyped-def]
    """Write the ``m`` slots ``idx[:m]`` (``ALLY_FIELDS`` / ``ENEMY_FIELDS``) at
    ``row[base:]``."""
    width = N_ENEMY if enemies else N_ALLY
    for r in range(m):
        o = idx[r]
        c = base + r * width
        row[c + OTHER.present] = 1.0
        row[c + OTHER.dx] = (pos[o, 0] - pos[g, 0]) / rng
        row[c + OTHER.dy] = (pos[o, 1] - pos[g, 1]) / rng
        row[c + OTHER.hp] = hp[o] / q[Q.initial_hp]
        row[c + OTHER.energy] = energy[o] / q[Q.initial_energy]
        if enemies:
            row[c + OTHER.is_target] = o == tg


@compiled
def build_obs(  # type: ignore[no-untyped-def]
    out, agents, pos, hp, energy, alive, formation, move, target, n_e, q, time_frac, k_a,
    k_e, team,
):  # fmt: skip
    """Write one observation row per entry of ``agents`` (global indices) into ``out``:
    the own block, then ``k_a`` ally and ``k_e`` enemy slots (:func:`nearest_k`,
    :func:`others_block`; zeros when dead or absent). (The own block is written here,
    not in a function: a call with this many array arguments per agent costs more than
    the block.)
    """
    n = pos.shape[0]
    out[:] = 0.0
    e_range = q[Q.explorer_sensing_range]
    seen = perceived_by_team(pos, alive, n_e, e_range**2) if team else np.zeros(0, np.bool_)
    d2s = np.empty(n)
    reach = max(e_range, q[Q.alien_sensing_range])
    explorers, aliens = build(pos, alive, 0, n_e, reach), build(pos, alive, n_e, n, reach)
    all_e, all_a = explorers[1], aliens[1]  # every living agent of a side (small worlds)
    one_e, one_a = one_cell(explorers), one_cell(aliens)
    work = np.empty(5 * n, dtype=np.int64)  # one allocation (each costs ~40 ns)
    idx, cand, seen_list, both = work[:n], work[n : 2 * n], work[2 * n : 3 * n], work[3 * n :]
    n_seen = _seen_list(seen, n_e, seen_list) if team else 0
    for r in range(agents.shape[0]):
        g = agents[r]
        if not alive[g]:
            continue
        side = 0 if g < n_e else 1
        rng = e_range if side == 0 else q[Q.alien_sensing_range]
        row = out[r]  # the own block (OWN_FIELDS), then the others
        row[OWN.x], row[OWN.y] = pos[g, 0] / q[Q.map_width], pos[g, 1] / q[Q.map_height]
        row[OWN.hp], row[OWN.energy] = hp[g] / q[Q.initial_hp], energy[g] / q[Q.initial_energy]
        row[OWN.treasure_dx] = (q[Q.treasure_x] - pos[g, 0]) / q[Q.map_width]
        row[OWN.treasure_dy] = (q[Q.treasure_y] - pos[g, 1]) / q[Q.map_height]
        if side == 0:
            f = formation[g]
            row[OWN.patrol], row[OWN.attack] = f == PATROL, f == ATTACK
            row[OWN.defend], row[OWN.retreat] = f == DEFEND, move[g] == RETREAT
        t = target[g]
        tg = -1 if t < 0 else (t + n_e if side == 0 else t)
        row[OWN.has_target] = tg >= 0 and alive[tg]
        row[OWN.time] = time_frac
        row[OWN.side] = side
        if side == 0:
            near = all_e if one_e else gather(explorers, pos[g, 0], pos[g, 1], rng, cand)
        else:
            near = all_a if one_a else gather(aliens, pos[g, 0], pos[g, 1], rng, cand)
        m = nearest_k(g, False, k_a, pos, alive, n_e, rng, team, seen, d2s, idx, near,
                      near.shape[0])  # fmt: skip
        others_block(row, N_OWN, g, False, m, idx, tg, pos, hp, energy, q, rng)
        if side == 0:
            near = all_a if one_a else gather(aliens, pos[g, 0], pos[g, 1], rng, cand)
        else:
            near = all_e if one_e else gather(explorers, pos[g, 0], pos[g, 1], rng, cand)
        if side == 0 and team and near.shape[0] < all_a.shape[0]:
            # in range or perceived by the team (a query that returned every living
            # alien, as in a small world, already holds them all)
            c = _union(near, near.shape[0], seen_list, n_seen, both)
            m = nearest_k(g, True, k_e, pos, alive, n_e, rng, team, seen, d2s, idx, both, c)
        else:
            m = nearest_k(g, True, k_e, pos, alive, n_e, rng, team, seen, d2s, idx, near,
                          near.shape[0])  # fmt: skip
        others_block(row, N_OWN + k_a * N_ALLY, g, True, m, idx, tg, pos, hp, energy, q, rng)


@compiled
def build_state(out, pos, hp, energy, alive, formation, move, n_e, q, time_frac):  # type: ignore[no-untyped-def]
    """The centralised state: ``N_STATE`` values an agent (``STATE_FIELDS``), then the
    time."""
    n = pos.shape[0]
    for g in range(n):
        c = N_STATE * g
        out[c + STATE.x] = pos[g, 0] / q[Q.map_width]
        out[c + STATE.y] = pos[g, 1] / q[Q.map_height]
        out[c + STATE.hp] = hp[g] / q[Q.initial_hp]
        out[c + STATE.energy] = energy[g] / q[Q.initial_energy]
        out[c + STATE.alive] = alive[g]
        live_e = g < n_e and alive[g]
        out[c + STATE.attack] = live_e and formation[g] == ATTACK
        out[c + STATE.defend] = live_e and formation[g] == DEFEND
        out[c + STATE.retreat] = live_e and move[g] == RETREAT
    out[N_STATE * n] = time_frac


# --------------------------------------------------------------------------- rewards
@compiled
def step_report(  # type: ignore[no-untyped-def]
    live, hp0, en0, alive0, hp, energy, alive, n_e, w, outcome, end, cut, reward, term, trunc,
):  # fmt: skip
    """Per living agent: reward, terminated, truncated (see ``docs/env.md``).

    ``w``: the :class:`RewardWeights` vector; ``outcome`` = 1 explorers won, -1
    explorers lost, 0 not over. Returns the number of agents still in play.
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
        x = -w[RW.hp] * (hp0[g] - hp[g]) - w[RW.energy] * (en0[g] - energy[g])
        if g < n_e:
            x += w[RW.kill] * kills_a + (w[RW.win] if outcome > 0 else 0.0)
        else:
            x += w[RW.kill] * kills_e + (w[RW.win] if outcome < 0 else 0.0)
        reward[r] = x
        term[r] = end or not alive[g]
        trunc[r] = cut and not term[r]
        if not (term[r] or trunc[r]):
            keep += 1
    return keep


__all__ = [
    "RW",
    "EnvParams",
    "Q",
    "RewardWeights",
    "alien_orders",
    "alien_target",
    "build_obs",
    "build_state",
    "explorer_orders",
    "explorer_target",
    "nearest_k",
    "neighbours_target",
    "others_block",
    "pack_env_params",
    "pack_reward_weights",
    "step_report",
]
