"""Combat: the damage rule and the costs of attacking (compiled).

Damage of one hit from attacker ``a`` on defender ``d`` (``docs/explore-domain.md``):

    damage = base_d * (t_a * mod_t(a) / t0_a) / max(r_d * mod_r(d) / r0_d, min_defence_fraction)

with ``t = gamma * e`` and ``r = delta * e`` (so ``t / t0 = r / r0 = e / e0``),
``base_d`` the HP a defender of that side loses per hit at full energy in neutral
formation (explorer 0.15, alien 0.05; paper, Experiments section), and the formation
modifiers of the utility model (Attack: attack x4/3, defence x2/3; Defend: the reverse;
Patrol and aliens neutral). An agent attacks its target at most once per
``attack_period`` ticks, when it is alive, has energy left, is within its attack range
of the target and is not retreating; each attack costs its side's unit attack energy.
Hits are resolved simultaneously from the energies at the start of the phase.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from gutree.domain.explore.codes import ATTACK, DEFEND, RETREAT
from gutree.domain.explore.sim.state import (
    C_A_ATTACKS,
    C_A_ENERGY,
    C_A_EVENT,
    C_A_HP,
    C_E_ATTACKS,
    C_E_ENERGY,
    C_E_EVENT,
    C_E_HP,
)

# parameter indices (kept in sync with kernels.P_*)
_E_RANGE, _A_RANGE, _E_ATT, _A_ATT, _E_HIT, _A_HIT, _E0 = 3, 4, 9, 10, 11, 12, 13
_MIN_DEF, _PERIOD, _STRONG, _WEAK = 14, 15, 16, 17


@njit(cache=True)
def modifiers(is_explorer: bool, formation: int, strong: float, weak: float) -> tuple[float, float]:
    """``(mod_t, mod_r)`` of an agent: Attack (strong, weak), Defend (weak, strong)."""
    if is_explorer and formation == ATTACK:
        return strong, weak
    if is_explorer and formation == DEFEND:
        return weak, strong
    return 1.0, 1.0


@njit(cache=True)
def hit_damage(
    base: float, e_att: float, mt_att: float, e_def: float, mr_def: float, e0: float,
    min_def: float,
) -> float:  # fmt: skip
    """HP one hit removes (the damage rule above)."""
    return base * (e_att / e0 * mt_att) / max(e_def / e0 * mr_def, min_def)


@njit(cache=True)
def fight(  # type: ignore[no-untyped-def]
    pos, hp, energy, alive, target, formation, move, cooldown, hits, attacks, died_pending,
    hp_uc, counters, p, n_e,
):  # fmt: skip
    """All attacks of one tick, then damage, deaths and cooldowns."""
    n = pos.shape[0]
    e_start = energy.copy()
    dmg = np.zeros(n)
    for a in range(n):
        if not alive[a] or e_start[a] <= 0.0 or cooldown[a] > 0 or target[a] < 0:
            continue
        is_e = a < n_e
        d = target[a] + n_e if is_e else target[a]
        if not alive[d] or (is_e and move[a] == RETREAT):
            continue
        reach = p[_E_RANGE] if is_e else p[_A_RANGE]
        if (pos[a, 0] - pos[d, 0]) ** 2 + (pos[a, 1] - pos[d, 1]) ** 2 > reach * reach:
            continue
        mt, _ = modifiers(is_e, formation[a], p[_STRONG], p[_WEAK])
        _, mr = modifiers(not is_e, formation[d], p[_STRONG], p[_WEAK])
        base = p[_A_HIT] if is_e else p[_E_HIT]
        damage = hit_damage(base, e_start[a], mt, e_start[d], mr, p[_E0], p[_MIN_DEF])
        cost = p[_E_ATT] if is_e else p[_A_ATT]
        new_e = max(0.0, energy[a] - cost)
        counters[C_E_ENERGY if is_e else C_A_ENERGY] += energy[a] - new_e
        energy[a] = new_e
        attacks[a] += 1.0
        counters[C_E_ATTACKS if is_e else C_A_ATTACKS] += 1.0
        cooldown[a] = int(p[_PERIOD])
        dmg[d] += damage
        hits[d] += 1.0
        if not is_e:
            hp_uc[d, a - n_e] = damage
    for d in range(n):
        if dmg[d] <= 0.0:
            continue
        lost = min(hp[d], dmg[d])
        hp[d] -= lost
        counters[C_E_HP if d < n_e else C_A_HP] += lost
        if hp[d] <= 0.0:
            hp[d] = 0.0
            alive[d] = False
            _on_death(d, alive, target, died_pending, counters, n_e)
    for a in range(n):
        if cooldown[a] > 0:
            cooldown[a] -= 1


@njit(cache=True)
def _on_death(d, alive, target, died_pending, counters, n_e):  # type: ignore[no-untyped-def]
    n = alive.shape[0]
    if d >= n_e:
        died_pending[d - n_e] = True
        for i in range(n_e):
            if alive[i] and target[i] == d - n_e:
                counters[C_E_EVENT] = 1.0
    else:
        # an explorer's death changes the team GUT decides for (level 1's members): the
        # explorers decide again (this also ends the retreat of a lone survivor)
        counters[C_E_EVENT] = 1.0
        for j in range(n_e, n):
            if alive[j] and target[j] == d:
                counters[C_A_EVENT] = 1.0
