"""Rule tests on crafted fixtures: costs, damage, formations, focus fire, energy 0."""

from __future__ import annotations

import pytest

from gutree.domain.explore import ADVANCE, ATTACK, DEFEND, HOLD, PATROL
from gutree.domain.explore.sim.rules.combat import hit_damage
from helpers.crafted import alien_order, make_crafted, order


def duel(formation: int = PATROL, **overrides: object):  # type: ignore[no-untyped-def]
    """One explorer and one alien 5 apart, both holding and targeting each other."""
    sim = make_crafted([(100.0, 80.0)], [(105.0, 80.0)], **overrides)
    order(sim, [0], formation=formation, move=HOLD)
    alien_order(sim, [0])
    return sim


def test_one_exchange_costs_exactly_the_paper_figures() -> None:
    sim = duel()
    sim.step(1, stop_at_decision=False)
    s = sim.state
    assert s.hp[0] == 100.0 - 0.15
    assert s.hp[1] == 100.0 - 0.05
    assert s.energy[0] == 100.0 - 0.01
    assert s.energy[1] == 100.0 - 0.03
    r = sim.result()
    assert (r.explorer_attacks, r.alien_attacks) == (1, 1)
    assert r.explorer_energy_spent == pytest.approx(0.01, abs=1e-12)
    assert r.alien_hp_spent == pytest.approx(0.05, abs=1e-12)


def test_one_attack_per_attack_period_and_abilities_fall_with_energy() -> None:
    sim = duel(attack_period=5)
    sim.step(5, stop_at_decision=False)
    assert sim.result().explorer_attacks == 1  # ticks 1..4 are the cooldown
    sim.step(1, stop_at_decision=False)
    s = sim.state
    assert sim.result().explorer_attacks == 2
    second = hit_damage(0.15, 100.0 - 0.03, 1.0, 100.0 - 0.01, 1.0, 100.0, 0.1)
    assert s.hp[0] == pytest.approx(100.0 - 0.15 - second, abs=1e-12)
    assert second < 0.15  # the alien paid 0.03 energy, the explorer 0.01: its attack fell more
    # defence falls with energy: a defender at half energy takes twice the damage
    assert hit_damage(0.15, 100.0, 1.0, 50.0, 1.0, 100.0, 0.1) == pytest.approx(0.30)
    assert hit_damage(0.15, 100.0, 1.0, 1.0, 1.0, 100.0, 0.1) == pytest.approx(1.5)  # floor


def test_movement_step_costs_its_energy() -> None:
    sim = make_crafted([(14.0, 56.0)], [(0.0, 0.0)], alien_sensing_range=5.0)
    order(sim, [-1], move=ADVANCE)
    sim.step(10, stop_at_decision=False)
    s = sim.state
    assert s.moves[0] == pytest.approx(10.0, rel=1e-12)
    assert s.energy[0] == pytest.approx(100.0 - 10 * 0.015, rel=1e-12)
    assert s.pos[0, 0] == pytest.approx(14.0 + 10 * sim.config.step_length, rel=1e-9)


def test_communication_rounds_are_charged_per_round() -> None:
    sim = make_crafted([(20.0, 80.0), (25.0, 80.0)], [(0.0, 0.0)])
    order(sim, [-1, -1], comm_rounds=3)
    assert sim.state.energy[:2].tolist() == [100.0 - 3 * 0.006] * 2
    assert sim.result().communication_rounds == 6
    assert sim.result().decisions == 1


def test_death_at_hp_zero_and_hp_spent_is_capped() -> None:
    sim = duel()
    sim.state.hp[1] = 0.04
    sim.step(1, stop_at_decision=False)
    r = sim.result()
    assert not sim.state.alive[1]
    assert sim.state.hp[1] == 0.0
    assert r.aliens_killed == 1
    assert r.alien_hp_spent == pytest.approx(0.04, abs=1e-12)


def test_no_energy_no_move_no_attack() -> None:
    sim = duel()
    sim.state.energy[0] = 0.0
    sim.step(3, stop_at_decision=False)
    assert sim.result().explorer_attacks == 0
    assert sim.state.hp[1] == 100.0
    sim2 = make_crafted([(14.0, 56.0)], [(0.0, 0.0)])
    order(sim2, [-1], move=ADVANCE)
    sim2.state.energy[0] = 0.0
    sim2.step(5, stop_at_decision=False)
    assert sim2.state.pos[0].tolist() == [14.0, 56.0]


def test_attack_formation_deals_more_and_takes_more_than_defend() -> None:
    lost = {}
    for formation in (ATTACK, DEFEND):
        sim = duel(formation=formation)
        sim.step(1, stop_at_decision=False)
        lost[formation] = (100.0 - sim.state.hp[1], 100.0 - sim.state.hp[0])
    dealt_a, taken_a = lost[ATTACK]
    dealt_d, taken_d = lost[DEFEND]
    assert dealt_a > dealt_d and taken_a > taken_d
    assert dealt_a == pytest.approx(0.05 * 4 / 3) and dealt_d == pytest.approx(0.05 * 2 / 3)
    assert taken_a == pytest.approx(0.15 / (2 / 3)) and taken_d == pytest.approx(0.15 / (4 / 3))


def first_kill_tick(targets: list[int]) -> int:
    explorers = [(100.0, 74.0 + 3 * k) for k in range(6)]
    sim = make_crafted(explorers, [(106.0, 78.0), (106.0, 84.0)], attack_period=2)
    sim.state.hp[6:] = 3.0
    order(sim, targets, move=HOLD)
    alien_order(sim, [-1, -1])
    while sim.state.alive[6:].all():
        sim.step(1, stop_at_decision=False)
    return sim.tick


def test_focus_fire_kills_faster_than_split_fire() -> None:
    focus = first_kill_tick([0] * 6)
    split = first_kill_tick([0, 1, 0, 1, 0, 1])
    assert focus < split
