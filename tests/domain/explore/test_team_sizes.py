"""Start layouts that make sense at every team size, 1 to the limit on both sides
(sampled, not the full grid): every start position is valid, no trial ends before tick 2,
and a bad size is refused naming the field."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial import cKDTree

from gutree.domain.explore import ExploreConfig, NearestExplorers, SelfInterestedAliens, Simulator
from gutree.domain.explore.config import WORLDS
from gutree.domain.explore.layout import layout_problem, start_positions
from gutree.domain.explore.sim.world import initial_state
from gutree.errors import ConfigError
from gutree.limits import MAX_ALIENS, MAX_EXPLORERS
from gutree.policies import EXPLORER_POLICIES, make_explorer_policy

SIZES = st.one_of(st.integers(1, 40), st.integers(1, MAX_EXPLORERS))
#: Worlds up to this many agents in all also play two ticks (bigger ones: the start only;
#: a 1000 vs 1000 trial is measured by benchmarks/bench_scale.py).
PLAYED_AGENTS = 2000


@pytest.mark.slow
@settings(max_examples=40)
@given(SIZES, SIZES, st.sampled_from(WORLDS))
def test_every_team_size_gets_a_valid_start_and_plays_past_tick_1(
    n_e: int, n_a: int, world: str
) -> None:
    n_a = min(n_a, MAX_ALIENS)
    cfg = ExploreConfig.for_teams(n_e, n_a, world=world)
    assert cfg.world == world
    assert layout_problem(cfg) is None
    pos = start_positions(cfg)
    assert pos.shape == (n_e, 2)
    assert (pos >= 0).all() and (pos[:, 0] <= cfg.map_width).all()
    d2 = (pos[:, 0] - cfg.treasure_x) ** 2 + (pos[:, 1] - cfg.treasure_y) ** 2
    assert (d2 > cfg.circling_radius**2).all()
    if world != "explore_v0":  # every later world keeps the explorers out of the alien zone
        assert pos[:, 0].max() < cfg.alien_zone_x_min
    if n_e + n_a > PLAYED_AGENTS:  # the start is checked at every size; ticks cost more
        return
    sim = Simulator(cfg, NearestExplorers(), SelfInterestedAliens(), 0)
    sim.step(2)
    assert not sim.done and sim.tick == 2


@pytest.mark.parametrize("policy", EXPLORER_POLICIES)
@pytest.mark.parametrize("world", ["explore_v1", "explore_v2"])
def test_no_trial_of_any_policy_starts_won(world: str, policy: str) -> None:
    """At 1 to 5,000 a side (the start only at the largest; two ticks played up to 500 a
    side), every explorer policy's trial is running after its first ticks."""
    for n_e, n_a in ((1, 1), (1, 40), (40, 1), (25, 25), (500, 500), (MAX_EXPLORERS, 1)):
        cfg = ExploreConfig.for_teams(n_e, n_a, world=world)
        sim = Simulator(cfg, make_explorer_policy(policy), SelfInterestedAliens(), 0)
        assert not sim.done, (n_e, n_a)
        sim.step(2)
        assert not sim.done and sim.tick == 2, (n_e, n_a)


def test_the_paper_cells_keep_the_default_map() -> None:
    for n_e, n_a in ((20, 30), (20, 25), (25, 25), (25, 20), (30, 20)):
        cfg = ExploreConfig.for_teams(n_e, n_a)
        assert cfg.layout_scale == 1.0 and cfg == ExploreConfig(n_explorers=n_e, n_aliens=n_a)


@pytest.mark.parametrize(
    ("n_e", "n_a", "message"),
    [
        (0, 25, "ExploreConfig.n_explorers: must be an integer in [1, 5000], got 0"),
        (25, MAX_ALIENS + 1, f"ExploreConfig.n_aliens: must be an integer in [1, 5000], "
         f"got {MAX_ALIENS + 1}"),
    ],
)  # fmt: skip
def test_a_bad_team_size_is_refused_naming_the_field(n_e: int, n_a: int, message: str) -> None:
    with pytest.raises(ConfigError) as err:
        ExploreConfig.for_teams(n_e, n_a)
    assert str(err.value) == message


def test_large_teams_form_rows_of_arrows() -> None:
    cfg = ExploreConfig.for_teams(1000, 1000)
    pos = start_positions(cfg)
    depth = np.ptp(pos[:, 0])
    assert cfg.patrol_arm == 3 and depth < cfg.alien_zone_x_min
    d = np.hypot(*(pos[:, None, :] - pos[None, :, :]).transpose(2, 0, 1))
    np.fill_diagonal(d, np.inf)
    assert d.min() >= cfg.formation_spacing - 1e-9  # no two explorers closer than spacing


def test_the_largest_teams_get_a_valid_layout_quickly_built() -> None:
    """5000 a side (the limit): the layout is built and checked without running a tick
    (a trial at that size is slow today); explorers keep their spacing, aliens their zone."""
    cfg = ExploreConfig.for_teams(MAX_EXPLORERS, MAX_ALIENS)
    assert (cfg.n_explorers, cfg.n_aliens) == (5000, 5000)
    assert layout_problem(cfg) is None
    assert cfg.layout_scale == pytest.approx(np.sqrt(5000 / 25))
    pos = start_positions(cfg)
    assert pos.shape == (5000, 2) and pos[:, 0].max() < cfg.alien_zone_x_min
    assert (pos >= 0).all() and (pos[:, 1] <= cfg.map_height).all()
    nearest, _ = cKDTree(pos).query(pos, k=2)
    assert nearest[:, 1].min() >= cfg.formation_spacing - 1e-9
    s = initial_state(cfg, np.random.default_rng(0))
    aliens = s.pos[cfg.n_explorers :]
    assert aliens.shape == (5000, 2)
    assert (aliens[:, 0] >= cfg.alien_zone_x_min).all()
    assert (aliens[:, 0] <= cfg.alien_zone_x_max).all()
    assert (aliens[:, 1] >= cfg.alien_zone_margin).all()
    assert (aliens[:, 1] <= cfg.map_height - cfg.alien_zone_margin).all()
