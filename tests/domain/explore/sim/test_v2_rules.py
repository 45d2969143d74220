"""The rules of explore_v2 (docs/explore-domain.md, "The rules of explore_v2"): each test
plays a scene with its rule on and off, and fails if the rule is switched off."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.domain.explore import (
    ADVANCE,
    ATTACK,
    DEFEND,
    HOLD,
    RETREAT,
    ExploreConfig,
    SelfInterestedAliens,
    Simulator,
)
from gutree.domain.explore.sim.params import attack_reaches, pack_params
from gutree.domain.explore.sim.rules.bodies import (
    STATED_MEAN_OVERLAP_FRACTION,
    STATED_OVERLAP_FRACTION,
    separate,
)
from gutree.domain.explore.sim.rules.formations import formation_offsets
from gutree.domain.explore.sim.world import start_positions
from gutree.errors import ConfigError
from gutree.policies import make_alien_policy, make_explorer_policy
from helpers.crafted import make_crafted, order

#: explore_v1's bodies and reach, a step long enough for short scenes, explore_v0's map.
WORLD = {"bodies": True, "reach": "surface", "formation_spacing": 7.0, "step_length": 0.3}
GUARD = {"alien_reaction_range": 21.0, "alien_leash": 2.0}


def _guarded(on: bool, explorers: list[tuple[float, float]], aliens: list[tuple[float, float]],
             dependent_prob: float = 0.5) -> Simulator:  # fmt: skip
    """Explorers on external orders (HOLD), self-interested aliens, placed by hand."""
    cfg = ExploreConfig.explore_v0(n_explorers=len(explorers), n_aliens=len(aliens),
                                   alien_guard=on, **WORLD, **GUARD)  # fmt: skip
    sim = Simulator(cfg, None, SelfInterestedAliens(dependent_prob), 0)
    sim.place_agents(explorers, aliens)
    order(sim, [-1] * len(explorers), move=HOLD)
    return sim


@pytest.mark.parametrize("on", [True, False])
def test_a_guarding_alien_waits_at_its_post_until_an_explorer_is_within_its_reaction_range(
    on: bool,
) -> None:
    sim = _guarded(on, [(75.0, 56.0)], [(100.0, 56.0)])  # 25 apart: sensed, not reacted to
    sim.step(200, stop_at_decision=False)
    moved = float(np.hypot(*(sim.state.pos[1] - (100.0, 56.0))))
    assert bool(moved == 0.0 and sim.state.target[1] == -1) is on


@pytest.mark.parametrize("on", [True, False])
def test_a_guarding_alien_does_not_leave_its_leash(on: bool) -> None:
    sim = _guarded(on, [(81.0, 56.0)], [(100.0, 56.0)])  # 19 apart: within its reaction range
    far = 0.0
    for _ in range(300):
        sim.step(1, stop_at_decision=False)
        far = max(far, float(np.hypot(*(sim.state.pos[1] - (100.0, 56.0)))))
    assert sim.state.target[1] == 0
    assert bool(far <= GUARD["alien_leash"] + 1e-9) is on
    assert far >= GUARD["alien_leash"] - 1e-9  # it does go out to meet the explorer


@pytest.mark.parametrize("on", [True, False])
def test_a_guarding_alien_walks_back_to_its_post_when_its_target_is_gone(on: bool) -> None:
    sim = _guarded(on, [(81.0, 56.0)], [(100.0, 56.0)])
    sim.step(100, stop_at_decision=False)
    order(sim, [-1], move=RETREAT)  # the explorer walks back to the start, out of range
    sim.step(1500, stop_at_decision=False)
    home = float(np.hypot(*(sim.state.pos[1] - (100.0, 56.0))))
    assert bool(home <= 1e-9) is on


@pytest.mark.parametrize("on", [True, False])
def test_a_guarding_alien_joins_a_fight_only_within_its_own_reaction_range(on: bool) -> None:
    # alien 0 is 20 from the explorer (reacts), alien 1 is 25 from it (sensed, not reacted
    # to) and 15 from alien 0 (a neighbour); alien 1 always follows its neighbours.
    sim = _guarded(on, [(80.0, 56.0)], [(100.0, 56.0), (100.0, 41.0)], dependent_prob=1.0)
    sim.step(5, stop_at_decision=False)
    assert sim.state.target[1] == 0
    assert bool(sim.state.target[2] == -1) is on


def _band(on: bool, n: int) -> np.ndarray:
    """Distances of ``n`` attacking explorers (five abreast) to an alien that cannot die."""
    ex = [(60.0 - 7.0 * (k // 5), 42.0 + (k % 5) * 7) for k in range(n)]
    sim = make_crafted(ex, [(80.0, 56.0)], attack_band=on, alien_hp_per_hit=1e-9, **WORLD)
    order(sim, [0] * n, formation=ATTACK, move=ADVANCE)
    sim.step(1500, stop_at_decision=False)
    d: np.ndarray = np.hypot(*(sim.state.pos[:n] - sim.state.pos[n]).T)
    return d


@pytest.mark.parametrize("on", [True, False])
def test_an_attacking_band_closes_until_every_member_can_reach_its_target(on: bool) -> None:
    reach = attack_reaches(make_crafted([(20.0, 20.0)], [(90.0, 60.0)], **WORLD).config)
    d = _band(on, 20)
    assert bool((d <= reach["explorer_reach"] + 1e-9).all()) is on


def _defend(on: bool) -> list[tuple[float, float]]:
    """Five defending explorers against an alien 13 away: (centroid x, distance) a while."""
    ex = [(60.0 + 3 * (k % 3), 50.0 + 7 * (k // 3)) for k in range(5)]
    sim = make_crafted(ex, [(75.0, 56.0)], defend_away=on, alien_hp_per_hit=1e-9, **WORLD)
    order(sim, [0] * 5, formation=DEFEND, move=ADVANCE)
    out = []
    for _ in range(6):
        sim.step(60, stop_at_decision=False)
        c = sim.state.pos[:5].mean(axis=0)
        out.append((float(c[0]), float(np.hypot(*(c - sim.state.pos[5])))))
    return out


@pytest.mark.parametrize("on", [True, False])
def test_a_defending_unit_moves_away_until_out_of_reach_then_walks_on(on: bool) -> None:
    cfg = make_crafted([(20.0, 20.0)], [(90.0, 60.0)], **WORLD).config
    polygon = cfg.formation_spacing / (2 * np.sin(np.pi / 5))  # the pentagon's circumradius
    out = _defend(on)
    escaped = bool(out[-1][1] >= attack_reaches(cfg)["alien_reach"] + polygon - 1e-6)
    walked_on = bool(out[-1][0] > out[0][0] + 10.0)  # towards the treasure (x grows)
    assert escaped is on
    assert walked_on is on


def test_explore_v2_patrols_in_one_y_arrow_with_a_third_of_the_team_on_each_arm() -> None:
    v2, v1 = ExploreConfig.explore_v2(), ExploreConfig.explore_v1()
    for cfg, arrows in ((v2, 1), (v1, 3)):  # explore_v1: arrows of ten
        off = formation_offsets(0, cfg.n_explorers, cfg.formation_spacing, cfg.patrol_arm)
        junctions = int(np.sum(np.all(np.isclose(off[:, None, :], off[None, :, :]), axis=2)))
        depth = np.ptp(off[:, 0]) / cfg.formation_spacing
        assert junctions == cfg.n_explorers  # no two slots on one point
        assert bool(depth > 8 * np.sqrt(0.5) + 8 - 1e-9) is (arrows == 1)  # arms of 8 at 25
    pos = start_positions(v2)
    assert pos[:, 0].max() < v2.alien_zone_x_min - 30.0  # the tip stays 40 from the zone


def _crowd(passes: int) -> int:
    cfg = ExploreConfig.explore_v1(n_explorers=25, n_aliens=1, body_passes=passes)
    rng = np.random.default_rng(0)
    pos = np.vstack([60.0 + rng.normal(0.0, 2.0, size=(25, 2)), [[120.0, 80.0]]])
    alive = np.ones(26, dtype=np.bool_)
    none = np.zeros((0, 0, 2))
    return int(separate(pos, alive, pack_params(cfg), none, none, 25))


def test_explore_v2_makes_at_most_its_stated_passes_a_tick() -> None:
    assert _crowd(6) == 6
    assert _crowd(0) > 6  # explore_v1: passes until settled


def _overlaps(policy: str, n_e: int, n_a: int, seed: int) -> tuple[float, float]:
    """The largest overlap of two living bodies after any tick of a trial, as a fraction
    of their two radii, and the mean over the ticks of each tick's largest."""
    cfg = ExploreConfig.explore_v2(n_explorers=n_e, n_aliens=n_a)
    sim = Simulator(cfg, make_explorer_policy(policy), make_alien_policy("self"), seed)
    radius = np.where(np.arange(cfg.n_agents) < n_e, cfg.explorer_body_radius,
                      cfg.alien_body_radius)  # fmt: skip
    largest = []
    while not sim.done:
        sim.step(1)
        live = np.flatnonzero(sim.state.alive)
        p = sim.state.pos[live]
        d = np.hypot(p[:, None, 0] - p[None, :, 0], p[:, None, 1] - p[None, :, 1])
        both = radius[live][:, None] + radius[live][None, :]
        frac = (both - d) / both
        np.fill_diagonal(frac, 0.0)
        largest.append(max(float(frac.max()), 0.0))
    return max(largest), float(np.mean(largest))


@pytest.mark.slow
@pytest.mark.parametrize(
    ("policy", "n_e", "n_a"),
    [("gut-fc", 25, 25), ("qmix-greedy", 20, 30), ("gut-nc", 30, 20)],
)
def test_explore_v2_contacts_keep_their_stated_tolerance(policy: str, n_e: int, n_a: int) -> None:
    worst, mean = _overlaps(policy, n_e, n_a, 1)
    assert worst <= STATED_OVERLAP_FRACTION
    assert mean <= STATED_MEAN_OVERLAP_FRACTION


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("alien_reaction_range", -1.0, "ExploreConfig.alien_reaction_range: must be > 0, got -1.0"),
        ("alien_leash", -0.5, "ExploreConfig.alien_leash: must be >= 0, got -0.5"),
        ("alien_guard", 1, "ExploreConfig.alien_guard: must be true or false, got 1"),
        ("attack_band", "yes", "ExploreConfig.attack_band: must be true or false, got 'yes'"),
        ("defend_away", None, "ExploreConfig.defend_away: must be true or false, got None"),
        ("body_passes", 65, "ExploreConfig.body_passes: must be an integer in [0, 64]"),
        ("nc_reading", "all", "ExploreConfig.nc_reading: must be one of neighbours-perceived"),
    ],
)
def test_a_bad_value_of_an_explore_v2_field_is_one_error_naming_it(
    field: str, value: object, message: str
) -> None:
    with pytest.raises(ConfigError) as err:
        ExploreConfig.explore_v2(**{field: value})
    assert str(err.value).startswith(message)
    assert "\n" not in str(err.value)
