"""The views are what their fields are defined to be (contract.ExplorerView and
AlienView): each array equal, bit for bit and dtype for dtype, to its definition written
with numpy from the state, read-only, and a copy (not the state's own memory)."""

from __future__ import annotations

import numpy as np
import pytest

from gutree.domain.explore import ExploreConfig, NearestExplorers, SelfInterestedAliens, Simulator
from gutree.domain.explore.codes import RETREAT
from gutree.domain.explore.sim.params import alien_engage_range, retreat_clear_ticks
from gutree.domain.explore.sim.perception import alien_view, explorer_view, graph


def _defined(s, c):  # type: ignore[no-untyped-def]
    """Every array field of the view from its definition (numpy, whole arrays)."""
    n_e = s.n_explorers
    e, a = slice(0, n_e), slice(n_e, None)
    dx = s.pos[e, None, 0] - s.pos[None, a, 0]
    dy = s.pos[e, None, 1] - s.pos[None, a, 1]
    r = c.explorer_sensing_range  # perception.in_range: squared distance <= r * r
    perceived = (dx * dx + dy * dy <= r * r) & s.alive[e, None] & s.alive[None, a]
    seen = perceived.any(axis=0)
    mask = seen.astype(np.float64)
    return {
        "positions": s.pos[e], "hp": s.hp[e], "energy": s.energy[e], "alive": s.alive[e],
        "unit_attack_cost": np.full(n_e, c.explorer_attack_cost),
        "attack_ability": c.explorer_gamma * s.energy[e],
        "defence_ability": c.explorer_delta * s.energy[e],
        "formation": s.formation[e], "group": s.group[e], "target": s.target[e],
        "move": s.move[e], "perceived": perceived, "alien_perceived": seen,
        "alien_positions": s.pos[a] * mask[:, None], "alien_hp": s.hp[a] * mask,
        "alien_energy": s.energy[a] * mask, "alien_alive": seen & s.alive[a],
        "alien_unit_attack_cost": c.alien_attack_cost * mask,
        "alien_attack_ability": c.alien_gamma * s.energy[a] * mask,
        "alien_defence_ability": c.alien_delta * s.energy[a] * mask,
        "new_aliens": s.new_pending, "died": s.died_pending, "hp_uc": s.hp_uc,
        "treasure": np.array([c.treasure_x, c.treasure_y]),
        "alien_target": np.where(seen, s.target[a], -1),
        "alien_mode": np.where(seen, s.mode[a], 0),
        "retreating": (s.move[e] == RETREAT) & (s.unseen < retreat_clear_ticks(c)),
    }  # fmt: skip


CASES = pytest.mark.parametrize(
    ("world", "sides", "seed", "ticks"),
    [("explore_v2", (25, 25), 3, 1500), ("explore_v2", (20, 30), 4, 900),
     ("explore_v1", (30, 20), 5, 700), ("explore_v2", (3, 1), 7, 50),
     ("explore_v2", (60, 60), 8, 600)],
)  # fmt: skip


def _mid_trial(world: str, sides: tuple[int, int], seed: int, ticks: int):  # type: ignore[no-untyped-def]
    """The config and the state of a nearest-vs-self trial after ``ticks`` ticks."""
    c = ExploreConfig.for_teams(*sides, world=world)
    sim = Simulator(c, NearestExplorers(), SelfInterestedAliens(), seed)
    sim.step(ticks)
    return c, sim.state


def _assert_fields(view, wanted, owns) -> None:  # type: ignore[no-untyped-def]
    """Each wanted field of ``view`` equal to its definition byte for byte and dtype for
    dtype, read-only, and sharing no memory with the state's arrays ``owns``."""
    for name, want in wanted.items():
        got = getattr(view, name)
        assert got.dtype == want.dtype and got.shape == want.shape, name
        assert got.tobytes() == want.tobytes(), name
        assert not got.flags.writeable, name
        for own in owns:
            assert not np.shares_memory(got, own), name


def _assert_graph(got, want) -> None:  # type: ignore[no-untyped-def]
    assert got.indptr.tolist() == want.indptr.tolist()
    assert got.indices.tolist() == want.indices.tolist()


@CASES
def test_every_field_is_its_definition(world: str, sides: tuple[int, int], seed: int,
                                       ticks: int) -> None:  # fmt: skip
    c, s = _mid_trial(world, sides, seed, ticks)
    view = explorer_view(s, c)
    _assert_fields(view, _defined(s, c), (s.pos, s.hp, s.energy, s.alive, s.target, s.move,
                                          s.hp_uc))  # fmt: skip
    e = slice(0, s.n_explorers)
    assert view.hp_asc == float((c.initial_hp - s.hp[e]).mean())
    for got, radius in ((view.observation_graph, c.explorer_sensing_range),
                        (view.communication_graph, c.communication_range)):  # fmt: skip
        _assert_graph(got, graph(s.pos[e], s.alive[e], radius))
    assert view.tick == s.tick
    if sides == (25, 25):
        assert view.alien_perceived.any() and not view.alien_perceived.all()


def _alien_defined(s, c):  # type: ignore[no-untyped-def]
    """Every array field of the aliens' view from its definition (numpy)."""
    n_e = s.n_explorers
    e, a = slice(0, n_e), slice(n_e, None)
    dx = s.pos[a, None, 0] - s.pos[None, e, 0]
    dy = s.pos[a, None, 1] - s.pos[None, e, 1]
    r = alien_engage_range(c)
    perceived = (dx * dx + dy * dy <= r * r) & s.alive[a, None] & s.alive[None, e]
    tgt = s.target[a]
    valid = (tgt >= 0) & perceived[np.arange(tgt.size), np.maximum(tgt, 0)]
    return {
        "positions": s.pos[a], "hp": s.hp[a], "energy": s.energy[a], "alive": s.alive[a],
        "unit_attack_cost": np.full(s.n_aliens, c.alien_attack_cost),
        "attack_ability": c.alien_gamma * s.energy[a], "target": tgt, "mode": s.mode[a],
        "perceived": perceived, "explorer_positions": s.pos[e], "explorer_hp": s.hp[e],
        "explorer_energy": s.energy[e],
        "explorer_attack_ability": c.explorer_gamma * s.energy[e],
        "explorer_alive": s.alive[e], "needs_target": s.alive[a] & ~valid,
    }  # fmt: skip


@CASES
def test_every_alien_field_is_its_definition(world: str, sides: tuple[int, int], seed: int,
                                             ticks: int) -> None:  # fmt: skip
    c, s = _mid_trial(world, sides, seed, ticks)
    view = alien_view(s, c)
    wanted = _alien_defined(s, c)
    _assert_fields(view, wanted, (s.pos, s.hp, s.energy, s.alive, s.target, s.mode))
    a = slice(s.n_explorers, None)
    _assert_graph(view.neighbour_graph, graph(s.pos[a], s.alive[a], c.alien_sensing_range))
    if sides == (25, 25):  # some aliens hold a perceived target, some need one
        assert wanted["needs_target"].any() and (s.target[s.n_explorers :] >= 0).any()
