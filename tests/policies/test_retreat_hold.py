"""A retreat lasts until it is over (``ExplorerView.retreating``; policies/orders.py).

The defect this pins: in GUT (NC) trials, an explorer that had just walked out of its
threat's sensing range perceived nothing, was given Patrol at another explorer's event,
walked back into range and was gated to retreat again; two such explorers out of phase
re-triggered each other on consecutive ticks (25v25 seed 2006: 714 decisions, one run of
166 decisions on ticks at most 2 apart)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from gutree.domain.explore import ADVANCE, DEFEND, RETREAT, Simulator
from gutree.experiments.spec import TrialSpec
from gutree.experiments.trial import trial_parts
from gutree.policies import make_explorer_policy
from helpers.crafted_retreat import crafted_retreat

PAPER_POLICIES = ("gut-nc", "gut-pc", "gut-fc", "qmix-greedy")


def _mid_retreat(make_view, retreating: bool):  # type: ignore[no-untyped-def]
    # explorer 0 (HP 5: safety unmet) retreats from alien 0 and is just out of its
    # sensing range; explorer 1 (healthy) perceives alien 0 and triggers the decision
    view = make_view([(10.0, 56.0), (52.0, 56.0)], [(60.0, 56.0)], hp=[5.0, 100.0])
    return dataclasses.replace(
        view,
        move=np.array([RETREAT, ADVANCE]),
        formation=np.array([DEFEND, 0]),
        target=np.array([0, -1]),
        retreating=np.array([retreating, False]),
    )


@pytest.mark.parametrize("name", PAPER_POLICIES)
def test_an_explorer_mid_retreat_keeps_its_orders(make_view, name: str) -> None:
    view = _mid_retreat(make_view, retreating=True)
    assert not view.perceived[0].any()  # it perceives nothing: alone it would Patrol
    orders = make_explorer_policy(name).decide(view, np.random.default_rng(0))
    assert orders.move[0] == RETREAT
    assert orders.formation[0] == DEFEND and orders.target[0] == 0  # the orders in force
    assert orders.move[1] != RETREAT  # the healthy explorer follows the decision


def test_without_the_hold_the_explorer_would_patrol(make_view) -> None:
    # the control: the same view with the retreat over (or a view built by hand)
    for retreating in (False, None):
        view = _mid_retreat(make_view, retreating=False)
        if retreating is None:
            view = dataclasses.replace(view, retreating=None)
        orders = make_explorer_policy("gut-nc").decide(view, np.random.default_rng(0))
        assert orders.move[0] == ADVANCE and orders.target[0] == -1


def test_the_view_says_who_is_mid_retreat() -> None:
    sim, clear = crafted_retreat()
    assert sim.explorer_view().retreating is not None
    assert sim.explorer_view().retreating[0]  # RETREAT, perceiving the alien
    ran = sim.step(5000)
    assert 0 < ran < 5000 and sim.needs_explorer_decision  # the retreat-over event
    assert ran >= clear
    assert not sim.explorer_view().retreating[0]


def _longest_close_run(ticks: list[int]) -> int:
    best = cur = 0
    for gap in np.diff(np.asarray(ticks)):
        cur = cur + 1 if gap <= 2 else 0
        best = max(best, cur)
    return best


@pytest.mark.parametrize("name", PAPER_POLICIES)
def test_no_decision_takes_a_retreat_back_before_it_is_over(name: str) -> None:
    seed = 2006  # the 25v25 GUT (NC) trial that chattered
    config, policy, aliens = trial_parts(TrialSpec("t", 0, seed, 25, 25, name, "self", "complete"))
    sim = Simulator(config, policy, aliens, seed, trace_every=0)
    ticks: list[int] = []
    held = 0
    decide = policy.decide

    def checked(view, rng):  # type: ignore[no-untyped-def]
        nonlocal held
        orders = decide(view, rng)
        mid = np.asarray(view.alive) & np.asarray(view.retreating)
        assert (orders.move[mid] == RETREAT).all()
        held += int(mid.sum())
        ticks.append(view.tick)
        return orders

    object.__setattr__(policy, "decide", checked)
    sim.run()
    assert len(ticks) > 20
    if name == "gut-nc":
        assert held > 0  # the trial exercises the hold
        assert _longest_close_run(ticks) <= 20  # 166 without the hold
