"""Seeding: twin runs are identical bit for bit, seeds differ, pickling mid-run resumes."""

from __future__ import annotations

import pickle

import numpy as np

from gutree.domain.explore import (
    ExploreConfig,
    NearestExplorers,
    SelfInterestedAliens,
    Simulator,
    run_trial,
    trace_trial,
)

CFG = ExploreConfig.from_dict({"n_explorers": 10, "n_aliens": 10, "step_limit": 20_000})


def test_twin_runs_are_identical_step_by_step() -> None:
    a, ta = trace_trial(CFG, NearestExplorers(), SelfInterestedAliens(), 11, trace_every=7)
    b, tb = trace_trial(CFG, NearestExplorers(), SelfInterestedAliens(), 11, trace_every=7)
    assert a == b
    assert np.array_equal(ta.ticks, tb.ticks)
    for name in ("positions", "hp", "energy", "alive", "target", "formation"):
        assert np.array_equal(getattr(ta, name), getattr(tb, name)), name


def test_different_seeds_differ() -> None:
    results = {
        run_trial(CFG, NearestExplorers(), SelfInterestedAliens(), seed).explorer_energy_spent
        for seed in range(4)
    }
    assert len(results) == 4


def test_a_seed_sequence_and_its_int_agree() -> None:
    a = run_trial(CFG, NearestExplorers(), SelfInterestedAliens(), 5)
    b = run_trial(CFG, NearestExplorers(), SelfInterestedAliens(), np.random.SeedSequence(5))
    assert a == b


def test_pickle_round_trip_mid_run_gives_the_same_trajectory() -> None:
    sim = Simulator(CFG, NearestExplorers(), SelfInterestedAliens(), 21)
    sim.step(1500)
    twin = pickle.loads(pickle.dumps(sim))
    assert twin.state.equals(sim.state)
    for _ in range(10):
        sim.step(400)
        twin.step(400)
        assert twin.state.equals(sim.state)
    assert sim.run() == twin.run()


def test_a_trial_stepped_a_tick_at_a_time_equals_it_run_at_once() -> None:
    """The contact lists (and the units' slot tables) are kept from one run of ticks to
    the next: a trial driven one tick a call ends bit for bit as the one run in long
    calls."""
    cfg = ExploreConfig.from_dict({"n_explorers": 25, "n_aliens": 25, "step_limit": 3_000})
    whole = Simulator(cfg, NearestExplorers(), SelfInterestedAliens(), 8)
    ticked = Simulator(cfg, NearestExplorers(), SelfInterestedAliens(), 8)
    while not ticked.done:
        ticked.step(1)
    assert whole.run() == ticked.result()
    assert whole.state.equals(ticked.state)
