"""The baselines decided inside the tick loop (``baselines_kernel``) are the Python
policies: the same trials bit for bit, the same draws from the trial's Generator."""

from __future__ import annotations

import copy
import pickle
from typing import Any

import numpy as np
import pytest

from gutree.domain.explore import ExploreConfig, NearestExplorers, SelfInterestedAliens, Simulator
from gutree.domain.explore import baselines_kernel as K
from gutree.domain.explore.baselines import loop_plan
from gutree.domain.explore.sim import loop, simulator
from gutree.domain.explore.sim.params import EV_ALIEN, EV_EXPLORER
from gutree.domain.explore.sim.state import C_A_DECISIONS, C_E_ENERGY
from gutree.domain.explore.sim.sums import numpy_sum
from gutree.domain.explore.targeting import RULES, pairwise_distances, rule_keys


class PythonNearest(NearestExplorers):
    """The same policy, decided in Python (a subclass is never decided in the loop)."""


class PythonSelf(SelfInterestedAliens):
    """The same policy, decided in Python."""


STATE = ("pos", "heading", "hp", "energy", "alive", "target", "mode", "formation", "group",
         "move", "unit", "counters", "known", "unseen")  # fmt: skip


def _play(config: ExploreConfig, explorers: Any, aliens: Any, seed: Any) -> Simulator:
    sim = Simulator(config, explorers, aliens, seed)
    sim.run()
    return sim


def _same(a: Simulator, b: Simulator) -> None:
    assert a.result() == b.result()
    for name in STATE:
        assert np.array_equal(getattr(a.state, name), getattr(b.state, name)), name
    assert copy.deepcopy(a.rng).random() == copy.deepcopy(b.rng).random()  # the same draws


def _counting(monkeypatch: pytest.MonkeyPatch) -> dict[str, int]:
    """Count the views built in Python (a decision made there builds one)."""
    calls = {"explorers": 0, "aliens": 0}
    for side, name in (("explorers", "explorer_view"), ("aliens", "alien_view")):
        original = getattr(simulator, name)

        def counted(*args: Any, _side: str = side, _f: Any = original) -> Any:
            calls[_side] += 1
            return _f(*args)

        monkeypatch.setattr(simulator, name, counted)
    return calls


CASES = [
    (ExploreConfig.for_teams(25, 25), {}),
    (ExploreConfig.for_teams(20, 30, n_mountains=2), {"rule": "lowest", "formation": 2}),
    (ExploreConfig.for_teams(30, 20, world="explore_v1", n_mountains=1), {"rule": "highest"}),
    (ExploreConfig.for_teams(12, 16), {"rule": "lowest-hp", "comm_rounds": 0}),
    (ExploreConfig.for_teams(40, 3), {"comm_rounds": 3}),  # one or few candidates, many seekers
    (ExploreConfig.for_teams(150, 150, n_mountains=2), {}),  # the grids' range queries
]


@pytest.mark.parametrize(("config", "options"), CASES)
def test_trials_decided_in_the_loop_equal_the_python_policies(
    config: ExploreConfig, options: dict[str, Any], monkeypatch: pytest.MonkeyPatch
) -> None:
    for seed in (1, 2):
        calls = _counting(monkeypatch)
        fast = _play(config, NearestExplorers(**options), SelfInterestedAliens(), seed)
        in_python = dict(calls)
        slow = _play(config, PythonNearest(**options), PythonSelf(), seed)
        _same(fast, slow)
        r = fast.result()
        assert r.decisions > 1 and r.alien_decisions > 1
        # the loop decided (Python saw at most the decisions the draws ahead did not cover)
        assert in_python["explorers"] <= in_python["aliens"] < r.alien_decisions


def test_one_side_in_the_loop_and_the_other_in_python_equal_both_in_python() -> None:
    config = ExploreConfig.for_teams(25, 25, n_mountains=1)
    slow = _play(config, PythonNearest(), PythonSelf(), 3)
    _same(_play(config, NearestExplorers(), PythonSelf(), 3), slow)
    _same(_play(config, PythonNearest(), SelfInterestedAliens(), 3), slow)


def test_draws_that_run_short_hand_the_decision_to_python(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    config = ExploreConfig.for_teams(25, 25)
    slow = _play(config, PythonNearest(), PythonSelf(), 4)
    monkeypatch.setattr(simulator, "FIRST_DRAWS_AHEAD", 0)  # 25 draws first: runs fall short
    calls = _counting(monkeypatch)
    fast = _play(config, NearestExplorers(), SelfInterestedAliens(), 4)
    _same(fast, slow)
    assert calls["aliens"] > 0  # (the case happened)


def test_a_generator_that_cannot_rewind_decides_the_aliens_in_python(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    config = ExploreConfig.for_teams(20, 20)

    def mt() -> np.random.Generator:
        return np.random.Generator(np.random.MT19937(8))

    calls = _counting(monkeypatch)
    fast = _play(config, NearestExplorers(), SelfInterestedAliens(), mt())
    r = fast.result()  # (the explorers go to Python on the ticks both sides decide)
    assert calls["aliens"] == r.alien_decisions > 0 and calls["explorers"] < r.decisions
    _same(fast, _play(config, PythonNearest(), PythonSelf(), mt()))


def test_a_policy_replaced_between_steps_decides_from_then_on() -> None:
    config = ExploreConfig.for_teams(20, 20)
    decided: list[int] = []

    class Counting(NearestExplorers):
        def decide(self, view: Any, rng: np.random.Generator) -> Any:
            decided.append(view.tick)
            return super().decide(view, rng)

    sim = Simulator(config, NearestExplorers(), SelfInterestedAliens(), 2)
    twin = Simulator(config, PythonNearest(), PythonSelf(), 2)
    for s in (sim, twin):
        s.step(400, stop_at_decision=False)
    sim.explorer_policy, twin.explorer_policy = Counting(), Counting()
    sim.alien_policy = PythonSelf()
    sim.run()
    n = len(decided)
    twin.run()
    assert n > 0 and decided[:n] == decided[n:]  # the new policy decided every time after
    _same(sim, twin)


def test_a_trace_keeps_the_explorers_decisions_in_python() -> None:
    config = ExploreConfig.for_teams(15, 15)
    plan = loop_plan(config, NearestExplorers(), SelfInterestedAliens(), True)
    assert plan[K.P_E_ON] == 0 and plan[K.P_A_ON] == 1
    traced = Simulator(config, NearestExplorers(), SelfInterestedAliens(), 5, trace_every=9)
    traced.run()
    trace = traced.trace()
    assert trace is not None and len(trace.decision_ticks) == traced.result().decisions
    _same(traced, _play(config, PythonNearest(), PythonSelf(), 5))


def test_the_plan_names_only_the_exact_policies() -> None:
    config = ExploreConfig.for_teams(10, 10)
    on = loop_plan(config, NearestExplorers(rule="lowest"), SelfInterestedAliens(0.3), False)
    assert on[K.P_E_ON] == on[K.P_A_ON] == 1
    assert on[K.P_RULE] == RULES.index("lowest") and on[K.P_DEPENDENT] == 0.3
    assert on[K.P_SENSE2] == float(config.explorer_sensing_range) ** 2
    for explorers in (PythonNearest(), NearestExplorers(n_groups=2), None):
        off = loop_plan(config, explorers, PythonSelf(), False)
        assert off[K.P_E_ON] == off[K.P_A_ON] == 0


@pytest.mark.parametrize("n", [0, 1, 7, 8, 9, 15, 16, 17, 127, 128, 129, 136, 255, 256, 1000, 4099])
def test_numpy_sum_is_numpys_sum(n: int) -> None:
    rng = np.random.default_rng(n)
    for scale in (1e-3, 1.0, 1e4):
        x = rng.random(n) * scale
        assert 0.0 + numpy_sum(x, 0, n) == x.sum()
        if n > 4:
            assert numpy_sum(x, 2, n - 4) == x[2 : n - 2].sum()


def test_numpy_sum_fails_a_plain_running_sum() -> None:
    """The pairwise order matters: a running sum differs on some input (so the test above
    can fail)."""
    rng = np.random.default_rng(0)
    differs = 0
    for _ in range(200):
        x = rng.random(100) * 1e3
        running = 0.0
        for v in x:
            running += v
        differs += running != x.sum()
    assert differs > 0


def _random_states(seed: int) -> Any:
    """Simulators part-way through trials of random sizes, energies and HP scattered (some
    explorers too weak to pay a communication round in full), no policy."""
    rng = np.random.default_rng(seed)
    for _ in range(40):
        n_e, n_a = int(rng.integers(1, 45)), int(rng.integers(1, 45))
        config = ExploreConfig.for_teams(n_e, n_a, n_mountains=int(rng.integers(0, 3)))
        sim = Simulator(config, None, None, int(rng.integers(1 << 30)))
        sim.step(int(rng.integers(0, 900)), stop_at_decision=False)
        s = sim.state
        s.energy[:] *= rng.random(s.energy.shape) * 1.2
        weak = rng.random(n_e) < 0.3
        s.energy[:n_e][weak] = rng.random(int(weak.sum())) * config.communication_cost * 2
        s.alive[:] &= rng.random(s.alive.shape) < 0.9
        s.counters[C_E_ENERGY] = 0.0  # (so that the decision's sum shows in full)
        yield sim


def _arrays(s: Any) -> dict[str, Any]:
    return {name: getattr(s, name).copy() for name in STATE}


def test_one_decision_in_the_loop_is_the_python_decision_and_its_orders() -> None:
    for sim in _random_states(11):
        config, s = sim.config, sim.state
        for rule, comm in (("nearest", 1), ("highest", 2), ("lowest-hp", 0)):
            policy = NearestExplorers(rule=rule, comm_rounds=comm)
            plan = loop_plan(config, policy, SelfInterestedAliens(), False)
            twin = copy.deepcopy(sim)
            K.decide_explorers(s.pos, s.hp, s.energy, s.alive, s.unit, s.group, s.target,
                               s.move, s.formation, s.counters, s.new_pending,
                               s.died_pending, s.n_explorers, plan)  # fmt: skip
            twin.apply_explorer_orders(policy.decide(twin.explorer_view(), twin.rng))
            got, want = _arrays(s), _arrays(twin.state)
            for name in STATE:
                assert np.array_equal(got[name], want[name]), name
            # the aliens: the draws taken ahead from the same generator
            draws, drawn = copy.deepcopy(sim.rng).random(s.n_aliens), np.zeros(1, np.int64)
            perceived, needing = K.aliens_needing(s.pos, s.alive, s.target, s.n_explorers, plan)
            K.decide_aliens(s.pos, s.alive, s.target, s.mode, s.counters, s.n_explorers, plan,
                            perceived, needing, draws, drawn)  # fmt: skip
            twin.apply_alien_orders(SelfInterestedAliens().decide(twin.alien_view(), twin.rng))
            for name in ("target", "mode", "counters"):
                assert np.array_equal(getattr(s, name), getattr(twin.state, name)), name
            assert drawn[0] == needing.size
            assert copy.deepcopy(sim.rng).random(drawn[0] + 1)[-1] == twin.rng.random()


def test_target_keys_are_the_rankers_keys() -> None:
    rng = np.random.default_rng(3)
    for _ in range(300):
        n_e, n_a = int(rng.integers(2, 60)), int(rng.integers(2, 12))
        pos = rng.random((n_e + n_a, 2)) * rng.choice([1.0, 300.0, 1e4])
        hp, energy = rng.random(n_e + n_a) * 100, rng.random(n_e + n_a) * 100
        living = np.flatnonzero(rng.random(n_e) < 0.8)
        if living.size == 0:
            continue
        candidates = np.flatnonzero(rng.random(n_a) < 0.7)
        if candidates.size < 2:
            continue
        aliens = n_e + candidates
        d = pairwise_distances(pos[living][None], pos[aliens][None])
        for code, rule in enumerate(RULES):
            got = K.target_keys(code, pos, hp, energy, living, candidates, n_e, 0.9)
            want = rule_keys(rule, d, np.ones((1, living.size), dtype=bool),
                             (0.9 * energy[aliens])[None], hp[aliens][None])[0]  # fmt: skip
            assert np.array_equal(got, want), rule


def test_the_draws_given_back_leave_the_generator_as_the_draws_used() -> None:
    for bits, half in ((np.random.PCG64, True), (np.random.PCG64DXSM, False)):
        for used in (0, 1, 5, 40):
            a, b = np.random.Generator(bits(7)), np.random.Generator(bits(7))
            if half:  # (leaves a buffered 32-bit half)
                a.integers(0, 10, size=3)
                b.integers(0, 10, size=3)
            kept, ahead = K.draw_ahead(a, 40)
            assert np.array_equal(ahead[:used], b.random(used))
            K.give_back(a, kept, used, 40)
            assert a.bit_generator.state == b.bit_generator.state
            assert np.array_equal(a.integers(0, 10, size=9), b.integers(0, 10, size=9))
            assert a.random() == b.random()


def test_run_state_without_draws_returns_at_the_aliens_decision() -> None:
    config = ExploreConfig.for_teams(8, 8)
    sim = Simulator(config, None, None, 0)
    plan = loop_plan(config, None, SelfInterestedAliens(), False)
    for _ in range(200):
        ev, _ = loop.run_state(sim.state, sim._params, sim._polys_e, sim._polys_a, sim._post,
                               5000, False, EV_EXPLORER, None, plan)  # fmt: skip
        if ev & EV_ALIEN or sim.done:
            break
        sim.apply_explorer_orders(NearestExplorers().decide(sim.explorer_view(), sim.rng))
    assert ev & EV_ALIEN and sim.state.counters[C_A_DECISIONS] == 0  # (Python decides it)


def test_the_rng_read_mid_trial_is_where_the_draws_used_leave_it() -> None:
    config = ExploreConfig.for_teams(25, 25)
    fast = Simulator(config, NearestExplorers(), SelfInterestedAliens(), 6)
    slow = Simulator(config, PythonNearest(), PythonSelf(), 6)
    for ticks in (300, 700, 1500):
        fast.step(ticks, stop_at_decision=False)
        slow.step(ticks, stop_at_decision=False)
        assert fast.result() == slow.result()
        assert fast.rng.random() == slow.rng.random()  # (a draw in between: both take it)
    twin = pickle.loads(pickle.dumps(fast))  # (mid-trial, draws lent again)
    fast.run(), twin.run(), slow.run()
    assert fast.result() == twin.result() == slow.result()
