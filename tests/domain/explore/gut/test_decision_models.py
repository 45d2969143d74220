"""The decision models of the Explore GUT: ``paper`` (default) and ``authors-code``
(docs/explore-gut.md, "Decision models")."""

from __future__ import annotations

import json

import numpy as np
import pytest

from gutree.domain.explore.gut.decision import ExploreDecision
from gutree.domain.explore.gut.features import explore_features
from gutree.domain.explore.gut.levels import build_explore_gut, decide_explore
from gutree.domain.explore.gut.models import DECISION_MODELS, decide_pure, stopped_level
from gutree.domain.explore.gut.summary import KnowledgeSummary, stack
from gutree.needs import NeedsConfig
from gutree.tree import GUT, Level

CFG = NeedsConfig()
AUTHORS = "authors-code"


def _summary(n: int, m: int, energy: float = 100.0) -> KnowledgeSummary:
    return KnowledgeSummary.from_dict(
        {
            "explorers": [
                {"id": i, "x": 0.0, "y": float(i), "hp": 100, "energy": energy} for i in range(n)
            ],
            "aliens": [
                {"id": 100 + j, "x": 30.0, "y": float(j), "hp": 100, "energy": 100}
                for j in range(m)
            ],
        }
    )


def _random_summary(rng: np.random.Generator, n: int, m: int, ties: bool) -> KnowledgeSummary:
    def side(k: int, first: int) -> list[dict[str, float]]:
        energy = rng.choice([20.0, 60.0, 100.0], k) if ties else rng.uniform(1, 100, k)
        return [
            {
                "id": first + i,
                "x": float(rng.uniform(-50, 50)),
                "y": float(rng.uniform(-50, 50)),
                "hp": float(rng.uniform(1, 100)),
                "energy": float(energy[i]),
            }
            for i in range(k)
        ]

    return KnowledgeSummary.from_dict({"explorers": side(n, 0), "aliens": side(m, 100)})


# The team sizes of a band test: every (n, m) in 1..30 with m/n <= 6. Above m/n = 6 the
# W of full-energy teams drops below 0.002 and the cut to int(1000 W) can tie the rows
# (test_the_integer_cut_can_tie_level1_at_very_unequal_sizes).
PAIRS = [(n, m) for n in range(1, 31) for m in range(1, 31) if m / n <= 6]


def _paper_band(ratio: float) -> str:
    if ratio <= 1 / 5 or 1 / 3 < ratio <= 4 / 9:
        return "attack"
    return "defend"


def test_authors_code_level1_gives_attack_up_to_one_third_and_defend_above() -> None:
    decisions = decide_explore([_summary(n, m) for n, m in PAIRS], CFG, decision_model=AUTHORS)
    got = {(n, m): d.formation for (n, m), d in zip(PAIRS, decisions, strict=True)}
    want = {(n, m): "attack" if m / n <= 1 / 3 else "defend" for n, m in PAIRS}
    assert got == want
    # both sides of each band edge are in the grid
    assert {(1, 5), (3, 1), (3, 2), (9, 4), (9, 5)} <= set(got)


def test_paper_level1_gives_the_four_bands() -> None:
    decisions = decide_explore([_summary(n, m) for n, m in PAIRS], CFG)
    got = {(n, m): d.formation for (n, m), d in zip(PAIRS, decisions, strict=True)}
    assert got == {(n, m): _paper_band(m / n) for n, m in PAIRS}


def test_the_band_result_does_not_depend_on_the_energies() -> None:
    rng = np.random.default_rng(np.random.SeedSequence(31))
    sizes = [(int(rng.integers(3, 26)), int(rng.integers(1, 31))) for _ in range(40)]
    sizes = [(n, m) for n, m in sizes if m / n <= 1.5]
    summaries = [_summary(n, m, energy=float(rng.uniform(60, 100))) for n, m in sizes]
    decisions = decide_explore(summaries, CFG, decision_model=AUTHORS)
    for (n, m), d in zip(sizes, decisions, strict=True):
        assert d.formation == ("attack" if m / n <= 1 / 3 else "defend"), (n, m)


def test_the_integer_cut_can_tie_level1_at_very_unequal_sizes() -> None:
    # one explorer against 10 aliens: W < 0.001 everywhere, so int(1000 W) is all 0 and
    # the tie goes to the first strategy (Attack), where the uncut game says Defend
    (d,) = decide_explore(_summary(1, 10), CFG, decision_model=AUTHORS)
    assert d.tree is not None
    assert np.array_equal(d.tree.steps[0].payoff, np.zeros((2, 2)))
    assert d.formation == "attack"


def test_authors_level1_is_floor_1000_w_transposed() -> None:
    rng = np.random.default_rng(np.random.SeedSequence(3))
    summaries = [_random_summary(rng, n, m, False) for n, m in [(1, 1), (5, 3), (3, 7), (9, 2)]]
    feats = explore_features(stack(summaries), CFG)
    (level1, *_) = build_explore_gut(CFG, AUTHORS).solve_all(feats, len(summaries))
    expect = np.floor(1000.0 * feats.w).transpose(0, 2, 1)
    assert np.array_equal(level1.payoffs[:, 0], expect)
    assert np.array_equal(level1.payoffs[:, 0], np.round(level1.payoffs[:, 0]))


def test_level3_is_plus_h_and_level2_keeps_the_configs_sign() -> None:
    rng = np.random.default_rng(np.random.SeedSequence(4))
    summaries = [_random_summary(rng, n, m, False) for n, m in [(4, 4), (6, 2), (2, 5)]]
    feats = explore_features(stack(summaries), CFG, merged_lists=True)
    authors = build_explore_gut(CFG, AUTHORS).solve_all(feats, 3)
    plus = build_explore_gut(NeedsConfig(utility_sign="plus")).solve_all(feats, 3)
    minus = build_explore_gut(CFG).solve_all(feats, 3)
    np.testing.assert_array_equal(authors[2].payoffs, plus[2].payoffs)  # +H
    np.testing.assert_array_equal(authors[1].payoffs, minus[1].payoffs)  # -E
    assert not np.array_equal(plus[2].payoffs, minus[2].payoffs)
    # with the config's sign flipped too, level 3 stays +H
    both = build_explore_gut(NeedsConfig(utility_sign="plus"), AUTHORS).solve_all(feats, 3)
    np.testing.assert_array_equal(both[2].payoffs, plus[2].payoffs)


def test_nearest_and_lowest_are_one_list_sorted_last_by_energy() -> None:
    # explorers at the origin; aliens by distance 10, 20, 30, 50 with energies 90, 100, 40, 40
    s = KnowledgeSummary.from_dict(
        {
            "explorers": [{"id": 0, "x": 0, "y": 0, "hp": 100, "energy": 100}],
            "aliens": [
                {"id": 10, "x": 10, "y": 0, "hp": 100, "energy": 90},
                {"id": 11, "x": 50, "y": 0, "hp": 100, "energy": 40},
                {"id": 12, "x": 30, "y": 0, "hp": 100, "energy": 40},
                {"id": 13, "x": 20, "y": 0, "hp": 100, "energy": 100},
            ],
        }
    )
    paper = explore_features(stack([s]), CFG).alien_rank[0]
    merged = explore_features(stack([s]), CFG, merged_lists=True).alien_rank[0]
    assert paper.tolist() == [[0, 3, 2, 1], [1, 2, 0, 3], [3, 0, 1, 2]]
    # lowest energy first; 11 and 12 tie at 40, and the earlier distance sort puts 12 first
    assert merged.tolist() == [[2, 1, 0, 3], [2, 1, 0, 3], [3, 0, 1, 2]]
    (d,) = decide_explore(s, CFG, decision_model=AUTHORS)
    assert d.target_rule in ("nearest", "lowest") and d.targets == (2, 1, 0, 3)


@pytest.mark.parametrize("ties", [False, True])
def test_merged_rows_against_an_oracle(ties: bool) -> None:
    rng = np.random.default_rng(np.random.SeedSequence(40 + ties))
    summaries = [_random_summary(rng, n, m, ties) for n, m in [(1, 1), (4, 6), (7, 3), (3, 40)]]
    batch = stack(summaries)
    paper = explore_features(batch, CFG)
    merged = explore_features(batch, CFG, merged_lists=True)
    for b, s in enumerate(summaries):
        ex, al = s.explorers, s.aliens
        mean_d = np.hypot(*(ex.xy[:, None, :] - al.xy[None, :, :]).transpose(2, 0, 1)).mean(0)
        t = CFG.alien_gamma * al.energy
        oracle = sorted(range(s.m), key=lambda j: (t[j], mean_d[j], j))
        for r in (0, 1):
            assert merged.alien_rank[b, r, : s.m].tolist() == oracle
    # the level-2/3 inputs of both merged rows are those of one list; the rest is unchanged
    for name in ("d", "q", "tr_m"):
        got = getattr(merged, name)
        np.testing.assert_array_equal(got[:, 0], got[:, 1])
        np.testing.assert_array_equal(got[:, 2], getattr(paper, name)[:, 2])
        if not ties:  # no energy ties: the merged list is the paper's "lowest" list
            np.testing.assert_array_equal(got[:, 1], getattr(paper, name)[:, 1])
    for name in ("n", "m", "w", "f0", "tr_e", "k_eff", "g"):
        np.testing.assert_array_equal(getattr(merged, name), getattr(paper, name))


@pytest.mark.parametrize("model", DECISION_MODELS)
def test_every_explore_unit_is_pure(model: str) -> None:
    # every unit's payoff is separable (W a product of a row and a column factor, E and H
    # sums of a row and a column term), so a pure saddle point exists, cut or not: the
    # authors' "stop at a mixed unit" never fires in this tree
    rng = np.random.default_rng(np.random.SeedSequence(50))
    summaries = [
        _random_summary(rng, int(rng.integers(1, 12)), int(rng.integers(1, 12)), bool(i % 2))
        for i in range(60)
    ]
    for cfg in (CFG, NeedsConfig(utility_sign="plus"), NeedsConfig(w_rule="clip")):
        feats = explore_features(stack(summaries), cfg, merged_lists=model == AUTHORS)
        for sol in build_explore_gut(cfg, model).solve_all(feats, len(summaries)):
            assert sol.is_pure.all()


class _Crafted:
    """A utility from a function of (state, path) -> matrix."""

    def __init__(self, fn, shape):  # type: ignore[no-untyped-def]
        self.fn, self.shape = fn, shape

    def __call__(self, states, batch_size, paths):  # type: ignore[no-untyped-def]
        out = np.empty((batch_size, paths.shape[0], *self.shape))
        for b in range(batch_size):
            for u in range(paths.shape[0]):
                out[b, u] = self.fn(int(states[b]), tuple(map(tuple, paths[u].tolist())))
        return out


# no saddle point: x = y = (0.4, 0.6), so MAP and greedy pick (1, 1)
MIXED = [[2.0, -1.0], [-1.0, 1.0]]
PURE_ROOT = [[3.0, 2.0], [0.0, 1.0]]  # saddle (0, 1)
PURE_LEAF = [[5.0, 4.0], [1.0, 0.0]]  # saddle (0, 1)


def _crafted_gut() -> GUT:
    """State 0: root pure, its saddle's child mixed; 1: root mixed; 2: everything pure."""

    def root(state: int, path: tuple) -> list[list[float]]:  # type: ignore[type-arg]
        return MIXED if state == 1 else PURE_ROOT

    def leaf(state: int, path: tuple) -> list[list[float]]:  # type: ignore[type-arg]
        return MIXED if state == 0 and path == ((0, 1),) else PURE_LEAF

    return GUT(
        [
            Level("top", ("a", "b"), ("x", "y"), _Crafted(root, (2, 2))),
            Level("low", ("c", "d"), ("z", "w"), _Crafted(leaf, (2, 2))),
        ]
    )


def test_pure_descent_stops_at_the_first_mixed_unit() -> None:
    gut = _crafted_gut()
    stop_low, stop_top, pure = decide_pure(gut, np.array([0, 1, 2]), 3)
    # state 0: the pure root pair (0, 1) is followed; its child is mixed: (0, 0) there
    assert stop_low.path == ((0, 1), (0, 0))
    assert stopped_level(stop_low) == 1
    assert stop_low.joint_probability == pytest.approx(0.4 * 0.4)
    # state 1: the root is mixed: the descent stops there, both levels take (0, 0)
    assert stop_top.path == ((0, 0), (0, 0))
    assert stopped_level(stop_top) == 0
    assert stop_top.steps[1].unit == 0 and stop_top.steps[1].is_pure
    # state 2: all pure: the saddle pairs, as MAP and greedy give
    assert pure.path == ((0, 1), (0, 1)) and stopped_level(pure) is None
    assert pure.joint_probability == 1.0
    for rule in ("map", "greedy"):
        assert gut.decide_one(np.array([2]), rule).path == pure.path
    # MAP and greedy do not stop: they take the mixed unit's most probable situation
    for rule in ("map", "greedy"):
        assert gut.decide_one(np.array([0]), rule).path == ((0, 1), (1, 1))
        assert gut.decide_one(np.array([1]), rule).path[0] == (1, 1)
    assert pure.rule == stop_top.rule == "pure"


def test_pure_descent_batch_equals_single() -> None:
    gut = _crafted_gut()
    together = decide_pure(gut, np.array([2, 0, 1]), 3)
    for state, d in zip((2, 0, 1), together, strict=True):
        (alone,) = decide_pure(gut, np.array([state]), 1)
        assert alone.to_dict() == d.to_dict()


def test_authors_code_decision_on_the_explore_tree_is_its_saddle_path() -> None:
    rng = np.random.default_rng(np.random.SeedSequence(6))
    summaries = [_random_summary(rng, int(rng.integers(1, 9)), int(rng.integers(0, 7)), False)
                 for _ in range(15)]  # fmt: skip
    for d in decide_explore(summaries, CFG, decision_model=AUTHORS):
        assert d.decision_model == AUTHORS
        if d.tree is None:
            assert d.formation == "patrol"
            continue
        assert d.tree.rule == "pure" and all(s.is_pure for s in d.tree.steps)
        for s in d.tree.steps:  # a pure saddle: x and y are unit vectors at (row, col)
            assert s.row_strategy[s.row] == 1.0 and s.col_strategy[s.col] == 1.0


def test_default_model_is_the_paper_and_unchanged() -> None:
    rng = np.random.default_rng(np.random.SeedSequence(7))
    summaries = [_random_summary(rng, int(rng.integers(1, 9)), int(rng.integers(1, 7)), True)
                 for _ in range(10)]  # fmt: skip
    default = decide_explore(summaries, CFG)
    paper = decide_explore(summaries, CFG, decision_model="paper")
    assert [d.to_dict() for d in default] == [d.to_dict() for d in paper]
    assert all(d.decision_model == "paper" and d.tree is not None for d in default)
    assert all(d.tree.rule == "map" for d in default if d.tree is not None)
    assert build_explore_gut(CFG) is build_explore_gut(CFG)


def test_the_models_disagree_where_the_bands_differ() -> None:
    s = _summary(4, 1)  # m/n = 1/4: the paper defends, the authors' code attacks
    (paper,) = decide_explore(s, CFG)
    (authors,) = decide_explore(s, CFG, decision_model=AUTHORS)
    assert (paper.formation, authors.formation) == ("defend", "attack")


def test_bad_decision_model_or_rule_is_one_clear_error() -> None:
    s = _summary(2, 2)
    msg = "decision_model: must be one of ('paper', 'authors-code'), got 'authors'"
    with pytest.raises(ValueError) as err:
        decide_explore(s, CFG, decision_model="authors")
    assert str(err.value) == msg
    with pytest.raises(ValueError, match="decision_model: must be one of"):
        build_explore_gut(CFG, "x")
    with pytest.raises(ValueError, match="rule: must be one of"):
        decide_explore(s, CFG, rule="best", decision_model=AUTHORS)


def test_decision_records_and_explains_its_model() -> None:
    s = _summary(5, 3)
    for model in DECISION_MODELS:
        (d,) = decide_explore(s, CFG, decision_model=model)
        data = json.loads(json.dumps(d.to_dict()))
        assert data["decision_model"] == model
        assert ExploreDecision.from_dict(data).to_dict() == d.to_dict()
        assert f"decision model: {model} (" in d.explain()
    old = {k: v for k, v in data.items() if k != "decision_model"}
    assert ExploreDecision.from_dict(old).decision_model == "paper"
    with pytest.raises(ValueError, match=r"ExploreDecision\.decision_model: must be one of"):
        ExploreDecision.from_dict({**data, "decision_model": "x"})
    patrol = KnowledgeSummary.from_dict({"explorers": [{"id": 0, "x": 0, "y": 0, "hp": 9,
                                                        "energy": 9}]})  # fmt: skip
    (p,) = decide_explore(patrol, CFG, decision_model=AUTHORS)
    assert p.decision_model == AUTHORS and "decision model: authors-code" in p.explain()
