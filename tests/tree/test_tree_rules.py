"""Decision rules: MAP vs greedy, sampling frequencies, ties, determinism, batching."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
import pytest
from scipy.stats import chisquare

import gutree.tree.decide as decide_mod
import gutree.tree.evaluate as evaluate_mod
from gutree.games import solve_batch
from gutree.tree import GUT, Level, joint_distribution

# Level 1: no saddle point; x = y = (0.4, 0.6) exactly (2x2 formula).
LEVEL1 = np.array([[2.0, -1.0], [-1.0, 1.0]])
# Level 2 under situation (1, 1): rock-paper-scissors, x = y = (1/3, 1/3, 1/3).
RPS = np.array([[0.0, -1.0, 1.0], [1.0, 0.0, -1.0], [-1.0, 1.0, 0.0]])
# Level 2 elsewhere: a strict saddle point at (0, 0) (pure, probability 1).
SADDLE = np.array([[3.0, 4.0, 5.0], [0.0, 1.0, 2.0], [-1.0, 0.0, 1.0]])


def _crafted_gut() -> GUT:
    def u1(states: object, b: int, paths: npt.NDArray[np.int64]) -> npt.NDArray[np.float64]:
        return np.broadcast_to(LEVEL1, (b, paths.shape[0], 2, 2)).copy()

    def u2(states: object, b: int, paths: npt.NDArray[np.int64]) -> npt.NDArray[np.float64]:
        mats = [RPS if tuple(p[0]) == (1, 1) else SADDLE for p in paths]
        return np.broadcast_to(np.stack(mats), (b, len(mats), 3, 3)).copy()

    return GUT(
        [
            Level("first", ("a", "b"), ("A", "B"), u1),
            Level("second", ("x", "y", "z"), ("X", "Y", "Z"), u2),
        ]
    )


def test_map_and_greedy_differ_on_crafted_tree() -> None:
    # Greedy (Algorithm 1) takes each side's most probable level-1 strategy, (b, B) with
    # probability 0.6 * 0.6 = 0.36, but below it lies rock-paper-scissors, whose best
    # situation has probability 1/9: joint 0.04. MAP weighs the subtrees: (a, B) has
    # 0.4 * 0.6 = 0.24 and a pure child (probability 1), joint 0.24. (a, B) and (b, A)
    # tie exactly; the tie rule takes the smallest row-major index, (a, B) = (0, 1).
    gut = _crafted_gut()
    greedy = gut.decide_one(None, rule="greedy")
    best = gut.decide_one(None, rule="map")
    assert greedy.path == ((1, 1), (0, 0))
    assert greedy.joint_probability == pytest.approx(0.36 / 9)
    assert best.path == ((0, 1), (0, 0))
    assert best.choices == (("a", "B"), ("x", "X"))
    assert best.joint_probability == pytest.approx(0.24)
    assert best.map_probability == pytest.approx(0.24)
    jd = joint_distribution(gut, None)
    assert jd.probabilities.max() == pytest.approx(0.24)
    # max-marginals at level 1: each situation's best complete path
    mm = best.steps[0].max_marginals
    assert mm is not None
    np.testing.assert_allclose(mm, [[0.16, 0.24], [0.24, 0.04]], rtol=1e-9)


def test_sample_frequencies_match_joint_distribution(kit) -> None:  # type: ignore[no-untyped-def]
    gut = kit.make_gut(seed=11, shapes=[(2, 2), (2, 3)], mixed_bias=1.0)
    n = 20_000
    states = np.zeros(n)
    jd = joint_distribution(gut, np.zeros(1))
    assert (jd.probabilities > 0.01).sum() >= 8  # a genuinely spread distribution
    rng = np.random.default_rng(np.random.SeedSequence(42))
    decisions = gut.decide(states, n, "sample", rng)
    index = {tuple(map(tuple, p)): j for j, p in enumerate(jd.paths.tolist())}
    counts = np.zeros(len(index))
    for d in decisions:
        counts[index[d.path]] += 1
    support = jd.probabilities > 0
    assert counts[~support].sum() == 0
    expected = jd.probabilities[support] * n
    p_value = chisquare(counts[support], expected).pvalue
    assert p_value > 1e-3
    # the reported joint probability is the product along the sampled path
    d = decisions[0]
    assert d.joint_probability == pytest.approx(jd.probabilities[index[d.path]])


def test_sample_requires_generator(kit) -> None:  # type: ignore[no-untyped-def]
    gut = kit.make_gut(seed=1, shapes=[(2, 2), (2, 2)])
    with pytest.raises(ValueError, match=r"rng: rule 'sample' requires a numpy.random.Generator"):
        gut.decide(None, 1, "sample")
    with pytest.raises(ValueError, match=r"rule: must be one of 'map', 'greedy', 'sample'"):
        gut.decide(None, 1, "best")
    with pytest.raises(ValueError, match=r"batch_size: must be an integer >= 1, got 0"):
        gut.decide(None, 0)


def test_twin_runs_are_identical(kit) -> None:  # type: ignore[no-untyped-def]
    gut = kit.make_gut(seed=5, shapes=[(3, 3), (2, 3), (2, 2)])
    states = np.linspace(0.0, 1.0, 6)
    for rule in ("map", "greedy"):
        a = [d.to_dict() for d in gut.decide(states, 6, rule)]
        b = [d.to_dict() for d in gut.decide(states, 6, rule)]
        assert a == b
    runs = [
        [d.path for d in gut.decide(states, 6, "sample", np.random.default_rng(seed))]
        for seed in (7, 7, 8)
    ]
    assert runs[0] == runs[1]
    many = [
        [d.path for d in gut.decide(np.zeros(50), 50, "sample", np.random.default_rng(s))]
        for s in (7, 8)
    ]
    assert many[0] != many[1]


@pytest.mark.parametrize("rule", ["map", "greedy"])
def test_batch_decide_equals_per_state_decide(kit, rule: str) -> None:  # type: ignore[no-untyped-def]
    gut = kit.make_gut(seed=9, shapes=[(2, 3), (3, 2), (2, 2)])
    states = np.array([0.0, 0.3, 1.5, 2.0, 4.0])
    batch = gut.decide(states, len(states), rule)
    single = [gut.decide_one(states[b : b + 1], rule) for b in range(len(states))]
    for d_batch, d_one in zip(batch, single, strict=True):
        assert d_batch.path == d_one.path
        assert d_batch.joint_probability == pytest.approx(d_one.joint_probability, rel=1e-12)
        for s1, s2 in zip(d_batch.steps, d_one.steps, strict=True):
            np.testing.assert_array_equal(s1.payoff, s2.payoff)
            np.testing.assert_allclose(s1.situation_probs, s2.situation_probs, atol=1e-12)
    # the states really change the decisions (otherwise the test above is weak)
    assert len({d.path for d in batch}) > 1


class _Counter:
    def __init__(self) -> None:
        self.solve_calls: list[int] = []

    def solve(self, payoffs):  # type: ignore[no-untyped-def]
        self.solve_calls.append(payoffs.shape[0])
        return solve_batch(payoffs)


def _counting_gut(requested: list[tuple[int, int]]) -> GUT:
    def make(i: int, shape: tuple[int, int]):  # type: ignore[no-untyped-def]
        def u(states: object, b: int, paths: npt.NDArray[np.int64]) -> npt.NDArray[np.float64]:
            requested.append((i, paths.shape[0]))
            seed = [i, *(paths.ravel() + 1).tolist()]
            return np.random.default_rng(seed).normal(size=(b, paths.shape[0], *shape))

        return u

    shapes = [(2, 2), (3, 3), (3, 2)]
    return GUT(
        [
            Level(
                f"L{i}", [f"r{j}" for j in range(s[0])], [f"c{j}" for j in range(s[1])], make(i, s)
            )
            for i, s in enumerate(shapes)
        ]
    )


def test_units_computed_only_when_needed(monkeypatch: pytest.MonkeyPatch) -> None:
    counter = _Counter()
    monkeypatch.setattr(evaluate_mod, "solve_valid_batch", counter.solve)
    monkeypatch.setattr(decide_mod, "solve_valid_batch", counter.solve)
    requested: list[tuple[int, int]] = []
    gut = _counting_gut(requested)
    assert gut.node_count() == 41
    gut.decide(np.zeros(25), 25, "map")
    # MAP: every unit, one utility call and one solve_batch call per level, whole batch
    assert requested == [(0, 1), (1, 4), (2, 36)]
    assert counter.solve_calls == [25 * 1, 25 * 4, 25 * 36]
    for rule, rng in (("greedy", None), ("sample", np.random.default_rng(0))):
        requested.clear()
        counter.solve_calls.clear()
        gut.decide(None, 1, rule, rng)
        assert requested == [(0, 1), (1, 1), (2, 1)]
        assert counter.solve_calls == [1, 1, 1]


def test_greedy_is_algorithm_1_argmax_of_each_side(kit) -> None:  # type: ignore[no-untyped-def]
    gut = kit.make_gut(seed=3, shapes=[(3, 3), (3, 2)])
    d = gut.decide_one(None, "greedy")
    for step in d.steps:
        assert step.row == int(np.argmax(step.row_strategy))
        assert step.col == int(np.argmax(step.col_strategy))
    assert d.map_probability is None
    assert all(s.max_marginals is None for s in d.steps)


def test_all_pure_tree_has_probability_one_and_rules_agree() -> None:
    # The paper's "Low Bound": every unit pure => the chosen path has probability 1, and
    # MAP, greedy and sample all follow the saddle points (the authors' pure descent).
    def make(shape: tuple[int, int], level: int):  # type: ignore[no-untyped-def]
        def u(states: object, b: int, paths: npt.NDArray[np.int64]) -> npt.NDArray[np.float64]:
            out = np.empty((b, paths.shape[0], *shape))
            g, k = np.meshgrid(np.arange(shape[0]), np.arange(shape[1]), indexing="ij")
            for n, p in enumerate(paths):
                h = int(np.abs(p).sum()) + level
                c1, c2 = h % shape[0], (3 * h + 1) % shape[1]
                out[:, n] = -((g - c1) ** 2) + (k - c2) ** 2  # strict saddle at (c1, c2)
            return out

        return u

    shapes = [(3, 2), (2, 3), (3, 3)]
    gut = GUT(
        [
            Level(
                f"P{i}", [f"r{j}" for j in range(s[0])], [f"c{j}" for j in range(s[1])], make(s, i)
            )
            for i, s in enumerate(shapes)
        ]
    )
    d_map = gut.decide_one(None, "map")
    d_greedy = gut.decide_one(None, "greedy")
    d_sample = gut.decide_one(None, "sample", np.random.default_rng(1))
    assert all(s.is_pure for s in d_map.steps)
    assert d_map.joint_probability == 1.0
    assert d_map.path == d_greedy.path == d_sample.path
