"""Alien policies: ``self`` (reused) and ``qmix-greedy`` (the greedy rule per alien)."""

from __future__ import annotations

import numpy as np

from gutree.domain.explore import INDEPENDENT, AlienView, ExploreConfig
from gutree.domain.explore.sim.perception import graph, within
from gutree.needs import NeedsConfig, winning_probability
from gutree.policies import QmixGreedyAliens

CFG = ExploreConfig()


def _alien_view(alien_pos, explorer_pos, explorer_hp, target=None) -> AlienView:
    apos = np.asarray(alien_pos, float)
    epos = np.asarray(explorer_pos, float)
    n_a, n_e = len(apos), len(epos)
    alive_a, alive_e = np.ones(n_a, bool), np.ones(n_e, bool)
    perceived = within(apos, alive_a, epos, alive_e, CFG.alien_sensing_range)
    tgt = np.full(n_a, -1, np.int64) if target is None else np.asarray(target, np.int64)
    valid = (tgt >= 0) & perceived[np.arange(n_a), np.maximum(tgt, 0)]
    return AlienView(
        tick=0,
        positions=apos,
        hp=np.full(n_a, 100.0),
        energy=np.full(n_a, 100.0),
        alive=alive_a,
        unit_attack_cost=np.full(n_a, 0.03),
        attack_ability=np.full(n_a, CFG.alien_gamma * 100),
        target=tgt,
        mode=np.zeros(n_a, np.int64),
        perceived=perceived,
        explorer_positions=epos,
        explorer_hp=np.asarray(explorer_hp, float),
        explorer_energy=np.full(n_e, 100.0),
        explorer_attack_ability=np.full(n_e, CFG.explorer_gamma * 100),
        explorer_alive=alive_e,
        neighbour_graph=graph(apos, alive_a, CFG.alien_sensing_range),
        needs_target=alive_a & ~valid,
    )


def test_attack_takes_the_weakest_defend_the_nearest() -> None:
    view = _alien_view([[100, 80]], [[110, 80], [120, 80]], [100.0, 20.0])
    rng = np.random.default_rng(0)
    attack = QmixGreedyAliens(attack_threshold=0.0).decide(view, rng)
    defend = QmixGreedyAliens(attack_threshold=1e9).decide(view, rng)
    assert attack.target.tolist() == [1]  # lowest HP
    assert defend.target.tolist() == [0]  # nearest
    assert attack.mode.tolist() == [INDEPENDENT]


def test_default_follows_the_aliens_w() -> None:
    # ten aliens together against two explorers, and one alien alone against two
    many = [[100 + k, 80] for k in range(10)] + [[30, 20]]
    view = _alien_view(many, [[112, 80], [125, 80], [35, 40], [40, 30]], [100, 20, 100, 50])
    orders = QmixGreedyAliens().decide(view, np.random.default_rng(0))
    cfg = NeedsConfig()
    t_a, r_a = cfg.alien_gamma * 100, cfg.alien_delta * 100
    t_e, r_e = cfg.explorer_gamma * 100, cfg.explorer_delta * 100
    for j in (0, 10):
        n = 1 + view.neighbours[j].sum()
        m = view.perceived[j].sum()
        w = float(winning_probability(t_a, r_a, t_e, r_e, n, m, cfg))
        seen = np.flatnonzero(view.perceived[j])
        if w >= 0.5:
            expect = seen[np.argmin(view.explorer_hp[seen])]
        else:
            d = np.hypot(*(view.explorer_positions[seen] - view.positions[j]).T)
            expect = seen[np.argmin(d)]
        assert orders.target[j] == expect


def test_valid_targets_are_kept_and_blind_aliens_get_none() -> None:
    view = _alien_view([[100, 80], [10, 150]], [[110, 80], [120, 80]], [100, 20], target=[0, 1])
    orders = QmixGreedyAliens(attack_threshold=0.0).decide(view, np.random.default_rng(0))
    assert orders.target.tolist() == [0, -1]
