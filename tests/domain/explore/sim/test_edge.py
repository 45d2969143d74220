"""Adapting The Edge: past two mountains without collision; stop on a tie; tie-break."""

from __future__ import annotations

import numpy as np

from gutree.domain.explore import ADVANCE, ExploreConfig, Simulator
from gutree.domain.explore.sim.mountains import mountain_polygons
from gutree.domain.explore.sim.rules.edge import edge_side, inside, ray_hit
from helpers.crafted import make_crafted, order


def no_collision(sim: Simulator) -> bool:
    """No living explorer's body overlaps a mountain."""
    c = sim.config
    polys = mountain_polygons(c, c.explorer_body_radius * 0.999)
    n_e = c.n_explorers
    return all(
        inside(float(x), float(y), polys) < 0
        for (x, y), alive in zip(sim.state.pos[:n_e], sim.state.alive[:n_e], strict=True)
        if alive
    )


def test_group_passes_two_mountains_to_the_goal_without_collision() -> None:
    cfg = ExploreConfig.from_dict({"n_explorers": 25, "n_aliens": 1, "n_mountains": 2})
    sim = Simulator(cfg, None, None, 3)
    sim.state.pos[cfg.n_explorers] = (0.0, 0.0)  # an alien far from the route
    order(sim, [-1] * 25, move=ADVANCE)
    used_edge = False
    while not sim.done:
        sim.step(2, stop_at_decision=False)
        used_edge |= bool((sim.state.edge_dir[: cfg.n_explorers] != 0).any())
        assert no_collision(sim)
    assert sim.won
    assert used_edge  # the mountains were in the way: the algorithm steered


def test_a_lone_explorer_head_on_stops_on_the_tie_then_breaks_it() -> None:
    sim = make_crafted(
        [(14.0, 56.0)], [(0.0, 0.0)], n_mountains=1, edge_tie_wait=30, alien_sensing_range=5.0
    )
    order(sim, [-1], move=ADVANCE)
    while sim.state.edge_wait[0] == 0:
        sim.step(1, stop_at_decision=False)
    stopped_at = sim.state.pos[0].copy()
    # waiting out the tie (n = m = 0 collision-free agents on each side)
    sim.step(29, stop_at_decision=False)
    assert np.array_equal(sim.state.pos[0], stopped_at)
    assert sim.state.edge_wait[0] == 30
    # the tie-break: +tangent when both sides are equally close to the goal
    sim.step(1, stop_at_decision=False)
    assert sim.state.edge_dir[0] == 1
    assert not np.array_equal(sim.state.pos[0], stopped_at)
    while not sim.done:
        sim.step(100, stop_at_decision=False)
        assert no_collision(sim)
    assert sim.won


def test_moves_to_the_side_with_more_collision_free_agents() -> None:
    pos = np.array([[0.0, 0.0], [5.0, 3.0], [6.0, 4.0], [5.0, -3.0]])
    clear = np.array([False, True, True, True])
    # collision point (10, 0), tangent +y: two agents on the +y side, one on the -y side
    assert edge_side(10.0, 0.0, 0.0, 1.0, pos, clear, 0) == 1
    assert edge_side(10.0, 0.0, 0.0, -1.0, pos, clear, 0) == -1
    clear[2] = False
    assert edge_side(10.0, 0.0, 0.0, 1.0, pos, clear, 0) == 0  # tie: stop


def test_ray_hit_finds_the_nearest_collision_point() -> None:
    square = np.array([[[10.0, -1.0], [12.0, -1.0], [12.0, 1.0], [10.0, 1.0]]])
    t, ex, ey = ray_hit(0.0, 0.0, 1.0, 0.0, 50.0, square)
    assert t == 10.0 and (ex, ey) == (0.0, -1.0)
    t, _, _ = ray_hit(0.0, 0.0, 1.0, 0.0, 5.0, square)
    assert t == np.inf
