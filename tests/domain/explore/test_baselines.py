"""Default policies, group splits and formation shapes."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.domain.explore import (
    ATTACK,
    DEFEND,
    DEPENDENT,
    INDEPENDENT,
    PATROL,
    AlienPolicy,
    ExploreConfig,
    ExplorerPolicy,
    NearestExplorers,
    SelfInterestedAliens,
    Simulator,
)
from gutree.domain.explore.sim.rules.formations import assign_groups, formation_offsets


def test_default_policies_satisfy_the_protocols() -> None:
    assert isinstance(NearestExplorers(), ExplorerPolicy)
    assert isinstance(SelfInterestedAliens(), AlienPolicy)


def test_nearest_patrols_when_no_alien_is_perceived() -> None:
    cfg = ExploreConfig.from_dict({"n_explorers": 4, "n_aliens": 3})
    sim = Simulator(cfg, None, None, 0)
    orders = NearestExplorers().decide(sim.explorer_view(), sim.rng)
    assert (orders.formation == PATROL).all() and (orders.target == -1).all()
    assert (orders.comm_rounds == 1).all()


def test_nearest_engages_the_alien_closest_to_the_team() -> None:
    cfg = ExploreConfig.from_dict({"n_explorers": 3, "n_aliens": 3})
    sim = Simulator(cfg, None, None, 0)
    sim.state.pos[:3] = [(50, 80), (52, 80), (54, 80)]
    sim.state.pos[3:] = [(64, 80), (58, 82), (150, 10)]
    orders = NearestExplorers().decide(sim.explorer_view(), sim.rng)
    assert orders.target.tolist() == [1, 1, 1]
    assert (orders.formation == ATTACK).all()
    two = NearestExplorers(n_groups=2).decide(sim.explorer_view(), sim.rng)
    assert sorted(two.target.tolist()) == [0, 1, 1]
    assert set(two.group.tolist()) == {0, 1}


def test_assign_groups_balances_sizes_and_takes_the_nearest() -> None:
    pos = np.array([[float(x), 0.0] for x in range(7)])
    alive = np.ones(7, dtype=bool)
    alive[3] = False
    group = assign_groups(pos, alive, np.array([[0.0, 0.0], [10.0, 0.0], [5.0, 0.0]]))
    sizes = np.bincount(group[alive], minlength=3)
    assert sizes.tolist() == [2, 2, 2]
    assert group[:2].tolist() == [0, 0] and group[5:].tolist() == [1, 1]


def test_alien_independent_takes_its_nearest_dependent_follows_neighbours() -> None:
    cfg = ExploreConfig.from_dict({"n_explorers": 2, "n_aliens": 2})
    sim = Simulator(cfg, None, None, 0)
    sim.state.pos[:2] = [(100, 80), (120, 80)]
    sim.state.pos[2:] = [(95, 80), (118, 85)]
    view = sim.alien_view()
    ind = SelfInterestedAliens(dependent_prob=0.0).decide(view, sim.rng)
    assert ind.target.tolist() == [0, 1] and (ind.mode == INDEPENDENT).all()
    sim.state.target[2] = 0  # alien 0 already hunts explorer 0
    dep = SelfInterestedAliens(dependent_prob=1.0).decide(sim.alien_view(), sim.rng)
    assert dep.target.tolist() == [0, 0] and dep.mode[1] == DEPENDENT


def test_formation_shapes() -> None:
    tri = formation_offsets(ATTACK, 10, 4.0)
    assert tri[0].tolist() == [0.0, 0.0]  # apex at the front point
    assert np.unique(np.round(tri[:, 0], 9)).size == 4  # rows of 1, 2, 3, 4
    poly = formation_offsets(DEFEND, 8, 4.0)
    centre = poly.mean(axis=0)
    radii = np.hypot(*(poly - centre).T)
    assert np.allclose(radii, radii[0])  # a regular polygon
    edges = np.hypot(*(poly - np.roll(poly, 1, axis=0)).T)
    assert np.allclose(edges, 4.0)
    arrow = formation_offsets(PATROL, 25, 4.0)
    assert arrow[:, 0].max() == pytest.approx(0.0)  # the column tip is the front point
    assert np.unique(arrow.round(9), axis=0).shape[0] == 25  # no two members share a slot


def test_the_explorer_view_shows_truth_for_perceived_aliens_only() -> None:
    cfg = ExploreConfig.from_dict({"n_explorers": 2, "n_aliens": 2})
    sim = Simulator(cfg, None, None, 0)
    sim.state.pos[:2] = [(50, 50), (52, 50)]
    sim.state.pos[2:] = [(60, 50), (150, 10)]
    sim.state.target[2:] = [1, 0]
    v = sim.explorer_view()
    assert v.perceived.tolist() == [[True, False], [True, False]]
    assert v.alien_perceived.tolist() == [True, False]
    assert v.alien_hp.tolist() == [100.0, 0.0]
    assert v.alien_positions[1].tolist() == [0.0, 0.0]
    assert v.alien_target is not None and v.alien_target.tolist() == [1, -1]
    assert v.observation.tolist() == [[False, True], [True, False]]
    assert v.hp_asc == 0.0
    assert not v.positions.flags.writeable
