"""Whole trials: a 25 vs 25 trial runs to the end; Algorithm 1's decision timing."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from gutree.domain.explore import (
    ExploreConfig,
    ExplorerOrders,
    ExplorerView,
    NearestExplorers,
    SelfInterestedAliens,
    Simulator,
    run_trial,
)


def test_a_25_vs_25_trial_runs_to_the_end() -> None:
    cfg = ExploreConfig()
    r = run_trial(cfg, NearestExplorers(), SelfInterestedAliens(), 0)
    assert 0 < r.steps <= cfg.step_limit
    assert r.won or r.explorers_alive == 0 or r.timed_out
    assert r.explorers_lost + r.explorers_alive == 25
    assert r.aliens_killed + r.aliens_alive == 25
    assert 0 <= r.explorer_hp_spent <= 25 * cfg.initial_hp + 1e-6
    assert r.explorer_hp_spent >= 100.0 * r.explorers_lost - 1e-9
    energy = (
        r.explorer_move_steps * cfg.explorer_move_cost
        + r.explorer_attacks * cfg.explorer_attack_cost
        + r.communication_rounds * cfg.communication_cost
    )
    # every energy unit spent is a movement step, an attack or a communication round
    # (less only where an agent ran dry mid-action)
    assert r.explorer_energy_spent == pytest.approx(energy, rel=1e-6) or (
        r.explorer_energy_spent < energy
    )
    assert r.decisions >= 1 and r.communication_rounds >= 1


def test_to_record_is_flat_snake_case_plain_scalars() -> None:
    cfg = ExploreConfig.from_dict({"n_explorers": 5, "n_aliens": 5})
    rec = run_trial(cfg, NearestExplorers(), SelfInterestedAliens(), 1).to_record()
    assert set(rec) == {f.name for f in dataclasses.fields(type(run_trial(
        cfg, NearestExplorers(), SelfInterestedAliens(), 1)))}  # fmt: skip
    for key, value in rec.items():
        assert key == key.lower() and " " not in key
        assert type(value) in (bool, int, float, str), key


@dataclasses.dataclass
class Recorder:
    """Wraps the default policy; records what each call was triggered by."""

    calls: list[tuple[int, bool, bool, bool]] = dataclasses.field(default_factory=list)
    inner: NearestExplorers = dataclasses.field(default_factory=NearestExplorers)
    last_targets: np.ndarray | None = None
    last_alive: np.ndarray | None = None

    @property
    def name(self) -> str:
        return "recorder"

    def reset(self, config: ExploreConfig, rng: np.random.Generator) -> None:
        self.calls.clear()

    def decide(self, view: ExplorerView, rng: np.random.Generator) -> ExplorerOrders:
        target_died = bool(
            self.last_targets is not None
            and any(view.died[t] for t in set(self.last_targets.tolist()) if t >= 0)
        )
        # an explorer died, or one without a living target started perceiving an alien
        other = False
        if self.last_targets is not None and self.last_alive is not None:
            lt = self.last_targets
            free = (lt < 0) | ~view.alien_alive[np.maximum(lt, 0)]
            contact = view.alive & free & view.perceived.any(axis=1)
            other = bool((self.last_alive & ~view.alive).any() or contact.any())
        self.calls.append((view.tick, bool(view.new_aliens.any()), target_died, other))
        orders = self.inner.decide(view, rng)
        self.last_targets = orders.target.copy()
        self.last_alive = view.alive.copy()
        return orders


def test_decisions_only_on_algorithm_1_events() -> None:
    cfg = ExploreConfig.from_dict({"n_explorers": 12, "n_aliens": 12})
    pol = Recorder()
    sim = Simulator(cfg, pol, SelfInterestedAliens(), 4)
    r = sim.run()
    assert r.decisions == len(pol.calls) >= 2
    for tick, new, target_died, other in pol.calls:
        assert new or target_died or other, f"decision at tick {tick} with nothing new"
    ticks = [c[0] for c in pol.calls]
    assert ticks == sorted(set(ticks))  # never twice in one tick


def test_the_redecision_period_adds_decisions() -> None:
    base = ExploreConfig.from_dict({"n_explorers": 12, "n_aliens": 12})
    periodic = base.replace(redecision_period=200)
    a = run_trial(base, NearestExplorers(), SelfInterestedAliens(), 4)
    b = run_trial(periodic, NearestExplorers(), SelfInterestedAliens(), 4)
    assert b.decisions > a.decisions
    assert b.decisions >= b.steps // 200


def test_bad_orders_name_the_field() -> None:
    cfg = ExploreConfig.from_dict({"n_explorers": 3, "n_aliens": 2})
    sim = Simulator(cfg, None, None, 0)
    bad = ExplorerOrders.patrol(3)
    bad = dataclasses.replace(bad, target=np.array([0, 5, -1]))
    with pytest.raises(ValueError, match=r"ExplorerOrders.target: values must be in \[-1, 1\]"):
        sim.apply_explorer_orders(bad)
    with pytest.raises(ValueError, match=r"ExplorerOrders.group: must be an integer array"):
        sim.apply_explorer_orders(dataclasses.replace(ExplorerOrders.patrol(3), group=np.zeros(2)))


def test_a_two_mountain_trial_runs_to_the_end_outside_the_mountains() -> None:
    from gutree.domain.explore.sim.mountains import mountain_polygons
    from gutree.domain.explore.sim.rules.edge import inside

    cfg = ExploreConfig.from_dict({"n_mountains": 2})
    sim = Simulator(cfg, NearestExplorers(), SelfInterestedAliens(), 8)
    polys_e = mountain_polygons(cfg, cfg.explorer_body_radius * 0.999)
    polys_a = mountain_polygons(cfg, cfg.alien_body_radius * 0.999)
    while not sim.done:
        sim.step(500)
        for k, (x, y) in enumerate(sim.state.pos):
            polys = polys_e if k < cfg.n_explorers else polys_a
            assert inside(float(x), float(y), polys) < 0, k
    r = sim.result()
    assert r.steps <= cfg.step_limit and (r.won or r.explorers_alive == 0 or r.timed_out)
