"""The rules of explore_v1 (opt-in): bodies, disengagement, needs events, the start layout."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.domain.explore import (
    ADVANCE,
    ATTACK,
    ExploreConfig,
    ExplorerOrders,
    NearestExplorers,
    SelfInterestedAliens,
    Simulator,
)
from gutree.domain.explore.layout import start_positions
from gutree.domain.explore.sim.rules.bodies import STATED_OVERLAP
from gutree.errors import ConfigError
from gutree.policies import EXPLORER_POLICIES, make_alien_policy, make_explorer_policy
from helpers.crafted import make_crafted, order

#: Overlap tolerated between two living bodies after a tick (map units): the stated bound.
OVERLAP_TOLERANCE = STATED_OVERLAP


def _min_gap(sim: Simulator) -> float:
    s, c = sim.state, sim.config
    live = np.flatnonzero(s.alive)
    radius = np.where(np.arange(c.n_agents) < c.n_explorers, c.explorer_body_radius,
                      c.alien_body_radius)[live]  # fmt: skip
    d = np.hypot(*(s.pos[live, None, :] - s.pos[None, live, :]).transpose(2, 0, 1))
    gap = d - (radius[:, None] + radius[None, :])
    np.fill_diagonal(gap, np.inf)
    return float(gap.min()) if live.size > 1 else np.inf


@pytest.mark.slow
@pytest.mark.parametrize(("policy", "seed"), [("nearest", 3), ("gut-fc", 4), ("gut-nc", 3)])
def test_no_two_living_bodies_overlap_after_any_tick(policy: str, seed: int) -> None:
    cfg = ExploreConfig.explore_v1(step_limit=6_000)
    pol = NearestExplorers() if policy == "nearest" else make_explorer_policy(policy)
    sim = Simulator(cfg, pol, SelfInterestedAliens(), seed)
    worst = np.inf
    while not sim.done:
        sim.step(1)
        worst = min(worst, _min_gap(sim))
    assert worst >= -OVERLAP_TOLERANCE


@pytest.mark.parametrize("n_e", [20, 25, 30])
@pytest.mark.parametrize("n_a", [20, 25, 30])
def test_at_the_papers_sizes_no_explorer_starts_in_the_alien_zone(n_e: int, n_a: int) -> None:
    cfg = ExploreConfig.explore_v1(n_explorers=n_e, n_aliens=n_a)
    pos = start_positions(cfg)
    assert pos[:, 0].max() < cfg.alien_zone_x_min
    assert _min_gap(Simulator(cfg, None, None, 0)) >= 0.0  # bodies apart at the start


@pytest.mark.parametrize("policy", list(EXPLORER_POLICIES))
def test_no_trial_of_any_policy_starts_won(policy: str) -> None:
    for n_e, n_a in ((20, 30), (25, 25), (30, 20)):
        cfg = ExploreConfig.explore_v1(n_explorers=n_e, n_aliens=n_a)
        sim = Simulator(cfg, make_explorer_policy(policy), make_alien_policy("self"), 1)
        sim.step(2)
        assert not sim.done and sim.tick == 2


@pytest.mark.parametrize(
    ("changes", "start"),
    [
        ({"n_explorers": 60}, "ExploreConfig.{n_explorers, formation_spacing, map_width, "
         "map_height}: explorer 57 would start at (5.8, 1.3), outside the map; 2 of 60 "
         "explorers do"),
        ({"formation_spacing": 10.0}, "ExploreConfig.{n_explorers, formation_spacing, "
         "map_width, map_height}: explorer 23 would start at (3.0, 112.6), outside the map"),
        ({"n_explorers": 60, "map_height": 300.0, "start_y": 150.0, "treasure_y": 150.0},
         "ExploreConfig.{n_explorers, formation_spacing, start_x, treasure_x, "
         "circling_radius}: explorer 58 would start at (139.6, 149.1), within "
         "circling_radius = 18.0 of the treasure (won at tick 0)"),
    ],
)  # fmt: skip
def test_explore_v0_layouts_won_at_tick_1_are_refused_naming_the_fields(changes, start) -> None:
    # explore_v0 accepted these and reported a win at tick 1 (the arrow's arms reached
    # the treasure's circle); the alien-zone check applies to explore_v1 only
    with pytest.raises(ConfigError) as err:
        ExploreConfig.explore_v0(**changes)
    assert str(err.value).startswith(start), str(err.value)


def test_a_v1_layout_in_the_alien_zone_is_refused() -> None:
    with pytest.raises(ConfigError, match=r"^ExploreConfig\.\{n_explorers, formation_spacing, "
                       r"start_x, alien_zone_x_min, alien_zone_margin\}: explorer \d+ would "
                       r"start at .*inside the alien zone"):  # fmt: skip
        ExploreConfig.explore_v1(start_x=50.0)


def test_the_world_is_the_declaration_the_config_was_made_from() -> None:
    assert ExploreConfig.explore_v0().world == "explore_v0"
    assert ExploreConfig() == ExploreConfig.explore_v2()  # explore_v2 is the default world
    assert ExploreConfig.explore_v1().world == "explore_v1"
    # rules switched off or on do not relabel a config: it lists what differs instead
    v1_off = ExploreConfig.explore_v1(bodies=False, disengage="never")
    assert v1_off.world == "explore_v1"
    assert v1_off.differences() == {"bodies": False, "disengage": "never"}
    v0_on = ExploreConfig.explore_v0(reach="surface")
    assert v0_on.world == "explore_v0" and v0_on.differences() == {"reach": "surface"}
    assert ExploreConfig.from_dict(v0_on.to_dict()) == v0_on


class _Watching:
    """Explorers that keep their target; records the ticks it is called at."""

    name = "watching"
    needs_watch = (10.0, 10.0)

    def __init__(self) -> None:
        self.ticks: list[int] = []

    def reset(self, config, rng):  # type: ignore[no-untyped-def]
        pass

    def decide(self, view, rng):  # type: ignore[no-untyped-def]
        self.ticks.append(view.tick)
        n = view.n_explorers
        return ExplorerOrders(np.full(n, ATTACK), np.zeros(n, np.int64), np.zeros(n, np.int64),
                              np.zeros(n, np.int64), np.full(n, ADVANCE))  # fmt: skip


@pytest.mark.parametrize("events", [True, False])
def test_the_needs_event_fires_at_the_tick_a_need_becomes_unmet(events: bool) -> None:
    cfg = ExploreConfig.from_dict({"n_explorers": 1, "n_aliens": 1, "needs_events": events})
    policy = _Watching()
    sim = Simulator(cfg, policy, SelfInterestedAliens(dependent_prob=0.0), 0)
    sim.state.pos[0], sim.state.pos[1] = (60.0, 56.0), (68.0, 56.0)
    sim.state.hp[0] = 10.1  # one alien hit (0.15 at full energy) takes it below 10
    while sim.state.hp[0] >= 10.0:
        sim.step(1)
    crossed = sim.tick  # the tick whose fight took HP below 10
    sim.step(1)
    assert (crossed in policy.ticks) is events  # decided at the next sense, before acting


def test_disengagement_latches_once_few_enough_survive() -> None:
    sim = make_crafted([(60.0, 56.0), (60.0, 70.0)], [(66.0, 56.0)], disengage="fraction",
                       disengage_fraction=0.5)  # fmt: skip
    order(sim, [0, 0], formation=ATTACK, move=ADVANCE)
    sim.state.hp[0] = 0.0
    sim.state.alive[0] = False
    sim.step(1, stop_at_decision=False)
    assert sim.state.counters[21] == 1.0  # C_DISENGAGED
    assert sim.result().disengaged_at == 0
    x0 = sim.state.pos[1, 0]
    sim.step(50, stop_at_decision=False)
    assert sim.state.pos[1, 0] > x0  # the survivor heads for the treasure (east)
