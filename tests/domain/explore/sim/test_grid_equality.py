"""Every grid-based range query equals the all-pairs loop it replaced, bit for bit.

The reference (``reference_allpairs.py``) is the simulator's code as it was: a loop over
every agent in index order. Random worlds: 1 to 2000 agents a side (mostly small, a
handful large), maps from 1 to 3000 units, ranges from 0.5 to 60, agents on the map's
borders, on cell borders (multiples of a range), on top of each other, some dead, with
and without mountains. Then three trials (one to its end, two for their first hundreds of
ticks, up to 200 a side), grid against all-pairs, compared field by field.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

import helpers.reference_allpairs as ref
from gutree.domain.explore import ExploreConfig, Simulator
from gutree.domain.explore.contract import Adjacency
from gutree.domain.explore.env import observations as env
from gutree.domain.explore.env.spaces import N_ALIEN_ACTIONS, N_ALLY, N_ENEMY, N_EXPLORER_ACTIONS
from gutree.domain.explore.env.spaces import N_OWN as OWN_WIDTH
from gutree.domain.explore.sim import perception, simulator
from gutree.domain.explore.sim.mountains import regular_polygon
from gutree.domain.explore.sim.params import INDEX, pack_params
from gutree.domain.explore.sim.rules.bodies import separate
from gutree.domain.explore.sim.rules.units import formation_units
from gutree.policies import make_alien_policy, make_explorer_policy

WORLDS = 240
#: Agents a side: mostly small, some hundreds, a few of 2000.
SIZES = [1, 2, 3, 5, 8, 13, 25, 40, 60] * 25 + [150, 300, 500] * 4 + [250, 1000, 2000]


def _sides(k: int, rng: np.random.Generator) -> tuple[int, int]:
    if k < len(SIZES) - 2:
        return int(rng.integers(1, SIZES[k] + 1)), int(rng.integers(1, SIZES[k] + 1))
    return SIZES[k], int(rng.integers(1, SIZES[k] + 1))


def _snap(pos: np.ndarray, w: float, h: float, r: float, rng: np.random.Generator) -> None:
    """Some agents on the map's borders, on multiples of the range, on other agents."""
    n = pos.shape[0]
    for axis, size in ((0, w), (1, h)):
        pick = rng.random(n) < 0.08
        pos[pick, axis] = rng.choice([0.0, size], pick.sum())
        lattice = rng.random(n) < 0.08
        pos[lattice, axis] = np.minimum(np.floor(pos[lattice, axis] / r) * r, size)
    twins = np.flatnonzero(rng.random(n) < 0.08)
    if n > 1 and twins.size:
        pos[twins] = pos[rng.integers(0, n, twins.size)]
    near = np.flatnonzero(rng.random(n) < 0.05)  # exactly a range apart
    if n > 1 and near.size:
        pos[near] = pos[rng.integers(0, n, near.size)] + np.array([r, 0.0])


def world(k: int) -> dict[str, Any]:
    rng = np.random.default_rng(np.random.SeedSequence([7, k]))
    n_e, n_a = _sides(k, rng)
    if rng.random() < 0.5:
        n_e, n_a = n_a, n_e
    n = n_e + n_a
    w, h = (float(rng.choice([1.0, 60.0, 168.0, rng.uniform(1.0, 3000.0)])) for _ in range(2))
    e_range = float(rng.choice([15.0, rng.uniform(0.5, 60.0)]))
    a_range = float(rng.choice([30.0, rng.uniform(0.5, 60.0)]))
    pos = rng.uniform(0.0, 1.0, (n, 2)) * np.array([w, h])
    _snap(pos, w, h, float(rng.choice([e_range, a_range])), rng)
    return {
        "rng": rng, "n_e": n_e, "n_a": n_a, "pos": pos, "w": w, "h": h,
        "alive": rng.random(n) < rng.uniform(0.4, 1.0),
        "e_range": e_range, "a_range": a_range,
        "comm": e_range + float(rng.uniform(0.1, 40.0)),
        "mountains": int(rng.integers(0, 4)) if rng.random() < 0.5 else 0,
    }  # fmt: skip


def _perception(wd: dict[str, Any]) -> None:
    pos, alive, n_e = wd["pos"], wd["alive"], wd["n_e"]
    e2, a2 = wd["e_range"] ** 2, wd["a_range"] ** 2
    n_a = pos.shape[0] - n_e
    got = [np.zeros(n_a, bool), np.zeros(n_a, bool), np.zeros(max(n_e, 1), bool)]
    want = [np.zeros(n_a, bool), np.zeros(n_a, bool), np.zeros(max(n_e, 1), bool)]
    perception.contacts(pos, alive, n_e, e2, a2, *got)
    ref.contacts(pos, alive, n_e, e2, a2, *want)
    assert all(np.array_equal(g, x) for g, x in zip(got, want, strict=True))
    assert np.array_equal(perception.perceived_by_team(pos, alive, n_e, e2),
                          ref.perceived_by_team(pos, alive, n_e, e2))  # fmt: skip
    e, a = slice(0, n_e), slice(n_e, None)
    for (p, q), r in (((e, a), wd["e_range"]), ((a, e), wd["a_range"])):
        assert np.array_equal(perception.within(pos[p], alive[p], pos[q], alive[q], r),
                              ref._within(pos[p], alive[p], pos[q], alive[q], r * r))  # fmt: skip


def _graphs(wd: dict[str, Any]) -> None:
    pos, alive, n_e = wd["pos"], wd["alive"], wd["n_e"]
    for side, r in ((slice(0, n_e), wd["e_range"]), (slice(0, n_e), wd["comm"]),
                    (slice(n_e, None), wd["a_range"])):  # fmt: skip
        g = perception.graph(pos[side], alive[side], r)
        dense = ref.graph_dense(pos[side], alive[side], r)
        rows = np.repeat(np.arange(g.n), g.degrees())
        want_rows, want_cols = np.nonzero(dense)  # row-major: each row ascending
        assert np.array_equal(rows, want_rows) and np.array_equal(g.indices, want_cols)
        if g.n <= 300:
            assert np.array_equal(g.dense(), dense)
            assert np.array_equal(g.components(alive[side]), _components(dense, alive[side]))


def _components(dense: np.ndarray, alive: np.ndarray) -> np.ndarray:
    """Labels by breadth-first search over the dense matrix (lowest member first)."""
    label = np.full(alive.size, -1)
    count = 0
    for s in np.flatnonzero(alive):
        if label[s] >= 0:
            continue
        label[s], todo = count, [s]
        while todo:
            v = todo.pop()
            for k in np.flatnonzero(dense[v] & alive & (label < 0)):
                label[k] = count
                todo.append(k)
        count += 1
    return label


def _units(wd: dict[str, Any]) -> None:
    rng, pos, alive, n_e = wd["rng"], wd["pos"], wd["alive"], wd["n_e"]
    n = pos.shape[0]
    group, target = rng.integers(0, 2, n), rng.integers(-1, 2, n)
    move = np.where(rng.random(n) < 0.8, 0, rng.integers(1, 3, n))
    got, want = np.zeros(n, np.int64), np.zeros(n, np.int64)
    k1 = formation_units(pos, alive, group, target, move, n_e, wd["e_range"], got)
    k2 = ref.formation_units(pos, alive, group, target, move, n_e, wd["e_range"], want)
    assert k1 == k2 and np.array_equal(got, want)


def _polygons(wd: dict[str, Any], body: float) -> np.ndarray:
    rng = np.random.default_rng(len(wd["pos"]))
    polys = np.zeros((wd["mountains"], 6, 2))
    for m in range(wd["mountains"]):
        centre = rng.uniform(0.0, 1.0, 2) * np.array([wd["w"], wd["h"]])
        polys[m] = regular_polygon(centre, 0.1 * min(wd["w"], wd["h"]) + body, 6)
    return polys


def _bodies(wd: dict[str, Any]) -> None:
    p = pack_params(ExploreConfig())
    p[INDEX.map_width], p[INDEX.map_height] = wd["w"], wd["h"]
    polys_e, polys_a = _polygons(wd, p[INDEX.explorer_body_radius]), _polygons(wd, 5.0)
    got, want = wd["pos"].copy(), wd["pos"].copy()
    n_e = wd["n_e"]
    k1 = separate(got, wd["alive"], p, polys_e, polys_a, n_e)
    k2 = ref.separate(want, wd["alive"], p, polys_e, polys_a, n_e)
    assert k1 == k2 and np.array_equal(got, want)


@pytest.mark.parametrize("k", range(9))
def test_crowded_bodies_equal_the_all_pairs_passes(k: int) -> None:
    """Crowds pressed together (a team converging on its target), of 30 to 2,000 bodies
    (k >= 6: at most 160, where the grid may be one cell): pushes chain, bodies on one
    point are pushed far enough that the lists are made again, agents that have not
    moved skip each other, and still every pass pushes what the all-pairs loop pushes,
    bit for bit, with or without mountains."""
    rng = np.random.default_rng(np.random.SeedSequence([11, k]))
    n = int(rng.integers(161, 2001) if k < 6 else rng.integers(30, 161))
    n_e = int(rng.integers(n // 4, 3 * n // 4))
    cols = int(np.ceil(np.sqrt(n)))
    spacing = 10.0 + rng.uniform(1e-6, 2.0)  # no pair overlaps on the lattice (reach <= 10)
    pos = spacing * np.stack([np.arange(n) % cols, np.arange(n) // cols], 1).astype(float)
    pos = pos[rng.permutation(n)]  # indices not in lattice order
    jolted = rng.random(n) < rng.uniform(0.02, 0.2)  # a few pushed into their neighbours
    pos[jolted] += rng.uniform(-6.0, 6.0, (int(jolted.sum()), 2))
    core = np.flatnonzero(np.hypot(*(pos - pos.mean(0)).T) < spacing * cols * 0.15)
    pos[core] = pos[core].mean(0) + 0.5 * (pos[core] - pos[core].mean(0))  # a crushed core
    pos[rng.random(n) < 0.01] = pos[0]  # some on one point
    pos -= pos.min(0)
    w, h = (float(pos[:, a].max() * rng.choice([1.0, 1.5])) for a in (0, 1))  # on the edge too
    wd = {"pos": pos, "w": w, "h": h, "n_e": n_e, "alive": rng.random(n) < 0.95,
          "mountains": int(k % 3)}  # fmt: skip
    p = pack_params(ExploreConfig.explore_v1())  # bodies pass until settled (body_passes 0)
    p[INDEX.map_width], p[INDEX.map_height] = w, h
    polys_e, polys_a = _polygons(wd, p[INDEX.explorer_body_radius]), _polygons(wd, 5.0)
    got, want = pos.copy(), pos.copy()
    k1 = separate(got, wd["alive"], p, polys_e, polys_a, n_e)
    k2 = ref.separate(want, wd["alive"], p, polys_e, polys_a, n_e)
    assert k1 == k2 and k1 > (8 if k < 6 else 4) and np.array_equal(got, want)


def _env_orders(wd: dict[str, Any]) -> None:
    rng, pos, alive, n_e = wd["rng"], wd["pos"], wd["alive"], wd["n_e"]
    n = pos.shape[0]
    energy, hp = rng.choice([50.0, 100.0], n), rng.choice([20.0, 100.0], n)
    sense_e, sense_a = wd["e_range"] ** 2, wd["a_range"] ** 2
    for team in (False, True):
        actions = rng.integers(0, N_EXPLORER_ACTIONS, n)
        out = [np.zeros(n_e, np.int64) for _ in range(8)]
        r1 = env.explorer_orders(actions, pos, energy, hp, alive, n_e, sense_e, team, *out[:4])
        r2 = ref.explorer_orders(actions, pos, energy, hp, alive, n_e, sense_e, team, *out[4:])
        assert r1 == r2 and all(np.array_equal(a, b) for a, b in zip(out[:4], out[4:], strict=True))
    actions = rng.integers(0, N_ALIEN_ACTIONS, n)
    cur = np.where(rng.random(n) < 0.7, rng.integers(0, n_e, n), -1)
    out = [np.zeros(n - n_e, np.int64) for _ in range(4)]
    r1 = env.alien_orders(actions, pos, energy, hp, alive, n_e, sense_a, cur, *out[:2])
    r2 = ref.alien_orders(actions, pos, energy, hp, alive, n_e, sense_a, cur, *out[2:])
    assert r1 == r2 and np.array_equal(out[0], out[2]) and np.array_equal(out[1], out[3])


def _env_obs(wd: dict[str, Any]) -> None:
    rng, pos, alive, n_e = wd["rng"], wd["pos"], wd["alive"], wd["n_e"]
    n = pos.shape[0]
    q = env.pack_env_params(ExploreConfig())
    q[env.Q.explorer_sensing_range], q[env.Q.alien_sensing_range] = wd["e_range"], wd["a_range"]
    hp, energy = rng.uniform(0, 100, n), rng.uniform(0, 100, n)
    formation, move = rng.integers(0, 3, n), rng.integers(0, 3, n)
    target = np.where(rng.random(n) < 0.5, rng.integers(0, max(min(n_e, n - n_e), 1), n), -1)
    k_a, k_e = int(rng.integers(0, 5)), int(rng.integers(0, 5))
    agents = np.arange(n) if n <= 400 else rng.choice(n, 400, replace=False)
    for team in (False, True):
        shape = (agents.size, OWN_WIDTH + k_a * N_ALLY + k_e * N_ENEMY)
        got, want = np.ones(shape), np.ones(shape)
        args = (pos, hp, energy, alive, formation, move, target, n_e, q, 0.5, k_a, k_e, team)
        env.build_obs(got, agents, *args)
        ref.build_obs(want, agents, *args)
        assert np.array_equal(got, want)


@pytest.mark.parametrize("chunk", range(4))
def test_every_grid_query_equals_the_all_pairs_loop(chunk: int) -> None:
    """240 random worlds (split in 4 for the two test workers)."""
    for k in range(chunk, WORLDS, 4):
        wd = world(k)
        for check in (_perception, _graphs, _units, _bodies, _env_orders, _env_obs):
            check(wd)


def test_the_worlds_cover_the_sizes_and_the_edge_cases() -> None:
    """The generator makes what the module docstring says (so the test above can fail)."""
    worlds = [world(k) for k in range(WORLDS)]
    sizes = [max(w["n_e"], w["n_a"]) for w in worlds]
    assert min(sizes) == 1 and max(sizes) == 2000 and sum(s > 100 for s in sizes) >= 10
    assert sum(w["mountains"] > 0 for w in worlds) >= WORLDS // 4
    borders = sum(bool((w["pos"][:, 0] == w["w"]).any()) for w in worlds)
    twins = sum(len(np.unique(w["pos"], axis=0)) < len(w["pos"]) for w in worlds)
    dead = sum(not w["alive"].all() for w in worlds)
    assert borders >= WORLDS // 4 and twins >= WORLDS // 4 and dead >= WORLDS // 2


def _reference_views(monkeypatch: pytest.MonkeyPatch) -> None:
    """Route the simulator through the all-pairs reference (tick loop, units, views)."""
    monkeypatch.setattr(simulator, "run_state", ref.run_state)
    monkeypatch.setattr(simulator, "formation_units", ref.formation_units)
    monkeypatch.setattr(perception, "within", _within_all_pairs)
    monkeypatch.setattr(perception, "graph", _graph_all_pairs)


def _within_all_pairs(a: Any, alive_a: Any, b: Any, alive_b: Any, radius: float) -> Any:
    return ref._within(a, alive_a, b, alive_b, float(radius) * float(radius))


def _graph_all_pairs(pos: Any, alive: Any, radius: float) -> Adjacency:
    return Adjacency.from_dense(ref.graph_dense(pos, alive, radius))


#: The 60v60 trial to its end and the 200v200 one are the heaviest (slow; make test runs them).
TRIALS = [
    pytest.param(ExploreConfig.for_teams(60, 60, n_mountains=2), "gut-fc", "self", None,
                 marks=pytest.mark.slow),
    (ExploreConfig.for_teams(40, 40, world="explore_v1", n_mountains=2), "gut-pc", "qmix-greedy",
     800),
    pytest.param(ExploreConfig.for_teams(200, 200, world="explore_v1", n_mountains=2), "gut-nc",
                 "self", 300, marks=pytest.mark.slow),
    # the baselines the tick loop decides itself (baselines_kernel), its range queries too
    (ExploreConfig.for_teams(60, 60, n_mountains=2), "nearest", "self", 1500),
]  # fmt: skip


@pytest.mark.parametrize(("config", "policy", "aliens", "ticks"), TRIALS)
def test_trials_with_the_grid_equal_trials_all_pairs(
    config: ExploreConfig, policy: str, aliens: str, ticks: int | None,
    monkeypatch: pytest.MonkeyPatch,
) -> None:  # fmt: skip
    def play() -> tuple[Any, Simulator]:
        sim = Simulator(config, make_explorer_policy(policy), make_alien_policy(aliens), 11)
        if ticks is None:
            return sim.run(), sim
        sim.step(ticks, stop_at_decision=False)
        return sim.result(), sim

    got, sim_got = play()
    with monkeypatch.context() as m:
        _reference_views(m)
        want, sim_want = play()
    assert got == want and got.decisions > 0
    for name in ("pos", "hp", "energy", "alive", "target", "unit", "moves"):
        assert np.array_equal(getattr(sim_got.state, name), getattr(sim_want.state, name))
