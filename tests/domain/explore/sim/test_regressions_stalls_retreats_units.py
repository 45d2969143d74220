"""Regression tests (crafted fixtures) for the simulator issues reported by the policy and
env helpers: stalled groups, endless retreats, team-wide formation centres, external
stepping, and the order check."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from gutree.domain.explore import ADVANCE, HOLD, PATROL, RETREAT, ExplorerOrders
from gutree.domain.explore.sim.params import retreat_clear_ticks
from gutree.domain.explore.sim.rules.units import formation_units
from helpers.crafted import make_crafted, order

FAR_ALIEN = [(160.0, 5.0)]  # out of everybody's sensing range
QUIET = {"alien_sensing_range": 5.0}  # aliens never see the explorers


def test_a_member_without_energy_does_not_stall_its_group() -> None:
    xs = [14.0, 18.0, 22.0, 26.0, 30.0, 34.0]
    sim = make_crafted([(x, 56.0) for x in xs], FAR_ALIEN, **QUIET)
    sim.state.energy[2] = 0.0
    order(sim, [-1] * 6, formation=PATROL, move=ADVANCE)
    start = sim.state.pos[:6, 0].copy()
    ticks = 1000
    assert sim.step(ticks) == ticks
    moved = sim.state.pos[:6, 0] - start
    assert moved[2] == 0.0  # no energy: it neither moves nor is waited for
    movers = np.delete(moved, 2)
    # the reported bug: about 24 units, then never again; now they march on in formation
    assert movers.mean() > 0.7 * ticks * sim.config.step_length


def test_a_retreat_ends_when_the_explorer_no_longer_perceives_an_alien() -> None:
    sim = make_crafted([(60.0, 56.0)], [(70.0, 56.0)], **QUIET)
    assert sim.step(10) == 0 and sim.needs_explorer_decision  # first sighting
    order(sim, [0], formation=PATROL, move=RETREAT)
    ran = sim.step(5000)
    assert 0 < ran < 5000
    assert sim.needs_explorer_decision  # the retreat is over: the explorers decide again
    gap = float(np.hypot(*(sim.state.pos[0] - sim.state.pos[1])))
    # it lost sight at the sensing range and then retreated for retreat_clear_ticks more
    # ticks (the time to cross its own sensing range) before the retreat counted as over
    cfg = sim.config
    expected = cfg.explorer_sensing_range + (retreat_clear_ticks(cfg) - 1) * cfg.step_length
    assert abs(gap - expected) <= 2 * cfg.step_length
    # back on Patrol towards the treasure, meeting the (already known) alien again is a
    # decision event too (Algorithm 1: beta != 0), so it can engage on its way
    order(sim, [-1], formation=PATROL, move=ADVANCE)
    ran = sim.step(5000)
    assert 0 < ran < 5000 and sim.needs_explorer_decision
    gap = float(np.hypot(*(sim.state.pos[0] - sim.state.pos[1])))
    assert gap <= sim.config.explorer_sensing_range


def test_a_retreat_at_the_edge_of_sensing_range_does_not_chatter() -> None:
    # the policy the needs hierarchy implies for an explorer whose safety need is unmet:
    # retreat while an alien is perceived, advance (Patrol) once the retreat is over. Seen
    # in real trials without the retreat hysteresis: a decision every tick, 5,000 a trial.
    sim = make_crafted([(60.0, 56.0)], [(70.0, 56.0)], **QUIET)
    ticks, decisions = 0, 0
    while ticks < 20_000:
        ran = sim.step(20_000 - ticks)
        ticks += ran
        if not sim.needs_explorer_decision:
            break
        decisions += 1
        sees = bool(sim.explorer_view().perceived.any())
        order(sim, [-1], formation=PATROL, move=RETREAT if sees else ADVANCE)
    # one cycle: advance to contact, retreat out of range, then retreat_clear_ticks more
    # (2 decisions); at most about 2 decisions per 2 * retreat_clear_ticks ticks
    cycle = 2 * retreat_clear_ticks(sim.config)
    assert decisions <= 2 * (20_000 // cycle) + 2
    assert decisions >= 4  # it did cycle (the test exercises the edge)


def test_edge_triggers_do_not_repeat_while_nothing_changes() -> None:
    sim = make_crafted([(60.0, 56.0)], [(70.0, 56.0)], **QUIET)
    sim.step(1)
    order(sim, [-1], formation=PATROL, move=HOLD)  # perceives the alien, holds, no target
    assert sim.step(300) == 300
    assert not sim.needs_explorer_decision


def test_clusters_sharing_a_group_index_keep_their_own_formation_centres() -> None:
    explorers = [(20.0, 20.0), (24.0, 20.0), (20.0, 92.0), (24.0, 92.0)]
    sim = make_crafted(explorers, FAR_ALIEN, **QUIET)
    order(sim, [-1] * 4, formation=PATROL, move=ADVANCE)  # everyone group 0, no target
    assert sim.state.unit[:4].tolist() == [0, 0, 1, 1]
    sim.step(400)
    y = sim.state.pos[:4, 1]
    # one team-wide centre would pull both pairs into one formation round y = 56
    assert y[2:].mean() - y[:2].mean() > 40.0
    assert sim.state.unit[:4].tolist() == [0, 0, 1, 1]


def test_formation_units_split_by_group_target_cluster_and_move() -> None:
    pos = np.array([[0.0, 0.0], [10.0, 0.0], [20.0, 0.0], [60.0, 0.0], [5.0, 5.0],
                    [8.0, 0.0], [2.0, 2.0]])  # fmt: skip
    alive = np.array([True, True, True, True, True, True, False])
    group = np.array([0, 0, 0, 0, 1, 0, 0])
    target = np.array([-1, -1, -1, -1, -1, 3, -1])
    move = np.array([ADVANCE, ADVANCE, ADVANCE, ADVANCE, ADVANCE, ADVANCE, ADVANCE])
    unit = np.zeros(7, dtype=np.int64)
    n = formation_units(pos, alive, group, target, move, 7, 15.0, unit)
    # 0-1-2 chained within range; 3 too far; 4 another group; 5 another target; 6 dead
    assert unit.tolist() == [0, 0, 0, 1, 2, 3, -1] and n == 4
    move[1] = RETREAT  # the chain breaks: 2 is out of 0's range without 1
    formation_units(pos, alive, group, target, move, 7, 15.0, unit)
    assert unit.tolist() == [0, -1, 1, 2, 3, 4, -1]


def test_step_stops_at_a_pending_external_decision() -> None:
    sim = make_crafted([(60.0, 56.0)], [(70.0, 56.0)], **QUIET)
    assert sim.step(100) == 0 and sim.needs_explorer_decision
    order(sim, [0], move=HOLD)
    assert not sim.needs_explorer_decision
    assert sim.step(100) == 100
    other = make_crafted([(60.0, 56.0)], [(70.0, 56.0)], **QUIET)
    assert other.step(100, stop_at_decision=False) == 100 and other.needs_explorer_decision
    resumed = make_crafted([(60.0, 56.0)], [(60.0, 70.0)], **QUIET)  # it walks away
    assert resumed.step(100) == 0
    assert resumed.step(100) == 100  # no orders applied: it resumes anyway


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("formation", np.full(3, 3), r"ExplorerOrders.formation: values must be in \[0, 2\]"),
        ("target", np.full(3, 4), r"ExplorerOrders.target: values must be in \[-1, 3\]"),
        ("group", np.zeros(3), "ExplorerOrders.group: must have an integer dtype"),
        ("comm_rounds", np.full(3, -1), r"ExplorerOrders.comm_rounds: values must be in"),
        ("move", np.zeros(2, dtype=np.int64), r"ExplorerOrders.move: must be an integer array"),
        ("move", [0, 0, 0], r"ExplorerOrders.move: must be an integer array"),
    ],
)
def test_order_check_keeps_its_messages(field: str, value: object, message: str) -> None:
    bad = dataclasses.replace(ExplorerOrders.patrol(3), **{field: value})
    with pytest.raises(ValueError, match=message):
        bad.validate(3, 4)


def test_order_check_accepts_valid_orders_of_any_integer_dtype() -> None:
    ok = ExplorerOrders.patrol(3)
    ok.validate(3, 4)
    dataclasses.replace(ok, target=np.array([3, -1, 0], dtype=np.int32)).validate(3, 4)
    ExplorerOrders.patrol(0).validate(0, 4)
