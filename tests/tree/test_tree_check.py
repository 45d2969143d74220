"""check_tree and the constructors, with deliberately broken inputs."""

from __future__ import annotations

import re
from types import SimpleNamespace

import numpy as np
import numpy.typing as npt
import pytest

import gutree.tree.evaluate as evaluate_mod
from gutree.tree import GUT, Level, check_tree


def _const(shape: tuple[int, int], value: float = 0.0):  # type: ignore[no-untyped-def]
    def u(states: object, b: int, paths: npt.NDArray[np.int64]) -> npt.NDArray[np.float64]:
        return np.full((b, paths.shape[0], *shape), value) + np.eye(*shape)

    return u


def _good(name: str = "L", shape: tuple[int, int] = (2, 2)) -> Level:
    return Level(
        name, [f"r{i}" for i in range(shape[0])], [f"c{i}" for i in range(shape[1])], _const(shape)
    )


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"name": ""}, "Level.name: must be a non-empty string, got ''"),
        (
            {"row_labels": []},
            "Level 'L'.row_labels: must be a non-empty sequence of strings, got []",
        ),
        (
            {"row_labels": "ab"},
            "Level 'L'.row_labels: must be a non-empty sequence of strings, got 'ab'",
        ),
        (
            {"col_labels": ("A", "")},
            "Level 'L'.col_labels: label 1 must be a non-empty string, got ''",
        ),
        (
            {"col_labels": ("A", 3)},
            "Level 'L'.col_labels: label 1 must be a non-empty string, got 3",
        ),
        ({"row_labels": ("a", "a")}, "Level 'L'.row_labels: duplicate label 'a'"),
        ({"children": "col"}, "Level 'L'.children: must be one of 'situation', 'row', got 'col'"),
        ({"utility": 3}, "Level 'L'.utility: must be callable, got 3"),
    ],
)
def test_level_rejects_broken_fields(kwargs: dict[str, object], message: str) -> None:
    fields: dict[str, object] = {
        "name": "L",
        "row_labels": ("a", "b"),
        "col_labels": ("A", "B"),
        "utility": _const((2, 2)),
    }
    fields.update(kwargs)
    with pytest.raises(ValueError, match=re.escape(message)):
        Level(**fields)  # type: ignore[arg-type]


def test_gut_rejects_broken_level_lists() -> None:
    with pytest.raises(
        ValueError, match=re.escape("GUT.levels: must contain at least one Level, got 0")
    ):
        check_tree([])
    with pytest.raises(
        ValueError, match=re.escape("GUT.levels: level names must be unique, duplicated ['L']")
    ):
        check_tree([_good(), _good()])
    with pytest.raises(ValueError, match=re.escape("GUT.levels: item 1 must be a Level, got str")):
        check_tree([_good(), "level"])  # type: ignore[list-item]


def test_check_tree_accepts_good_trees(kit) -> None:  # type: ignore[no-untyped-def]
    gut = check_tree([_good("a"), _good("b", (3, 2))], states=None)
    assert gut.node_count() == 5
    check_tree(kit.make_gut(2, [(3, 3), (2, 3), (2, 2)]), states=np.linspace(0, 1, 4), batch_size=4)


def test_check_tree_rejects_wrong_utility_shape() -> None:
    bad = Level("b", ("x", "y"), ("X", "Y", "Z"), _const((2, 2)))
    with pytest.raises(
        ValueError,
        match=re.escape(
            "Level 'b'.utility: returned shape (3, 4, 2, 2), expected (3, 4, 2, 3) "
            "(batch_size, units, rows, cols)"
        ),
    ):
        check_tree([_good("a"), bad], states=np.zeros(3), batch_size=3)


@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_check_tree_rejects_non_finite_payoffs(value: float) -> None:
    bad = Level("b", ("x", "y"), ("X", "Y"), _const((2, 2), value))
    msg = "Level 'b'.utility: returned non-finite payoffs (NaN or inf)"
    with pytest.raises(ValueError, match=re.escape(msg)):
        check_tree([_good("a"), bad], states=np.zeros(1))
    # decide checks the same on every call: NaN never reaches the solver
    with pytest.raises(ValueError, match=re.escape(msg)):
        GUT([_good("a"), bad]).decide(None, 1)


def _fake_solver(row: list[float], col: list[float]):  # type: ignore[no-untyped-def]
    def solve(payoffs: npt.NDArray[np.float64]) -> SimpleNamespace:
        n = payoffs.shape[0]
        return SimpleNamespace(
            row_strategies=np.tile(row, (n, 1)),
            col_strategies=np.tile(col, (n, 1)),
            values=np.zeros(n),
            is_pure=np.zeros(n, dtype=bool),
        )

    return solve


@pytest.mark.parametrize(
    ("row", "col", "message"),
    [
        ([1.2, -0.2], [0.5, 0.5], "Level 'a': negative row strategy probability"),
        ([0.5, 0.5], [0.7, 0.7], "Level 'a': col strategy does not sum to 1"),
        ([0.6, 0.6], [0.5, 0.5], "Level 'a': row strategy does not sum to 1"),
    ],
)
def test_check_tree_rejects_broken_probabilities(
    monkeypatch: pytest.MonkeyPatch, row: list[float], col: list[float], message: str
) -> None:
    # the CP module's axioms are checked on whatever the game module returns
    monkeypatch.setattr(evaluate_mod, "solve_valid_batch", _fake_solver(row, col))
    with pytest.raises(ValueError, match=re.escape(message)):
        check_tree([_good("a")], states=np.zeros(1))


@pytest.mark.parametrize(
    ("scale", "shift", "message"),
    [
        (1.1, 0.0, "Level 'a': situation probabilities of a unit sum to 1.1, not 1"),
        (1.0, -0.3, "Level 'a': negative situation probability"),
    ],
)
def test_check_tree_rejects_a_broken_cp_module(
    monkeypatch: pytest.MonkeyPatch, scale: float, shift: float, message: str
) -> None:
    def broken(x: npt.NDArray[np.float64], y: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        p = x[..., :, None] * y[..., None, :] * scale
        p[..., 0, 0] += shift
        p[..., 0, 1] -= shift
        return p

    monkeypatch.setattr(evaluate_mod, "situation_probabilities", broken)
    with pytest.raises(ValueError, match=re.escape(message)):
        check_tree([_good("a")], states=np.zeros(1))


def test_joint_check_sums_over_all_paths() -> None:
    from gutree.tree.check import _check_joint
    from gutree.tree.evaluate import LevelSolution

    gut = GUT([_good("a"), _good("b")])
    z = np.zeros

    def sol(probs: npt.NDArray[np.float64]) -> LevelSolution:
        b, u = probs.shape[:2]
        return LevelSolution(probs, z((b, u, 2)), z((b, u, 2)), z((b, u)), z((b, u), bool), probs)

    top = np.full((1, 1, 2, 2), 0.25)
    good_below = np.full((1, 4, 2, 2), 0.25)
    _check_joint(gut, [sol(top), sol(good_below)])
    bad_below = good_below.copy()
    bad_below[0, 3] = 0.5  # the unit under (1, 1) sums to 2: the joint sums to 1.25
    with pytest.raises(
        ValueError, match=re.escape("GUT: joint probability over all paths sums to 1.25, not 1")
    ):
        _check_joint(gut, [sol(top), sol(bad_below)])
