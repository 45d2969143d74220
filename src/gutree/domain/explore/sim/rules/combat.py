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

from gutree._jit import compiled
from gutree.domain.explore.codes import ATTACK, DEFEND, RETREAT
from gutree.domain.explore.sim.params import INDEX as I
from gutree.domain.explore.sim.perception import in_range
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


@compiled
def modifiers(is_explorer: bool, formation: int, strong: float, weak: float) -> tuple[float, float]:
    """``(mod_t, mod_r)`` of an agent: Attack (strong, weak), Defend (weak, strong)."""
    if is_explorer and formation == ATTACK:
        return strong, weak
    if is_explorer and formation == DEFEND:
        return weak, strong
    return 1.0, 1.0


@compiled
def hit_damage(
    base: float, e_att: float, mt_att: float, e_def: float, mr_def: float, e0: float,
    min_def: float,
) -> float:  # fmt: skip
    """HP one hit removes (the damage rule above)."""
    return base * (e_att / e0 * mt_att) / max(e_def / e0 * mr_def, min_def)


@compiled
def fight(  # type: ignore[no-untyped-def]
    pos, hp, energy, alive, target, formation, move, cooldown, hits, attacks, died_pending,
    hp_uc, counters, p, n_e,
):  # fmt: skip
    """Phase 3 of a tick: all attacks, then damage, deaths and cooldowns."""
    dmg = _attacks(pos, energy, alive, target, formation, move, cooldown, hits, attacks,
                   hp_uc, counters, p, n_e)  # fmt: skip
    _damage(hp, alive, target, died_pending, counters, dmg, n_e)
    for a in range(cooldown.shape[0]):
        if cooldown[a] > 0:
            cooldown[a] -= 1


@compiled
def _attacks(  # type: ignore[no-untyped-def]
    pos, energy, alive, target, formation, move, cooldown, hits, attacks, hp_uc, counters, p,
    n_e,
):  # fmt: skip
    """Every attack of the tick (energies read at the start of the phase); returns the
    damage each agent receives."""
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
        reach = p[I.explorer_reach] if is_e else p[I.alien_reach]
        if not in_range(pos[a, 0], pos[a, 1], pos[d, 0], pos[d, 1], reach * reach):
            continue
        mt, _ = modifiers(is_e, formation[a], p[I.strong_modifier], p[I.weak_modifier])
        _, mr = modifiers(not is_e, formation[d], p[I.strong_modifier], p[I.weak_modifier])
        base = p[I.alien_hp_per_hit] if is_e else p[I.explorer_hp_per_hit]
        damage = hit_damage(base, e_start[a], mt, e_start[d], mr, p[I.initial_energy],
                            p[I.min_defence_fraction])  # fmt: skip
        cost = p[I.explorer_attack_cost] if is_e else p[I.alien_attack_cost]
        new_e = max(0.0, energy[a] - cost)
        counters[C_E_ENERGY if is_e else C_A_ENERGY] += energy[a] - new_e
        energy[a] = new_e
        attacks[a] += 1.0
        counters[C_E_ATTACKS if is_e else C_A_ATTACKS] += 1.0
        cooldown[a] = int(p[I.attack_period])
        dmg[d] += damage
        hits[d] += 1.0
        if not is_e:
            hp_uc[d, a - n_e] = damage
    return dmg


@compiled
def _damage(hp, alive, target, died_pending, counters, dmg, n_e):  # type: ignore[no-untyped-def]
    """Apply the tick's damage; an agent at 0 HP dies."""
    for d in range(dmg.shape[0]):
        if dmg[d] <= 0.0:
            continue
        lost = min(hp[d], dmg[d])
        hp[d] -= lost
        counters[C_E_HP if d < n_e else C_A_HP] += lost
        if hp[d] <= 0.0:
            hp[d] = 0.0
            alive[d] = False
            _on_death(d, alive, target, died_pending, counters, n_e)


@compiled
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
