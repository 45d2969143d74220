"""The tree API without silent surprises: the batch is inferred or refused, one word for a
level's strategies (labels) and another for the chosen one (choice), levels numbered from
1 everywhere, a labelled most probable path, read-only arrays, and ``constant_utility``."""

from __future__ import annotations

import re
from types import SimpleNamespace

import numpy as np
import pytest

from gutree.tree import (
    GUT,
    Decision,
    JointPath,
    Level,
    batch_size_of,
    check_tree,
    constant_utility,
    joint_distribution,
)

RPS = [[0.0, -1.0, 1.0], [1.0, 0.0, -1.0], [-1.0, 1.0, 0.0]]


def _tree() -> GUT:
    """Two levels: a 2x2 game with a mixed equilibrium, then a 3x3 one per situation."""
    top = Level("what", ("a", "b"), ("A", "B"), constant_utility([[3, -1], [-2, 4]]))
    below = Level(
        "how", ("r", "p", "s"), ("R", "P", "S"),
        constant_utility(lambda path: np.array(RPS) + path[0][0] + 2 * path[0][1]),
    )  # fmt: skip
    return GUT([top, below])


def _scaled(states: object, batch_size: int, paths: np.ndarray) -> np.ndarray:
    """Payoffs that depend on the state (one number a state)."""
    x = np.asarray(states, dtype=float).reshape(batch_size, 1, 1, 1)
    return x * np.array([[1.0, -1.0], [-1.0, 1.0]]) + np.array([[0.5, 0.0], [0.0, 0.0]])


# ------------------------------------------------------------------- the batch
@pytest.mark.parametrize(
    ("states", "n"),
    [([1, 2, 3], 3), ((1, 2), 2), (np.zeros((4, 2)), 4), (SimpleNamespace(batch_size=5), 5)],
)
def test_a_batch_without_batch_size_is_inferred(states: object, n: int) -> None:
    gut = _tree()
    assert batch_size_of(states) == n
    assert len(gut.decide(states)) == n
    assert gut.decide_paths(states).shape == (n, 2, 2)
    assert gut.solve_all(states)[1].payoffs.shape == (n, 4, 3, 3)
    check_tree(gut, states)


def test_three_states_give_three_decisions_that_follow_each_state() -> None:
    gut = GUT([Level("only", ("x", "y"), ("X", "Y"), _scaled)])
    states = [0.0, 2.0, -3.0]
    decisions = gut.decide(states)
    assert len(decisions) == 3
    assert [d.to_dict() for d in decisions] == [gut.decide_one([s]).to_dict() for s in states]


@pytest.mark.parametrize(
    ("states", "kind"),
    [(None, "NoneType"), (5, "int"), ({"x": [1, 2]}, "dict"), (np.float64(1), "float64")],
)
def test_a_state_that_is_not_a_batch_fails_in_one_line(states: object, kind: str) -> None:
    gut = _tree()
    calls = [gut.decide, gut.decide_paths, gut.solve_all]
    if states is not None:  # check_tree(gut) without states runs the static checks only
        calls.append(lambda s: check_tree(gut, s))
    for call in calls:
        with pytest.raises(ValueError) as err:
            call(states)
        message = str(err.value)
        assert "\n" not in message
        assert message.startswith(f"batch_size: not given, and a {kind} does not say how many")
        assert "decide_one(state)" in message
    assert gut.decide(states, 1)[0].path == gut.decide_one(states).path  # explicit: fine


def test_an_empty_batch_is_refused() -> None:
    with pytest.raises(ValueError, match=re.escape("the batch of states is empty (0)")):
        _tree().decide([])


# -------------------------------------------------------- labels and choices
def test_labels_are_all_strategies_and_choices_the_chosen_ones() -> None:
    gut = _tree()
    d = gut.decide_one(None)
    for level, step in zip(gut.levels, d.steps, strict=True):
        assert step.row_labels == level.row_labels and step.col_labels == level.col_labels
        assert step.row_choice == level.row_labels[step.row]
        assert step.col_choice == level.col_labels[step.col]
    assert d.row_choices == tuple(s.row_choice for s in d.steps)
    assert d.choices == tuple((s.row_choice, s.col_choice) for s in d.steps)
    assert not hasattr(Level, "row_choice") and "row_choices" not in Decision.to_dict(d)


def test_the_old_names_still_work_and_say_they_are_renamed() -> None:
    d = _tree().decide_one(None)
    step = d.steps[0]
    with pytest.warns(
        DeprecationWarning, match=r"LevelStep\.row_label is renamed LevelStep\.row_choice"
    ):
        assert step.row_label == step.row_choice
    with pytest.warns(DeprecationWarning, match=r"LevelStep\.col_label is renamed"):
        assert step.col_label == step.col_choice
    with pytest.warns(
        DeprecationWarning, match=r"Decision\.row_labels is renamed Decision\.row_choices"
    ):
        assert d.row_labels == d.row_choices
    with pytest.warns(DeprecationWarning, match=r"Decision\.labels is renamed Decision\.choices"):
        assert d.labels == d.choices


# ------------------------------------------------------------ level numbers
def test_levels_are_numbered_from_one_in_explain_and_in_unit_paths() -> None:
    gut = _tree()
    d = gut.decide_one(None)
    text = d.explain()
    for n, step in enumerate(d.steps, start=1):
        assert f"Level {n} '{step.level}' (unit {step.unit})" in text
        # unit_paths(n)[unit] is the path the decision took above level n
        assert tuple(map(tuple, gut.unit_paths(n)[step.unit].tolist())) == d.path[: n - 1]
        np.testing.assert_array_equal(gut.unit_paths(step.level), gut.unit_paths(n))
    assert gut.level_number("how") == 2


def test_bad_level_numbers_and_the_old_zero_based_paths() -> None:
    gut = _tree()
    with pytest.raises(ValueError, match=r"level: must be a level number in \[1, 2\]"):
        gut.unit_paths(0)
    with pytest.raises(
        ValueError, match=r"level: no level named 'who'; the levels are 'what', 'how'"
    ):
        gut.unit_paths("who")
    with pytest.warns(DeprecationWarning, match=r"GUT\.paths\(i\) counts levels from 0"):
        old = gut.paths(1)
    np.testing.assert_array_equal(old, gut.unit_paths(2))


# ------------------------------------------------------ the most probable path
def test_most_probable_returns_the_labelled_map_path() -> None:
    gut = _tree()
    jd = joint_distribution(gut, None)
    best = jd.most_probable()
    assert isinstance(best, JointPath)
    d = gut.decide_one(None, "map")
    assert (best.path, best.choices) == (d.path, d.choices)
    assert best.probability == pytest.approx(d.joint_probability)
    assert best == jd.path(best.index)
    assert best.probability == float(jd.probabilities.max())


# --------------------------------------------------------------- read-only
@pytest.mark.parametrize("rule", ["map", "greedy", "sample"])
@pytest.mark.parametrize("states", [[0.0], [0.0, 1.0, 2.0]])
def test_every_array_of_a_decision_is_read_only(rule: str, states: list[float]) -> None:
    gut = _tree()
    rng = np.random.default_rng(0)
    decisions = gut.decide(states, rule=rule, rng=rng)
    back = Decision.from_dict(decisions[0].to_dict())
    for d in [*decisions, back]:
        for step in d.steps:
            arrays = [step.payoff, step.row_strategy, step.col_strategy, step.situation_probs]
            if step.max_marginals is not None:
                arrays.append(step.max_marginals)
            for a in arrays:
                assert not a.flags.writeable
                with pytest.raises(ValueError, match="read-only"):
                    a[...] = 0.0
    for sol in gut.solve_all(states):
        assert not any(a.flags.writeable for a in vars(sol).values())
    jd = joint_distribution(gut, None)
    assert not (jd.paths.flags.writeable or jd.probabilities.flags.writeable)


def test_the_utilitys_own_array_is_left_writable() -> None:
    mine = np.array([[[[1.0, 0.0], [0.0, 1.0]]]])

    def utility(states: object, batch_size: int, paths: np.ndarray) -> np.ndarray:
        return mine

    d = GUT([Level("l", ("a", "b"), ("A", "B"), utility)]).decide_one(None)
    assert not d.steps[0].payoff.flags.writeable and mine.flags.writeable


# ----------------------------------------------------------- constant_utility
def test_constant_utility_broadcasts_one_matrix_to_every_unit_and_state() -> None:
    utility = constant_utility([[3, -1], [-2, 4]])
    out = utility(None, 4, np.zeros((3, 1, 2), dtype=np.int64))
    assert out.shape == (4, 3, 2, 2) and not out.flags.writeable
    np.testing.assert_array_equal(out[2, 1], [[3, -1], [-2, 4]])
    d = _tree().decide_one(None)
    assert d.steps[0].value == pytest.approx(1.0)  # the tour's game: v = 1
    np.testing.assert_allclose(d.steps[0].row_strategy, [0.6, 0.4])


def test_constant_utility_of_a_path_depends_on_the_path_only() -> None:
    gut = _tree()
    sols = gut.solve_all([0.0, 7.0])
    paths = gut.unit_paths(2)
    for u, ((g, k),) in enumerate(paths.tolist()):
        expected = np.array(RPS) + g + 2 * k
        np.testing.assert_array_equal(sols[1].payoffs[0, u], expected)
        np.testing.assert_array_equal(sols[1].payoffs[1, u], expected)


@pytest.mark.parametrize(
    ("payoff", "message"),
    [
        ([1, 2], "constant_utility: payoff must be a non-empty 2-D matrix, got shape (2,)"),
        ([[1, float("nan")]], "constant_utility: payoff must be finite (no NaN or inf)"),
        ([["a"]], "constant_utility: payoff must be a 2-D matrix of numbers"),
    ],
)
def test_constant_utility_rejects_bad_matrices(payoff: object, message: str) -> None:
    with pytest.raises(ValueError) as err:
        constant_utility(payoff)  # type: ignore[arg-type]
    assert str(err.value) == message


def test_a_constant_of_the_wrong_shape_is_caught_when_the_level_is_evaluated() -> None:
    gut = GUT([Level("l", ("a", "b", "c"), ("A", "B"), constant_utility([[1, 2], [3, 4]]))])
    with pytest.raises(ValueError, match=r"Level 'l'\.utility: returned shape \(1, 1, 2, 2\)"):
        gut.decide_one(None)
