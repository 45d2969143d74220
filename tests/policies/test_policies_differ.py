"""Crafted situations where the four explorer policies differ (issue 5, tests)."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.domain.explore import ATTACK, DEFEND, PATROL, RETREAT, ExplorerOrders
from gutree.experiments.paper import POLICY_LABELS
from gutree.policies import (
    EXPLORER_POLICIES,
    GutFC,
    GutNC,
    GutPC,
    QmixGreedy,
    make_explorer_policy,
)
from gutree.policies.base import PolicyBase
from gutree.policies.knowledge import local_aliens
from gutree.policies.qmix_greedy import local_win_probability
from helpers.reference_dense import closed_neighbourhood

#: Registered policies built on PolicyBase: they apply the needs hierarchy (docs/needs.md).
NEEDS_GATED = [n for n in EXPLORER_POLICIES if isinstance(make_explorer_policy(n), PolicyBase)]


def _decide(name: str, view, seed: int = 0) -> ExplorerOrders:
    return make_explorer_policy(name).decide(view, np.random.default_rng(seed))


def _consistent(orders: ExplorerOrders, members: np.ndarray) -> None:
    """Members of one group share one target; distinct groups engage distinct targets
    unless there are fewer aliens than groups."""
    pairs = {
        (int(g), int(t)) for g, t in zip(orders.group[members], orders.target[members], strict=True)
    }
    groups = {g for g, _ in pairs}
    assert len(pairs) == len(groups)


def test_nc_targets_inconsistent_where_pc_and_fc_agree(make_view) -> None:
    # explorers 0 and 1 observe each other; each perceives a different alien
    view = make_view([[50, 80], [60, 80]], [[38, 80], [72, 80]], alien_hp=[90, 40])
    assert view.perceived.tolist() == [[True, False], [False, True]]
    assert view.observation[0, 1]
    nc = _decide("gut-nc", view)
    assert nc.target.tolist() == [0, 1]  # each its own alien: no agreement
    pc = _decide("gut-pc", view)
    fc = _decide("gut-fc", view)
    for orders in (pc, fc):
        _consistent(orders, np.arange(2))
    if len(set(pc.group.tolist())) == 1:
        assert pc.target.tolist() == [1, 1]  # the component's lowest-HP alien
    if len(set(fc.group.tolist())) == 1:
        assert fc.target[0] == fc.target[1]
    assert nc.comm_rounds.tolist() == [0, 0]


def test_qmix_and_gut_pc_choose_differently_on_a_chain(make_view) -> None:
    # chain 0 - 1 - 2 in the observation graph; alien 0 (HP 40) seen by 0 only, alien 1
    # (HP 90) seen by 2 only. QMIX: explorer 2 only knows alien 1 and takes it; GUT (PC):
    # the component agrees on the lowest-HP alien 0.
    view = make_view([[50, 80], [62, 80], [74, 80]], [[40, 80], [86, 80]], alien_hp=[40, 90])
    assert view.observation[0, 1] and view.observation[1, 2] and not view.observation[0, 2]
    q = _decide("qmix-greedy", view)
    assert q.target.tolist() == [0, 0, 1]
    pc = _decide("gut-pc", view)
    _consistent(pc, np.arange(3))
    assert pc.target[0] == 0  # the lowest-HP alien engages group 0
    if len(set(pc.group.tolist())) == 1:
        assert pc.target.tolist() == [0, 0, 0]
    assert q.target.tolist() != pc.target.tolist()
    # communication: QMIX one local round; GUT (PC) floods for the chain's diameter (2)
    assert q.comm_rounds.tolist() == [1, 1, 1]
    assert pc.comm_rounds.tolist() == [2, 2, 2]


def test_gut_pc_floods_only_where_there_is_something_to_agree_on(make_view) -> None:
    # two chains 0 - 1 - 2 and 3 - 4 - 5 (diameter 2 each), far apart; only explorer 0
    # perceives an alien. The first chain floods to agree on a target (2 rounds each);
    # the second has nothing to agree on and pays the one local exchange.
    pos = [[50, 40], [62, 40], [74, 40], [50, 140], [62, 140], [74, 140]]
    view = make_view(pos, [[40, 40]])
    assert view.perceived[:, 0].tolist() == [True, False, False, False, False, False]
    pc = _decide("gut-pc", view)
    assert pc.comm_rounds.tolist() == [2, 2, 2, 1, 1, 1]
    assert pc.target.tolist() == [0, 0, 0, -1, -1, -1]
    quiet = make_view(pos, [[200, 20]])  # nobody perceives the alien: one round each
    assert _decide("gut-pc", quiet).comm_rounds.tolist() == [1] * 6
    alone = make_view([[50, 40]], [[200, 20]])  # an isolated explorer talks to nobody
    assert _decide("gut-pc", alone).comm_rounds.tolist() == [0]


def test_qmix_formation_follows_the_w_threshold(make_view) -> None:
    view = make_view([[50, 80], [62, 80], [74, 80]], [[40, 80], [86, 80]], alien_hp=[40, 90])
    pol = QmixGreedy()
    alive = view.alive
    local = closed_neighbourhood(view.observation, alive)
    w = local_win_probability(view, local, local_aliens(view, local), pol, np.random.default_rng(0))
    orders = pol.decide(view, np.random.default_rng(0))
    expect = np.where(w >= pol.attack_threshold, ATTACK, DEFEND)
    assert orders.formation.tolist() == expect.tolist()
    high = QmixGreedy(attack_threshold=float(w.max()) + 1.0).decide(view, np.random.default_rng(0))
    assert high.formation.tolist() == [DEFEND] * 3


def test_fc_acts_as_one_team_with_one_round_each(make_view) -> None:
    # explorers far apart (no observation edges) still form one team under FC
    pos = [[30, 40], [30, 120], [100, 80], [110, 80]]
    aliens = [[20, 40], [30, 132], [112, 92]]
    view = make_view(pos, aliens, alien_hp=[70, 30, 50], alive=[True, True, True, False])
    fc = _decide("gut-fc", view)
    live = np.flatnonzero(view.alive)
    assert fc.comm_rounds.tolist() == [1, 1, 1, 0]
    assert len(set(fc.formation[live].tolist())) == 1
    _consistent(fc, live)
    nc = _decide("gut-nc", view)
    assert nc.comm_rounds.tolist() == [0, 0, 0, 0]
    assert len(set(nc.target[live].tolist())) == 3  # each engages the alien it sees


def test_fc_range_graph_floods_each_component(make_view) -> None:
    pos = [[30, 40], [60, 40], [90, 40], [30, 140]]  # 0-1-2 within 40, 3 alone
    view = make_view(pos, [[20, 40]])
    orders = GutFC(graph="range").decide(view, np.random.default_rng(0))
    assert orders.comm_rounds.tolist() == [2, 2, 2, 0]
    assert orders.target[:3].tolist() == [0, 0, 0]
    assert orders.target[3] == -1 and orders.formation[3] == PATROL


@pytest.mark.parametrize("name", list(EXPLORER_POLICIES))
def test_no_alien_means_patrol_one_group(make_view, name: str) -> None:
    view = make_view([[30, 80], [40, 80], [50, 80]], [[200, 20]])
    orders = _decide(name, view)
    assert orders.formation.tolist() == [PATROL] * 3
    assert orders.target.tolist() == [-1] * 3
    assert orders.group.tolist() == [0] * 3


@pytest.mark.parametrize("name", NEEDS_GATED)
def test_needs_gating(make_view, name: str) -> None:
    view = make_view(
        [[50, 80], [55, 80], [60, 80]],
        [[62, 80]],
        hp=[5.0, 100.0, 100.0],
        energy=[100.0, 5.0, 100.0],
    )
    orders = _decide(name, view)
    assert orders.target.tolist() == [0, 0, 0]
    assert orders.move[0] == RETREAT and orders.formation[0] == DEFEND  # safety unmet
    assert orders.move[1] != RETREAT and orders.formation[1] == DEFEND  # basic unmet
    assert orders.move[2] != RETREAT


def test_the_papers_policies_are_distinct_objects() -> None:
    kinds = {n: type(make_explorer_policy(n)) for n in POLICY_LABELS}
    assert kinds == {"gut-nc": GutNC, "qmix-greedy": QmixGreedy, "gut-pc": GutPC, "gut-fc": GutFC}
    assert set(NEEDS_GATED) >= set(POLICY_LABELS)
