"""Whole trials: every explorer policy x information model x mountains x alien policy
runs to the end, twin runs are identical; GUT (FC) charges one round per participant."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.domain.explore import ExploreConfig, Simulator, run_trial
from gutree.policies import (
    ALIEN_POLICIES,
    EXPLORER_POLICIES,
    INFO_MODELS,
    make_alien_policy,
    make_explorer_policy,
)


@pytest.mark.slow  # 168 whole trials: every registered combination (make test runs them)
@pytest.mark.parametrize("alien", list(ALIEN_POLICIES))
@pytest.mark.parametrize("mountains", [0, 2])
@pytest.mark.parametrize("info", list(INFO_MODELS))
@pytest.mark.parametrize("policy", list(EXPLORER_POLICIES))
def test_trial_runs_to_the_end_and_twins_agree(policy, info, mountains, alien) -> None:
    """Every combination runs to its end; its twin run (the same seed) is played with
    mountains, where every code path of a trial is exercised (Adapting The Edge too)."""
    cfg = ExploreConfig.from_dict({"n_explorers": 6, "n_aliens": 6, "n_mountains": mountains})
    records = [
        run_trial(cfg, make_explorer_policy(policy, info), make_alien_policy(alien), 5).to_record()
        for _ in range(2 if mountains else 1)
    ]
    if mountains:
        assert records[0] == records[1]
    r = records[0]
    assert r["policy"] == policy and r["alien_policy"] == alien
    assert r["won"] or r["explorers_alive"] == 0 or r["steps"] >= cfg.step_limit
    assert r["decisions"] >= 1
    if policy == "gut-nc":
        assert r["communication_rounds"] == 0


def test_fc_charges_one_round_per_living_participant_per_decision() -> None:
    cfg = ExploreConfig.from_dict({"n_explorers": 6, "n_aliens": 6})
    fc = make_explorer_policy("gut-fc")
    sim = Simulator(cfg, None, make_alien_policy("self"), 9)
    fc.reset(cfg, sim.rng)
    n_e, decisions, rounds = cfg.n_explorers, 0, 0
    while not sim.done:
        sim.step(1)
        if sim.needs_explorer_decision and not sim.done:
            view = sim.explorer_view()
            orders = fc.decide(view, sim.rng)
            talk = view.alive & (view.energy > 0)
            assert np.array_equal(orders.comm_rounds, view.alive.astype(np.int64))
            before = sim.state.energy[:n_e].copy()
            sim.apply_explorer_orders(orders)
            spent = before - sim.state.energy[:n_e]
            expect = np.where(talk, np.minimum(before, cfg.communication_cost), 0.0)
            np.testing.assert_allclose(spent, expect, rtol=0, atol=1e-12)
            decisions += 1
            rounds += int(talk.sum())
    result = sim.result()
    assert decisions >= 1
    assert result.communication_rounds == rounds


@pytest.mark.parametrize("options", [{"graph": "range"}, {"rule": "sample"}, {"rule": "greedy"}])
def test_fc_variants_run_and_twins_agree(options) -> None:
    cfg = ExploreConfig.from_dict({"n_explorers": 8, "n_aliens": 6})
    records = [
        run_trial(
            cfg,
            make_explorer_policy("gut-fc", "learned", **options),
            make_alien_policy("qmix-greedy"),
            21,
        ).to_record()
        for _ in range(2)
    ]
    assert records[0] == records[1]
