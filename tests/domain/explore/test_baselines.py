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
from gutree.domain.explore.groups import assign_groups
from gutree.domain.explore.sim.rules.formations import formation_offsets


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
    assert not v.perceived.flags.writeable  # frozen in place, not copied
    assert not sim.alien_view().perceived.flags.writeable


def _self_interested_reference(policy: SelfInterestedAliens, view, rng):  # type: ignore[no-untyped-def]
    """The per-alien numpy loop that SelfInterestedAliens.decide compiled (the oracle)."""
    target, mode = view.target.copy(), view.mode.copy()
    needing = np.flatnonzero(view.needs_target)
    draws = rng.random(needing.size)
    n_e = view.explorer_hp.shape[0]
    for k, j in enumerate(needing):
        seen = np.flatnonzero(view.perceived[j])
        if seen.size == 0:
            target[j] = -1
            continue
        d = np.hypot(*(view.explorer_positions[seen] - view.positions[j]).T)
        choice = int(seen[int(np.argmin(d))])
        mode[j] = INDEPENDENT
        if draws[k] < policy.dependent_prob:
            mode[j] = DEPENDENT
            mates = view.neighbour_graph.neighbours(int(j))
            theirs = view.target[mates[view.target[mates] >= 0]]
            theirs = theirs[view.perceived[j][theirs]] if theirs.size else theirs
            if theirs.size:
                choice = int(np.argmax(np.bincount(theirs, minlength=n_e)))
        target[j] = choice
    return target, mode


@pytest.mark.parametrize("n", [3, 25, 120, 400])
def test_self_interested_aliens_decide_as_the_per_alien_loop(n: int) -> None:
    """Mid-trial views (random targets and modes, so that Dependent aliens find
    neighbours' targets, ties included): the orders equal the numpy loop's, and the
    random draws are the same."""
    rng = np.random.default_rng(n)
    for trial in range(6):
        cfg = ExploreConfig.for_teams(n, n)
        sim = Simulator(cfg, NearestExplorers(), SelfInterestedAliens(), trial)
        sim.step(int(rng.integers(0, 400)))
        s, n_e = sim.state, sim.state.n_explorers
        lost = rng.random(s.n_aliens) < 0.5  # half lose their target: they need one
        s.target[n_e:] = np.where(lost, -1, rng.integers(0, n_e, s.n_aliens))
        s.target[n_e:][rng.random(s.n_aliens) < 0.3] = rng.integers(0, 3)  # ties, crowds
        view = sim.alien_view()
        for prob in (0.0, 0.5, 1.0):
            policy = SelfInterestedAliens(dependent_prob=prob)
            want = _self_interested_reference(policy, view, np.random.default_rng(trial))
            got = policy.decide(view, np.random.default_rng(trial))
            assert np.array_equal(got.target, want[0]) and np.array_equal(got.mode, want[1])
            assert view.needs_target.any()
