"""The decision path on adjacency lists and batched arrays equals, bit for bit, its old
version on dense ``(n, n)`` matrices (``reference_dense``: its structures unchanged, the
rules changed on purpose since written there densely too) on random
views: the same orders and the same random draws, for every GUT policy, decision rule,
decision model and information model; and each rewritten function equals the one it
replaced."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

import helpers.reference_dense as ref
from gutree.domain.explore import ExploreConfig, ExplorerView
from gutree.domain.explore.gut.features import explore_features
from gutree.domain.explore.gut.levels import build_explore_gut, decide_batch, decide_explore
from gutree.domain.explore.gut.summary import stack
from gutree.needs.config import NeedsConfig
from gutree.policies import make_explorer_policy
from gutree.policies.communication import (
    Lists,
    closed_lists,
    complete_flooding,
    component_diameters,
    flooding,
    graph_lists,
)
from gutree.policies.knowledge import (
    BLOCK,
    batched_summary,
    blocks,
    estimates_for,
    local_aliens,
    member_sums,
)
from gutree.policies.orders import OrderBuilder, choice_targets, row_groups
from gutree.policies.qmix_greedy import local_win_probability

CFG = ExploreConfig()
DECIDE = {"gut-fc": ref.decide_fc, "gut-nc": ref.decide_nc, "gut-pc": ref.decide_pc,
          "qmix-greedy": ref.decide_qmix}  # fmt: skip


def random_view(
    make: Callable[..., ExplorerView], seed: int, n_e: int | None = None, n_a: int | None = None
) -> ExplorerView:
    """Teams scattered over a square a few sensing ranges wide (clusters, chains and
    isolated explorers), random HP / energy (some below the needs thresholds), deaths,
    past hits (HP_uc) and HP_asc."""
    rng = np.random.default_rng(seed)
    n_e = int(rng.integers(1, 40)) if n_e is None else n_e
    n_a = int(rng.integers(1, 30)) if n_a is None else n_a
    side = CFG.explorer_sensing_range * rng.uniform(1.0, 5.0) * np.sqrt(max(n_e, n_a) / 10)
    hp_uc = np.where(rng.random((n_e, n_a)) < 0.3, rng.uniform(0.5, 9.0, (n_e, n_a)), 0.0)
    return make(
        rng.uniform(0, side, (n_e, 2)),
        rng.uniform(0, side, (n_a, 2)),
        alien_hp=rng.uniform(1, 100, n_a).round(rng.integers(0, 3)),
        hp=rng.uniform(1, 100, n_e),
        energy=rng.uniform(0, 100, n_e),
        alien_energy=np.where(rng.random(n_a) < 0.1, 0.0, rng.uniform(0, 100, n_a)),
        hp_uc=hp_uc,
        hp_asc=float(rng.uniform(0, 40)),
        alive=rng.random(n_e) < 0.85,
        alien_alive=rng.random(n_a) < 0.9,
    )


def _random_graph(rng: np.random.Generator, n: int, directed: bool) -> np.ndarray:
    g = rng.random((n, n)) < rng.uniform(0.02, 0.5)
    if not directed:
        g = np.triu(g, 1)
        g = g | g.T
    return g


def _same_orders(a: Any, b: Any) -> None:
    for field in ("formation", "target", "group", "comm_rounds", "move"):
        assert np.array_equal(getattr(a, field), getattr(b, field)), field


CASES = [
    (name, rule, model, info)
    for name in ("gut-fc", "gut-nc", "gut-pc", "qmix-greedy")
    for rule, model in (("map", "paper"), ("greedy", "paper"), ("sample", "paper"),
                        ("map", "authors-code"))
    for info in ("complete", "linear", "poly")
]  # fmt: skip


@pytest.mark.parametrize(("name", "rule", "model", "info"), CASES)
def test_policy_orders_equal_the_dense_version(
    make_view: Callable[..., ExplorerView], name: str, rule: str, model: str, info: str
) -> None:
    graphs = ("complete", "range") if name == "gut-fc" else (None,)
    for seed in range(12):
        view = random_view(make_view, 1000 * seed + len(name))
        for graph in graphs:
            opts: dict[str, Any] = {"rule": rule, "decision_model": model}
            if graph is not None:
                opts["graph"] = graph
            new, old = (make_explorer_policy(name, info, **opts) for _ in range(2))
            r_new, r_old = np.random.default_rng(seed), np.random.default_rng(seed)
            _same_orders(new.decide(view, r_new), DECIDE[name](old, view, r_old))
            assert r_new.bit_generator.state == r_old.bit_generator.state


@pytest.mark.parametrize("name", ["gut-nc", "gut-pc", "qmix-greedy", "gut-fc"])
def test_more_deciders_than_a_block(make_view: Callable[..., ExplorerView], name: str) -> None:
    """Over BLOCK deciders: the sums over members are computed block by block."""
    view = random_view(make_view, 7, n_e=BLOCK + 45, n_a=60)
    assert int(view.alive.sum()) > BLOCK
    for info in ("linear", "complete"):
        new, old = (make_explorer_policy(name, info, rule="sample") for _ in range(2))
        r_new, r_old = np.random.default_rng(3), np.random.default_rng(3)
        _same_orders(new.decide(view, r_new), DECIDE[name](old, view, r_old))
        assert r_new.bit_generator.state == r_old.bit_generator.state


@pytest.mark.parametrize("directed", [False, True])
def test_flooding_equals_the_reach_matrix(directed: bool) -> None:
    rng = np.random.default_rng(11)
    for _ in range(60):
        n = int(rng.integers(1, 30))
        g = _random_graph(rng, n, directed)
        alive = rng.random(n) < 0.8
        labels, rounds = flooding(g, alive)
        ref_labels, ref_rounds = ref.flooding(g, alive)
        assert np.array_equal(labels, ref_labels) and np.array_equal(rounds, ref_rounds)
        assert np.array_equal(
            component_diameters(g, labels), ref.component_diameters(g, ref_labels)
        )


def test_complete_flooding_equals_flooding_the_complete_graph() -> None:
    rng = np.random.default_rng(5)
    for n in range(1, 12):
        alive = rng.random(n) < 0.6
        got = complete_flooding(alive)
        want = ref.flooding(ref.complete_graph(alive), alive)
        assert all(np.array_equal(a, b) for a, b in zip(got, want, strict=True))


def test_lists_equal_the_dense_neighbourhoods() -> None:
    rng = np.random.default_rng(2)
    for _ in range(40):
        n = int(rng.integers(1, 25))
        g = _random_graph(rng, n, bool(rng.integers(2)))
        alive = rng.random(n) < 0.8
        dense = ref.closed_neighbourhood(g, alive)
        assert np.array_equal(closed_lists(g, alive).dense(0, n), dense)
        assert np.array_equal(graph_lists(g, alive).dense(0, n), dense & ~np.eye(n, dtype=bool))
        rows = rng.permutation(n)[: int(rng.integers(0, n + 1))]
        assert np.array_equal(closed_lists(g, alive).take(rows).dense(0, rows.size), dense[rows])
        assert np.array_equal(Lists.from_dense(dense).dense(0, n), dense)


@pytest.mark.parametrize("info", ["complete", "linear", "poly"])
def test_summaries_equal_the_stacked_summaries(
    make_view: Callable[..., ExplorerView], info: str
) -> None:
    for seed in range(10):
        view = random_view(make_view, seed)
        alive = np.asarray(view.alive)
        dense = ref.closed_neighbourhood(view.observation, alive)
        lists = closed_lists(view.observation, alive)
        known = local_aliens(view, lists)
        assert np.array_equal(known, ref.local_aliens(view, dense))
        rows = np.flatnonzero(alive & known.any(axis=1))
        if rows.size == 0:
            continue
        pol = make_explorer_policy("gut-nc", info)
        est = estimates_for(view, lists.take(rows), pol.info, np.random.default_rng(seed))
        want_est = ref.estimates_for(view, dense[rows], pol.info, np.random.default_rng(seed))
        assert np.array_equal(est.attack_cost, want_est.attack_cost)
        assert np.array_equal(est.energy, want_est.energy)
        batch, ids = batched_summary(
            view, lists.take(rows), known[rows], pol.info, np.random.default_rng(seed)
        )
        old = ref.build_summaries(
            view, dense[rows], known[rows], pol.info, np.random.default_rng(seed)
        )
        want = stack(old)
        for side in ("explorers", "aliens"):
            a, b = getattr(batch, side), getattr(want, side)
            for f in ("xy", "hp", "energy", "attack_cost", "mask"):
                assert np.array_equal(getattr(a, f), getattr(b, f)), (side, f)
        for b_row, s in enumerate(old):
            assert ids[b_row, : s.m].tolist() == s.aliens.ids.tolist()
            assert np.all(ids[b_row, s.m :] == -1)


PAIRS = [("map", "paper"), ("greedy", "paper"), ("sample", "paper"), ("sample", "authors-code")]


@pytest.mark.parametrize(("rule", "model"), PAIRS)
def test_decide_batch_equals_decide_explore(
    make_view: Callable[..., ExplorerView], rule: str, model: str
) -> None:
    cfg = NeedsConfig()
    for seed in range(10):
        view = random_view(make_view, seed)
        alive = np.asarray(view.alive)
        lists = closed_lists(view.observation, alive)
        known = local_aliens(view, lists)
        rows = np.flatnonzero(alive & known.any(axis=1))
        for take in (rows, rows[:1]):  # a batch, and one state (the tree's one-state path)
            if take.size == 0:
                continue
            pol = make_explorer_policy("gut-nc", "complete")
            batch, ids = batched_summary(
                view, lists.take(take), known[take], pol.info, np.random.default_rng(0)
            )
            summaries = ref.build_summaries(
                view, ref.closed_neighbourhood(view.observation, alive)[take], known[take],
                pol.info, np.random.default_rng(0),
            )  # fmt: skip
            r_new, r_old = np.random.default_rng(seed), np.random.default_rng(seed)
            got = decide_batch(batch, cfg, rule, r_new, model)
            want = decide_explore(summaries, cfg, rule, r_old, model)
            assert r_new.bit_generator.state == r_old.bit_generator.state
            for b, d in enumerate(want):
                assert tuple(map(tuple, got.path[b].tolist())) == d.tree.path
                assert got.groups[b] == d.groups
                assert choice_targets(got, ids)[b, : d.groups].tolist() == list(d.target_ids)


def test_decide_paths_are_the_decisions_paths(make_view: Callable[..., ExplorerView]) -> None:
    view = random_view(make_view, 3, n_e=30, n_a=20)
    alive = np.asarray(view.alive)
    lists = closed_lists(view.observation, alive)
    known = local_aliens(view, lists)
    rows = np.flatnonzero(alive & known.any(axis=1))
    batch, _ = batched_summary(
        view, lists.take(rows), known[rows], make_explorer_policy("gut-nc").info,
        np.random.default_rng(0),
    )  # fmt: skip
    feats = explore_features(batch, NeedsConfig())
    gut = build_explore_gut(NeedsConfig())
    for rule in ("map", "greedy", "sample"):
        got = gut.decide_paths(feats, rows.size, rule, np.random.default_rng(1))
        want = gut.decide(feats, rows.size, rule, np.random.default_rng(1))
        assert [tuple(map(tuple, p)) for p in got.tolist()] == [d.path for d in want]


def test_row_groups_equal_member_groups(make_view: Callable[..., ExplorerView]) -> None:
    rng = np.random.default_rng(9)
    for seed in range(20):
        view = random_view(make_view, seed, n_e=int(rng.integers(2, 40)), n_a=5)
        alive = np.asarray(view.alive)
        lists = closed_lists(view.observation, alive).take(np.flatnonzero(alive))
        targets = np.full((lists.n_rows, 3), -1, dtype=np.int64)
        g = rng.integers(1, 4, lists.n_rows)
        for b in range(lists.n_rows):
            targets[b, : g[b]] = rng.integers(0, view.n_aliens, g[b])
        got = row_groups(view, lists, targets)
        for b in range(lists.n_rows):
            want = ref.member_groups(view, lists.row(b), targets[b, : g[b]])
            assert got[lists.indptr[b] : lists.indptr[b + 1]].tolist() == want.tolist()
        out = OrderBuilder(view)
        out.engage_rows(lists.take([0]), np.ones(lists.sizes[0], np.int64), targets[:1])
        old = OrderBuilder(view)
        old.engage(lists.row(0), 1, targets[0, : g[0]])
        assert np.array_equal(out.group, old.group) and np.array_equal(out.target, old.target)


def test_member_sums_by_blocks_equal_the_whole_product(
    make_view: Callable[..., ExplorerView],
) -> None:
    rng = np.random.default_rng(4)
    for n_rows in (1, 2, BLOCK, BLOCK + 1, BLOCK + 2, 2 * BLOCK + 1, 3 * BLOCK + 7):
        assert all(hi - lo >= 2 for lo, hi in blocks(n_rows)) or n_rows == 1
        dense = rng.random((n_rows, 70)) < 0.3
        dense[:, 0] = True
        lists = Lists.from_dense(dense)
        values = rng.uniform(0, 100, 70)
        assert np.array_equal(member_sums(values, lists), dense.astype(np.float64) @ values)
        view = random_view(make_view, int(n_rows), n_e=70, n_a=12)
        pol = make_explorer_policy("qmix-greedy", "linear")
        known = rng.random((n_rows, 12)) < 0.5
        known[:, 0] = True
        got = local_win_probability(view, lists, known, pol, np.random.default_rng(0))
        want = ref.local_win_probability_dense(view, dense, known, pol, np.random.default_rng(0))
        assert np.array_equal(got, want)
